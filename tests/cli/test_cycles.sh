#!/usr/bin/env bash
# tests/cli/test_cycles.sh -- `vesflow cycles`: the swinging branch from its
# Hopf point to the tumbling-to-swinging connection and a tumbling branch as
# tables (shape, no nan/inf, Hopf start and l1 as `vesflow continue` gives
# them, the end at alpha_D -> 0 with the connection shear of the exact
# flow), bad input (exit 2, one line naming the option, nothing written)
# and a range without a Hopf point (exit 1, reason, header kept).
# Usage: bash test_cycles.sh <path-to-vesflow>
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

"$bin" cycles --help >/dev/null
check "cycles --help exits 0" test $? -eq 0

# swinging at V* 0.78, shear 10: born at the Hopf point eta_in* 4.2418,
# ends at alpha_D -> 0 next to the connection (tsline: eta_in* ~ 4.5846)
b="$work/sw.tsv" s="$work/sw_sp.tsv"
"$bin" cycles --vstar 0.78 --vary eta-in --from 3 --to 5 --shear 10 -o "$b" --special "$s"
check "cycles swinging: exit 0" test $? -eq 0
check "cycles: 13 columns" test "$(ncols "$b")" -eq 13
check "cycles: every row has 13 fields" fields_ok "$b"
check "cycles: no nan/inf" no_nan "$b"
check "cycles special: no nan/inf" no_nan "$s"
check "cycles: more than 50 cycles" test "$(rows "$b")" -gt 50
"$bin" continue --vstar 0.78 --vary eta-in --from 3 --to 5 --shear 10 -o "$work/eq.tsv" \
  --special "$work/eq_sp.tsv"
hb_eq=$(awk -F'\t' '!/^#/ && $3 == "HB" {print $5, $10; exit}' "$work/eq_sp.tsv")
hb_cy=$(awk -F'\t' '!/^#/ && $3 == "HB" {print $4, $8; exit}' "$s")
check "cycles: Hopf start = continue's HB ($hb_cy vs $hb_eq)" \
  near "${hb_cy% *}" "${hb_eq% *}" 1e-12
check "cycles: l1 at the start = continue's l1" near "${hb_cy#* }" "${hb_eq#* }" 1e-9
ts=$(awk -F'\t' '!/^#/ && $3 == "TS" {print $4, $11; exit}' "$s")
check "cycles: branch ends with TS near eta_in* 4.5846 ($ts)" near "${ts% *}" 4.5846 1e-3
check "cycles: the connection at p_star has the branch's shear 10" near "${ts#* }" 10 1e-3
check "cycles: stop reason in the table" \
  grep -q '^# branch 0 (swinging): .*ended: alpha_D -> 0' "$b"
check "cycles: period decreasing from the Hopf value 2 pi/omega" \
  awk -F'\t' '!/^#/ { if (n++ && $4 >= p) bad = 1; p = $4 } END {exit bad}' "$b"
check "cycles: swinging winding 0, theta bounded" \
  awk -F'\t' '!/^#/ { if ($11 != 0 || $9 - $8 >= 3.14159) bad = 1 } END {exit bad}' "$b"

# tumbling in shear from the integrated orbit at 5 towards 50: ends at the
# connection, shear_conn = vf_tsc_locate's connection shear 11.22085
t="$work/tu.tsv" u="$work/tu_sp.tsv"
"$bin" cycles --vstar 0.78 --vary shear --from 5 --to 50 --eta-in 4.6 --kind tumbling \
  -o "$t" --special "$u"
check "cycles tumbling: exit 0" test $? -eq 0
check "cycles tumbling: no nan/inf" no_nan "$t"
check "cycles tumbling: winding 1 on every row" \
  awk -F'\t' '!/^#/ { if ($11 != 1) bad = 1 } END {exit bad}' "$t"
check "cycles tumbling: first row at exactly shear 5" \
  test "$(grep -v '^#' "$t" | head -1 | cut -f3)" = 5
