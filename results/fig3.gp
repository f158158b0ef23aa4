# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 900,600 font 'Sans,13'
if (!exists('outfile')) outfile = 'fig3.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'Fig. 3: V* = 0.9, η_{in}* = 6, η_{mb}* = 0, no noise'
set xlabel 'γ̇*'
set ylabel 'oscillation amplitude (half peak-to-peak)'
set logscale x
set key top right box opaque
set grid
plot 'fig3.tsv' using 1:($2==2 ? $7 : 1/0) with linespoints lc rgb '#0072b2' dt 2 lw 2 pt 7 ps 0.8 title 'α_D, tumbling', \
     'fig3.tsv' using 1:(($2==3 || $2==4) ? $7 : 1/0) with linespoints lc rgb '#0072b2' dt 1 lw 2 pt 5 ps 0.8 title 'α_D, swinging', \
     'fig3.tsv' using 1:(($2==3 || $2==4) ? $10/pi : 1/0) with linespoints lc rgb '#d55e00' dt 1 lw 2 pt 9 ps 0.8 title 'θ / π, swinging'
set output
