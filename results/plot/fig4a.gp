# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'fig4a.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'phase diagram: V* = 0.78,0.85,0.9, η_{in}* = 1, plane = eta-mb:shear'
set xlabel 'η_{mb}*'
set ylabel 'γ̇*'
set logscale y
set grid
set key outside bottom center horizontal box
plot '../fig4a.tsv' using 4:($3 == 0 ? $5 : NaN) with lines lw 2 dt 2 lc rgb '#0072b2' title 'V* = 0.78, tank-treading boundary', \
     '../fig4a.tsv' using 4:($3 == 1 ? $5 : NaN) with lines lw 2 dt 2 lc rgb '#0072b2' notitle, \
     '../fig4a.tsv' using 4:($3 == 2 ? $5 : NaN) with lines lw 2 lc rgb '#0072b2' title 'V* = 0.78, tumbling → swinging', \
     '../fig4a.tsv' using 4:($3 == 3 ? $5 : NaN) with lines lw 2 dt 2 lc rgb '#d55e00' title 'V* = 0.85, tank-treading boundary', \
     '../fig4a.tsv' using 4:($3 == 4 ? $5 : NaN) with lines lw 2 dt 2 lc rgb '#d55e00' notitle, \
     '../fig4a.tsv' using 4:($3 == 5 ? $5 : NaN) with lines lw 2 lc rgb '#d55e00' title 'V* = 0.85, tumbling → swinging', \
     '../fig4a.tsv' using 4:($3 == 6 ? $5 : NaN) with lines lw 2 dt 2 lc rgb '#009e73' title 'V* = 0.9, tank-treading boundary', \
     '../fig4a.tsv' using 4:($3 == 7 ? $5 : NaN) with lines lw 2 dt 2 lc rgb '#009e73' notitle, \
     '../fig4a.tsv' using 4:($3 == 8 ? $5 : NaN) with lines lw 2 lc rgb '#009e73' title 'V* = 0.9, tumbling → swinging'
set output
