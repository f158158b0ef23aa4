# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1500,520 font 'Sans,13'
if (!exists('outfile')) outfile = 'redcell_tran-son-tay_young.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set datafile missing '-'
set multiplot layout 1,2 title 'tst-young: red cells in shear and the fixed-ellipsoid Keller-Skalak model, λ = η_{in}/η_0 = 0.2857'
set title 'tank-treading frequency'
set xlabel 'shear rate γ̇ (1/s)'
set ylabel 'f (rad/s)'
set grid
set key outside bottom center horizontal box
set bmargin 8
plot '../redcell_tran-son-tay_young.tsv' using 1:2:3 with yerrorbars pt 7 ps 1.4 lc rgb '#000000' title 'measured (Tran-Son-Tay et al. 1984)', \
     '../redcell_tran-son-tay_young.tsv' using 1:8 with linespoints pt 5 lw 2 lc rgb '#0072b2' title 'model, η_m of the table', \
     '../redcell_tran-son-tay_young.tsv' using 1:10 with linespoints pt 4 lw 2 dt 2 lc rgb '#d55e00' title 'model, η_m = 0'
set title 'inclination'
set xlabel 'shear rate γ̇ (1/s)'
set ylabel 'θ (degrees)'
set grid
set key outside bottom center horizontal box
set bmargin 8
plot '../redcell_tran-son-tay_young.tsv' using 1:7 with points pt 7 ps 1.4 lc rgb '#000000' title 'measured (Tran-Son-Tay et al. 1984)', \
     '../redcell_tran-son-tay_young.tsv' using 1:9 with linespoints pt 5 lw 2 lc rgb '#0072b2' title 'model, η_m of the table', \
     '../redcell_tran-son-tay_young.tsv' using 1:11 with linespoints pt 4 lw 2 dt 2 lc rgb '#d55e00' title 'model, η_m = 0'
unset multiplot
set output
