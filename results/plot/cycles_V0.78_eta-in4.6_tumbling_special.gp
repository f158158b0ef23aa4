# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'cycles_V0.78_eta-in4.6_tumbling_special.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'special points: V* = 0.78, η_{in}* = 4.6, η_{mb}* = 0'
set xlabel 'γ̇*'
set ylabel 'period'
set grid
set key outside bottom center horizontal box
set bmargin 6
spec(s) = s ne '-' && s ne ''
set key off
set bmargin
set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05
plot 'cycles_V0.78_eta-in4.6_tumbling_special.tsv' using 4:(spec(strcol(3)) ? $5 : NaN) with points pt 7 ps 1.3 lc rgb '#000000' notitle, \
     'cycles_V0.78_eta-in4.6_tumbling_special.tsv' using 4:(spec(strcol(3)) ? $5 : NaN):(strcol(3)) with labels offset char 1.3,0.9 font ',12' notitle
set output
