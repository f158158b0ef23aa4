# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 900,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'fig2.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'Fig. 2: V* = 0.78, η_{in}* = 1, γ̇ η_0 R_S^3/k_BT = 36.8'
set xlabel 'γ̇*'
set ylabel 'f_{tum} / f_{tum}^{KS}'
set logscale x
set yrange [-0.050000000000000003:1.3]
set key bottom left box opaque
set grid
plot 'fig2_etamb2.9.tsv' using 1:15:16 with yerrorbars lc rgb '#0072b2' dt 1 lw 1.5 pt 7 ps 0.8 title 'η_{mb}* = 2.9, noise (±1 s.e.)', \
     'fig2_etamb2.9.tsv' using 1:15 with lines lc rgb '#0072b2' dt 1 lw 2 notitle, \
     'fig2_etamb2.9.tsv' using 1:6 with lines lc rgb '#0072b2' dt 2 lw 2 title 'η_{mb}* = 2.9, no noise (exact flow)', \
     'fig2_etamb4.1.tsv' using 1:15:16 with yerrorbars lc rgb '#d55e00' dt 1 lw 1.5 pt 7 ps 0.8 title 'η_{mb}* = 4.1, noise (±1 s.e.)', \
     'fig2_etamb4.1.tsv' using 1:15 with lines lc rgb '#d55e00' dt 1 lw 2 notitle, \
     'fig2_etamb4.1.tsv' using 1:6 with lines lc rgb '#d55e00' dt 2 lw 2 title 'η_{mb}* = 4.1, no noise (exact flow)'
set output
