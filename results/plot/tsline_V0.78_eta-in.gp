# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'tsline_V0.78_eta-in.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set ytics add ('0.002' 0.002, '0.005' 0.005, '0.02' 0.02, '0.05' 0.05, '0.2' 0.2, '0.5' 0.5, '2' 2, '5' 5, '20' 20, '50' 50, '200' 200, '500' 500, '2000' 2000, '5000' 5000, '20000' 20000, '50000' 50000, '200000' 200000, '500000' 500000)
set arrow from 4.5999999999999996,11.220853772275852 to 4.6106707059701142,12.393960574168823 nohead back lw 2.5 lc rgb '#0072b2'
set title 'tumbling-to-swinging line: V* = 0.78, η_{mb}* = 0, plane = eta-in:shear'
set xlabel 'η_{in}*'
set ylabel 'γ̇*'
set logscale y
set grid
set key outside bottom center horizontal box
set bmargin 6
plot for [g in '0 1'] '../tsline_V0.78_eta-in.tsv' using 3:(strcol(1) eq g ? $4 : NaN) with lines lw 2.5 lc rgb '#0072b2' title (g eq '0' ? 'tumbling → swinging (exact-flow connection)' : '')
set output
