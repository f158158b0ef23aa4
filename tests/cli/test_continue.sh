#!/usr/bin/env bash
# tests/cli/test_continue.sh -- `vesflow continue` on the cases where a
# branch used to leave the shape family or step over special points, each
# cross-checked against `vesflow fixed-points` (a fold is where the number
# of fixed points changes, a Hopf point where tr J of a fixed point with
# det J > 0 changes sign), from both directions with the default step.
# Usage: bash test_continue.sh <path-to-vesflow>
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

# special <file> <label>: the parameter values of the special points so labelled
special() { grep -v '^#' "$1" | awk -F'\t' -v l="$2" '$3 == l {printf "%.17g\n", $5}' | sort -g; }
# count <vstar> <eta_in> <eta_mb> <shear> [f3]: fixed points there
count() { "$bin" fixed-points --vstar "$1" --eta-in "$2" --eta-mb "$3" --shear "$4" --f3 "${5:-deviatoric}" | rows /dev/stdin; }
# same_points <special1> <special2>: the same LP and HB values, pairwise within 1e-9
same_points() {
  paste <(special "$1" LP; special "$1" HB) <(special "$2" LP; special "$2" HB) |
    awk '{d = $1 - $2; if (d < 0) d = -d; if (d > 1e-9 || NF != 2) bad = 1} END {exit bad || NR == 0}'
}
# scale <x> <factor>
scale() { awk -v x="$1" -v f="$2" 'BEGIN {printf "%.17g", x * f}'; }
# fold_ok <vstar> <param> <value> <eta_in> <eta_mb> <shear>: the count differs just below / above
fold_ok() {
  local v=$1 which=$2 x=$3 lo hi a b
  lo=$(scale "$x" 0.9999999) hi=$(scale "$x" 1.0000001)
  if [ "$which" = eta-in ]; then a=$(count "$v" "$lo" "$5" "$6"); b=$(count "$v" "$hi" "$5" "$6")
  else a=$(count "$v" "$4" "$lo" "$6"); b=$(count "$v" "$4" "$hi" "$6"); fi
  echo "$a -> $b"
  [ -n "$a" ] && [ -n "$b" ] && [ "$a" -ne "$b" ]
}
# hopf_ok <vstar> <eta_in> <value> <shear> [f3]: some fixed point with det > 0 has tr J of
# opposite signs at eta_in = value (1 -+ 1e-7), nearest the same alpha_D
hopf_ok() {
  local lo hi
  lo=$(scale "$3" 0.9999999) hi=$(scale "$3" 1.0000001)
  "$bin" fixed-points --vstar "$1" --eta-in "$lo" --eta-mb 0 --shear "$4" --f3 "${5:-deviatoric}" -o "$work/h_lo.tsv" &&
  "$bin" fixed-points --vstar "$1" --eta-in "$hi" --eta-mb 0 --shear "$4" --f3 "${5:-deviatoric}" -o "$work/h_hi.tsv" || return 1
  paste <(grep -v '^#' "$work/h_lo.tsv") <(grep -v '^#' "$work/h_hi.tsv") |
    awk -F'\t' '{n = 13} $5 > 0 && $(n + 5) > 0 && $4 * $(n + 4) < 0 {found = 1} END {exit !found}'
}

# --- the physical family: V* 0.78, eta_in 0..100, shear 1.333521432163324 -------------
g=1.333521432163324
"$bin" continue --vstar 0.78 --vary eta-in --from 0 --to 100 --shear $g \
  -o "$work/fam.tsv" --special "$work/fam_sp.tsv"
check "shear $g: exit 0" test $? -eq 0
nneg=$(grep -v '^#' "$work/fam.tsv" | awk -F'\t' '$6 < 0' | wc -l)
check "shear $g: no row with s < 0 ($nneg of $(rows "$work/fam.tsv"))" test "$nneg" -eq 0
check "shear $g: no branch point" test -z "$(special "$work/fam_sp.tsv" BP)"
mapfile -t lp < <(special "$work/fam_sp.tsv" LP)
check "shear $g: two folds (${lp[*]})" test "${#lp[@]}" -eq 2
check "shear $g: fold near eta_in 0.77835" near "${lp[0]:-}" 0.77835 5e-6
check "shear $g: fold near eta_in 3.98086" near "${lp[1]:-}" 3.98086 5e-6
for x in "${lp[@]}"; do
  check "shear $g: fixed-points count changes across the fold at $x" fold_ok 0.78 eta-in "$x" 0 0 $g
