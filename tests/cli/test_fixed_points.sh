#!/usr/bin/env bash
# tests/cli/test_fixed_points.sh -- `vesflow fixed-points` and `vesflow continue`:
# table shape and header, no nan/inf, cross-checks between the commands
# (the stable fixed point is where `vesflow run` ends up; the fold of `continue`
# is where `fixed-points` goes from 3 points to 1), bad input (exit 2, nothing
# written) and a numerical failure (exit 1, reason + last good point, rows kept).
# Usage: bash test_fixed_points.sh <path-to-vesflow>
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

# --- fixed-points ------------------------------------------------------------
check "fixed-points --help exits 0" "$bin" fixed-points --help >/dev/null
fp="$work/fp.tsv"
"$bin" fixed-points --vstar 0.78 --eta-in 2.385 --eta-mb 0 --shear 0.37 -o "$fp"
check "fixed-points: exit 0" test $? -eq 0
check "fixed-points: 3 rows" test "$(rows "$fp")" -eq 3
check "fixed-points: header count = 3" grep -q '^# count: 3$' "$fp"
check "fixed-points: 13 columns" test "$(ncols "$fp")" -eq 13
check "fixed-points: every row has 13 fields" fields_ok "$fp"
check "fixed-points: no nan/inf" no_nan "$fp"
types_ok() { # column $1 of every data row is a fixed-point type word
  [ "$(rows "$2")" -gt 0 ] || return 1
  grep -v '^#' "$2" | awk -F'\t' -v c="$1" '$c !~ /^(stable_node|unstable_node|stable_focus|unstable_focus|saddle|nonhyperbolic)$/ {bad = 1} END {exit bad}'
}
check "fixed-points: type column holds type words" types_ok 11 "$fp"
check "fixed-points: types are unstable_focus, saddle, stable_node" \
  test "$(grep -v '^#' "$fp" | cut -f11 | tr '\n' ' ')" = "unstable_focus saddle stable_node "
check "fixed-points: stable = 1 exactly on stable_* types" \
  awk -F'\t' '!/^#/ && (($10 == 1) != ($11 ~ /^stable_/)) {bad = 1} END {exit bad}' "$fp"
nstable=$(grep -v '^#' "$fp" | awk -F'\t' '$10 == 1' | wc -l)
check "fixed-points: exactly one stable point ($nstable)" test "$nstable" -eq 1
check "fixed-points: residuals < 1e-12" \
  awk -F'\t' '!/^#/ && ($13 < 0 || $13 >= 1e-12) {bad = 1} END {exit bad}' "$fp"
# the stable point is where a trajectory from the default start settles
read -r a_fp th_fp < <(grep -v '^#' "$fp" | awk -F'\t' '$10 == 1 {print $1, $2}')
"$bin" run --vstar 0.78 --eta-in 2.385 --eta-mb 0 --shear 0.37 --t-end 300 \
  --output-every 300 --method adaptive -o "$work/run.tsv"
read -r a_run th_run < <(grep -v '^#' "$work/run.tsv" | tail -1 |
  awk -F'\t' '{pi = 3.14159265358979; t = $3 - pi * int($3 / pi); if (t > pi / 2) t -= pi; if (t <= -pi / 2) t += pi; print $2, t}')
check "fixed-points: stable alpha_D = end of vesflow run ($a_fp vs $a_run)" near "$a_fp" "$a_run" 1e-6
check "fixed-points: stable theta = end of vesflow run mod pi ($th_fp vs $th_run)" near "$th_fp" "$th_run" 1e-6

# --- continue -----------------------------------------------------------------
check "continue --help exits 0" "$bin" continue --help >/dev/null
br="$work/br.tsv" sp="$work/sp.tsv"
"$bin" continue --vstar 0.78 --eta-in 2.385 --vary shear --from 0.37 --to 50 --log \
  -o "$br" --special "$sp"
check "continue: exit 0" test $? -eq 0
check "continue: branch table has rows ($(rows "$br"))" test "$(rows "$br")" -gt 50
check "continue: branch table 11 columns" test "$(ncols "$br")" -eq 11
check "continue: every branch row has 11 fields" fields_ok "$br"
check "continue: special table 14 columns" test "$(ncols "$sp")" -eq 14
check "continue: every special row has 14 fields" fields_ok "$sp"
check "continue: no nan/inf in the branch table" no_nan "$br"
check "continue: branch type column holds type words" types_ok 10 "$br"
check "continue: branch labels are -, LP, BP, HB or EP" \
  awk -F'\t' '!/^#/ && $11 !~ /^(-|LP|BP|HB|EP)$/ {bad = 1} END {exit bad}' "$br"
check "continue: every branch starts and ends with EP" \
  awk -F'\t' '!/^#/ { if ($2 == 0 && $11 != "EP") bad = 1; last[$1] = $11 }
               END { for (b in last) if (last[b] != "EP") bad = 1; exit bad }' "$br"
check "continue: special labels are LP, BP or HB" \
  awk -F'\t' '!/^#/ && $3 !~ /^(LP|BP|HB)$/ {bad = 1} END {exit bad}' "$sp"
check "continue: stable_* type exactly where n_unstable = 0 off the fold rows" \
  awk -F'\t' '!/^#/ && $11 != "LP" && (($7 == 0) != ($10 ~ /^stable_/)) {bad = 1} END {exit bad}' "$br"
