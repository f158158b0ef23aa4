#!/usr/bin/env bash
# tests/cli/test_bad_input.sh -- every class of bad input gives exit status 2,
# exactly one line on stderr naming the offending option, and no output file
# (nor a leftover temporary); --help exits 0 for every command.
# Usage: bash test_bad_input.sh <path-to-vesflow>
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

good_run=(run --vstar 0.78 --eta-in 1.37 --eta-mb 2.9 --shear 3.1 --t-end 0.5)
good_shape=(shape --vstar 0.85 --points 7)

# --- unknown / malformed options -------------------------------------------
expect_usage "--bogus"     "${good_run[@]}" --bogus 1
expect_usage "-q"          "${good_run[@]}" -q
expect_usage "--vstar"     run --eta-in 1 --eta-mb 0 --shear 2 --vstar
expect_usage "stray"       "${good_run[@]}" stray
expect_usage "--shear"     run --vstar 0.78 --eta-in 1 --eta-mb 0
expect_usage "--vstar"     shape --points 9
# --- non-numeric and non-finite values --------------------------------------
expect_usage "--vstar"     run --vstar abc --eta-in 1 --eta-mb 0 --shear 2
expect_usage "--shear"     run --vstar 0.78 --eta-in 1 --eta-mb 0 --shear 2x
expect_usage "--eta-in"    run --vstar 0.78 --eta-in nan --eta-mb 0 --shear 2
expect_usage "--t-end"     run --vstar 0.78 --eta-in 1.37 --eta-mb 2.9 --shear 3.1 --t-end inf
expect_usage "--eta-mb"    run --vstar 0.78 --eta-in 1 --eta-mb "" --shear 2
expect_usage "--points"    shape --vstar 0.78 --points 2.5
expect_usage "--seed"      "${good_run[@]}" --seed 12abc
# --- values out of range -----------------------------------------------------
# the range is the library's VF_VSTAR_MIN, VF_VSTAR_MAX (shape_table.h)
expect_usage "--vstar must be in [0.5, 0.995], got 1.3" run --vstar 1.3 --eta-in 1 --eta-mb 0 --shear 2
expect_usage "--vstar must be in [0.5, 0.995], got 0.45" shape --vstar 0.45
expect_usage "--vstar must be in [0.5, 0.995]" fixed-points --vstar 0.4999 --eta-in 1 --eta-mb 0 --shear 1
expect_usage "--vstar must be in [0.5, 0.995]" continue --vstar 0.996 --vary shear --from 1 --to 2
expect_usage "--vstar"     run --vstar 0 --eta-in 1 --eta-mb 0 --shear 2
expect_usage "--vstar"     run --vstar 1 --eta-in 1 --eta-mb 0 --shear 2
expect_usage "--vstar"     shape --vstar -0.5
expect_usage "--vstar"     shape --vstar 0.05
expect_usage "--vstar"     run --vstar 0.999 --eta-in 1 --eta-mb 0 --shear 2
expect_usage "--eta-in"    run --vstar 0.78 --eta-in -1 --eta-mb 0 --shear 2
expect_usage "--eta-mb"    run --vstar 0.78 --eta-in 1 --eta-mb -0.1 --shear 2
expect_usage "--shear"     run --vstar 0.78 --eta-in 1 --eta-mb 0 --shear -3
expect_usage "--kT"        "${good_run[@]}" --method heun --kT -0.01
expect_usage "--eta-mb"    shape --vstar 0.78 --eta-mb -2
expect_usage "--points"    shape --vstar 0.78 --points 1
expect_usage "--points"    shape --vstar 0.78 --points -4
expect_usage "--dt"        "${good_run[@]}" --dt 0
expect_usage "--t-end"     run --vstar 0.78 --eta-in 1.37 --eta-mb 2.9 --shear 3.1 --t-end -1
expect_usage "--output-every" "${good_run[@]}" --output-every 0
expect_usage "--output-every" run --vstar 0.78 --eta-in 1.37 --eta-mb 2.9 --shear 3.1 --t-end 1e9 --output-every 1
expect_usage "--dt"        run --vstar 0.78 --eta-in 1.37 --eta-mb 2.9 --shear 3.1 --method rk4 --t-end 1e7 --dt 1e-3
expect_usage "--alpha0"    "${good_run[@]}" --alpha0 0.9
expect_usage "--alpha0"    "${good_run[@]}" --alpha0 -0.1
expect_usage "--method"    "${good_run[@]}" --method euler
expect_usage "--f3"        shape --vstar 0.78 --f3 partial
expect_usage "--kT"        "${good_run[@]}" --kT 0.1
# --- unwritable output ------------------------------------------------------
mkdir -p "$work/adir"
for target in "$work/no/such/dir/out.tsv" "/proc/version" "$work/adir"; do
  "$bin" "${good_shape[@]}" -o "$target" >/dev/null 2>"$work/err"
  rc=$?
  if [ $rc -eq 2 ] && [ "$(wc -l <"$work/err")" -eq 1 ] && grep -q -- "-o" "$work/err"; then
    ok "unwritable -o $target -> exit 2: $(cat "$work/err")"
  else
    bad "unwritable -o $target -> exit $rc: $(cat "$work/err")"
  fi
done
# --- a bad run leaves an existing file untouched -----------------------------
echo "precious" >"$work/keep.tsv"
"$bin" run --vstar 1.3 --eta-in 1 --eta-mb 0 --shear 2 -o "$work/keep.tsv" 2>/dev/null
if [ "$(cat "$work/keep.tsv")" = "precious" ]; then ok "existing -o file untouched by bad input"
else bad "existing -o file was modified by bad input"; fi
# --- unknown command and no command ----------------------------------------
"$bin" frobnicate >/dev/null 2>"$work/err"; rc=$?
if [ $rc -eq 2 ] && grep -q frobnicate "$work/err"; then ok "unknown command -> exit 2"
else bad "unknown command -> exit $rc"; fi
"$bin" >/dev/null 2>&1; rc=$?
if [ $rc -eq 2 ]; then ok "no command -> exit 2"; else bad "no command -> exit $rc"; fi
# --- help and version --------------------------------------------------------
for cmd in shape run fig1b; do
  out=$("$bin" $cmd --help 2>&1); rc=$?
  if [ $rc -eq 0 ] && grep -q "usage: vesflow $cmd" <<<"$out"; then ok "vesflow $cmd --help exits 0"
  else bad "vesflow $cmd --help -> exit $rc"; fi
done
for cmd in shape run fixed-points continue; do
  check "vesflow $cmd --help states the V* range [0.5, 0.995]" \
    bash -c "'$bin' $cmd --help | grep -- '--vstar' | grep -qF '[0.5, 0.995]'"
done
out=$("$bin" --help); rc=$?
if [ $rc -eq 0 ] && grep -q "^  shape" <<<"$out" && grep -q "^  run" <<<"$out"; then
  ok "vesflow --help exits 0 and lists shape and run"
else bad "vesflow --help -> exit $rc"; fi
out=$("$bin" --version); rc=$?
if [ $rc -eq 0 ] && grep -Eq '^vesflow [0-9]+\.[0-9]+\.[0-9]+$' <<<"$out"; then ok "--version: $out"
else bad "--version -> exit $rc '$out'"; fi

cli_test_done
