#!/usr/bin/env bash
# tests/cli/test_sweep.sh -- `vesflow sweep`: bad input gives exit 2, one
# stderr line naming the option and no output file; a small sweep writes a
# complete table (header with units, one row per cell, right column count, no
# nan/inf, states of the known Fig. 1b cells as words with their codes); the
# table is byte-identical for --threads 1 and 2; no progress when stderr is
# not a terminal (on a terminal: test_progress.sh).
# Usage: bash test_sweep.sh <path-to-vesflow>
set -u
bin=${1:?usage: test_sweep.sh <path-to-vesflow>}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0 fail=0
ok()   { echo "ok   $*"; pass=$((pass + 1)); }
bad()  { echo "FAIL $*"; fail=$((fail + 1)); }

expect_usage() {
  local word=$1; shift
  local dir="$work/case$((pass + fail))"
  mkdir -p "$dir"
  "$bin" sweep -o "$dir/out.tsv" "$@" >"$dir.stdout" 2>"$dir.stderr"
  local rc=$? lines left
  lines=$(wc -l <"$dir.stderr")
  left=$(ls -A "$dir")
  if [ "$rc" -eq 2 ] && [ "$lines" -eq 1 ] && grep -qF -- "$word" "$dir.stderr" \
     && [ -z "$left" ] && [ ! -s "$dir.stdout" ]; then
    ok "sweep $* -> exit 2 naming '$word': $(cat "$dir.stderr")"
  else
    bad "sweep $* -> exit $rc, $lines line(s), files '$left': $(cat "$dir.stderr")"
  fi
}

good=(--vstar 0.78 --x eta-mb --x-range 0.5:2.9:2 --y-range 1.8:10:2 --eta-in 1)
expect_usage "--x-range" --vstar 0.78 --x eta-mb --y-range 1:2:2
expect_usage "--x"       --vstar 0.78 --x shear --x-range 1:2:2 --y-range 1:2:2
expect_usage "--x-range" --vstar 0.78 --x eta-in --x-range 1:2 --y-range 1:2:2
expect_usage "--x-range" --vstar 0.78 --x eta-in --x-range 1:abc:3 --y-range 1:2:2
expect_usage "--x-range" --vstar 0.78 --x eta-in --x-range 3:1:3 --y-range 1:2:2
expect_usage "--x-range" --vstar 0.78 --x eta-in --x-range -1:1:3 --y-range 1:2:2
expect_usage "--x-range" --vstar 0.78 --x eta-in --x-range 1:2:0 --y-range 1:2:2
expect_usage "--x-range" --vstar 0.78 --x eta-in --x-range 1:nan:3 --y-range 1:2:2
expect_usage "--y-range" --vstar 0.78 --x eta-in --x-range 1:2:2 --y-range 0:2:2
expect_usage "--y-range" --vstar 0.78 --x eta-in --x-range 1:2:2 --y-range 1:2:2.5
expect_usage "--eta-in"  --vstar 0.78 --x eta-in --x-range 1:2:2 --y-range 1:2:2 --eta-in 3
expect_usage "--eta-mb"  --vstar 0.78 --x eta-in --x-range 1:2:2 --y-range 1:2:2 --eta-mb -1
expect_usage "--threads" "${good[@]}" --threads -2
expect_usage "--ics"     "${good[@]}" --ics 5
expect_usage "--vstar"   --vstar 1.2 --x eta-in --x-range 1:2:2 --y-range 1:2:2
expect_usage "--y"       "${good[@]}" --y eta-in
expect_usage "--bogus"   "${good[@]}" --bogus

if "$bin" sweep --help >"$work/help" 2>&1 && grep -q -- "--x-range" "$work/help"; then
  ok "sweep --help exits 0 and lists --x-range"
else
  bad "sweep --help"
fi

# a good sweep, 1 and 2 threads
"$bin" sweep "${good[@]}" --threads 1 -o "$work/t1.tsv" 2>"$work/err1"; rc1=$?
"$bin" sweep "${good[@]}" --threads 2 -o "$work/t2.tsv" 2>"$work/err2"; rc2=$?
if [ "$rc1" -eq 0 ] && [ "$rc2" -eq 0 ]; then ok "good sweeps exit 0"; else bad "good sweeps exit $rc1 $rc2"; fi
if cmp -s "$work/t1.tsv" "$work/t2.tsv"; then
  ok "--threads 1 and 2: byte-identical tables"
else
  bad "--threads 1 and 2 differ"
fi
if [ ! -s "$work/err1" ]; then ok "no progress bar when stderr is not a terminal"; else bad "stderr not empty: $(cat "$work/err1")"; fi
ncol=$(grep '^# columns:' "$work/t1.tsv" | awk -F'\t' '{print NF - 1}')
rows=$(grep -vc '^#' "$work/t1.tsv")
badcols=$(grep -v '^#' "$work/t1.tsv" | awk -F'\t' -v n="$ncol" 'NF != n' | wc -l)
if [ "$ncol" -eq 19 ] && [ "$rows" -eq 4 ] && [ "$badcols" -eq 0 ]; then
  ok "table: 19 columns, 4 rows (2 x 2 cells)"
else
  bad "table: $ncol columns, $rows rows, $badcols malformed"
fi
if grep -v '^#' "$work/t1.tsv" | grep -qiE 'nan|inf'; then bad "nan/inf in table"; else ok "no nan/inf in the table"; fi
# cells: (eta_mb 0.5, 1.8) tank-treading; (2.9, 1.8) tumbling; (2.9, 10) smooth swinging
# state is the library's name (a word), state_code its number
st=$(grep -v '^#' "$work/t1.tsv" | awk -F'\t' '{printf "%s:%s:%s:%s ", $1, $2, $3, $4}')
if [ "$st" = "0.5:1.8:tank-treading:1 0.5:10:tank-treading:1 2.9:1.8:tumbling:2 2.9:10:swinging-smooth:4 " ]; then
  ok "states (word and code): TT at eta_mb 0.5; tumbling at (2.9, 1.8); swinging at (2.9, 10)"
else
  bad "states: $st"
fi
if grep -q $'^# columns:\tx\tshear\tstate\tstate_code\tbranch' "$work/t1.tsv"; then
  ok "columns: state (word), then state_code"
else
  bad "columns: $(grep '^# columns:' "$work/t1.tsv")"
fi
if grep -q '^# units: .*theta_min, theta_max in radians; period in tau = eta0 R_S^3/kappa' "$work/t1.tsv"; then
  ok "header states the units (radians, tau)"
else
  bad "no units line in the header"
fi
if grep -q '^# shear_spacing: linear' "$work/t1.tsv" && grep -q '^# x: eta_mb' "$work/t1.tsv"; then
  ok "header records the grid"
else
  bad "header lacks the grid"
fi
"$bin" sweep --vstar 0.78 --x eta-mb --x-range 0.5:2.9:2 --eta-in 1 --log-y --y-range 1:100:3 --ics 1 \
  -o "$work/log.tsv" 2>/dev/null
mid=$(grep -v '^#' "$work/log.tsv" | awk -F'\t' 'NR == 2 {print $2}')
if [ "$mid" = "10" ] || [ "$mid" = "9.9999999999999982" ] || [ "$mid" = "10.000000000000002" ]; then
  ok "--log-y 1:100:3: middle shear 10 ($mid)"
else
  bad "--log-y middle shear $mid"
fi

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
