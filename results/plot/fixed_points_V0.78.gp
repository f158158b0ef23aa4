# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'fixed_points_V0.78.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'fixed points: V* = 0.78, η_{in}* = 3.615, η_{mb}* = 0, γ̇* = 2.5'
set xlabel 'α_D'
set ylabel 'θ (rad)'
set grid
set key outside bottom center horizontal box
set bmargin 6
plot 'fixed_points_V0.78.tsv' using 1:($10 == 1 ? $2 : NaN) with points pt 7 ps 2 lc rgb '#0072b2' title 'stable', \
     'fixed_points_V0.78.tsv' using 1:($10 == 0 ? $2 : NaN) with points pt 6 ps 2 lw 2 lc rgb '#d55e00' title 'unstable'
set output
