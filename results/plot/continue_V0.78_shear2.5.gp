# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'continue_V0.78_shear2.5.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'continue: V* = 0.78, η_{mb}* = 0, γ̇* = 2.5'
set xlabel 'η_{in}*'
set ylabel 'α_D'
set grid
set key outside bottom center horizontal box
set bmargin 6
keep(c, g) = (k_ = (c || (k_prev && g == g_prev)), k_prev = c, g_prev = g, k_)
k_prev = 0; g_prev = -1
spec(s) = s ne '-' && s ne '' && s ne 'EP' && strstrt('|', '|'.s.'|') == 0
cl = '#0072b2 #d55e00 #009e73 #cc79a7 #e69f00 #56b4e9 #000000 #f0e442'
plot for [b=0:0] 'continue_V0.78_shear2.5.tsv' using 3:(keep(column(1) == b && column(7) == 0, column(1)) ? $4 : NaN) with lines lw 2.5 lc rgb word(cl, b % 8 + 1) notitle, \
     for [b=0:0] 'continue_V0.78_shear2.5.tsv' using 3:(keep(column(1) == b && column(7) > 0, column(1)) ? $4 : NaN) with lines lw 1.5 dt 2 lc rgb word(cl, b % 8 + 1) notitle, \
     NaN with lines lw 2.5 lc rgb '#555555' title 'stable', \
     NaN with lines lw 1.5 dt 2 lc rgb '#555555' title 'unstable', \
     'continue_V0.78_shear2.5.tsv' using 3:(spec(strcol(11)) ? $4 : NaN) with points pt 7 ps 1.3 lc rgb '#000000' notitle, \
     'continue_V0.78_shear2.5.tsv' using 3:(spec(strcol(11)) ? $4 : NaN):(strcol(11)) with labels offset char 1.3,0.9 font ',12' notitle
set output
