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
# plotted <table> <title word> <script fragment>: exit 0, a PNG, a script
# with that title and that fragment
plotted() {
  local t=$1 title=$2 frag=$3 png=${1%.tsv}.png
  "$bin" plot "$t" >"$w/out" 2>&1 && is_png "$png" && grep -qF -- "set title '$title" "${png%.png}.gp" &&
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
  bash -c "'$bin' plot '$w/run.tsv' && [ -s '$w/run.png' ] && grep -q \"multiplot layout 1,3 .*title 'run: V\" '$w/run.gp' &&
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
  bash -c "'$bin' plot '$w/cyc_special.tsv' && grep -q \"spec(s) = s ne '-' && s ne ''\$\" '$w/cyc_special.gp' && [ -s '$w/cyc_special.png' ]"

# a compare table of two model levels, as `vesflow compare` writes it
{ printf '# vesflow 0.1.0 compare\n# vstar: 0.78\n# plane: eta-in:shear\n'
  printf '# columns:\tmodel\tcurve\tkind\tboundary\tlabel\tvisc\tshear\talpha_D\ttheta\n'
  printf 'ellipsoid\t0\tfold\t1\tsn\t3.97\t0.1\t0.5\t0\nellipsoid\t0\tfold\t0\tsn\t3.98\t4.1\t0.5\t0\n'
  printf 'ellipsoid\t0\tBT\t-\t-\t3.98\t4.1\t0.5\t0\nqs-cubic\t0\tfold\t1\tsn\t1.2\t0.1\t0.5\t0\n'
  printf 'qs-cubic\t0\tfold\t1\tsn\t1.25\t1.2\t0.5\t0\nqs-cubic\t1\thopf\t1\thb\t1.7\t90\t0.5\t0\n'
  printf 'qs-cubic\t1\thopf\t1\thb\t1.75\t9.5\t0.5\t0\n'; } >"$w/compare.tsv"
check "compare: one legend entry per model level" \
  bash -c "'$bin' plot '$w/compare.tsv' >/dev/null && grep -q \"title 'ellipsoid'\" '$w/compare.gp' && grep -q \"title 'qs-cubic'\" '$w/compare.gp' && [ -s '$w/compare.png' ]"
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
grep '^#' "$w/cont.tsv" >"$w/empty.tsv"
expect_plot_usage "no data rows" "$w/empty.tsv" -o out.png
expect_plot_usage "one table at a time" "$w/cont.tsv" "$w/fp.tsv"
expect_plot_usage "-o" "$w/cont.tsv" -o "$w/no-such-dir/x.png"
expect_plot_usage "--frob" "$w/cont.tsv" --frob
cp "$w/fp.tsv" "$w/fp.keep"
expect_plot_usage "the table itself" "$w/fp.tsv" -o "$w/fp.tsv"
check "the table named as -o is untouched" cmp -s "$w/fp.tsv" "$w/fp.keep"

# ---- output through a symbolic link: the target is written, the link stays -----
mkdir -p "$w/img"; ln -s "$w/img/real.png" "$w/link.png"
"$bin" plot "$w/fp.tsv" -o "$w/link.png" 2>/dev/null
check "-o a symbolic link: image in its target, link kept" \
  bash -c "[ -L '$w/link.png' ] && [ \"\$(head -c 4 '$w/img/real.png' | od -An -c | tr -d ' ')\" = '211PNG' ]"
cli_test_done
