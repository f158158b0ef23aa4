#!/usr/bin/env bash
# tests/cli/test_fig1b.sh -- `vesflow fig1b` writes the three Fig. 1b tables
# and the plot; each table is byte-identical to the `vesflow run` recorded in
# its header (so results/README.md can name that command); the curves show
# what the paper's Fig. 1b shows (shear 1.8 and 3 tumble, 10 swings with
# bounded theta); a missing gnuplot is reported.
# Usage: bash test_fig1b.sh <path-to-vesflow>
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

out="$work/fig"
"$bin" fig1b --outdir "$out" >"$work/stdout" 2>"$work/stderr"
check "fig1b exits 0" test $? -eq 0
for s in 1.8 3 10; do
  check "fig1b_shear$s.tsv written" test -s "$out/fig1b_shear$s.tsv"
done
check "fig1b.png is a PNG" bash -c "head -c 8 '$out/fig1b.png' | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a'"
check "fig1b.gp script kept next to it" grep -q "^plot 'fig1b_shear1.8.tsv'" "$out/fig1b.gp"
check "no temporary files left" bash -c "! ls -A '$out' | grep -q tmp"
check "the script redraws the PNG by hand" bash -c "cd '$out' && rm fig1b.png && gnuplot fig1b.gp && test -s fig1b.png"

for s in 1.8 3 10; do
  f="$out/fig1b_shear$s.tsv"
  tols=()
  [ "$(param "$f" method)" = adaptive ] && tols=(--rtol "$(param "$f" rtol)" \
    --atol "$(param "$f" atol)" --h-max "$(param "$f" h_max)")
  "$bin" run --vstar "$(param "$f" vstar)" --eta-in "$(param "$f" eta_in)" \
    --eta-mb "$(param "$f" eta_mb)" --shear "$(param "$f" shear)" \
    --method "$(param "$f" method)" --dt "$(param "$f" dt)" "${tols[@]}" \
    --t-end "$(param "$f" t_end)" --output-every "$(param "$f" output_every)" \
    >"$work/run_$s.tsv"
  check "shear $s: table identical to the vesflow run in its header" cmp "$f" "$work/run_$s.tsv"
  check "shear $s: parameters are the paper's" test "$(param "$f" vstar) $(param "$f" eta_in) $(param "$f" eta_mb) $(param "$f" kT)" = "0.78 1 2.9 0"
done
# Fig. 1b: the default run (adaptive) covers strain gamma_dot* t = 40 (two
# tumbling periods).
last() { grep -v '^#' "$1" | tail -1 | cut -f"$2"; }
lt() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%s < %s", a, b; exit !(a < b) }'; }
check "shear 1.8 tumbles: theta falls below -1.5 pi" lt "$(last "$out/fig1b_shear1.8.tsv" 3)" -4.712
check "shear 1.8 tumbles without resets" test "$(last "$out/fig1b_shear1.8.tsv" 4)" -eq 0
check "shear 3 tumbles: theta falls below -1.5 pi" lt "$(last "$out/fig1b_shear3.tsv" 3)" -4.712
check "shear 3 tumbles without resets (passes close to alpha_D = 0, see test_fig1b_methods)" \
  test "$(last "$out/fig1b_shear3.tsv" 4)" -eq 0
# over the second half (strain 20..40, past the transient from theta0 = pi/4)
late() { grep -v '^#' "$1" | awk -F'\t' -v g="$2" '$1 * g >= 20'; }
late "$out/fig1b_shear10.tsv" 10 >"$work/late10"
check "shear 10 swings: late theta above -pi/4" lt -0.7854 "$(awk -F'\t' 'NR == 1 || $3 < m { m = $3 } END { print m }' "$work/late10")"
check "shear 10 swings: late theta below pi/4" lt "$(awk -F'\t' 'NR == 1 || $3 > m { m = $3 } END { print m }' "$work/late10")" 0.7854
check "shear 10 swings: late theta oscillates (range > 0.2 rad, not tank-treading)" \
  lt 0.2 "$(awk -F'\t' 'NR == 1 { lo = hi = $3 } { if ($3 < lo) lo = $3; if ($3 > hi) hi = $3 } END { print hi - lo }' "$work/late10")"
check "shear 10 swings without resets" test "$(last "$out/fig1b_shear10.tsv" 4)" -eq 0

# No gnuplot on PATH: a clear message, non-zero exit, no PNG.
PATH=/nonexistent "$bin" fig1b --outdir "$work/nognuplot" --strain-end 2 >/dev/null 2>"$work/err"
rc=$?
check "without gnuplot: exit status 1" test $rc -eq 1
check "without gnuplot: message says so" grep -q "gnuplot not found" "$work/err"
check "without gnuplot: no PNG" test ! -e "$work/nognuplot/fig1b.png"
# Bad input.
"$bin" fig1b --outdir "$work/x" --strain-end -3 2>"$work/err"; rc=$?
check "fig1b --strain-end -3: exit 2 naming the option" bash -c "test $rc -eq 2 && grep -q -- --strain-end '$work/err'"
check "fig1b bad input: no directory created" test ! -e "$work/x"
"$bin" fig1b --outdir /proc/nope 2>"$work/err"; rc=$?
check "fig1b --outdir unwritable: exit 2 naming the option" bash -c "test $rc -eq 2 && grep -q -- --outdir '$work/err'"

cli_test_done
