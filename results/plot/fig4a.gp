# written by vesflow; `cd` here and run `gnuplot <this file>` to redraw
set encoding utf8
set terminal pngcairo enhanced size 1400,700 font 'Sans,13'
if (!exists('outfile')) outfile = 'fig4a.png'
if (outfile eq '-') { set output } else { set output outfile }
set datafile commentschars '#'
set datafile separator '\t'
set title 'Dynamic phase diagram (cf. Fig. 4a), η_{in}* = 1, f_3 deviatoric'
set xlabel 'η_{mb}*'
set ylabel 'γ̇* = γ̇ η_0 R_S^3 / κ'
set logscale y
set xrange [0:10]
set yrange [0.10000000000000001:100]
set key outside right top font ',11' box opaque
set grid
set label 1 'tank-treading' at 0.79280211601463724,2.2387211385683399 center rotate by 90 front tc rgb '#000000' font ',14'
set label 2 'tumbling' at 8,0.22908676527677732 center rotate by 0 front tc rgb '#000000' font ',16'
set label 3 'swinging' at 7.5,35.481338923357541 center rotate by 0 front tc rgb '#000000' font ',16'
set label 4 'bistable' at 0.34868959991849291,16.105095837639066 right rotate by 0 front tc rgb '#000000' font ',11'
set arrow 4 from 0.34868959991849291,16.105095837639066 to 1.5486895999184929,7.3204981080177571 front lw 1.2 lc rgb '#333333'
set multiplot
set rmargin at screen 0.63
plot '/work/main/results/fig4a.tsv' using 4:($3==4 ? $5 : 1/0) with filledcurves closed lc rgb '#7f7f7f' dt 1 lw 2.5 fs transparent solid 0.45 noborder title 'two stable tank-treading states', \
     '/work/main/results/fig4a.tsv' using 4:($3==5 ? $5 : 1/0) with filledcurves closed lc rgb '#7f7f7f' dt 1 lw 2.5 fs transparent solid 0.45 noborder notitle, \
     '/work/main/results/fig4a.tsv' using 4:($3==10 ? $5 : 1/0) with filledcurves closed lc rgb '#7f7f7f' dt 1 lw 2.5 fs transparent solid 0.45 noborder notitle, \
     '/work/main/results/fig4a.tsv' using 4:($3==11 ? $5 : 1/0) with filledcurves closed lc rgb '#7f7f7f' dt 1 lw 2.5 fs transparent solid 0.45 noborder notitle, \
     '/work/main/results/fig4a.tsv' using 4:($3==16 ? $5 : 1/0) with filledcurves closed lc rgb '#7f7f7f' dt 1 lw 2.5 fs transparent solid 0.45 noborder notitle, \
     '/work/main/results/fig4a.tsv' using 4:($3==17 ? $5 : 1/0) with filledcurves closed lc rgb '#7f7f7f' dt 1 lw 2.5 fs transparent solid 0.45 noborder notitle, \
     '/work/main/results/fig4a.tsv' using 4:($3==0 ? $5 : 1/0) with lines lc rgb '#0072b2' dt 2 lw 2 title 'V* = 0.78 tank-treading boundary', \
     '/work/main/results/fig4a.tsv' using 4:($3==1 ? $5 : 1/0) with lines lc rgb '#0072b2' dt 2 lw 2 notitle, \
     '/work/main/results/fig4a.tsv' using 4:($3==6 ? $5 : 1/0) with lines lc rgb '#d55e00' dt 2 lw 2 title 'V* = 0.85 tank-treading boundary', \
     '/work/main/results/fig4a.tsv' using 4:($3==7 ? $5 : 1/0) with lines lc rgb '#d55e00' dt 2 lw 2 notitle, \
     '/work/main/results/fig4a.tsv' using 4:($3==12 ? $5 : 1/0) with lines lc rgb '#009e73' dt 2 lw 2 title 'V* = 0.9 tank-treading boundary', \
     '/work/main/results/fig4a.tsv' using 4:($3==13 ? $5 : 1/0) with lines lc rgb '#009e73' dt 2 lw 2 notitle, \
     '/work/main/results/fig4a.tsv' using 4:($3==2 ? $5 : 1/0) with lines lc rgb '#0072b2' dt 1 lw 2.5 title 'V* = 0.78 tumbling → swinging', \
     '/work/main/results/fig4a.tsv' using 4:($3==8 ? $5 : 1/0) with lines lc rgb '#d55e00' dt 1 lw 2.5 title 'V* = 0.85 tumbling → swinging', \
     '/work/main/results/fig4a.tsv' using 4:($3==14 ? $5 : 1/0) with lines lc rgb '#009e73' dt 1 lw 2.5 title 'V* = 0.9 tumbling → swinging', \
     '/work/main/results/fig4a.tsv' using 4:($3==3 && $7==1 ? $5 : 1/0) with lines lc rgb '#0072b2' dt 4 lw 1.5 title 'V* = 0.78 reset reading (α_{reset} = 10^{-7})', \
     '/work/main/results/fig4a.tsv' using 4:($3==9 && $7==1 ? $5 : 1/0) with lines lc rgb '#d55e00' dt 4 lw 1.5 title 'V* = 0.85 reset reading (α_{reset} = 10^{-7})', \
     '/work/main/results/fig4a.tsv' using 4:($3==15 && $7==1 ? $5 : 1/0) with lines lc rgb '#009e73' dt 4 lw 1.5 title 'V* = 0.9 reset reading (α_{reset} = 10^{-7})'
unset label
unset arrow
unset key
unset xlabel
unset ylabel
set lmargin
set rmargin
set origin 0.7,0.08
set size 0.29,0.5
set xrange [1.0445230703290243:2.0342880323861579]
set yrange [3.2068983832726672:100]
set title 'magnified: bistable window, V* = 0.78'
set ytics (4.9, 12, 28, 65)
set xtics 0.5
replot
unset multiplot
set output
