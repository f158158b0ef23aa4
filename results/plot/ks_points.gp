# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'ks_points.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
stname(s) = s eq '0' ? 'undecided' : s eq '1' ? 'tank-treading' : s eq '2' ? 'tumbling' : s eq '3' ? 'swinging-reset' : s eq '4' ? 'swinging-smooth' : s
set offsets graph 0.1, graph 0.3, graph 0.1, graph 0.1
set title 'observation points'
set xlabel 'η_{in}*'
set ylabel 'γ̇*'
set grid
set key outside bottom center horizontal box
set bmargin 6
plot '../ks_points.tsv' using 2:4 with points pt 7 ps 2 title 'observations', \
     '../ks_points.tsv' using 2:4:(' '.stname(strcol(5))) with labels left offset char 1,0 notitle
set output
