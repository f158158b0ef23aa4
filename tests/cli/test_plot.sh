#!/usr/bin/env bash
# vesflow plot: each kind of table is recognised from its own header and drawn
# (PNG + gnuplot script, the script naming the table's own columns); bad input
# exits 2 with one line and writes nothing.
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"
w=$work

# colnum <table> <name>: 1-based position of name on the "# columns:" line
colnum() { grep '^# columns:' "$1" | tr '\t' '\n' | tail -n +2 | grep -nx -- "$2" | cut -d: -f1; }
is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; }
# png_ok <png>: a PNG of plausible size: 10 kB .. 5 MB, width and height
# (IHDR, bytes 17..24) between 400 and 3000 pixels
png_ok() {
  is_png "$1" || return 1
  local size w h; size=$(stat -c %s "$1")
  w=$(od -An -tu1 -j16 -N4 "$1" | awk '{print $1*16777216 + $2*65536 + $3*256 + $4}')
  h=$(od -An -tu1 -j20 -N4 "$1" | awk '{print $1*16777216 + $2*65536 + $3*256 + $4}')
  [ "$size" -ge 10000 ] && [ "$size" -le 5000000 ] && [ "$w" -ge 400 ] && [ "$w" -le 3000 ] &&
    [ "$h" -ge 400 ] && [ "$h" -le 3000 ]
}
export -f is_png png_ok
# plotted <table> <title word> <script fragment>: exit 0, a PNG, a script
# with that title and that fragment
plotted() {
  local t=$1 title=$2 frag=$3 png=${1%.tsv}.png
  "$bin" plot "$t" >"$w/out" 2>&1 && png_ok "$png" && grep -qF -- "set title '$title" "${png%.png}.gp" &&
    grep -qF -- "$frag" "${png%.png}.gp"
}

"$bin" continue --vstar 0.78 --vary eta-in --from 1 --to 6 --shear 2.385 -o "$w/cont.tsv" \
  --special "$w/cont_special.tsv" 2>/dev/null
nu=$(colnum "$w/cont.tsv" n_unstable); px=$(colnum "$w/cont.tsv" eta_in)
check "continue branch: stable solid / unstable dashed from n_unstable (column $nu)" \
  plotted "$w/cont.tsv" continue "using $px:(keep(column(1) == b && column($nu) > 0"
check "continue branch: LP rows labelled" grep -q 'spec(strcol(' "$w/cont.gp"
check "continue branch: the table has the LP labels the plot marks" \
  bash -c "grep -v '^#' '$w/cont.tsv' | cut -f$(colnum "$w/cont.tsv" label) | grep -qx LP"
check "continue special points" plotted "$w/cont_special.tsv" "special points" "with labels"

"$bin" boundary --vstar 0.78 -o "$w/bd" >/dev/null 2>&1
bc=$(colnum "$w/bd_curves.tsv" boundary)
check "boundary curves: solid where boundary (column $bc) = 1, with the special table's points" \
  plotted "$w/bd_curves.tsv" "tank-treading boundary" "column($bc) == 1"
check "boundary curves: BT and CP symbols from bd_special.tsv" \
  bash -c "grep -q \"'bd_special.tsv' using .* eq 'BT'\" '$w/bd_curves.gp' && grep -q \"eq 'CP'\" '$w/bd_curves.gp'"
check "boundary special table: drawn with its curves" \
  plotted "$w/bd_special.tsv" "tank-treading boundary" "'bd_curves.tsv'"

"$bin" run --vstar 0.78 --eta-in 1 --eta-mb 2.385 --shear 3 --t-end 5 -o "$w/run.tsv"
check "run: alpha_D(t), theta(t) and the (alpha_D, theta) plane in three panels" \
  bash -c "'$bin' plot '$w/run.tsv' && png_ok '$w/run.png' && grep -q \"multiplot layout 1,3 .*title 'run: V\" '$w/run.gp' &&
           [ \$(grep -c '^plot ' '$w/run.gp') -eq 3 ]"

"$bin" sweep --vstar 0.78 --x eta-in --x-range 1:6:2 --y-range 0.5:5:2 --log-y --ics 1 \
  -o "$w/sweep.tsv" 2>/dev/null
