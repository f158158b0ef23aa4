# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 900,600 font 'Sans,13'
if (!exists('outfile')) outfile = 'compare_V0.78_eta-mb_qs-mb.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'tank-treading boundary of the model levels, V* = 0.78'
set xlabel 'η_{mb}*'
set ylabel 'γ̇*'
set logscale y
set key top right box opaque
set grid
plot for [c=0:2] 'compare_V0.78_eta-mb_qs-mb.tsv' using (strcol(1) eq 'ellipsoid' && $2 == c && $4 == 1 && (strcol(3) eq 'fold' || strcol(3) eq 'hopf' || strcol(3) eq 'limit') ? $6 : NaN):7 with lines lw 2 lc rgb '#000000' title (c == 0 ? 'ellipsoid' : ''), \
     'compare_V0.78_eta-mb_qs-mb.tsv' using (strcol(1) eq 'ellipsoid' && (strcol(3) eq 'BT' || strcol(3) eq 'CP' || strcol(3) eq 'GH') ? $6 : NaN):7 with points pt 7 ps 1.2 lc rgb '#000000' notitle, \
     for [c=0:1] 'compare_V0.78_eta-mb_qs-mb.tsv' using (strcol(1) eq 'qs-cubic' && $2 == c && $4 == 1 && (strcol(3) eq 'fold' || strcol(3) eq 'hopf' || strcol(3) eq 'limit') ? $6 : NaN):7 with lines lw 2 lc rgb '#d62728' title (c == 0 ? 'qs-cubic' : ''), \
     'compare_V0.78_eta-mb_qs-mb.tsv' using (strcol(1) eq 'qs-cubic' && (strcol(3) eq 'BT' || strcol(3) eq 'CP' || strcol(3) eq 'GH') ? $6 : NaN):7 with points pt 7 ps 1.2 lc rgb '#d62728' notitle, \
     for [c=0:0] 'compare_V0.78_eta-mb_qs-mb.tsv' using (strcol(1) eq 'fixed-shape' && $2 == c && $4 == 1 && (strcol(3) eq 'fold' || strcol(3) eq 'hopf' || strcol(3) eq 'limit') ? $6 : NaN):7 with lines lw 2 lc rgb '#2ca02c' title (c == 0 ? 'fixed-shape' : ''), \
     'compare_V0.78_eta-mb_qs-mb.tsv' using (strcol(1) eq 'fixed-shape' && (strcol(3) eq 'BT' || strcol(3) eq 'CP' || strcol(3) eq 'GH') ? $6 : NaN):7 with points pt 7 ps 1.2 lc rgb '#2ca02c' notitle, \
     'compare_V0.78_eta-mb_qs-mb.tsv' using (strcol(1) eq 'ellipsoid' && strcol(3) eq 'ts' ? $6 : NaN):7 with lines lw 2 dt 2 lc rgb '#000000' title 'ellipsoid tumbling-swinging'
set output
