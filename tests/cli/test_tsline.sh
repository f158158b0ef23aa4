#!/usr/bin/env bash
# tests/cli/test_tsline.sh -- `vesflow tsline`: the continued
# tumbling-to-swinging line (vesflow/tsconnect.h) as a table: shape, header,
# no nan/inf, the seed on the line located by the library test
# (V* 0.78, eta_mb* 10), the low end at the tank-treading boundary (its
# last row the end located on the saddle-node curve, named in the header,
# the value of test_tsconnect_end) and the high end on the box edge, the
# reset-level reading below the exact line, --model (ellipsoid accepted,
# the other levels refused), bad input (exit 2, one line, nothing written)
# and a box without a line (exit 1, reason, header kept).
# Usage: bash test_tsline.sh <path-to-vesflow>
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

"$bin" tsline --help >/dev/null
check "tsline --help exits 0" test $? -eq 0
t="$work/mb.tsv"
"$bin" tsline --vstar 0.78 --plane eta-mb:shear -o "$t"
check "tsline eta-mb: exit 0" test $? -eq 0
check "tsline: 7 columns" test "$(ncols "$t")" -eq 7
check "tsline: every row has 7 fields" fields_ok "$t"
check "tsline: no nan/inf" no_nan "$t"
check "tsline: more than 10 points" test "$(rows "$t")" -gt 10
check "tsline: seed at eta_mb* 10" near "$(param "$t" seed_visc)" 10 0
check "tsline: seed shear 11.0600623854 (the connection)" \
  near "$(param "$t" seed_shear)" 11.0600623854 1e-8
low=$(grep -v '^#' "$t" | awk -F'\t' '$1 == 0 {p = $2; v = $3; g = $4} END {print p, v, g}')
read -r lp lv lg <<<"$low"
check "tsline: low end eta_mb* = 1.585605288695 ($lv)" near "$lv" 1.585605288695 1e-11
check "tsline: low end shear = 2.329223559516 ($lg)" near "$lg" 2.329223559516 1e-11
check "tsline: header end_half 0" test "$(param "$t" end_half)" = 0
check "tsline: header end_point = the last row of half 0 ($lp)" test "$(param "$t" end_point)" = "$lp"
check "tsline: header end_visc = that row" near "$(param "$t" end_visc)" "$lv" 1e-15
check "tsline: header end_shear = that row" near "$(param "$t" end_shear)" "$lg" 1e-15
check "tsline: low end stopped on the tank-treading boundary, last row the located end" \
  grep -q '^# half 0: .*stopped: ended on the tank-treading boundary (last row: the located end)' "$t"
hi=$(grep -v '^#' "$t" | awk -F'\t' 'NR == 1 || $3 > v {v = $3} END {print v}')
check "tsline: high end on the box edge eta_mb* = 10 ($hi)" near "$hi" 10 1e-9
check "tsline: high half stopped on the box edge" grep -q '^# half 1: .*stopped: box edge' "$t"
check "tsline: viscosity decreasing along half 0" \
  awk -F'\t' '!/^#/ && $1 == 0 { if (n++ && $3 >= p) bad = 1; p = $3 } END {exit bad}' "$t"

# the reset-level reading at 1e-7, in a narrow box: far below the exact line
r="$work/reading.tsv"
"$bin" tsline --vstar 0.78 --plane eta-mb:shear --visc-range 9.9:10 --alpha-reset 1e-7 -o "$r"
check "tsline --alpha-reset 1e-7: exit 0" test $? -eq 0
check "tsline --alpha-reset 1e-7: seed shear 4.2208 (the reading)" \
  near "$(param "$r" seed_shear)" 4.2208 1e-3
check "tsline --alpha-reset: labelled as the reading" grep -q '^# line: the reset-level reading' "$r"

# --model: the connection needs B ~ 1/alpha_D (the ellipsoid level)
e="$work/ellipsoid.tsv"
"$bin" tsline --vstar 0.78 --plane eta-mb:shear --visc-range 9.9:10 --model ellipsoid -o "$e"
check "tsline --model ellipsoid: exit 0" test $? -eq 0
check "tsline --model ellipsoid: the default line (seed shear 11.0600623854)" \
  near "$(param "$e" seed_shear)" 11.0600623854 1e-8
for lv in qs-harmonic qs-cubic fixed-shape; do
  expect_usage "--model $lv" tsline --vstar 0.78 --model $lv
  check "tsline --model $lv: the message names the accepted level" \
    grep -q 'levels accepted: ellipsoid' "$work/case$((pass + fail - 1)).stderr"
done
expect_usage model tsline --vstar 0.78 --model spheroid

expect_usage alpha-reset tsline --vstar 0.78 --alpha-reset 0.5
expect_usage alpha-reset tsline --vstar 0.78 --alpha-reset -1e-9
expect_usage eta-in tsline --vstar 0.78 --eta-in 3
expect_usage eta-mb tsline --vstar 0.78 --plane eta-mb:shear --eta-mb 1
expect_usage vstar tsline --vstar 0.3
expect_usage visc-range tsline --vstar 0.78 --visc-range 5:4

# no line in the box: exit 1 with the reason; the table keeps its header
n="$work/none.tsv"
"$bin" tsline --vstar 0.78 --plane eta-in:shear --visc-range 7:10 -o "$n" 2>"$work/none.err"
check "tsline, no line in the box: exit 1" test $? -eq 1
check "tsline, no line: reason on stderr" grep -q 'no tumbling-to-swinging line' "$work/none.err"
check "tsline, no line: header and error line kept" grep -q '^# error: no line found' "$n"
cli_test_done
