# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1400,700 font 'Sans,13'
if (!exists('outfile')) outfile = 'phase_diagram.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'Dynamic phase diagram (cf. Fig. 4b), η_{mb}* = 0, f_3 deviatoric; symbols: observations at V* ≈ 0.9, η_{mb}* ≈ 0.1'
set xlabel 'η_{in}*'
set ylabel 'γ̇* = γ̇ η_0 R_S^3 / κ'
set logscale y
set xrange [1:10]
set yrange [0.10000000000000001:100]
set key outside right top font ',11' box opaque
set grid
set label 1 'tank-treading' at 2.4890309329941362,3.1622776601683795 center rotate by 0 front tc rgb '#000000' font ',16'
set label 2 'tumbling' at 8.1999999999999993,0.22908676527677732 center rotate by 0 front tc rgb '#000000' font ',16'
set label 3 'swinging' at 4.4663491554187935,25.118864315095809 center rotate by 90 front tc rgb '#0072b2' font ',9'
set label 4 'swinging' at 5.1818124283510132,25.118864315095809 center rotate by 90 front tc rgb '#d55e00' font ',9'
set label 5 'swinging' at 6.1171872645815437,25.118864315095809 center rotate by 90 front tc rgb '#009e73' font ',9'
set label 6 'bistable' at 2.9356720918914743,9.6345658564090844 right rotate by 0 front tc rgb '#000000' font ',11'
set arrow 6 from 2.9356720918914743,9.6345658564090844 to 4.0156720918914743,4.3793481165495836 front lw 1.2 lc rgb '#333333'
set multiplot
set rmargin at screen 0.63
plot 'phase_diagram.tsv' using 4:($3==4 ? $5 : 1/0) with filledcurves closed lc rgb '#7f7f7f' dt 1 lw 2.5 fs transparent solid 0.45 noborder title 'two stable tank-treading states', \
     'phase_diagram.tsv' using 4:($3==9 ? $5 : 1/0) with filledcurves closed lc rgb '#7f7f7f' dt 1 lw 2.5 fs transparent solid 0.45 noborder notitle, \
     'phase_diagram.tsv' using 4:($3==14 ? $5 : 1/0) with filledcurves closed lc rgb '#7f7f7f' dt 1 lw 2.5 fs transparent solid 0.45 noborder notitle, \
     'phase_diagram.tsv' using 4:($3==0 ? $5 : 1/0) with lines lc rgb '#0072b2' dt 2 lw 2 title 'V* = 0.78 tank-treading boundary', \
     'phase_diagram.tsv' using 4:($3==1 ? $5 : 1/0) with lines lc rgb '#0072b2' dt 2 lw 2 notitle, \
     'phase_diagram.tsv' using 4:($3==5 ? $5 : 1/0) with lines lc rgb '#d55e00' dt 2 lw 2 title 'V* = 0.85 tank-treading boundary', \
     'phase_diagram.tsv' using 4:($3==6 ? $5 : 1/0) with lines lc rgb '#d55e00' dt 2 lw 2 notitle, \
     'phase_diagram.tsv' using 4:($3==10 ? $5 : 1/0) with lines lc rgb '#009e73' dt 2 lw 2 title 'V* = 0.9 tank-treading boundary', \
     'phase_diagram.tsv' using 4:($3==11 ? $5 : 1/0) with lines lc rgb '#009e73' dt 2 lw 2 notitle, \
     'phase_diagram.tsv' using 4:($3==2 ? $5 : 1/0) with lines lc rgb '#0072b2' dt 1 lw 2.5 title 'V* = 0.78 tumbling → swinging', \
     'phase_diagram.tsv' using 4:($3==7 ? $5 : 1/0) with lines lc rgb '#d55e00' dt 1 lw 2.5 title 'V* = 0.85 tumbling → swinging', \
     'phase_diagram.tsv' using 4:($3==12 ? $5 : 1/0) with lines lc rgb '#009e73' dt 1 lw 2.5 title 'V* = 0.9 tumbling → swinging', \
     'phase_diagram.tsv' using 4:($3==15 && $6==3 ? $5 : 1/0) with points lc rgb '#000000' dt 1 lw 1.8 pt 9 ps 1.8 title 'swinging (Kantsler–Steinberg 2006)', \
     'phase_diagram.tsv' using 4:($3==15 && $6==2 ? $5 : 1/0) with points lc rgb '#000000' dt 1 lw 1.8 pt 4 ps 1.8 title 'tumbling (Kantsler–Steinberg 2006)'
unset label
unset arrow
unset key
unset xlabel
unset ylabel
set lmargin
set rmargin
set origin 0.7,0.08
set size 0.29,0.5
set xrange [3.9098058878229587:4.1177110702630273]
set yrange [3.143538208181007:6.1057865553443609]
set title 'magnified: bistable window, V* = 0.78'
set ytics (3.4, 4, 4.8, 5.6)
set xtics 0.10000000000000001
replot
unset multiplot
set output