check "sweep: one coloured cell per state (boxxyerror), bistable marked" \
  plotted "$w/sweep.tsv" sweep "with boxxyerror"
check "sweep: every state of the library named in the legend" \
  bash -c "for s in undecided tank-treading tumbling; do grep -q \"title '\$s'\" '$w/sweep.gp' || exit 1; done"

"$bin" fixed-points --vstar 0.78 --eta-in 2.385 --eta-mb 0 --shear 2.5 -o "$w/fp.tsv"
check "fixed points" plotted "$w/fp.tsv" "fixed points" "title 'stable'"
"$bin" shape --vstar 0.78 -o "$w/shape.tsv"
check "shape family" plotted "$w/shape.tsv" "shape family" "F / 8πκ"

"$bin" cycles --vstar 0.78 --vary shear --from 2 --to 4 --kind tumbling --eta-in 4.6 \
  -o "$w/cyc.tsv" --special "$w/cyc_special.tsv" >/dev/null 2>&1
st=$(colnum "$w/cyc.tsv" stable); pe=$(colnum "$w/cyc.tsv" period); am=$(colnum "$w/cyc.tsv" amplitude)
sx=$(colnum "$w/cyc.tsv" shear)
check "cycles branch: period (column $pe) against shear, stable (column $st) = 1 solid" \
  plotted "$w/cyc.tsv" cycles "using $sx:(keep(column(1) == b && column($st) == 1, column(1)) ? \$$pe"
check "cycles branch: amplitude (column $am) in a second panel, unstable dashed" \
  bash -c "grep -q 'multiplot layout 2,1' '$w/cyc.gp' && grep -qF 'column($st) != 1, column(1)) ? \$$am : NaN) with lines lw 1.5 dt 2' '$w/cyc.gp'"
check "cycles special points alone: labelled, the branch ends (EP) included" \
  bash -c "'$bin' plot '$w/cyc_special.tsv' && grep -q \"spec(s) = s ne '-' && s ne ''\$\" '$w/cyc_special.gp' && png_ok '$w/cyc_special.png'"

# a compare table of two model levels, as `vesflow compare` writes it
{ printf '# vesflow 0.1.0 compare\n# vstar: 0.78\n# plane: eta-in:shear\n'
  printf '# columns:\tmodel\tcurve\tkind\tboundary\tlabel\tvisc\tshear\talpha_D\ttheta\n'
  printf 'ellipsoid\t0\tfold\t1\tsn\t3.97\t0.1\t0.5\t0\nellipsoid\t0\tfold\t0\tsn\t3.98\t4.1\t0.5\t0\n'
  printf 'ellipsoid\t0\tBT\t-\t-\t3.98\t4.1\t0.5\t0\nqs-cubic\t0\tfold\t1\tsn\t1.2\t0.1\t0.5\t0\n'
  printf 'qs-cubic\t0\tfold\t1\tsn\t1.25\t1.2\t0.5\t0\nqs-cubic\t1\thopf\t1\thb\t1.7\t90\t0.5\t0\n'
  printf 'qs-cubic\t1\thopf\t1\thb\t1.75\t9.5\t0.5\t0\n'; } >"$w/compare.tsv"
check "compare: one legend entry per model level" \
  bash -c "'$bin' plot '$w/compare.tsv' >/dev/null && grep -q \"title 'ellipsoid'\" '$w/compare.gp' && grep -q \"title 'qs-cubic'\" '$w/compare.gp' && png_ok '$w/compare.png'"
check "compare: boundary curves solid where boundary = 1, BT marked" \
  bash -c "grep -qF \"strcol(1) eq 'qs-cubic' && (strcol(3) eq 'fold' || strcol(3) eq 'hopf') && column(4) == 1\" '$w/compare.gp' && grep -q \"eq 'BT'\" '$w/compare.gp'"

# the engine's own format (as cont_eq_write_branch writes it)
printf '# cont-branch 2\n# units: the problem'"'"'s own\n# n: 1\n# np: 2\n# free_parameter_index: 1\n# legend: row, parameters, state, ...\n# columns:\trow\ta\tb\tx\tn_unstable\ttf_fold\ttf_bp\ttf_hopf\tlabel\n0\t1\t-1\t1\t0\t1\t1\t-\tEP\n1\t1\t-0.5\t0.7\t0\t1\t1\t-\t-\n2\t1\t0\t0\t1\t0\t1\t-\tLP\n3\t1\t-0.5\t-0.7\t1\t-1\t1\t-\tEP\n# stopped: left the parameter box\n' >"$w/eng.tsv"
check "engine branch (cont-branch 2): free parameter b (column 3) against x (column 4)" \
  plotted "$w/eng.tsv" "equilibrium branch" "using 3:(keep(0 == b && column(5) == 0"

