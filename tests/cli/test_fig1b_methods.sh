#!/usr/bin/env bash
# tests/cli/test_fig1b_methods.sh -- the Fig. 1b curves do not depend on the
# integrator: `vesflow fig1b` with the paper's RK4 (step 1e-3 tau, the
# default) and with the adaptive rk8pd pair (rtol 1e-10) give the same
# alpha_D, theta and reset count on every row.  Tolerance 2e-5: the RK4
# global error at h = 1e-3 (O(h^4), largest at shear 10 where
# gamma_dot* h = 0.01) is a few 1e-6.  Through a reset the two must also
# agree, since both locate the alpha_D = 0 event (dynamics.h).
# Usage: bash test_fig1b_methods.sh <path-to-vesflow>
set -u
bin=${1:?usage: test_fig1b_methods.sh <path-to-vesflow>}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0 fail=0
check() {
  local what=$1 out rc; shift
  out=$("$@" 2>&1); rc=$?
  [ -n "$out" ] && what="$what  ($(echo $out))"
  if [ $rc -eq 0 ]; then echo "ok   $what"; pass=$((pass + 1));
  else echo "FAIL $what"; fail=$((fail + 1)); fi
}
# agree <file a> <file b> <column> <tol>: max |a - b| over rows <= tol
agree() {
  paste <(grep -v '^#' "$1") <(grep -v '^#' "$2") | awk -F'\t' -v c="$3" -v tol="$4" '
    { d = $c - $(c + 4); if (d < 0) d = -d; if (d > m) { m = d; t = $1 } n++ }
    END { printf "max |diff| %.3g at t = %s over %d rows, tol %s", m, t, n, tol
          exit !(n > 0 && m <= tol) }'
}
"$bin" fig1b --outdir "$work/rk4" >/dev/null
"$bin" fig1b --outdir "$work/adaptive" --method adaptive >/dev/null
for s in 1.8 3 10; do
  a="$work/rk4/fig1b_shear$s.tsv" b="$work/adaptive/fig1b_shear$s.tsv"
  check "shear $s: same number of rows" test "$(grep -vc '^#' "$a")" -eq "$(grep -vc '^#' "$b")"
  check "shear $s: alpha_D rk4 vs adaptive" agree "$a" "$b" 2 2e-5
  check "shear $s: theta rk4 vs adaptive" agree "$a" "$b" 3 2e-5
  check "shear $s: reset count rk4 vs adaptive" agree "$a" "$b" 4 0
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
