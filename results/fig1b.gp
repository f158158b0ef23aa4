# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 900,600 font 'Sans,13'
if (!exists('outfile')) outfile = 'fig1b.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'Fig. 1b: V* = 0.78, η_{in}* = 1, η_{mb}* = 2.9, no noise (adaptive)'
set xlabel 'γ̇* t'
set ylabel 'θ / π'
set key top right box opaque
set grid
plot 'fig1b_shear1.8.tsv' using ($1*1.8):($3/pi) with lines lw 2 title 'γ̇* = 1.8', \
     'fig1b_shear3.tsv' using ($1*3):($3/pi) with lines lw 2 title 'γ̇* = 3', \
     'fig1b_shear10.tsv' using ($1*10):($3/pi) with lines lw 2 title 'γ̇* = 10'
set output