# ---- bad input: exit 2, one line, nothing written --------------------------------
expect_plot_usage() { # word, then arguments of vesflow plot
  local word=$1; shift
  local d="$w/bad$((pass + fail))"; mkdir -p "$d"
  (cd "$d" && "$bin" plot "$@" >"$d.out" 2>"$d.err"); local rc=$?
  if [ $rc -eq 2 ] && [ "$(wc -l <"$d.err")" -eq 1 ] && grep -qF -- "$word" "$d.err" &&
     [ -z "$(ls -A "$d")" ] && [ ! -s "$d.out" ]; then ok "plot $* -> exit 2: $(cat "$d.err")"
  else bad "plot $* -> exit $rc, stderr '$(cat "$d.err")', files '$(ls -A "$d")'"; fi
}
expect_plot_usage "missing" 
expect_plot_usage "cannot read" "$w/no-such-table.tsv"
printf '# vesflow 0.1.0 frobnicate\n# columns:\ta\tb\n1\t2\n' >"$w/unknown.tsv"
expect_plot_usage "tables of 'vesflow frobnicate' are not drawn (drawn: run, continue" "$w/unknown.tsv" -o out.png
printf 'just\ttext\n1\t2\n' >"$w/plain.tsv"
expect_plot_usage "not a table vesflow writes" "$w/plain.tsv" -o out.png
expect_plot_usage "one table at a time" "$w/cont.tsv" "$w/fp.tsv"
expect_plot_usage "-o" "$w/cont.tsv" -o "$w/no-such-dir/x.png"
expect_plot_usage "--frob" "$w/cont.tsv" --frob
cp "$w/fp.tsv" "$w/fp.keep"
expect_plot_usage "the table itself" "$w/fp.tsv" -o "$w/fp.tsv"
check "the table named as -o is untouched" cmp -s "$w/fp.tsv" "$w/fp.keep"

# ---- phase diagrams: the command's own drawing, every line kind ---------------------
# eta-mb plane with --bisection (lines 1..5), eta-in plane with the observations (line 6)
"$bin" phase-diagram --vstar 0.78 --plane eta-mb:shear --visc-range 1:8 --shear-range 1:40 \
  --bisection --n-visc 3 --scan-shear 6 --refine 0 -o "$w/pdm" >/dev/null 2>&1
"$bin" phase-diagram --vstar 0.9 --visc-range 5:9 --shear-range 1:30 -o "$w/pdi" >/dev/null 2>&1
lines_in() { grep -v '^#' "$1" | cut -f"$(colnum "$1" line)" | sort -u | tr '\n' ' '; }
check "phase-diagram tables hold lines 1..5 (eta-mb) and 1, 2, 3, 6 (eta-in)" \
  bash -c "[ \"$(lines_in "$w/pdm.tsv")\" = '1 2 3 4 5 ' ] && [ \"$(lines_in "$w/pdi.tsv")\" = '1 2 3 6 ' ]"
mkdir -p "$w/pdplot"
"$bin" plot "$w/pdm.tsv" -o "$w/pdm_plot.png" >/dev/null 2>&1 &&
  "$bin" plot "$w/pdi.tsv" -o "$w/pdplot/pdi.png" >/dev/null 2>&1
check "phase diagram: plot exits 0 with PNGs of plausible size" \
  bash -c "png_ok '$w/pdm_plot.png' && png_ok '$w/pdplot/pdi.png'"
# series of a line: the series numbers of the rows of line L (flag F if given)
series_of() { grep -v '^#' "$1" | awk -F'\t' -v l="$2" -v f="${3:-}" \
  '$2 == l && (f == "" || $7 == f) {print $3}' | sort -un | head -1; }
