#!/usr/bin/env bash
# tests/cli/test_shape_redcell.sh -- `vesflow shape --root upper`, `shape
# --model` and `vesflow redcell`: the upper root meets the lower root at the
# fold and its a3 = a1 member is the lower root's oblate end turned (same F);
# the columns obey their closed forms (B = (1 + a^2)/(2a) at eta_in 1,
# eta_in_c = 1 + (1 + a^2)/(2 a f2)); Keller & Skalak's Table 1 and oblate case
# are reproduced; the Tran-Son-Tay overlay is self-consistent; bad input is
# refused with one line.
# Usage: bash test_shape_redcell.sh <path-to-vesflow>
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

up="$work/up.tsv" lo="$work/lo.tsv"
"$bin" shape --vstar 0.7385 --root upper --points 400 -o "$up"
check "shape --root upper exits 0" test $? -eq 0
"$bin" shape --vstar 0.7385 --points 20 -o "$lo"
check "upper table: no NaN, full rows" eval 'no_nan "$up" && fields_ok "$up"'
check "upper table: 400 rows" test "$(rows "$up")" -eq 400

# column k of the rows, extrapolated linearly from the two rows nearest an end
# (first: the a3 = a1 end at s_oblate_upper; last: the fold s = 0)
extrap() { # <file> <column> first|last
  awk -F'\t' -v c="$2" -v end="$3" '
    /^# s_oblate_upper: / { s0 = $0; sub(/.*: /, "", s0) }
    /^#/ { next }
    { n++; s[n] = $11; v[n] = $c }
    END { if (end == "first") { x = s0; i = 1; j = 2 } else { x = 0; i = n; j = n - 1 }
          printf "%.12g", v[i] + (v[j] - v[i]) * (x - s[i]) / (s[j] - s[i]) }' "$1"
}
f_fold=$(extrap "$up" 5 last) f_ob=$(extrap "$up" 5 first)
check "upper F at the fold = lower F_8pi_at_alpha_max (got $f_fold)" near "$f_fold" "$(param "$lo" F_8pi_at_alpha_max)" 1e-5
check "upper F at a3 = a1 = lower F_8pi_oblate, the same body (got $f_ob)" near "$f_ob" "$(param "$lo" F_8pi_oblate)" 1e-5
check "upper a2 at the fold -> p_min" near "$(extrap "$up" 3 last)" "$(param "$up" p_min)" 1e-6
# linear extrapolation over h = s_oblate/400: error O(h^2) ~ 1e-6
check "upper a3 at the fold -> q_fold" near "$(extrap "$up" 4 last)" "$(param "$up" q_fold)" 1e-5
check "upper a3 at the a3 = a1 end -> 1" near "$(extrap "$up" 4 first)" 1 1e-5
worst=$(awk -F'\t' '/^#/ {next} { a = $1; f2 = $8; B = $10; lc = $12
  e1 = B / ((1 + a*a) / (2*a)) - 1; e2 = lc / (1 + (1 + a*a) / (2*a*f2)) - 1
  e = (e1 < 0 ? -e1 : e1); if ((e2 < 0 ? -e2 : e2) > e) e = (e2 < 0 ? -e2 : e2)
  if (e > m) m = e } END { printf "%.3g", m }' "$up")
check "upper rows: B and eta_in_c closed forms (max rel err $worst)" near "$worst" 0 1e-13
check "upper rows: a1 >= a3 >= a2" awk -F'\t' '/^#/ {next} !($2 >= $4 && $4 >= $3) {exit 1}' "$up"

# --model: ellipsoid and fixed-shape share the family; the qs levels are refused
"$bin" shape --vstar 0.7385 --points 20 --model fixed-shape -o "$work/fs.tsv"
check "shape --model fixed-shape: same rows as ellipsoid" \
  cmp <(grep -v '^#' "$lo") <(grep -v '^#' "$work/fs.tsv")
check "shape --model fixed-shape: header names the level" test "$(param "$work/fs.tsv" model)" = fixed-shape
expect_usage "--model" shape --vstar 0.78 --model qs-harmonic
expect_usage "--model" shape --vstar 0.78 --model qs-cubic
expect_usage "--root" shape --vstar 0.78 --root middle
expect_usage "--vstar" shape --vstar 0.4999 --root upper

