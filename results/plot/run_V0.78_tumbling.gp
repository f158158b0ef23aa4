# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1500,520 font 'Sans,13'
if (!exists('outfile')) outfile = 'run_V0.78_tumbling.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set grid
set multiplot layout 1,3 margins 0.06,0.98,0.14,0.88 spacing 0.08,0 title 'run: V* = 0.78, η_{in}* = 6.2173, η_{mb}* = 0, γ̇* = 2.385'
set xlabel 't (τ = η_0 R_S^3/κ)'
set ylabel 'α_D'
plot 'run_V0.78_tumbling.tsv' using 1:2 with lines lw 1.5 lc rgb '#0072b2' notitle
set ylabel 'θ / π (unwrapped)'
plot 'run_V0.78_tumbling.tsv' using 1:($3/pi) with lines lw 1.5 lc rgb '#d55e00' notitle
set xlabel 'α_D'
set ylabel 'θ / π  (mod 1, in [-1/2, 1/2))'
plot 'run_V0.78_tumbling.tsv' using 2:(w_ = $3/pi, w_ - floor(w_ + 0.5)) with points pt 7 ps 0.35 lc rgb '#009e73' notitle
unset multiplot
set output
