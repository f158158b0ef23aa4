# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'redcell_ks_arc.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set object 1 rect from graph 0, first 2.8 to graph 1, first 3.2 fc rgb '#dddddd' fs solid 0.5 noborder behind
set label 1 'Keller and Skalak: 2.8 to 3.2' at graph 0.02, first 3.2 offset 0,-0.8 font ',11'
set title 'Keller-Skalak threshold along the red-cell-like arc: V* = 0.6443, η_{mb}* = 0'
set xlabel 'r3 = a3/a1 (a1 ≥ a3 ≥ a2; a3 along the vorticity)'
set ylabel 'threshold λ_c = η_{in}/η_0 (B = 1)'
set grid
set key outside bottom center horizontal box
set bmargin 6
plot '../redcell_ks_arc.tsv' using 6:(strcol(12) ne 'lower' ? $10 : NaN) with lines lw 2.5 lc rgb '#0072b2' title 'vesflow, upper root (from a3 = a1)', \
     '../redcell_ks_arc.tsv' using 6:(strcol(12) ne 'upper' ? $10 : NaN) with lines lw 2.5 lc rgb '#d55e00' title 'vesflow, lower root (fold to prolate)'
set output
