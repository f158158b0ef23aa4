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
brk(g, v) = (b_ = (g != g_last), g_last = g, b_ ? NaN : v)
g_last = NaN
plot '../fig3_inset.tsv' using 4:(brk($1, $3)) with lines lw 2 title 'F / 8πκ (one line per V*)'
set output
