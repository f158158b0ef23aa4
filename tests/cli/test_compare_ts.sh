#!/usr/bin/env bash
# test_compare_ts.sh -- `vesflow compare`: qs-cubic's tumbling-to-swinging line
# (kind ts, vesflow/qs_cycles.h).  The seed row (label UZ) sits at the seed's
# Lambda = 1.3851 (eta_in* from the closed form Lambda = am (32 + 23 eta_in*)/30,
# am = K sqrt(Delta_S)/2), and its S = 0.6 K C3 Delta_S / (V* Lambda shear) is
# the same at V* 0.9 and 0.95 (the level's set depends on (Lambda, S) only).
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

# uz <file>: "visc shear" of the UZ row of kind ts
uz() { awk -F'\t' '$1 == "qs-cubic" && $3 == "ts" && $5 == "UZ" {print $6, $7}' "$1"; }
# seed_eta <vstar>: eta_in* of Lambda 1.3851 (Keller-Skalak friction)
seed_eta() {
  awk -v v="$1" 'BEGIN {K = sqrt(15 / (2 * 3.14159265358979)) / 2;
    ds = 4 * 3.14159265358979 * (v ^ (-2 / 3) - 1); am = K * sqrt(ds) / 2;
    printf "%.15g", (30 * 1.3851 / am - 32) / 23}'
}
# scaled_S <vstar> <shear>: S of the scaled pair at Lambda 1.3851
scaled_S() {
  awk -v v="$1" -v g="$2" 'BEGIN {K = sqrt(15 / (2 * 3.14159265358979)) / 2;
    C3 = 0.5097497474722203; ds = 4 * 3.14159265358979 * (v ^ (-2 / 3) - 1);
    printf "%.15g", 0.6 * K * C3 * ds / (v * 1.3851 * g)}'
}

"$bin" compare --vstar 0.9 --visc-range 3.4:3.6 -o "$work/a" >/dev/null 2>"$work/a.err"
check "V* 0.9: exit 0" test $? -eq 0
nts=$(awk -F'\t' '$1 == "qs-cubic" && $3 == "ts"' "$work/a.tsv" | grep -c .)
check "V* 0.9: ts rows ($nts)" test "$nts" -ge 5
check "V* 0.9: no NaN, fields complete" bash -c "$(declare -f no_nan ncols fields_ok); no_nan '$work/a.tsv' && fields_ok '$work/a.tsv'"
nuz=$(awk -F'\t' '$1 == "qs-cubic" && $3 == "ts" && $5 == "UZ"' "$work/a.tsv" | grep -c .)
check "V* 0.9: one UZ row ($nuz)" test "$nuz" -eq 1
read -r e9 g9 <<<"$(uz "$work/a.tsv")"
check "V* 0.9: UZ eta_in* = closed form of Lambda 1.3851 ($e9)" near "$e9" "$(seed_eta 0.9)" 1e-9
check "V* 0.9: ts rows in increasing eta_in*, inside the box" bash -c \
  "awk -F'\t' '\$1 == \"qs-cubic\" && \$3 == \"ts\" {if (n++ && \$6 <= p) bad = 1; if (\$6 < 3.4 || \$6 > 3.6) bad = 1; p = \$6} END {exit bad || n < 2}' '$work/a.tsv'"
check "V* 0.9: ts rows at alpha_D 0" bash -c "awk -F'\t' '\$1 == \"qs-cubic\" && \$3 == \"ts\" && \$8 != 0 {bad = 1} END {exit bad}' '$work/a.tsv'"
check "plot script draws the line" grep -q "tumbling-swinging" "$work/a.gp"

"$bin" compare --vstar 0.95 --visc-range 5.5:5.9 -o - >"$work/b.tsv" 2>/dev/null
read -r e95 g95 <<<"$(uz "$work/b.tsv")"
check "V* 0.95: UZ eta_in* = closed form ($e95)" near "$e95" "$(seed_eta 0.95)" 1e-9
s9=$(scaled_S 0.9 "$g9") s95=$(scaled_S 0.95 "$g95")
check "S of the seed: V* 0.9 $s9 = V* 0.95 $s95" near "$s9" "$s95" 1e-9
check "S of the seed between the bracket's 0.2113 and 0.3457" \
  awk -v s="$s9" 'BEGIN {exit !(s > 0.2113 && s < 0.3457)}'

# the seed outside the box: no ts rows, exit 0
"$bin" compare --vstar 0.9 --visc-range 1:2 -o - >"$work/c.tsv" 2>/dev/null
check "seed outside the box: exit 0" test $? -eq 0
check "seed outside the box: no qs-cubic ts rows" bash -c "! awk -F'\t' '\$1 == \"qs-cubic\" && \$3 == \"ts\"' '$work/c.tsv' | grep -q ."

# the ellipsoid's line: the connection as tsline traces it, its END row the
# end tsline locates on the saddle-node curve
"$bin" compare --vstar 0.78 -o - >"$work/e.tsv" 2>/dev/null
check "ellipsoid: compare exit 0" test $? -eq 0
"$bin" tsline --vstar 0.78 --plane eta-in:shear -o "$work/t.tsv" 2>/dev/null
ev=$(awk -F'\t' '$1 == "ellipsoid" && $3 == "ts" && $5 == "END" {print $6}' "$work/e.tsv")
es=$(awk -F'\t' '$1 == "ellipsoid" && $3 == "ts" && $5 == "END" {print $7}' "$work/e.tsv")
check "ellipsoid: END row viscosity = tsline's end_visc ($ev)" test "$ev" = "$(param "$work/t.tsv" end_visc)"
check "ellipsoid: END row shear = tsline's end_shear ($es)" test "$es" = "$(param "$work/t.tsv" end_shear)"
nt=$(grep -vc '^#' "$work/t.tsv")
ne=$(awk -F'\t' '$1 == "ellipsoid" && $3 == "ts"' "$work/e.tsv" | wc -l)
check "ellipsoid: as many ts rows as tsline's points ($ne, $nt)" test "$ne" -eq "$nt"
check "ellipsoid: ts rows in increasing eta_in*" bash -c \
  "awk -F'\t' '\$1 == \"ellipsoid\" && \$3 == \"ts\" {if (n++ && \$6 <= p) bad = 1; p = \$6} END {exit bad || n < 2}' '$work/e.tsv'"
cli_test_done
