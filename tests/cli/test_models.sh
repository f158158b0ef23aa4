#!/bin/bash
# tests/cli/test_models.sh -- --model, --friction, --alpha-fixed on every model
# command (docs/model_levels.md): the default output is byte for byte the one
# of --model ellipsoid --friction ks (and carries no model line), every level
# runs with a table free of NaN and records itself in the header, bad values
# are refused with exit 2 and one line, and a few closed-form values.
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

# command name and arguments of one small run each
cases=(
  "fixed-points --vstar 0.9 --eta-in 2.385 --shear 0.4129"
  "continue --vstar 0.9 --vary shear --from 0.3 --to 3 --eta-in 2.7"
  "run --vstar 0.9 --eta-in 2.385 --shear 3 --t-end 5 --method adaptive"
  "boundary --vstar 0.9 --plane eta-in:shear"
  "sweep --vstar 0.9 --x eta-in --x-range 1:3.5:2 --y-range 0.5:2:2 --ics 1"
)
for c in "${cases[@]}"; do
  read -r cmd args <<<"$c"
  # shellcheck disable=SC2086
  "$bin" $cmd $args -o "$work/def" >/dev/null 2>&1
  # shellcheck disable=SC2086
  "$bin" $cmd $args --model ellipsoid --friction ks -o "$work/ell" >/dev/null 2>&1
  same=1
  for f in "$work"/def*; do
    g=$work/ell${f#"$work"/def}
    cmp -s "$f" "$g" || same=0
  done
  if [ "$same" = 1 ] && ! grep -q '^# model[:= ]' "$work"/def*; then
    ok "$cmd: default output = --model ellipsoid --friction ks, byte for byte, no model line"
  else
    bad "$cmd: default output differs from --model ellipsoid --friction ks"
  fi
  rm -f "$work"/def* "$work"/ell*
  for m in qs-harmonic qs-cubic fixed-shape; do
    # shellcheck disable=SC2086
    "$bin" $cmd $args --model $m -o "$work/lv" >/dev/null 2>"$work/lv.err"
    rc=$?
    good=1
    for f in "$work"/lv*; do
      [ "$f" = "$work/lv.err" ] && continue
      no_nan "$f" || good=0
      [ "$(param "$f" model)" = "$m" ] || good=0
    done
    if [ "$rc" -eq 0 ] && [ "$good" = 1 ]; then
      ok "$cmd --model $m: exit 0, header names the level, no NaN"
    else
      bad "$cmd --model $m: exit $rc ($(head -c 200 "$work/lv.err"))"
    fi
    rm -f "$work"/lv*
  done
done

expect_usage "--model" fixed-points --vstar 0.9 --shear 1 --model spherical
expect_usage "--friction" run --vstar 0.9 --shear 1 --friction membrane
expect_usage "--alpha-fixed" fixed-points --vstar 0.9 --shear 1 --model fixed-shape --alpha-fixed 1
expect_usage "--alpha-fixed" continue --vstar 0.9 --vary shear --from 1 --to 2 --alpha-fixed -0.1
expect_usage "--alpha-fixed" fixed-points --vstar 0.9 --shear 1 --model fixed-shape --alpha-fixed 0.4
expect_usage "--model" boundary --vstar 0.9 --model qs-cubic --model qs-cubic

# qs-harmonic centre at alpha = A1 = 30/(32 + 23 eta_in) (docs/model_levels.md)
"$bin" fixed-points --vstar 0.9 --eta-in 2.385 --shear 0.4129 --model qs-harmonic -o "$work/h.tsv"
a=$(grep -v '^#' "$work/h.tsv" | cut -f1)
check "qs-harmonic: centre alpha_D = 30/(32 + 23 x 2.385) ($a)" near "$a" 0.345403258304070 1e-14
# fixed shape: tank-treading below eta_in^c = 5.268926 (V* 0.9), none above
"$bin" fixed-points --vstar 0.9 --eta-in 5.2689 --shear 2.385 --model fixed-shape -o "$work/f1.tsv"
"$bin" fixed-points --vstar 0.9 --eta-in 5.2690 --shear 2.385 --model fixed-shape -o "$work/f2.tsv"
n1=$(rows "$work/f1.tsv"); n2=$(rows "$work/f2.tsv")
check "fixed-shape: 2 points at eta_in 5.2689, none at 5.2690 ($n1, $n2)" test "$n1" -eq 2 -a "$n2" -eq 0
# qs-cubic boundary: the BT point at (Lambda, S) = (2/sqrt 3, 1/2), i.e. V* 0.9:
# eta_in = 2.68623303155507, shear = 0.415805616543681
"$bin" boundary --vstar 0.9 --model qs-cubic -o "$work/b" >/dev/null
bt=$(awk -F'\t' '!/^#/ && $2 == 1 {print $8, $9}' "$work/b_special.tsv")
read -r bv bs <<<"$bt"
check "qs-cubic boundary: BT eta_in ($bv) = closed form" near "$bv" 2.68623303155507 1e-9
check "qs-cubic boundary: BT shear ($bs) = closed form" near "$bs" 0.415805616543681 1e-9
# the friction variant changes the eta_mb plane of the ellipsoid
"$bin" fixed-points --vstar 0.78 --eta-mb 2.9 --shear 3 -o "$work/k.tsv"
"$bin" fixed-points --vstar 0.78 --eta-mb 2.9 --shear 3 --friction qs-mb -o "$work/q.tsv"
fq=$(param "$work/q.tsv" friction)
check "--friction qs-mb: header line ($fq) and different eigenvalues" \
  bash -c "[ '$fq' = qs-mb ] && ! cmp -s <(grep -v '^#' '$work/k.tsv') <(grep -v '^#' '$work/q.tsv')"

# compare: one table with every level, and the plot
"$bin" compare --vstar 0.9 -o "$work/cmp" >/dev/null 2>&1
levels=$(grep -v '^#' "$work/cmp.tsv" | cut -f1 | sort -u | tr '\n' ' ')
check "compare V* 0.9: rows of all four levels ($levels)" test "$levels" = "ellipsoid fixed-shape qs-cubic qs-harmonic "
check "compare: no NaN, fields complete" bash -c "$(declare -f no_nan ncols fields_ok); no_nan '$work/cmp.tsv' && fields_ok '$work/cmp.tsv'"
check "compare: plot and script written" test -s "$work/cmp.png" -a -s "$work/cmp.gp"
cbt=$(awk -F'\t' '!/^#/ && $1 == "qs-cubic" && $3 == "BT" {print $6}' "$work/cmp.tsv")
check "compare: qs-cubic BT = boundary's ($cbt)" near "$cbt" "$bv" 0
expect_usage "--plane" compare --vstar 0.9 --plane eta-in
expect_usage "--eta-in" compare --vstar 0.9 --eta-in 2

cli_test_done
