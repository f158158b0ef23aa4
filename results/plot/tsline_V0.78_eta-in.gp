# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'tsline_V0.78_eta-in.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'tumbling-to-swinging line: V* = 0.78, η_{mb}* = 0, plane = eta-in:shear'
set xlabel 'η_{in}*'
set ylabel 'γ̇*'
set logscale y
set grid
set key outside bottom center horizontal box
brk(g, v) = (b_ = (g != g_last), g_last = g, b_ ? NaN : v)
g_last = NaN
plot '../tsline_V0.78_eta-in.tsv' using 3:(brk($1, $4)) with lines lw 2.5 title 'tumbling → swinging (exact-flow connection)', \
     '../tsline_V0.78_eta-in.tsv' using 3:($7 == 1 ? $4 : NaN) with points pt 7 ps 1.5 lc rgb '#000000' title 'turning point'
set output
