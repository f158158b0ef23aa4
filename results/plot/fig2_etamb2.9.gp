# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 950,680 font 'Sans,13'
if (!exists('outfile')) outfile = 'fig2_etamb2.9.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'tumbling frequency: V* = 0.78, η_{in}* = 1, η_{mb}* = 2.9'
set xlabel 'γ̇*'
set ylabel 'f_{tum} / f_{tum}^{KS}'
set logscale x
set yrange [-0.050000000000000003:1.3]
set key bottom left font ',10' box opaque
set grid
set autoscale xfix
set offsets graph 0.02, graph 0.02, 0, 0
set xtics add ('0.002' 0.002, '0.005' 0.005, '0.02' 0.02, '0.05' 0.05, '0.2' 0.2, '0.5' 0.5, '2' 2, '5' 5, '20' 20, '50' 50, '200' 200, '500' 500, '2000' 2000, '5000' 5000, '20000' 20000, '50000' 50000, '200000' 200000, '500000' 500000)
plot '/work/main/results/fig2_etamb2.9.tsv' using 1:(($20 == 1) ? $19 : 1/0) with lines lc rgb '#0072b2' dt 1 lw 2.5 title 'η_{mb}* = 2.9: tumbling cycle branch (continued)', \
     '/work/main/results/fig2_etamb2.9.tsv' using 1:((1) ? $6 : 1/0) with points lc rgb '#0072b2' dt 1 lw 1.6 pt 6 ps 1.6 title 'η_{mb}* = 2.9: integration, exact flow', \
     '/work/main/results/fig2_etamb2.9.tsv' using 1:((1) ? $8 : 1/0) with points lc rgb '#0072b2' dt 1 lw 1.2 pt 2 ps 1.2 title 'η_{mb}* = 2.9: integration, RK4 with reset', \
     '/work/main/results/fig2_etamb2.9.tsv' using 1:15:16 with yerrorbars lc rgb '#0072b2' dt 1 lw 1 pt 9 ps 0.8 title 'η_{mb}* = 2.9: thermal noise (±1 s.e.)'
set output
