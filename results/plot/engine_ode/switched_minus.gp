# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'switched_minus.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'equilibrium branch'
set xlabel 'mu'
set ylabel 'x'
set grid
set key outside bottom center horizontal box
set bmargin 6
keep(c, g) = (k_ = (c || (k_prev && g == g_prev)), k_prev = c, g_prev = g, k_)
k_prev = 0; g_prev = -1
spec(s) = s ne '-' && s ne '' && s ne 'EP' && strstrt('|', '|'.s.'|') == 0
cl = '#0072b2 #d55e00 #009e73 #cc79a7 #e69f00 #56b4e9 #000000 #f0e442'
plot for [b=0:0] 'switched_minus.tsv' using 2:(keep(0 == b && column(6) == 0, 0) ? $4 : NaN) with lines lw 2.5 lc rgb word(cl, b % 8 + 1) notitle, \
     for [b=0:0] 'switched_minus.tsv' using 2:(keep(0 == b && column(6) > 0, 0) ? $4 : NaN) with lines lw 1.5 dt 2 lc rgb word(cl, b % 8 + 1) notitle, \
     NaN with lines lw 2.5 lc rgb '#555555' title 'stable', \
     NaN with lines lw 1.5 dt 2 lc rgb '#555555' title 'unstable', \
     'switched_minus.tsv' using 2:(spec(strcol(10)) ? $4 : NaN) with points pt 7 ps 1.3 lc rgb '#000000' notitle, \
     'switched_minus.tsv' using 2:(spec(strcol(10)) ? $4 : NaN):(strcol(10)) with labels offset char 1.3,0.9 font ',12' notitle
set output