# Keller & Skalak: Table 1 reproduced, the oblate case, the rigid period
t1="$work/t1.tsv"
"$bin" redcell --table ks-table1 -o "$t1"
check "redcell ks-table1 exits 0, 6 rows" test $? -eq 0 -a "$(rows "$t1")" -eq 6
worst=$(awk -F'\t' '/^#/ {next} { for (k = 1; k <= 3; k++) { e = $(k+3) / $k - 1; if (e < 0) e = -e
  if (e > m) m = e } } END { printf "%.3g", m }' "$t1")
check "Table 1 axes from V* 0.6443 to 1e-3 (max rel err $worst)" near "$worst" 0 1e-3
check "KS oblate r2 0.245 threshold 2.78 ($(param "$t1" ks_oblate_eta_in_c_model))" \
  near "$(param "$t1" ks_oblate_eta_in_c_model)" "$(param "$t1" ks_oblate_lambda_c)" 0.005
check "KS oblate rigid K T 13.59 ($(param "$t1" ks_oblate_KT_rigid_model))" \
  near "$(param "$t1" ks_oblate_KT_rigid_model)" "$(param "$t1" ks_oblate_KT_rigid)" 0.005
check "KT_rigid_data = pi (r2 + 1/r2) on every row" awk -F'\t' '/^#/ {next}
  { r = $2 / $1; w = 3.14159265358979 * (r + 1 / r); d = $10 - w; if (d < 0) d = -d
    if (d > 1e-12 * w) exit 1 }' "$t1"

arc="$work/arc.tsv"
"$bin" redcell --table ks-arc --points 33 --eta-mb 0.2385 -o "$arc"
check "ks-arc: 33 rows, no NaN" eval 'test "$(rows "$arc")" -eq 33 && no_nan "$arc"'
check "ks-arc: first row a3 = a1 (upper), last a2 = a3 (lower)" awk -F'\t' '/^#/ {next}
  { n++; if (n == 1 && !($6 > 1 - 1e-12 && $12 == "upper")) exit 1; last = $0 }
  END { split(last, f, "\t"); d = f[5] - f[6]; if (d < 0) d = -d; exit !(d < 1e-12 && f[12] == "lower") }' "$arc"
check "ks-arc: volume 95 um^3 on every row" awk -F'\t' '/^#/ {next}
  { v = 4 / 3 * 3.14159265358979 * $2 * $3 * $4; if (v / 95 - 1 > 1e-13 || 1 - v / 95 > 1e-13) exit 1 }' "$arc"
check "ks-arc: eta_in_c = 1 + (1 + a^2)/(2 a f2) - f3 eta_mb" awk -F'\t' '/^#/ {next}
  { a = $7; w = 1 + (1 + a*a) / (2*a*$8) - $9 * 0.2385; d = $10 / w - 1; if (d < 0) d = -d
    if (d > 1e-13) exit 1 }' "$arc"

# Tran-Son-Tay overlays
ty="$work/ty.tsv" to="$work/to.tsv"
"$bin" redcell --table tst-young -o "$ty" && "$bin" redcell --table tst-old -o "$to"
check "tst tables exit 0, 5 rows each" test $? -eq 0 -a "$(rows "$ty")" -eq 5 -a "$(rows "$to")" -eq 5
check "young: the paper's Eq. (10) ties the measured f and theta (0.3 deg)" awk -F'\t' '/^#/ {next}
  { d = $15 - $7; if (d < 0) d = -d; if (d > 0.3) exit 1 }' "$ty"
check "young: membrane viscosity slows the membrane (f_model < f_model_mb0)" \
  awk -F'\t' '/^#/ {next} !($8 < $10) {exit 1}' "$ty"
check "young: eta_m_fit > 0 on every row" awk -F'\t' '/^#/ {next} !($13 > 0) {exit 1}' "$ty"
check "old: model only where the axes are stated (the two ends)" \
  test "$(awk -F'\t' '/^#/ {next} $10 != "-" {n++} END {print n + 0}' "$to")" -eq 2
"$bin" redcell --table tst-young --eta-in-cp 0 -o "$work/l0.tsv"
check "young at eta_in 0: still tank-treading, no NaN" no_nan "$work/l0.tsv"

expect_usage "--data" redcell --table tst-young --data "$work/nowhere"
expect_usage "--table" redcell --table ks
expect_usage "--eta-out-cp" redcell --table tst-old --eta-out-cp 0
expect_usage "--points" redcell --points 1
cli_test_done