check "continue: no nan/inf in the special table" no_nan "$sp"
# the two fixed points at --from that merge at the fold lie on one branch,
# traced once: one LP, the same as continuing from --to back to --from
nlp=$(grep -v '^#' "$br" | awk -F'\t' '$11 == "LP"' | wc -l)
check "continue: one row labelled LP in the branch table ($nlp)" test "$nlp" -eq 1
"$bin" continue --vstar 0.78 --eta-in 2.385 --vary shear --from 50 --to 0.37 --log \
  -o "$work/br_down.tsv" --special "$work/sp_down.tsv"
mapfile -t folds < <(cat "$sp" "$work/sp_down.tsv" | grep -v '^#' | awk -F'\t' '$3 == "LP" {printf "%.17g\n", $5}')
check "continue: one LP special point in each direction (${#folds[@]})" test "${#folds[@]}" -eq 2
check "continue: LP from both directions agree (${folds[0]:-?} ${folds[1]:-?})" \
  near "${folds[0]:-0}" "${folds[1]:-1}" 1e-10
below=$(awk -v f="${folds[0]:-1}" 'BEGIN {printf "%.17g", f * (1 - 1e-7)}')
above=$(awk -v f="${folds[0]:-1}" 'BEGIN {printf "%.17g", f * (1 + 1e-7)}')
n_below=$("$bin" fixed-points --vstar 0.78 --eta-in 2.385 --eta-mb 0 --shear "$below" | rows /dev/stdin)
n_above=$("$bin" fixed-points --vstar 0.78 --eta-in 2.385 --eta-mb 0 --shear "$above" | rows /dev/stdin)
check "continue: fixed-points has 3 points just below the LP ($n_below)" test "$n_below" -eq 3
check "continue: fixed-points has 1 point just above the LP ($n_above)" test "$n_above" -eq 1
"$bin" continue --vstar 0.78 --eta-in 1 --shear 10 --vary eta-mb --from 0 --to 3 \
  -o "$work/brh.tsv" --special "$work/sph.tsv"
check "continue in eta-mb: exit 0" test $? -eq 0
nhb=$(grep -v '^#' "$work/sph.tsv" | awk -F'\t' '$3 == "HB" && $10 < 0' | wc -l)
check "continue in eta-mb: a supercritical HB (l1 < 0) in the special table ($nhb)" test "$nhb" -ge 1
check "continue in eta-mb: no nan/inf" no_nan "$work/brh.tsv"

# --- bad input: exit 2, one line naming the option, nothing written --------------
expect_usage "--shear"  fixed-points --vstar 0.78 --eta-in 1 --eta-mb 0 --shear 0
expect_usage "--vstar"  fixed-points --vstar 1.3 --eta-in 1 --eta-mb 0 --shear 1
expect_usage "--eta-mb" fixed-points --vstar 0.78 --eta-in 1 --eta-mb -1 --shear 1
# --eta-mb defaults to 0 and --eta-in to 1, as in every command
"$bin" fixed-points --vstar 0.78 --shear 1 -o "$work/fpdef.tsv" &&
  "$bin" fixed-points --vstar 0.78 --eta-in 1 --eta-mb 0 --shear 1 -o "$work/fpexp.tsv"
check "fixed-points: default --eta-in 1 --eta-mb 0 gives the explicit table" \
  cmp -s "$work/fpdef.tsv" "$work/fpexp.tsv"
expect_usage "--eta-in" fixed-points --vstar 0.78 --eta-in -2 --eta-mb 0 --shear 1
expect_usage "--vary"   continue --vstar 0.78 --vary bogus --from 1 --to 2
expect_usage "--from"   continue --vstar 0.78 --vary shear --from 2 --to 2
expect_usage "--log"    continue --vstar 0.78 --vary eta-mb --from 0 --to 2 --log
expect_usage "--from"   continue --vstar 0.78 --vary shear --from 0 --to 2
expect_usage "--shear"  continue --vstar 0.78 --vary shear --shear 3 --from 1 --to 2
expect_usage "--to"     continue --vstar 0.78 --vary eta-in --from 1
mkdir -p "$work/same"
"$bin" continue --vstar 0.78 --vary shear --from 1 --to 2 --special "$work/same/t.tsv" \
  -o "$work/same/t.tsv" 2>"$work/same.err"
rc=$?
check "continue: --special = -o -> exit 2, nothing written" test "$rc" -eq 2 -a -z "$(ls -A "$work/same")"
check "continue: --special = -o message names --special" grep -qF -- "--special" "$work/same.err"
"$bin" fixed-points --vstar 0.78 --eta-in 1 --eta-mb 0 --shear 1 -o "$work/no/such/dir/x.tsv" 2>/dev/null
check "fixed-points: unwritable -o -> exit 2" test $? -eq 2

# --- a numerical failure: exit 1, reason and last good point, rows kept -----------
"$bin" continue --vstar 0.78 --eta-in 2.385 --vary shear --from 0.5 --to 1e-300 --log \
  -o "$work/fail.tsv" 2>"$work/fail.err"
check "continue to shear 1e-300: exit 1 (no fixed points computable there)" test $? -eq 1
check "continue failure: stderr names the reason" \
  grep -q "fixed points at shear = 1e-300 (--to): " "$work/fail.err"
check "continue failure: '# error:' line in the table" grep -q '^# error: fixed points at shear' "$work/fail.tsv"
check "continue failure: the branch into the oblate end says so" \
  grep -q '^# branch 0 ended: oblate end of the shape family' "$work/fail.tsv"
check "continue failure: rows kept ($(rows "$work/fail.tsv"))" test "$(rows "$work/fail.tsv")" -gt 100
check "continue failure: no nan/inf" no_nan "$work/fail.tsv"

cli_test_done
