# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'fig2_etamb2.9.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'tumbling frequency / Keller-Skalak: V* = 0.78, η_{in}* = 1, η_{mb}* = 2.9'
set xlabel 'γ̇*'
set ylabel 'f_{tum} / f_{KS}'
set logscale x
set grid
set key outside bottom center horizontal box
brk(g, v) = (b_ = (g != g_last), g_last = g, b_ ? NaN : v)
g_last = NaN
plot '../fig2_etamb2.9.tsv' using 1:6 with linespoints lw 2 pt 7 title 'exact flow', \
     '../fig2_etamb2.9.tsv' using 1:8 with points pt 4 ps 1.5 title 'RK4 with the reset rule', \
     '../fig2_etamb2.9.tsv' using 1:15:16 with yerrorbars pt 9 ps 1.2 title 'thermal noise (± s.e.)'
set output
