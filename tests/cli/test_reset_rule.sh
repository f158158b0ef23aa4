#!/usr/bin/env bash
# tests/cli/test_reset_rule.sh -- `vesflow run --reset-rule`: the two readings
# of the alpha_D = 0 reset (dynamics.h vf_reset_rule).  V* 0.78, eta_mb* 2.9,
# shear 3 with fixed-step RK4 h = 1e-3 steps past alpha_D = 0 near t = 2.587
# (the exact flow passes at alpha_D ~ 4e-7): the paper's upward jump turns the
# tumbling into a swing back, the nearest representative keeps tumbling.
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

common=(run --vstar 0.78 --eta-in 1 --eta-mb 2.9 --shear 3 --method rk4 --t-end 10)
"$bin" "${common[@]}" -o "$work/nearest.tsv" 2>/dev/null
"$bin" "${common[@]}" --reset-rule paper -o "$work/paper.tsv" 2>/dev/null

check "default rule recorded as nearest" test "$(param "$work/nearest.tsv" reset_rule)" = nearest
check "paper rule recorded as paper" test "$(param "$work/paper.tsv" reset_rule)" = paper
last_theta() { grep -v '^#' "$1" | tail -1 | cut -f3; }
last_resets() { grep -v '^#' "$1" | tail -1 | cut -f4; }
check "both runs meet the reset (1 each)" \
  test "$(last_resets "$work/nearest.tsv")$(last_resets "$work/paper.tsv")" = 11
# nearest: theta keeps falling (tumbling, below -pi at t = 10); paper: the
# jump sends it back up and it swings about 0 (above -pi/2)
check "nearest: theta(10) < -pi (tumbling)" \
  awk -v t="$(last_theta "$work/nearest.tsv")" 'BEGIN {exit !(t < -3.14159)}'
check "paper: theta(10) > -pi/2 (swinging back)" \
  awk -v t="$(last_theta "$work/paper.tsv")" 'BEGIN {exit !(t > -1.5708)}'
check "tables have no nan/inf" no_nan "$work/paper.tsv"

"$bin" "${common[@]}" --reset-rule bogus -o "$work/bad.tsv" 2>"$work/err"
rc=$?
check "unknown reset rule -> exit 2" test $rc -eq 2
check "error names the option" grep -q -- "--reset-rule" "$work/err"
check "no output file on bad input" test ! -e "$work/bad.tsv"

cli_test_done
