# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 700,500 font 'Sans,13'
if (!exists('outfile')) outfile = 'fig3_inset.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'Fig. 3 inset: bending energy of the ellipsoid'
set xlabel 'α_D'
set ylabel 'F / 8πκ'
set key top right box opaque
set grid
plot 'fig3_inset.tsv' using 2:($1==0.78 ? $3 : 1/0) with lines lc rgb '#0072b2' dt 1 lw 2 title 'V* = 0.78', \
     'fig3_inset.tsv' using 2:($1==0.85 ? $3 : 1/0) with lines lc rgb '#d55e00' dt 1 lw 2 title 'V* = 0.85', \
     'fig3_inset.tsv' using 2:($1==0.9 ? $3 : 1/0) with lines lc rgb '#009e73' dt 1 lw 2 title 'V* = 0.9'
set output