s4=$(series_of "$w/pdm.tsv" 4); s3=$(series_of "$w/pdm.tsv" 3 1); s5=$(series_of "$w/pdm.tsv" 5)
check "phase diagram: the bistable window (series $s4) is a shaded closed polygon" \
  grep -qF "using 4:(\$3==$s4 ? \$5 : 1/0) with filledcurves closed" "$w/pdm_plot.gp"
check "phase diagram: the boundary dashed (dt 2), the exact line solid, both in the legend" \
  bash -c "grep -q \"with lines .* dt 2 .*title 'V\\* = 0.78 tank-treading boundary'\" '$w/pdm_plot.gp' &&
           grep -q \"with lines .* dt 1 .*title 'V\\* = 0.78 tumbling → swinging'\" '$w/pdm_plot.gp'"
check "phase diagram: the reset reading (series $s3) dash-dotted, only where flagged" \
  grep -qF "using 4:(\$3==$s3 && \$7==1 ? \$5 : 1/0) with lines lc rgb '#0072b2' dt 4" "$w/pdm_plot.gp"
check "phase diagram: the --bisection points (series $s5) as symbols in the legend" \
  bash -c "grep -F 'using 4:(\$3==$s5 ? \$5 : 1/0) with points' '$w/pdm_plot.gp' | grep -q \"title 'V\\* = 0.78 bisection check'\""
check "phase diagram, eta-in plane: no flagged reset row, so no reset reading drawn" \
  bash -c "! grep -q 'reset reading' '$w/pdplot/pdi.gp' && [ -z \"$(series_of "$w/pdi.tsv" 3 1)\" ]"
check "phase diagram, eta-in plane: the observations as symbols with their state" \
  bash -c "grep -q \"\\\$6==3 ? \\\$5 : 1/0) with points .*title 'swinging (Kantsler–Steinberg 2006)'\" '$w/pdplot/pdi.gp' &&
           grep -q \"\\\$6==2 ? \\\$5 : 1/0) with points .*title 'tumbling (Kantsler–Steinberg 2006)'\" '$w/pdplot/pdi.gp'"
check "phase diagram: the table seen from another folder by its absolute path" \
  grep -qF "plot '$(cd "$w" && pwd -P)/pdi.tsv' using" "$w/pdplot/pdi.gp"
check "phase diagram: plot draws what phase-diagram drew (same script but the output name)" \
  bash -c "diff <(grep -v '^if (!exists' '$w/pdm.gp') <(grep -v '^if (!exists' '$w/pdm_plot.gp')"

# ---- tables with little or nothing to draw ------------------------------------------
# a special table holding only EP rows: the points are drawn and labelled
{ grep '^#' "$w/cont_special.tsv"
  printf '0\t0\tEP\t0\t2.385\t0.515\t0.31\t0.12\t-\t-\t-5.2\t0\t5.6\t0\n'
  printf '1\t0\tEP\t0\t3.5\t0.52\t0.30\t0.11\t-\t-\t-5.1\t0\t5.4\t0\n'; } >"$w/ep_only.tsv"
check "special table of EP rows only: drawn, the EP points labelled" \
  plotted "$w/ep_only.tsv" "special points" "with labels"
{ grep '^#' "$w/ep_only.tsv"; grep -v '^#' "$w/ep_only.tsv" | head -1; } >"$w/ep_one.tsv"
check "special table of one EP row: drawn (gnuplot 5.4 crashes on labels from a one-row file of undefined points)" \
  plotted "$w/ep_one.tsv" "special points" "with labels"
{ grep '^#' "$w/cont.tsv"; grep -v '^#' "$w/cont.tsv" | head -1; } >"$w/cont_one.tsv"
check "branch table of one row: drawn as a symbol (a line needs two points)" \
  plotted "$w/cont_one.tsv" continue "with linespoints pt 7"
check "branch table of one row: its EP label is not an element (no undefined-only labels)" \
  bash -c "! grep -q 'spec(strcol' '$w/cont_one.gp'"
