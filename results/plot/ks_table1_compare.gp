# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'ks_table1_compare.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set object 1 rect from graph 0, first 2.8 to graph 1, first 3.2 fc rgb '#dddddd' fs solid 0.5 noborder behind
set label 1 'Keller and Skalak: 2.8 to 3.2' at graph 0.02, first 3.2 offset 0,-0.8 font ',11'
set offsets graph 0.05, graph 0.05, graph 0.1, graph 0.1
set title 'Keller-Skalak Table 1: threshold per row: V* = 0.6443, η_{mb}* = 0'
set xlabel 'r3 = a3/a1'
set ylabel 'threshold λ_c = η_{in}/η_0 (B = 1)'
set grid
set key outside bottom center horizontal box
set bmargin 9
plot '../ks_table1_compare.tsv' using ($3/$1):8 with points pt 7 ps 1.6 lc rgb '#000000' title 'their axes (Table 1 rows)', \
     '../ks_table1_compare.tsv' using ($6/$4):9 with linespoints pt 6 ps 2 lw 2 lc rgb '#0072b2' title 'vesflow arc member at V* (same a3/a1)', \
     '../ks_table1_compare.tsv' using (1):(2.78) every ::0::0 with points pt 5 ps 1.6 lc rgb '#d55e00' title 'oblate cell r2 = 0.245: Keller and Skalak''s λ_c = 2.78', \
     '../ks_table1_compare.tsv' using (1):(2.778836036221306) every ::0::0 with points pt 4 ps 2.4 lw 2 lc rgb '#009e73' title 'oblate cell r2 = 0.245: vesflow λ_c = 2.779'
set output
