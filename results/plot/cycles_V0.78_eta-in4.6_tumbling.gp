# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,900 font 'Sans,13'
if (!exists('outfile')) outfile = 'cycles_V0.78_eta-in4.6_tumbling.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set multiplot layout 2,1
set lmargin 10
set offsets graph 0.02, graph 0.02, graph 0.06, graph 0.06
set title 'cycles: V* = 0.78, η_{in}* = 4.6, η_{mb}* = 0'
set xlabel 'γ̇*'
set ylabel 'period (τ)'
set grid
set key inside top right box opaque
keep(c, g) = (k_ = (c || (k_prev && g == g_prev)), k_prev = c, g_prev = g, k_)
k_prev = 0; g_prev = -1
spec(s) = s ne '-' && s ne '' && s ne 'EP' && strstrt('|', '|'.s.'|') == 0
cl = '#0072b2 #d55e00 #009e73 #cc79a7 #e69f00 #56b4e9 #000000 #f0e442'
plot for [b=0:0] 'cycles_V0.78_eta-in4.6_tumbling.tsv' using 3:(keep(column(1) == b && column(12) == 1, column(1)) ? $4 : NaN) with lines lw 2.5 lc rgb word(cl, b % 8 + 1) notitle, \
     for [b=0:0] 'cycles_V0.78_eta-in4.6_tumbling.tsv' using 3:(keep(column(1) == b && column(12) != 1, column(1)) ? $4 : NaN) with lines lw 1.5 dt 2 lc rgb word(cl, b % 8 + 1) notitle, \
     NaN with lines lw 2.5 lc rgb '#555555' title 'stable', \
     NaN with lines lw 1.5 dt 2 lc rgb '#555555' title 'unstable', \
     'cycles_V0.78_eta-in4.6_tumbling.tsv' using 3:(spec(strcol(13)) ? $4 : NaN) with points pt 7 ps 1.3 lc rgb '#000000' notitle, \
     'cycles_V0.78_eta-in4.6_tumbling.tsv' using 3:(spec(strcol(13)) ? $4 : NaN):(strcol(13)) with labels offset char 1.3,0.9 font ',12' notitle
unset title
set xlabel 'γ̇*'
set ylabel 'amplitude'
set grid
set key off
keep(c, g) = (k_ = (c || (k_prev && g == g_prev)), k_prev = c, g_prev = g, k_)
k_prev = 0; g_prev = -1
spec(s) = s ne '-' && s ne '' && s ne 'EP' && strstrt('|', '|'.s.'|') == 0
cl = '#0072b2 #d55e00 #009e73 #cc79a7 #e69f00 #56b4e9 #000000 #f0e442'
plot for [b=0:0] 'cycles_V0.78_eta-in4.6_tumbling.tsv' using 3:(keep(column(1) == b && column(12) == 1, column(1)) ? $10 : NaN) with lines lw 2.5 lc rgb word(cl, b % 8 + 1) notitle, \
     for [b=0:0] 'cycles_V0.78_eta-in4.6_tumbling.tsv' using 3:(keep(column(1) == b && column(12) != 1, column(1)) ? $10 : NaN) with lines lw 1.5 dt 2 lc rgb word(cl, b % 8 + 1) notitle, \
     NaN with lines lw 2.5 lc rgb '#555555' title 'stable', \
     NaN with lines lw 1.5 dt 2 lc rgb '#555555' title 'unstable', \
     'cycles_V0.78_eta-in4.6_tumbling.tsv' using 3:(spec(strcol(13)) ? $10 : NaN) with points pt 7 ps 1.3 lc rgb '#000000' notitle, \
     'cycles_V0.78_eta-in4.6_tumbling.tsv' using 3:(spec(strcol(13)) ? $10 : NaN):(strcol(13)) with labels offset char 1.3,0.9 font ',12' notitle
unset multiplot
set output
