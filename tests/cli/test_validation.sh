#!/usr/bin/env bash
# tests/cli/test_validation.sh -- every input is validated before any work:
# grid and range options element by element, floors of tiny values,
# subnormal numbers, the tracer's minimum step; --help states the ranges
# that are enforced (the same option table); no run goes on for hours
# (bounded ranges, work estimates up front, a work limit per trajectory or
# classification that stops with exit 1, the reason and the rows so far);
# progress only on a terminal.
# Usage: bash test_validation.sh <path-to-vesflow>
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

# quick_rc <seconds> <command...>: the exit status, 124 if it did not end
quick_rc() { local s=$(( $1 * ${VESFLOW_TEST_SLOWDOWN:-1} )); shift; timeout "$s" "$@" >/dev/null 2>&1; echo $?; }

sweep_ok=(sweep --vstar 0.78 --x eta-in --ics 1 --threads 1)

# --- every element of a grid or range option, before any work ------------
# the last grid value is beyond the model's eta limit (1e6): the first is fine
expect_usage "--x-range" "${sweep_ok[@]}" --x-range 0:2e6:3 --y-range 1:1:1
expect_usage "--x-range: each value must be in [0, 1e6]" "${sweep_ok[@]}" --x-range 0:2e6:3 --y-range 1:1:1
expect_usage "--y-range" "${sweep_ok[@]}" --x-range 1:1:1 --y-range 1:1e5:2
expect_usage "--vstar must be in [0.5, 0.995]" sweep --vstar 0.3 --x eta-in --x-range 1:1:1 --y-range 1:1:1
expect_usage "--shear-range" boundary --vstar 0.78 --shear-range 0:10
expect_usage "--shear-range" boundary --vstar 0.78 --shear-range 1:1e9
expect_usage "--visc-range" boundary --vstar 0.78 --visc-range -1:10
expect_usage "--vstar must be in [0.5, 0.995]" boundary --vstar 0.3
expect_usage "--visc-range" phase-diagram --visc-range 1:2e6
expect_usage "--vstar" phase-diagram --vstar 0.78,
expect_usage "--to must be in [0, 1e6]" continue --vstar 0.78 --vary eta-mb --from 1 --to 2e6
# below the tracer's smallest step: refused, not "out of memory"
expect_usage "--step-max must be in [1e-9, 10]" continue --vstar 0.78 --vary shear --from 1 --to 2 --step-max 1e-10
# floors of tiny values and subnormal numbers, with their reasons
expect_usage "--alpha0 must be at least 1e-14" run --vstar 0.78 --shear 1 --alpha0 1e-20
expect_usage "subnormal" run --vstar 0.78 --shear 1 --eta-mb 1e-310
expect_usage "subnormal" run --vstar 0.78 --shear 1 --eta-in 1e-400
expect_usage "--eta-in must be in [0, 1e6]" run --vstar 0.78 --shear 1 --eta-in 2e6
expect_usage "--shear must be in [0, 1e8]" run --vstar 0.78 --shear 2e8
expect_usage "--eta-mb must be in [0, 1e6]" fixed-points --vstar 0.78 --shear 1 --eta-mb 1.5e6
expect_usage "--rtol must be at least 1e-14" run --vstar 0.78 --shear 1 --rtol 1e-17

# fig1b: an option that only the third run would refuse -> nothing created
"$bin" fig1b --outdir "$work/fig" --method rk4 --dt 1e-7 >"$work/f.out" 2>"$work/f.err"
rc=$?
if [ "$rc" -eq 2 ] && [ ! -e "$work/fig" ] && [ "$(wc -l <"$work/f.err")" -eq 1 ] &&
   grep -q -- "--dt" "$work/f.err"; then
  ok "fig1b --dt 1e-7 (rk4): exit 2, folder not created: $(cat "$work/f.err")"
else
  bad "fig1b --dt 1e-7 (rk4): exit $rc, folder $( [ -e "$work/fig" ] && echo created || echo absent): $(cat "$work/f.err")"
fi
"$bin" fig1b --outdir "$work/fig2" --strain-every 1e-9 >/dev/null 2>"$work/f.err"
rc=$?
if [ "$rc" -eq 2 ] && [ ! -e "$work/fig2" ]; then ok "fig1b --strain-every 1e-9: exit 2, nothing created"
else bad "fig1b --strain-every 1e-9: exit $rc: $(cat "$work/f.err")"; fi

# --- --help states the enforced ranges ------------------------------------
help_has() { "$bin" "$1" --help 2>&1 | grep -F -- "$2" | grep -qF -- "$3"; }
check "run --help: --eta-in range [0, 1e6]" help_has run "--eta-in" "range [0, 1e6]"
check "run --help: --eta-mb default 0, range [0, 1e6]" help_has run "--eta-mb" "default 0; range [0, 1e6]"
check "run --help: --shear range [0, 1e8]" help_has run "--shear" "range [0, 1e8]"
check "run --help: --alpha0 floor 1e-14" help_has run "--alpha0" ">= 1e-14"
check "fixed-points --help: --eta-in default 1" help_has fixed-points "--eta-in" "default 1;"
check "fixed-points --help: --eta-mb default 0" help_has fixed-points "--eta-mb" "default 0;"
check "continue --help: --step-max range [1e-9, 10]" help_has continue "--step-max" "range [1e-9, 10]"
check "sweep --help: --vstar range [0.5, 0.995]" help_has sweep "--vstar" "range [0.5, 0.995]"
check "boundary --help: --vstar range [0.5, 0.995]" help_has boundary "--vstar" "range [0.5, 0.995]"
check "sweep --help: --y-range each value in [0.001, 1000]" help_has sweep "--y-range" "each value in [0.001, 1000]"
check "phase-diagram --help: V* range" help_has phase-diagram "--vstar" "[0.5, 0.995]"
# every "range [lo, hi]" printed by run --help is the enforced one: just
# outside each closed end is refused naming the option, the end itself is not
"$bin" run --help | grep -oE -- '--[a-zA-Z0-9-]+ [A-Z0-9]+ .*range \[[-0-9.e]+, [-0-9.e]+\]' |
  sed -E 's/^(--[a-zA-Z0-9-]+) .*range \[([-0-9.e]+), ([-0-9.e]+)\]$/\1 \2 \3/' >"$work/ranges"
