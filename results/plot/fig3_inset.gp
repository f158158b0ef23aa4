# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'fig3_inset.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'bending energy'
set xlabel 'α_D / α_D^{max}'
set ylabel 'F / 8πκ'
set grid
set key outside bottom center horizontal box
set bmargin 6
plot for [g in '0.78 0.85 0.9'] '../fig3_inset.tsv' using 4:(strcol(1) eq g ? $3 : NaN) with lines lw 2 title 'V* = '.g
set output
