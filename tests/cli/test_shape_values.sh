#!/usr/bin/env bash
# tests/cli/test_shape_values.sh -- the numbers `vesflow shape` prints are the
# right ones in the right columns: the header values reproduce docs/model.md
# section 2 (6 digits), and every row satisfies the closed forms that tie the
# columns together (docs/model.md sections 2 and 4):
#   a2 = (1 - alpha)/(1 + alpha), alpha = alpha_max - s^2,
#   f0 = (1 - alpha^2)/(1 + alpha^2), f1 = 2 alpha/(1 - alpha^2),
#   P_dF_dalpha = (1 - (alpha/alpha_max)^2) dF_dalpha,
#   B = (1 + alpha^2)/(2 alpha) at eta_in* = 1, eta_mb* = 0 (exact identity),
#   B = f0 (f1 + 1/(f1 (1 + f2 (eta_in - 1) + f2 f3 eta_mb))) otherwise.
# Usage: bash test_shape_values.sh <path-to-vesflow>
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

# header_close <file> <name> <want> <abs tol>
header_close() {
  awk -v name="$2" -v want="$3" -v tol="$4" '
    $1 == "#" && $2 == name ":" { got = $3; found = 1 }
    END { d = got - want; if (d < 0) d = -d
          printf "got %s, want %s, tol %s", got, want, tol
          exit !(found && d <= tol) }' "$1"
}
# rows_satisfy <file> <awk expression for the relative error of a row>
# <tolerance>: max over rows of the error <= tolerance.
rows_satisfy() {
  awk -F'\t' -v tol="$3" '
    /^# alpha_max: / { amax = $0; sub(/.*: /, "", amax); amax += 0 }
    /^#/ { next }
    { a = $1; a2 = $3; F = $5; dF = $6; PdF = $7; f0 = $8; f1 = $9; f2 = $10
      f3 = $11; B = $12; s = $13; err = '"$2"'; if (err < 0) err = -err
      if (err > max) max = err; n++ }
    END { printf "max error %.3g over %d rows, tol %s", max, n, tol
          exit !(n > 0 && max <= tol) }' "$1"
}

declare -A amax=([0.78]=0.531402 [0.85]=0.437340 [0.90]=0.356040)
declare -A pmin=([0.78]=0.305993 [0.85]=0.391460 [0.90]=0.474883)
declare -A apro=([0.78]=0.497853 [0.85]=0.403940 [0.90]=0.324821)
declare -A Fpro=([0.78]=1.574800 [0.85]=1.349799 [0.90]=1.217308)
declare -A Fobl=([0.78]=1.728938 [0.85]=1.424866 [0.90]=1.254424)
declare -A Fmax=([0.78]=1.618830 [0.85]=1.373996 [0.90]=1.230470)
for v in 0.78 0.85 0.90; do
  f="$work/shape_$v.tsv"
  "$bin" shape --vstar $v --points 41 >"$f"
  check "V* $v: alpha_max (docs/model.md 2)" header_close "$f" alpha_max ${amax[$v]} 6e-7
  check "V* $v: p_min" header_close "$f" p_min ${pmin[$v]} 6e-7
  check "V* $v: prolate alpha_D" header_close "$f" alpha_prolate ${apro[$v]} 6e-7
  check "V* $v: F/8pi at the prolate" header_close "$f" F_8pi_prolate ${Fpro[$v]} 6e-7
  check "V* $v: F/8pi at the oblate" header_close "$f" F_8pi_oblate ${Fobl[$v]} 6e-7
  check "V* $v: F/8pi at alpha_max" header_close "$f" F_8pi_at_alpha_max ${Fmax[$v]} 6e-7
  check "V* $v: alpha = alpha_max - s^2 per row" rows_satisfy "$f" "a - (amax - s*s)" 1e-14
  check "V* $v: a2 = (1-alpha)/(1+alpha) per row" rows_satisfy "$f" "a2 - (1-a)/(1+a)" 1e-14
  check "V* $v: f0 = (1-alpha^2)/(1+alpha^2) per row" rows_satisfy "$f" "f0 - (1-a*a)/(1+a*a)" 1e-14
  check "V* $v: f1 = 2 alpha/(1-alpha^2) per row" rows_satisfy "$f" "(f1 - 2*a/(1-a*a))/f1" 1e-13
  check "V* $v: P_dF_dalpha = P dF_dalpha per row" rows_satisfy "$f" "(PdF - (1-(a/amax)^2)*dF)/(1+(PdF<0?-PdF:PdF))" 1e-9
  check "V* $v: B = (1+alpha^2)/(2 alpha) at eta_in 1, eta_mb 0" rows_satisfy "$f" "(B - (1+a*a)/(2*a))/B" 1e-12
done
f="$work/shape_visc.tsv"
"$bin" shape --vstar 0.85 --points 29 --eta-in 2.385 --eta-mb 4.1 --f3 full >"$f"
check "B = f0 (f1 + 1/(f1 (1 + f2 (eta_in-1) + f2 f3 eta_mb))) at 2.385, 4.1, full" \
  rows_satisfy "$f" "(B - f0*(f1 + 1/(f1*(1 + f2*1.385 + f2*f3*4.1))))/B" 1e-12
"$bin" shape --vstar 0.85 --points 29 --eta-in 2.385 --eta-mb 4.1 >"$work/dev.tsv"
check "--f3 full and deviatoric differ only in columns f3 and B" bash -c "
  diff <(grep -v '^#' '$f' | cut -f1-10,13) <(grep -v '^#' '$work/dev.tsv' | cut -f1-10,13) >/dev/null &&
  ! diff <(grep -v '^#' '$f' | cut -f11) <(grep -v '^#' '$work/dev.tsv' | cut -f11) >/dev/null"
check "full f3 > deviatoric f3 on every row" bash -c "
  paste <(grep -v '^#' '$f' | cut -f11) <(grep -v '^#' '$work/dev.tsv' | cut -f11) |
  awk '{ if (!(\$1 > \$2)) bad = 1 } END { exit bad }'"

cli_test_done
