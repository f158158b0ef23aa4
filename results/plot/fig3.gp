# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 950,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'fig3.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'oscillation amplitudes: V* = 0.9, η_{in}* = 6, η_{mb}* = 0'
set xlabel 'γ̇*'
set ylabel 'oscillation amplitude (half peak-to-peak)'
set logscale x
set yrange [0:0.29999999999999999]
set key top left font ',10' box opaque
set grid
set ytics nomirror
set y2tics
set y2label 'frequency (1/τ)'
set logscale y2
set format y2 '10^{%L}'
set autoscale xfix
set offsets graph 0.02, graph 0.02, 0, 0
set xtics add ('0.002' 0.002, '0.005' 0.005, '0.02' 0.02, '0.05' 0.05, '0.2' 0.2, '0.5' 0.5, '2' 2, '5' 5, '20' 20, '50' 50, '200' 200, '500' 500, '2000' 2000, '5000' 5000, '20000' 20000, '50000' 50000, '200000' 200000, '500000' 500000)
plot '/work/main/results/fig3.tsv' using 1:(($2 == 2 && $16 == 1) ? $13 : 1/0) with lines lc rgb '#0072b2' dt 2 lw 2.5 title 'α_D: cycle branch, tumbling', \
     '/work/main/results/fig3.tsv' using 1:((($2 == 3 || $2 == 4) && $16 == 1) ? $13 : 1/0) with lines lc rgb '#0072b2' dt 1 lw 2.5 title 'α_D: cycle branch, swinging', \
     '/work/main/results/fig3.tsv' using 1:((($2 == 3 || $2 == 4) && $16 == 1) ? $14/pi : 1/0) with lines lc rgb '#d55e00' dt 1 lw 2.5 title 'θ / π: cycle branch, swinging', \
     '/work/main/results/fig3.tsv' using 1:((1) ? $7 : 1/0) with points lc rgb '#0072b2' dt 1 lw 1.5 pt 6 ps 1.5 title 'α_D: integration', \
     '/work/main/results/fig3.tsv' using 1:(($2 == 3 || $2 == 4) ? $10/pi : 1/0) with points lc rgb '#d55e00' dt 1 lw 1.5 pt 6 ps 1.5 title 'θ / π: integration', \
     '/work/main/results/fig3.tsv' using 1:(($2 == 2 && $16 == 1) ? $15 : 1/0) with lines lc rgb '#009e73' dt 2 lw 2.5 title 'frequency: cycle branch (right axis)' axes x1y2, \
     '/work/main/results/fig3.tsv' using 1:((($2 == 3 || $2 == 4) && $16 == 1) ? $15 : 1/0) with lines lc rgb '#009e73' dt 1 lw 2.5 notitle axes x1y2, \
     '/work/main/results/fig3.tsv' using 1:((1) ? $11 : 1/0) with points lc rgb '#009e73' dt 1 lw 1.5 pt 8 ps 1.5 title 'frequency: integration' axes x1y2
set output