# nothing to draw: exit 1, one line saying why, nothing written
expect_plot_nothing() { # word, table
  local d="$w/none$((pass + fail))"; mkdir -p "$d"
  (cd "$d" && "$bin" plot "$2" -o out.png >"$d.out" 2>"$d.err"); local rc=$?
  if [ $rc -eq 1 ] && [ "$(wc -l <"$d.err")" -eq 1 ] && grep -qF -- "$1" "$d.err" &&
     [ -z "$(ls -A "$d")" ]; then ok "plot $(basename "$2") -> exit 1: $(cat "$d.err")"
  else bad "plot $(basename "$2") -> exit $rc, stderr '$(cat "$d.err")', files '$(ls -A "$d")'"; fi
}
grep '^#' "$w/cont.tsv" >"$w/empty.tsv"
expect_plot_nothing "nothing to draw: the table has no data rows" "$w/empty.tsv"
ac=$(colnum "$w/cont.tsv" alpha_D)
{ grep '^#' "$w/cont.tsv"; grep -v '^#' "$w/cont.tsv" | head -3 |
    awk -F'\t' -v c="$ac" 'BEGIN {OFS = "\t"} {$c = "-"; print}'; } >"$w/no_alpha.tsv"
expect_plot_nothing "no row has numbers in both 'eta_in' and 'alpha_D'" "$w/no_alpha.tsv"
# gnuplot failing: neither the script nor the image is written
mkdir -p "$w/fakebin" "$w/fail"
printf '#!/bin/sh\ncat >/dev/null; echo "gnuplot: refused" >&2; exit 1\n' >"$w/fakebin/gnuplot"
chmod +x "$w/fakebin/gnuplot"
PATH="$w/fakebin:$PATH" "$bin" plot "$w/fp.tsv" -o "$w/fail/fp.png" >/dev/null 2>"$w/fail.err"; rc=$?
check "gnuplot failing: exit 1, no script and no image left (rc $rc)" \
  bash -c "[ $rc -eq 1 ] && [ -z \"\$(ls -A '$w/fail')\" ] && grep -q 'gnuplot failed' '$w/fail.err'"

# ---- the paper's Fig. 2 and Fig. 3: the cycle branches as lines, integrations as symbols
fig2_cols="shear B_rest f_KS state_exact f_exact ratio_exact f_rk4 ratio_rk4 resets_rk4 kT n_runs seed_first f_noise f_noise_se ratio_noise ratio_noise_se resets_noise f_cycle ratio_cycle cycle"
{ printf '# vesflow 0.1.0 paper\n# vstar: 0.78\n# eta_in: 1\n# eta_mb: 2.9\n# columns:'
  for c in $fig2_cols; do printf '\t%s' "$c"; done; printf '\n'
  for r in "0.2 0.99 0.011 2 0.011 0.99 0.011 0.99 0 0.005 32 1 0.011 0.0002 1.01 0.019 0 0.011 0.99 1" \
           "1.2 0.99 0.06 2 0.06 0.999 0.06 0.999 0 0.03 32 33 0.06 0.001 0.99 0.02 0 0.06 0.999 1" \
           "2.7 0.99 0.15 2 0.16 1.09 0.16 1.09 0 0.07 32 65 0.12 0.006 0.82 0.04 0 0.16 1.09 1" \
           "4.5 0.99 0.25 4 0 0 0 0 0 0.12 32 97 0.06 0.009 0.26 0.04 0 0 0 0"; do
    echo $r | tr ' ' '\t'; done; } >"$w/fig2.tsv"
c2() { colnum "$w/fig2.tsv" "$1"; }
check "Fig. 2: the tumbling cycle branch (ratio_cycle where cycle = 1) is the line" \
  plotted "$w/fig2.tsv" "tumbling frequency" "using $(c2 shear):((\$$(c2 cycle) == 1) ? \$$(c2 ratio_cycle) : 1/0) with lines"
check "Fig. 2: exact flow, RK4 as points, noise as error bars (the check)" \
  bash -c "grep -qF 'using $(c2 shear):((1) ? \$$(c2 ratio_exact) : 1/0) with points' '$w/fig2.gp' &&
           grep -qF 'using $(c2 shear):((1) ? \$$(c2 ratio_rk4) : 1/0) with points' '$w/fig2.gp' &&
           grep -qF 'using $(c2 shear):$(c2 ratio_noise):$(c2 ratio_noise_se) with yerrorbars' '$w/fig2.gp'"