done
check "shear $g: one branch, ended on the fixed point at eta_in = 100" \
  grep -q '^# branch 0 ended at eta_in = to on the fixed point' "$work/fam.tsv"

# --- a fold pair 0.02 apart with a Hopf point between, both directions ---------------
g=4.216965034285822
for dir in "0 10" "10 0"; do
  set -- $dir
  "$bin" continue --vstar 0.78 --vary eta-in --from "$1" --to "$2" --shear $g \
    -o "$work/pair.tsv" --special "$work/pair_$1.tsv"
  check "shear $g, eta_in $1 -> $2: exit 0" test $? -eq 0
  mapfile -t lp < <(special "$work/pair_$1.tsv" LP)
  mapfile -t hb < <(special "$work/pair_$1.tsv" HB)
  check "shear $g, eta_in $1 -> $2: 2 LP (${lp[*]}), 1 HB (${hb[*]})" \
    test "${#lp[@]}" -eq 2 -a "${#hb[@]}" -eq 1
  check "shear $g, $1 -> $2: folds at 3.99630 and 4.01658" \
    eval 'near "${lp[0]:-}" 3.99630 5e-6 && near "${lp[1]:-}" 4.01658 5e-6'
  check "shear $g, $1 -> $2: Hopf at 3.99667, between the folds" \
    eval 'near "${hb[0]:-}" 3.99667 5e-6 && awk -v a="${lp[0]:-9}" -v h="${hb[0]:-0}" "BEGIN {exit !(a < h)}"'
done
check "shear $g: both directions give the same points to 1e-9" \
  same_points "$work/pair_0.tsv" "$work/pair_10.tsv"
check "shear $g: fixed-points count changes across both folds" \
  eval 'fold_ok 0.78 eta-in "${lp[0]:-1}" 0 0 '$g' && fold_ok 0.78 eta-in "${lp[1]:-1}" 0 0 '$g
check "shear $g: tr J changes sign across the Hopf point (fixed-points)" hopf_ok 0.78 0 "${hb[0]:-1}" $g

# --- near the cusp in eta_mb (eta_in 1, shear 12.409377607517195), both directions --
g=12.409377607517195
for dir in "0 10" "10 0"; do
  set -- $dir
  "$bin" continue --vstar 0.78 --vary eta-mb --from "$1" --to "$2" --eta-in 1 --shear $g \
    -o "$work/cusp.tsv" --special "$work/cusp_$1.tsv"
  check "eta_mb, shear $g, $1 -> $2: exit 0" test $? -eq 0
  mapfile -t lp < <(special "$work/cusp_$1.tsv" LP)
  mapfile -t hb < <(special "$work/cusp_$1.tsv" HB)
  check "eta_mb, shear $g, $1 -> $2: 2 LP (${lp[*]}), 1 HB (${hb[*]})" \
    test "${#lp[@]}" -eq 2 -a "${#hb[@]}" -eq 1
done
check "eta_mb, shear $g: both directions give the same points to 1e-9" \
  same_points "$work/cusp_0.tsv" "$work/cusp_10.tsv"
check "eta_mb, shear $g: fixed-points count changes across both folds" \
  eval 'fold_ok 0.78 eta-mb "${lp[0]:-1}" 1 0 '$g' && fold_ok 0.78 eta-mb "${lp[1]:-1}" 1 0 '$g

# --- shear 1e6: the Hopf point, every V* and f3 reading ---------------------------
for v in 0.78 0.85 0.90 0.95; do
  for f3 in deviatoric full; do
    "$bin" continue --vstar $v --f3 $f3 --vary eta-in --from 0 --to 10 --shear 1e6 \
      -o "$work/hi.tsv" --special "$work/hi_sp.tsv" 2>"$work/hi.err"
    rc=$?
    mapfile -t hb < <(special "$work/hi_sp.tsv" HB)
    check "shear 1e6, V* $v, f3 $f3: exit 0, one HB (${hb[*]}) $(cat "$work/hi.err")" \
      test $rc -eq 0 -a "${#hb[@]}" -eq 1
    check "shear 1e6, V* $v, f3 $f3: tr J changes sign across it (fixed-points)" \
      hopf_ok $v 0 "${hb[0]:-1}" 1e6 $f3
    check "shear 1e6, V* $v, f3 $f3: no nan/inf" no_nan "$work/hi_sp.tsv"
  done
done

cli_test_done