check "run --help lists 8 closed ranges" test "$(wc -l <"$work/ranges")" -eq 8
while read -r opt lo hi; do
  for out in $(awk -v lo="$lo" -v hi="$hi" 'BEGIN {
      d = (hi < 0 ? -hi : hi) * 0.5 + 1; printf "%.17g %.17g", hi + d, lo - d}'); do
    "$bin" run --vstar 0.78 --shear 1 --t-end 0.01 "$opt" "$out" -o "$work/r.tsv" >/dev/null 2>"$work/r.err"
    rc=$?
    if [ "$rc" -eq 2 ] && grep -qF -- "$opt" "$work/r.err" && [ ! -e "$work/r.tsv" ]; then
      ok "run $opt $out (outside [$lo, $hi]) -> exit 2 naming $opt"
    else bad "run $opt $out (outside [$lo, $hi]) -> exit $rc: $(cat "$work/r.err")"; fi
  done
done <"$work/ranges"

# --- no silent hour-long runs -------------------------------------------------
# sweep outside the measured shear decades: refused at once (was 64 s per
# cell at 1e-5, endless at 1e-12)
for y in 1e-5:1e-5:1 1e-12:1e-12:1 1e5:1e7:3; do
  rc=$(quick_rc 10 "$bin" "${sweep_ok[@]}" --x-range 1:1:1 --y-range "$y" -o "$work/s.tsv")
  if [ "$rc" -eq 2 ] && [ ! -e "$work/s.tsv" ]; then ok "sweep --y-range $y -> exit 2 at once"
  else bad "sweep --y-range $y -> exit $rc"; fi
done
# run --h-max 1e-9: 1e11 steps estimated up front -> exit 2 naming --h-max
expect_usage "--h-max" run --vstar 0.78 --shear 1 --h-max 1e-9
expect_usage "--max-steps" run --vstar 0.78 --shear 1 --max-steps 10
# the work limit of a trajectory: exit 1, the reason, the rows so far
"$bin" run --vstar 0.78 --eta-mb 2.9 --shear 3 --t-end 1e9 --output-every 500 \
  --max-steps 100000 -o "$work/long.tsv" >/dev/null 2>"$work/long.err"
rc=$?
if [ "$rc" -eq 1 ] && grep -q "work limit" "$work/long.err" && [ "$(wc -l <"$work/long.err")" -eq 1 ] &&
   [ "$(rows "$work/long.tsv")" -ge 2 ] && grep -q '^# error: work limit' "$work/long.tsv" &&
   no_nan "$work/long.tsv"; then
  ok "run --t-end 1e9 --max-steps 1e5 -> exit 1, $(rows "$work/long.tsv") rows kept: $(cat "$work/long.err")"
else
  bad "run --t-end 1e9 --max-steps 1e5 -> exit $rc: $(cat "$work/long.err")"
fi
# the default work limit is stated by --help and recorded
check "run --help: --max-steps default 10000000" help_has run "--max-steps" "default 10000000"
# the work limit of a classification: the cell fails with status 11, the
# other cells are kept, exit 1 naming the reason
"$bin" sweep --vstar 0.78 --x eta-in --x-range 3:3:1 --eta-mb 2.9 --y-range 1e-3:1:2 --ics 1 \
  --threads 1 --max-steps 20000 -o "$work/sw.tsv" >/dev/null 2>"$work/sw.err"
rc=$?
st=$(grep -v '^#' "$work/sw.tsv" | awk -F'\t' '{printf "%s ", $NF}')
if [ "$rc" -eq 1 ] && grep -q "work limit" "$work/sw.err" && [ "$st" = "11 0 " ] &&
   grep -q '^# max_steps: 20000$' "$work/sw.tsv"; then
  ok "sweep --max-steps 20000: shear 1e-3 cell stops (status 11), shear 1 kept, exit 1: $(head -1 "$work/sw.err")"
else
  bad "sweep --max-steps 20000 -> exit $rc, statuses '$st': $(cat "$work/sw.err")"
fi

# --- progress: on a terminal only ---------------------------------------------
"$bin" run --vstar 0.78 --shear 3 --t-end 5 -o "$work/p.tsv" 2>"$work/p.err" >/dev/null
if [ ! -s "$work/p.err" ]; then ok "run: no progress when stderr is not a terminal"
else bad "run: stderr not empty when redirected: $(cat "$work/p.err")"; fi
if command -v script >/dev/null; then
  script -qc "'$bin' run --vstar 0.78 --shear 3 --t-end 5 -o '$work/p2.tsv'" /dev/null >"$work/tty.out" 2>&1
  if grep -q "run: t = " "$work/tty.out" && cmp -s "$work/p.tsv" "$work/p2.tsv"; then
    ok "run: progress on a terminal, same table"
  else bad "run: no progress on a terminal (script)"; fi
  script -qc "'$bin' ${sweep_ok[*]} --x-range 1:2:2 --y-range 1:2:2 -o '$work/ps.tsv'" /dev/null >"$work/tty2.out" 2>&1
  if grep -q "sweep: [0-9]*/4 " "$work/tty2.out"; then ok "sweep: progress on a terminal"
  else bad "sweep: no progress on a terminal"; fi
fi
cli_test_done
