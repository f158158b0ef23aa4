# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'fig3.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'oscillation amplitudes: V* = 0.9, η_{in}* = 6, η_{mb}* = 0'
set xlabel 'γ̇*'
set ylabel 'amplitude'
set logscale x
set grid
set key outside bottom center horizontal box
brk(g, v) = (b_ = (g != g_last), g_last = g, b_ ? NaN : v)
g_last = NaN
plot '../fig3.tsv' using 1:7 with points pt 7 title 'α_D amplitude', \
     '../fig3.tsv' using 1:10 with points pt 5 title 'θ amplitude (rad)'
set output
