# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'boundary_V0.90_eta-mb_curves.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'tank-treading boundary: V* = 0.9, η_{in}* = 1, plane = eta-mb:shear'
set xlabel 'η_{mb}*'
set ylabel 'γ̇*'
set logscale y
set grid
set key outside bottom center horizontal box
set bmargin 10
keep(c, g) = (k_ = (c || (k_prev && g == g_prev)), k_prev = c, g_prev = g, k_)
k_prev = 0; g_prev = -1
spec(s) = s ne '-' && s ne '' && s ne 'EP' && strstrt('|-|', '|'.s.'|') == 0
sptype(s) = s eq '1' ? 'BT' : s eq '2' ? 'CP' : s eq '3' ? 'GH' : s eq '4' ? 'X' : s eq '6' ? 'TS' : s eq '5' || s eq 'END' ? '-' : s
plot for [c=0:2] '../boundary_V0.90_eta-mb_curves.tsv' using 8:(keep(column(1) == c && (strcol(2) eq '1' || strcol(2) eq 'fold') && column(4) == 1, column(1)) ? $9 : NaN) with lines lw 3 lc rgb '#0072b2' notitle, \
     for [c=0:2] '../boundary_V0.90_eta-mb_curves.tsv' using 8:(keep(column(1) == c && (strcol(2) eq '1' || strcol(2) eq 'fold') && column(4) == 0, column(1)) ? $9 : NaN) with lines lw 1.2 dt 2 lc rgb '#0072b2' notitle, \
     for [c=0:2] '../boundary_V0.90_eta-mb_curves.tsv' using 8:(keep(column(1) == c && (strcol(2) eq '2' || strcol(2) eq 'hopf') && column(4) == 1, column(1)) ? $9 : NaN) with lines lw 3 lc rgb '#d55e00' notitle, \
     for [c=0:2] '../boundary_V0.90_eta-mb_curves.tsv' using 8:(keep(column(1) == c && (strcol(2) eq '2' || strcol(2) eq 'hopf') && column(4) == 0, column(1)) ? $9 : NaN) with lines lw 1.2 dt 2 lc rgb '#d55e00' notitle, \
     for [c=0:2] '../boundary_V0.90_eta-mb_curves.tsv' using 8:(keep(column(1) == c && column(5) == 1, column(1)) ? $9 : NaN) with lines lw 2 dt 3 lc rgb '#009e73' notitle, \
     NaN with lines lw 2 dt 3 lc rgb '#009e73' title 'edge of the bistable window', \
     NaN with lines lw 3 lc rgb '#0072b2' title 'fold (boundary)', \
     NaN with lines lw 3 lc rgb '#d55e00' title 'Hopf (boundary)', \
     NaN with lines lw 1.2 dt 2 lc rgb '#555555' title 'fold / Hopf inside', \
     '../boundary_V0.90_eta-mb_special.tsv' using 8:(sptype(strcol(2)) eq 'BT' ? $9 : NaN) with points pt 5 ps 1.8 lw 2 lc rgb '#000000' title 'BT (Bogdanov-Takens)', \
     '../boundary_V0.90_eta-mb_special.tsv' using 8:(sptype(strcol(2)) eq 'CP' ? $9 : NaN) with points pt 9 ps 1.8 lw 2 lc rgb '#000000' title 'CP (cusp)', \
     '../boundary_V0.90_eta-mb_special.tsv' using 8:(sptype(strcol(2)) eq 'GH' ? $9 : NaN) with points pt 7 ps 1.8 lw 2 lc rgb '#000000' title 'GH (generalised Hopf)', \
     '../boundary_V0.90_eta-mb_special.tsv' using 8:(sptype(strcol(2)) eq 'X' ? $9 : NaN) with points pt 3 ps 1.8 lw 2 lc rgb '#000000' title 'X (crossing)', \
     '../boundary_V0.90_eta-mb_special.tsv' using 8:(sptype(strcol(2)) eq 'TS' ? $9 : NaN) with points pt 13 ps 1.8 lw 2 lc rgb '#000000' title 'TS (tumbling/swinging switch)'
set output
