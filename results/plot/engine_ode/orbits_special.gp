# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'orbits_special.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'special points'
set xlabel 'mu'
set ylabel 'T'
set grid
set key outside bottom center horizontal box
set bmargin 6
spec(s) = s ne '-' && s ne ''
set key off
set bmargin
set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05
plot 'orbits_special.tsv' using 5:(spec(strcol(1)) ? $7 : NaN) with points pt 7 ps 1.3 lc rgb '#000000' notitle, \
     'orbits_special.tsv' using 5:(spec(strcol(1)) ? $7 : NaN):(strcol(1)) with labels offset char 1.3,0.9 font ',12' notitle
set output