fig3_cols="shear state ic n_distinct alpha_min alpha_max alpha_amp theta_min theta_max theta_amp frequency resets_per_period alpha_amp_cycle theta_amp_cycle frequency_cycle cycle"
{ printf '# vesflow 0.1.0 paper\n# vstar: 0.9\n# eta_in: 6\n# eta_mb: 0\n# columns:'
  for c in $fig3_cols; do printf '\t%s' "$c"; done; printf '\n'
  for r in "0.1 2 0 1 0.31 0.33 0.008 -1.57 1.57 1.57 0.0045 0 0.008 1.57 0.0045 1" \
           "0.5 2 0 1 0.30 0.34 0.05 -1.57 1.57 1.57 0.022 0 0.05 1.57 0.022 1" \
           "2.0 4 0 1 0.2 0.4 0.106 -0.2 0.3 0.276 0.094 0 0.106 0.276 0.094 1" \
           "10 4 0 1 0.2 0.36 0.080 -0.1 0.29 0.193 0.47 0 0.080 0.193 0.47 1"; do
    echo $r | tr ' ' '\t'; done; } >"$w/fig3.tsv"
c3() { colnum "$w/fig3.tsv" "$1"; }
check "Fig. 3: alpha_amp_cycle lines, tumbling (state 2) dashed and swinging solid" \
  plotted "$w/fig3.tsv" "oscillation amplitudes" "((\$2 == 2 && \$$(c3 cycle) == 1) ? \$$(c3 alpha_amp_cycle) : 1/0) with lines lc rgb '#0072b2' dt 2"
check "Fig. 3: theta_amp_cycle / pi of the swinging branch as a line" \
  grep -qF "(((\$2 == 3 || \$2 == 4) && \$$(c3 cycle) == 1) ? \$$(c3 theta_amp_cycle)/pi : 1/0) with lines" "$w/fig3.gp"
check "Fig. 3: frequency_cycle a line and frequency symbols against the right (log) axis" \
  bash -c "grep -q 'set logscale y2' '$w/fig3.gp' &&
           grep -F '? \$$(c3 frequency_cycle) : 1/0) with lines' '$w/fig3.gp' | grep -q 'axes x1y2' &&
           grep -F '((1) ? \$$(c3 frequency) : 1/0) with points' '$w/fig3.gp' | grep -q 'axes x1y2'"
check "Fig. 3: the integration amplitudes as symbols" \
  bash -c "grep -qF '((1) ? \$$(c3 alpha_amp) : 1/0) with points' '$w/fig3.gp' &&
           grep -qF '((\$2 == 3 || \$2 == 4) ? \$$(c3 theta_amp)/pi : 1/0) with points' '$w/fig3.gp'"

# ---- tsline: the exact line and the reset reading named as what they are --------------
tsl() { printf '# vesflow 0.1.0 tsline\n# vstar: 0.78\n# plane: eta-mb:shear\n# eta_in: 1\n# alpha_reset: %s\n' "$1"
  printf '# columns:\thalf\tpoint\tvisc\tshear\tdvisc\tdlnshear\tturning\n'
  printf '0\t0\t5\t4.0\t1\t0.1\t0\n0\t1\t3\t3.3\t1\t0.1\t0\n1\t1\t7\t4.3\t1\t0\t0\n'; }
tsl 0 >"$w/ts_exact.tsv"; tsl 1e-07 >"$w/ts_reset.tsv"
check "tsline (alpha_reset 0): the exact-flow connection, no turning point in the legend" \
  bash -c "'$bin' plot '$w/ts_exact.tsv' && png_ok '$w/ts_exact.png' &&
           grep -qF \"'tumbling → swinging (exact-flow connection)'\" '$w/ts_exact.gp' && ! grep -q 'turning point' '$w/ts_exact.gp'"
check "tsline: one line per half (no point lost to a break), the seed joined to half 1's first point" \
  bash -c "grep -qF \"plot for [g in '0 1'] 'ts_exact.tsv' using 3:(strcol(1) eq g ? \\\$4 : NaN)\" '$w/ts_exact.gp' &&
           grep -q '^set arrow from 5,4 to 7,4.29999.* nohead' '$w/ts_exact.gp'"
check "tsline --alpha-reset table: drawn as the reset reading with its level" \
  plotted "$w/ts_reset.tsv" "tumbling-to-swinging line, reset reading" "an orbit reaching α_D = 1e-07 counts as swinging"