conn=$(awk -F'\t' '!/^#/ && $3 == "TS" {print $10, $11; exit}' "$u")
check "cycles tumbling: p_star = located connection shear 11.22085 ($conn)" \
  near "${conn% *}" "${conn#* }" 1e-3

expect_usage vstar cycles --vstar 0.3 --vary shear --from 1 --to 2
expect_usage vary cycles --vstar 0.78 --vary viscosity --from 1 --to 2
expect_usage from cycles --vstar 0.78 --vary shear --from 0 --to 2
expect_usage from cycles --vstar 0.78 --vary eta-in --from -1 --to 2
expect_usage to cycles --vstar 0.78 --vary eta-mb --from 1 --to 1e7
expect_usage differ cycles --vstar 0.78 --vary shear --from 2.385 --to 2.385
expect_usage kind cycles --vstar 0.78 --vary shear --from 1 --to 2 --kind rotating
expect_usage alpha-end cycles --vstar 0.78 --vary shear --from 1 --to 2 --alpha-end 0.5
expect_usage alpha-end cycles --vstar 0.78 --vary shear --from 1 --to 2 --alpha-end 1e-101
expect_usage eta-in cycles --vstar 0.78 --vary eta-in --from 1 --to 2 --eta-in 3
expect_usage shear cycles --vstar 0.78 --vary eta-in --from 1 --to 2 --shear 0
expect_usage max-points cycles --vstar 0.78 --vary shear --from 1 --to 2 --max-points 3
expect_usage vary cycles --vstar 0.78 --from 1 --to 2

# no Hopf point in the range: exit 1 with the reason; header kept
n="$work/none.tsv"
"$bin" cycles --vstar 0.78 --vary eta-in --from 1 --to 2 --shear 10 -o "$n" 2>"$work/none.err"
check "cycles, no Hopf point: exit 1" test $? -eq 1
check "cycles, no Hopf point: reason on stderr" grep -q 'no Hopf point' "$work/none.err"
check "cycles, no Hopf point: header and error line kept" grep -q '^# error: no Hopf point' "$n"
# tumbling asked where the vesicle tank-treads: exit 1, reason
"$bin" cycles --vstar 0.78 --vary eta-in --from 1 --to 2 --shear 10 --kind tumbling \
  -o "$n" 2>"$work/tt.err"
check "cycles, no tumbling cycle at --from: exit 1" test $? -eq 1
check "cycles, no tumbling cycle: the attractor named" grep -q 'tank-treading' "$work/tt.err"
# model levels: the default is --model ellipsoid --friction ks byte for byte;
# qs-cubic cycles (s chart) named in the header; below alpha_end 1e-4 only
# the ellipsoid with friction ks (exit 2, nothing written)
"$bin" cycles --vstar 0.78 --vary shear --from 5 --to 6 --eta-in 4.6 --kind tumbling -o "$work/d.tsv"
"$bin" cycles --vstar 0.78 --vary shear --from 5 --to 6 --eta-in 4.6 --kind tumbling \
  --model ellipsoid --friction ks -o "$work/e.tsv"
check "cycles: default = --model ellipsoid --friction ks, byte for byte" cmp -s "$work/d.tsv" "$work/e.tsv"
q="$work/q.tsv"
"$bin" cycles --vstar 0.9 --model qs-cubic --eta-in 3.517 --vary shear --from 1.1931 --to 1.4 -o "$q"
check "cycles --model qs-cubic: exit 0" test $? -eq 0
check "cycles --model qs-cubic: header names the level" test "$(param "$q" model)" = qs-cubic
check "cycles --model qs-cubic: swinging branch from its Hopf point (HB row)" \
  bash -c "grep -v '^#' '$q' | awk -F'\t' '\$13 == \"HB\"' | grep -q ."
check "cycles --model qs-cubic: no NaN" no_nan "$q"
expect_usage alpha-end cycles --vstar 0.9 --model qs-cubic --eta-in 3.517 --vary shear \
  --from 0.4517 --to 0.3 --kind tumbling --alpha-end 1e-6
cli_test_done
