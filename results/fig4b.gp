# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1200,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'fig4b.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'Dynamic phase diagram (Fig. 4b), η_{mb}* = 0'
set xlabel 'η_{in}*'
set ylabel 'γ̇* = γ̇ η_0 R_S^3 / κ'
set logscale y
set xrange [1:10]
set yrange [0.10000000000000001:100]
set key outside right top box opaque
set grid
plot 'fig4b.tsv' using 4:($3==0 ? $5 : 1/0) with lines lc rgb '#0072b2' dt 2 lw 2 title 'V* = 0.78, tank-treading boundary', \
     'fig4b.tsv' using 4:($3==1 ? $5 : 1/0) with lines lc rgb '#0072b2' dt 2 lw 2 notitle, \
     'fig4b.tsv' using 4:($3==2 ? $5 : 1/0) with lines lc rgb '#0072b2' dt 1 lw 2 title 'V* = 0.78, tumbling → swinging', \
     'fig4b.tsv' using 4:($3==3 ? $5 : 1/0) with lines lc rgb '#d55e00' dt 2 lw 2 title 'V* = 0.85, tank-treading boundary', \
     'fig4b.tsv' using 4:($3==4 ? $5 : 1/0) with lines lc rgb '#d55e00' dt 2 lw 2 notitle, \
     'fig4b.tsv' using 4:($3==5 ? $5 : 1/0) with lines lc rgb '#d55e00' dt 1 lw 2 title 'V* = 0.85, tumbling → swinging', \
     'fig4b.tsv' using 4:($3==6 ? $5 : 1/0) with lines lc rgb '#009e73' dt 2 lw 2 title 'V* = 0.9, tank-treading boundary', \
     'fig4b.tsv' using 4:($3==7 ? $5 : 1/0) with lines lc rgb '#009e73' dt 2 lw 2 notitle, \
     'fig4b.tsv' using 4:($3==8 ? $5 : 1/0) with lines lc rgb '#009e73' dt 1 lw 2 title 'V* = 0.9, tumbling → swinging'
set output
