#!/usr/bin/env bash
# tests/cli/test_fig1b_methods.sh -- the Fig. 1b curves are converged: they do
# not change when the integrator is made more accurate or replaced.
#  1. `vesflow fig1b` (adaptive rk8pd, rtol 1e-10, atol 1e-12) against the same
#     runs at rtol 1e-12, atol 1e-14: alpha_D, theta, resets on every row.
#  2. Fixed-step RK4 at the default h = 1e-3 against the adaptive tables at
#     shear 1.8 and 10 (tolerance 2e-5: the RK4 error at h = 1e-3 is a few
#     1e-6 at shear 10, where gamma_dot* h = 0.01).
#  3. Shear 3 passes within ~5e-7 of alpha_D = 0 near t = 5.3427, where B ~
#     1/alpha_D makes theta turn on a time scale ~1e-6: RK4 with h = 1e-3 ...
#     1e-5 crosses alpha_D = 0 there spuriously and resets.  With h = 1e-6
#     RK4 does not reset, and agrees with the adaptive table at t = 5.36 to
#     2e-3 (the RK4 error left at that step).
# Usage: bash test_fig1b_methods.sh <path-to-vesflow>
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

# agree <file a> <file b> <column> <tol>: max |a - b| over rows <= tol
agree() {
  paste <(grep -v '^#' "$1") <(grep -v '^#' "$2") | awk -F'\t' -v c="$3" -v tol="$4" '
    { d = $c - $(c + 4); if (d < 0) d = -d; if (d > m) m = d; n++ }
    END { printf "max |diff| %.3g over %d rows, tol %s", m, n, tol
          exit !(n > 0 && m <= tol) }'
}
# rerun <fig1b table> <extra options...>: the same run with other numerics
rerun() {
  local f=$1; shift
  "$bin" run --vstar "$(param "$f" vstar)" --eta-in "$(param "$f" eta_in)" \
    --eta-mb "$(param "$f" eta_mb)" --shear "$(param "$f" shear)" \
    --t-end "$(param "$f" t_end)" --output-every "$(param "$f" output_every)" "$@"
}
"$bin" fig1b --outdir "$work/fig" >/dev/null
for s in 1.8 3 10; do
  f="$work/fig/fig1b_shear$s.tsv"
  check "shear $s: fig1b table made by the adaptive method" test "$(param "$f" method)" = adaptive
  rerun "$f" --method adaptive --rtol 1e-12 --atol 1e-14 >"$work/tight_$s.tsv"
  check "shear $s: alpha_D, rtol 1e-10 vs 1e-12" agree "$f" "$work/tight_$s.tsv" 2 1e-7
  check "shear $s: theta, rtol 1e-10 vs 1e-12" agree "$f" "$work/tight_$s.tsv" 3 1e-7
  check "shear $s: resets, rtol 1e-10 vs 1e-12" agree "$f" "$work/tight_$s.tsv" 4 0
done
for s in 1.8 10; do
  f="$work/fig/fig1b_shear$s.tsv"
  rerun "$f" --method rk4 --dt 1e-3 >"$work/rk4_$s.tsv"
  check "shear $s: alpha_D, rk4 h = 1e-3 vs adaptive" agree "$f" "$work/rk4_$s.tsv" 2 2e-5
  check "shear $s: theta, rk4 h = 1e-3 vs adaptive" agree "$f" "$work/rk4_$s.tsv" 3 2e-5
  check "shear $s: resets, rk4 h = 1e-3 vs adaptive" agree "$f" "$work/rk4_$s.tsv" 4 0
done
# shear 3 through the close approach, RK4 at h = 1e-6 (5.4e6 steps)
f="$work/fig/fig1b_shear3.tsv"
"$bin" run --vstar 0.78 --eta-in 1 --eta-mb 2.9 --shear 3 --t-end 5.36 \
  --output-every 0.01 --method rk4 --dt 1e-6 | grep -v '^#' | tail -1 >"$work/rk4_fine"
"$bin" run --vstar 0.78 --eta-in 1 --eta-mb 2.9 --shear 3 --t-end 5.36 \
  --output-every 0.01 --method adaptive | grep -v '^#' | tail -1 >"$work/ad_fine"
check "shear 3: rk4 h = 1e-6 does not reset up to t = 5.36" test "$(cut -f4 "$work/rk4_fine")" -eq 0
check "shear 3: rk4 h = 1e-6 vs adaptive, theta(5.36) within 2e-3" \
  awk -v a="$(cut -f3 "$work/rk4_fine")" -v b="$(cut -f3 "$work/ad_fine")" \
  'BEGIN { d = a - b; if (d < 0) d = -d; printf "%s vs %s, |diff| %.3g", a, b, d; exit !(d <= 2e-3) }'
cli_test_done
