# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'shape_V0.78.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'shape family: V* = 0.78, η_{in}* = 1, η_{mb}* = 0'
set xlabel 'α_D'
set ylabel 'F / 8πκ'
set grid
set key outside bottom center horizontal box
set bmargin 6
plot 'shape_V0.78.tsv' using 1:5 with lines lw 2 title 'F / 8πκ'
set output
