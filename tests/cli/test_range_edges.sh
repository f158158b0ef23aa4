#!/usr/bin/env bash
# tests/cli/test_range_edges.sh -- commands at the edges of the accepted range:
#  - fixed-points at shear 1e-6, 1e-9, 1e-12 (V* 0.78, eta_in 1, eta_mb 0):
#    exactly three fixed points (unstable node near the oblate end, the saddle
#    and the stable node near the rest shape at theta = -+(1/2) acos(1/B)),
#    none listed twice; at shear 1e8 one (the stable node near alpha_max);
#  - continue from shear 1e-6 traces each fixed point's branch once;
#  - run --vstar 0.78 --eta-in 1 --eta-mb 10 --shear 8 / 10 / 12 (and --f3 full)
#    reaches t_end (an orbit passing within ~1e-12 of alpha_D = 0).
# Usage: bash test_range_edges.sh <path-to-vesflow>
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

# distinct_points <file>: no two rows within 1e-9 in both s (col 3) and theta
# (col 2, mod pi)
distinct_points() {
  [ "$(rows "$1")" -gt 0 ] || return 1
  grep -v '^#' "$1" | awk -F'\t' '
    { s[NR] = $3; th[NR] = $2 }
    END {
      pi = 3.14159265358979323846
      for (i = 1; i <= NR; i++) for (j = i + 1; j <= NR; j++) {
        ds = s[i] - s[j]; if (ds < 0) ds = -ds
        dt = th[i] - th[j]; dt -= pi * int(dt / pi); if (dt < 0) dt = -dt
        if (pi - dt < dt) dt = pi - dt
        if (ds <= 1e-9 && dt <= 1e-9) bad = 1
      }
      exit bad
    }'
}

for g in 1e-6 1e-9 1e-12; do
  fp="$work/fp_$g.tsv"
  "$bin" fixed-points --vstar 0.78 --eta-in 1 --eta-mb 0 --shear "$g" -o "$fp"
  check "fixed-points shear $g: exit 0" test $? -eq 0
  check "fixed-points shear $g: 3 rows ($(rows "$fp"))" test "$(rows "$fp")" -eq 3
  check "fixed-points shear $g: types unstable_node saddle stable_node" \
    test "$(grep -v '^#' "$fp" | cut -f11 | tr '\n' ' ')" = "unstable_node saddle stable_node "
  check "fixed-points shear $g: no point listed twice" distinct_points "$fp"
  check "fixed-points shear $g: no nan/inf" no_nan "$fp"
done
fp="$work/fp_1e8.tsv"
"$bin" fixed-points --vstar 0.78 --eta-in 1 --eta-mb 0 --shear 1e8 -o "$fp"
check "fixed-points shear 1e8: exit 0, one stable node" \
  test "$(grep -v '^#' "$fp" | cut -f11 | tr '\n' ' ')" = "stable_node "

br="$work/br.tsv" sp="$work/sp.tsv"
"$bin" continue --vstar 0.78 --vary eta-mb --from 0 --to 1 --shear 1e-6 -o "$br" --special "$sp"
check "continue shear 1e-6: exit 0" test $? -eq 0
starts_from=$(grep -c '^# branch [0-9]* starts at eta_mb = from' "$br")
check "continue shear 1e-6: one branch per fixed point at the start ($starts_from)" \
  test "$starts_from" -eq 3
check "continue shear 1e-6: no nan/inf" no_nan "$br"

for f3 in deviatoric full; do
  for g in 8 10 12; do
    out="$work/run_${g}_$f3.tsv"
    "$bin" run --vstar 0.78 --eta-in 1 --eta-mb 10 --shear "$g" --f3 "$f3" -o "$out" 2>"$out.err"
    rc=$?
    check "run eta_mb 10 shear $g f3 $f3: exit 0 ($(head -c 200 "$out.err"))" test $rc -eq 0
    t_last=$(grep -v '^#' "$out" | tail -1 | cut -f1)
    check "run eta_mb 10 shear $g f3 $f3: reaches t_end = 100 (last t $t_last)" \
      near "$t_last" 100 1e-9
    check "run eta_mb 10 shear $g f3 $f3: resets counted ($(grep -v '^#' "$out" | tail -1 | cut -f4))" \
      test "$(grep -v '^#' "$out" | tail -1 | cut -f4)" -gt 0
  done
done

cli_test_done
