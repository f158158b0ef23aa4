# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'fold_curve_up.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'fold curve'
set xlabel 'nu'
set ylabel 'mu'
set grid
set key outside bottom center horizontal box
set bmargin 6
keep(c, g) = (k_ = (c || (k_prev && g == g_prev)), k_prev = c, g_prev = g, k_)
k_prev = 0; g_prev = -1
spec(s) = s ne '-' && s ne '' && s ne 'EP' && strstrt('|LP|H|NS|TURN1|TURN2|', '|'.s.'|') == 0
plot 'fold_curve_up.tsv' using 2:(keep(strcol(11) ne 'NS', 0) ? $3 : NaN) with lines lw 2.5 lc rgb '#0072b2' title 'fold', \
     'fold_curve_up.tsv' using 2:(spec(strcol(11)) ? $3 : NaN) with points pt 7 ps 1.3 lc rgb '#000000' notitle, \
     'fold_curve_up.tsv' using 2:(spec(strcol(11)) ? $3 : NaN):(strcol(11)) with labels offset char 1.3,0.9 font ',12' notitle
set output
