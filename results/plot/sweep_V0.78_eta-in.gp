# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1000,650 font 'Sans,13'
if (!exists('outfile')) outfile = 'sweep_V0.78_eta-in.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'sweep: V* = 0.78, η_{mb}* = 0'
set xlabel 'η_{in}*'
set ylabel 'γ̇*'
set logscale y
set grid
set key outside bottom center horizontal box
set bmargin 7
set style fill solid 1.0 noborder
plot 'sweep_V0.78_eta-in.tsv' using 1:(strcol(3) eq '0' || strcol(3) eq 'undecided' ? $2 : NaN):($1-0.25):($1+0.25):($2*exp(-0.19188209108283666)):($2*exp(0.19188209108283666)) with boxxyerror lc rgb '#bbbbbb' title 'undecided', \
     'sweep_V0.78_eta-in.tsv' using 1:(strcol(3) eq '1' || strcol(3) eq 'tank-treading' ? $2 : NaN):($1-0.25):($1+0.25):($2*exp(-0.19188209108283666)):($2*exp(0.19188209108283666)) with boxxyerror lc rgb '#009e73' title 'tank-treading', \
     'sweep_V0.78_eta-in.tsv' using 1:(strcol(3) eq '2' || strcol(3) eq 'tumbling' ? $2 : NaN):($1-0.25):($1+0.25):($2*exp(-0.19188209108283666)):($2*exp(0.19188209108283666)) with boxxyerror lc rgb '#0072b2' title 'tumbling', \
     'sweep_V0.78_eta-in.tsv' using 1:(strcol(3) eq '3' || strcol(3) eq 'swinging-reset' ? $2 : NaN):($1-0.25):($1+0.25):($2*exp(-0.19188209108283666)):($2*exp(0.19188209108283666)) with boxxyerror lc rgb '#e69f00' title 'swinging-reset', \
     'sweep_V0.78_eta-in.tsv' using 1:(strcol(3) eq '4' || strcol(3) eq 'swinging-smooth' ? $2 : NaN):($1-0.25):($1+0.25):($2*exp(-0.19188209108283666)):($2*exp(0.19188209108283666)) with boxxyerror lc rgb '#d55e00' title 'swinging-smooth', \
     'sweep_V0.78_eta-in.tsv' using 1:(column(16) == 1 ? $2 : NaN) with points pt 2 ps 1.2 lc rgb '#000000' title 'bistable'
set output