# ---- redcell: the header's table names the drawing ---------------------------------
for tb in ks-arc ks-table1 tst-young tst-old; do "$bin" redcell --table $tb -o "$w/rc_$tb.tsv"; done
ca() { colnum "$w/rc_ks-arc.tsv" "$1"; }
check "redcell ks-arc: eta_in_c against r3 on the upper root" \
  plotted "$w/rc_ks-arc.tsv" 'Keller-Skalak threshold along' \
  "using $(ca r3):(strcol($(ca root)) ne 'lower' ? \$$(ca eta_in_c) : NaN)"
check "redcell ks-arc: the lower root, and Keller-Skalak's 2.8-3.2 as a band" \
  bash -c "grep -qF \"using $(ca r3):(strcol($(ca root)) ne 'upper' ? \\\$$(ca eta_in_c) : NaN)\" '$w/rc_ks-arc.gp' &&
           grep -q 'first 2.8 to graph 1, first 3.2 ' '$w/rc_ks-arc.gp'"
ct() { colnum "$w/rc_ks-table1.tsv" "$1"; }
check "redcell ks-table1: per row the threshold of their axes against a3/a1" \
  plotted "$w/rc_ks-table1.tsv" 'Keller-Skalak Table 1' \
  "using (\$$(ct a3)/\$$(ct a1)):$(ct eta_in_c_data) with points"
check "redcell ks-table1: the model's threshold per row, the quoted oblate value from the header" \
  bash -c "grep -qF 'using (\$$(ct a3_model)/\$$(ct a1_model)):$(ct eta_in_c_model) with linespoints' '$w/rc_ks-table1.gp' &&
           grep -qF 'using (1):(2.78) every ::0::0 with points' '$w/rc_ks-table1.gp' &&
           grep -qF \"Keller and Skalak''s λ_c = 2.78'\" '$w/rc_ks-table1.gp'"
cy() { colnum "$w/rc_tst-young.tsv" "$1"; }
check "redcell tst-young: measured f with its error bars" \
  plotted "$w/rc_tst-young.tsv" 'tank-treading frequency' \
  "using $(cy gamma):$(cy f_data):$(cy f_sd) with yerrorbars"
check "redcell tst-young: model f and theta as lines (table's eta_m and 0), theta measured, two panels" \
  bash -c "grep -qF 'using $(cy gamma):$(cy f_model) with linespoints' '$w/rc_tst-young.gp' &&
           grep -qF 'using $(cy gamma):$(cy f_model_mb0) with linespoints' '$w/rc_tst-young.gp' &&
           grep -qF 'using $(cy gamma):$(cy theta_data) with points' '$w/rc_tst-young.gp' &&
           grep -qF 'using $(cy gamma):$(cy theta_model) with linespoints' '$w/rc_tst-young.gp' &&
           grep -qF 'using $(cy gamma):$(cy theta_model_mb0) with linespoints' '$w/rc_tst-young.gp' &&
           [ \$(grep -c '^plot ' '$w/rc_tst-young.gp') -eq 2 ]"
co() { colnum "$w/rc_tst-old.tsv" "$1"; }
check "redcell tst-old: measured f as symbols (no stated sd)" \
  plotted "$w/rc_tst-old.tsv" 'tank-treading frequency' "using $(co gamma):$(co f_data) with points"
check "redcell tst-old: the model only where the axes are stated (symbols), no empty series" \
  bash -c "grep -qF 'using $(co gamma):$(co f_model_mb0) with points' '$w/rc_tst-old.gp' &&
           grep -qF 'using $(co gamma):$(co theta_model_mb0) with points' '$w/rc_tst-old.gp' &&
           ! grep -qF 'using $(co gamma):$(co f_model) ' '$w/rc_tst-old.gp' &&
           ! grep -q 'yerrorbars' '$w/rc_tst-old.gp'"

# ---- output through a symbolic link: the target is written, the link stays -----
mkdir -p "$w/img"; ln -s "$w/img/real.png" "$w/link.png"
"$bin" plot "$w/fp.tsv" -o "$w/link.png" 2>/dev/null
check "-o a symbolic link: image in its target, link kept" \
  bash -c "[ -L '$w/link.png' ] && [ \"\$(head -c 4 '$w/img/real.png' | od -An -c | tr -d ' ')\" = '211PNG' ]"
cli_test_done
