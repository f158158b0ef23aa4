#!/usr/bin/env bash
# tests/cli/test_phase_diagram.sh -- `vesflow phase-diagram`: the
# tumbling-to-swinging line of the table is the one `vesflow tsline`
# continues (same viscosities, shears to 1e-9 relative), for both f3
# readings; --f3 and --data refused as bad input; the observations come
# from the data folder; the table has no NaN; the plot names its regions.
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

expect_usage "--f3" phase-diagram --f3 fullish
expect_usage "--f3" phase-diagram --f3 ""
expect_usage "--data" phase-diagram --data "$work/no-such-dir"
expect_usage "--alpha-reset" phase-diagram --alpha-reset 0.5
mkdir -p "$work/baddata"
printf '# columns:\tvstar\teta_in\teta_mb\tshear\tstate\n0.9\t6\t0.1\tx\tswinging\n' \
  >"$work/baddata/kantsler_steinberg_2006.tsv"
expect_usage "--data" phase-diagram --data "$work/baddata"

# line_vs_tsline <pd.tsv> <vstar> <tsline.tsv>: every line-2 row of V*
# <vstar> has a tsline row at the same viscosity (the same double) and
# shears agree to 1e-9 relative; prints "matched/rows max-rel-diff".
line_vs_tsline() {
  awk -F'\t' -v v="$2" '
    FNR == NR { if ($0 !~ /^#/) ts[$3] = $4; next }
    $0 !~ /^#/ && $1 == v && $2 == 2 {
      n++
      if ($4 in ts) { m++; d = ($5 - ts[$4]) / ts[$4]; if (d < 0) d = -d; if (d > w) w = d }
    }
    END { printf "%d/%d %.3g\n", m, n, w; exit !(n >= 10 && m == n && w <= 1e-9) }' "$3" "$1"
}

for f3 in deviatoric full; do
  "$bin" phase-diagram --plane eta-mb:shear --vstar 0.78 --f3 "$f3" \
    -o "$work/mb_$f3" 2>"$work/mb_$f3.err"
  check "eta-mb, f3 $f3: exit 0" test $? -eq 0
  "$bin" tsline --vstar 0.78 --plane eta-mb:shear --f3 "$f3" -o "$work/ts_$f3.tsv"
  check "f3 $f3: line 2 = vesflow tsline at the same viscosities" \
    line_vs_tsline "$work/mb_$f3.tsv" 0.78 "$work/ts_$f3.tsv"
  check "f3 $f3: header says so" test "$(param "$work/mb_$f3.tsv" f3)" = "$f3"
  check "f3 $f3: no NaN" no_nan "$work/mb_$f3.tsv"
  check "f3 $f3: every row complete" fields_ok "$work/mb_$f3.tsv"
done
check "the two f3 readings give different lines" \
  bash -c "! cmp -s <(awk -F'\t' '!/^#/ && \$2 == 2' '$work/mb_deviatoric.tsv') \
                    <(awk -F'\t' '!/^#/ && \$2 == 2' '$work/mb_full.tsv')"
check "eta-mb: reading rows flagged where they differ" \
  awk -F'\t' '!/^#/ && $2 == 3 && $7 == 1 {n++} END {print n; exit !(n >= 5)}' \
  "$work/mb_deviatoric.tsv"
check "eta-mb: bistable window rows" \
  awk -F'\t' '!/^#/ && $2 == 4 {n++} END {print n; exit !(n >= 10)}' "$work/mb_deviatoric.tsv"
check "eta-mb: PNG written" test -s "$work/mb_deviatoric.png"
for word in tank-treading tumbling swinging bistable "reset reading" \
            "two stable tank-treading states" filledcurves; do
  check "eta-mb: the script draws '$word'" grep -qF -- "$word" "$work/mb_deviatoric.gp"
done
check "eta-mb: no observations in this plane" \
  awk -F'\t' '!/^#/ && $2 == 6 {n++} END {exit n > 0}' "$work/mb_deviatoric.tsv"

# eta-in plane at V* 0.9: the observations, from the checkout's data/ and
# from a --data folder of one's own
"$bin" phase-diagram --vstar 0.9 -o "$work/in" 2>"$work/in.err"
check "eta-in: exit 0" test $? -eq 0
"$bin" tsline --vstar 0.9 -o "$work/ts_in.tsv"
check "eta-in: line 2 = vesflow tsline" line_vs_tsline "$work/in.tsv" 0.9 "$work/ts_in.tsv"
check "eta-in: no NaN" no_nan "$work/in.tsv"
check "eta-in: the two observations, as data/ gives them" \
  test "$(awk -F'\t' '!/^#/ && $2 == 6 {printf "%s %s %s;", $4, $5, $6}' "$work/in.tsv")" \
  = "6 17 3;8.4 4.5 2;"
check "eta-in: the table names the data file" \
  grep -q '^# observations: .*kantsler_steinberg_2006.tsv' "$work/in.tsv"
for word in tank-treading tumbling swinging Kantsler; do
  check "eta-in: the script draws '$word'" grep -qF -- "$word" "$work/in.gp"
done
check "eta-in: PNG written" test -s "$work/in.png"
mkdir -p "$work/mydata"
printf '# columns:\tvstar\teta_in\teta_mb\tshear\tstate\n0.9\t7.25\t0.1\t2.385\ttumbling\n' \
  >"$work/mydata/kantsler_steinberg_2006.tsv"
"$bin" phase-diagram --vstar 0.9 --visc-range 5:8 --shear-range 0.5:50 \
  --data "$work/mydata" -o "$work/in2" 2>/dev/null
check "--data DIR: its observation is drawn" \
  test "$(awk -F'\t' '!/^#/ && $2 == 6 {printf "%s %s %s;", $4, $5, $6}' "$work/in2.tsv")" \
  = "7.25 2.385 2;"

cli_test_done
