# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'compare_V0.78_eta-mb_qs-mb.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'tank-treading boundary per model level: V* = 0.78, η_{in}* = 1, plane = eta-mb:shear'
set xlabel 'η_{mb}*'
set ylabel 'γ̇*'
set logscale y
set grid
set key outside bottom center horizontal box
set bmargin 10
keep(c, g) = (k_ = (c || (k_prev && g == g_prev)), k_prev = c, g_prev = g, k_)
k_prev = 0; g_prev = -1
sptype(s) = s eq '1' ? 'BT' : s eq '2' ? 'CP' : s eq '3' ? 'GH' : s eq '4' ? 'X' : s eq '6' ? 'TS' : s eq '5' || s eq 'END' ? '-' : s
plot for [c=0:3] '../compare_V0.78_eta-mb_qs-mb.tsv' using 6:(keep(column(2) == c && strcol(1) eq 'ellipsoid' && (strcol(3) eq 'fold' || strcol(3) eq 'hopf') && column(4) == 1, column(2)) ? $7 : NaN) with lines lw 3 lc rgb '#0072b2' notitle, \
     for [c=0:3] '../compare_V0.78_eta-mb_qs-mb.tsv' using 6:(keep(column(2) == c && strcol(1) eq 'ellipsoid' && (strcol(3) eq 'fold' || strcol(3) eq 'hopf') && column(4) == 0, column(2)) ? $7 : NaN) with lines lw 1.2 dt 2 lc rgb '#0072b2' notitle, \
     NaN with lines lw 3 lc rgb '#0072b2' title 'ellipsoid', \
     for [c=0:3] '../compare_V0.78_eta-mb_qs-mb.tsv' using 6:(keep(column(2) == c && strcol(1) eq 'qs-cubic' && (strcol(3) eq 'fold' || strcol(3) eq 'hopf') && column(4) == 1, column(2)) ? $7 : NaN) with lines lw 3 lc rgb '#d55e00' notitle, \
     for [c=0:3] '../compare_V0.78_eta-mb_qs-mb.tsv' using 6:(keep(column(2) == c && strcol(1) eq 'qs-cubic' && (strcol(3) eq 'fold' || strcol(3) eq 'hopf') && column(4) == 0, column(2)) ? $7 : NaN) with lines lw 1.2 dt 2 lc rgb '#d55e00' notitle, \
     NaN with lines lw 3 lc rgb '#d55e00' title 'qs-cubic', \
     for [c=0:3] '../compare_V0.78_eta-mb_qs-mb.tsv' using 6:(keep(column(2) == c && strcol(1) eq 'fixed-shape' && (strcol(3) eq 'fold' || strcol(3) eq 'hopf') && column(4) == 1, column(2)) ? $7 : NaN) with lines lw 3 lc rgb '#009e73' notitle, \
     for [c=0:3] '../compare_V0.78_eta-mb_qs-mb.tsv' using 6:(keep(column(2) == c && strcol(1) eq 'fixed-shape' && (strcol(3) eq 'fold' || strcol(3) eq 'hopf') && column(4) == 0, column(2)) ? $7 : NaN) with lines lw 1.2 dt 2 lc rgb '#009e73' notitle, \
     NaN with lines lw 3 lc rgb '#009e73' title 'fixed-shape', \
     NaN with lines lw 1.2 dt 2 lc rgb '#555555' title 'fold / Hopf inside', \
     '../compare_V0.78_eta-mb_qs-mb.tsv' using 6:(sptype(strcol(3)) eq 'BT' ? $7 : NaN) with points pt 5 ps 1.8 lw 2 lc rgb '#000000' title 'BT (Bogdanov-Takens)', \
     '../compare_V0.78_eta-mb_qs-mb.tsv' using 6:(sptype(strcol(3)) eq 'CP' ? $7 : NaN) with points pt 9 ps 1.8 lw 2 lc rgb '#000000' title 'CP (cusp)', \
     '../compare_V0.78_eta-mb_qs-mb.tsv' using 6:(sptype(strcol(3)) eq 'GH' ? $7 : NaN) with points pt 7 ps 1.8 lw 2 lc rgb '#000000' title 'GH (generalised Hopf)', \
     '../compare_V0.78_eta-mb_qs-mb.tsv' using 6:(sptype(strcol(3)) eq 'X' ? $7 : NaN) with points pt 3 ps 1.8 lw 2 lc rgb '#000000' title 'X (crossing)', \
     '../compare_V0.78_eta-mb_qs-mb.tsv' using 6:(sptype(strcol(3)) eq 'TS' ? $7 : NaN) with points pt 13 ps 1.8 lw 2 lc rgb '#000000' title 'TS (tumbling/swinging switch)'
set output
