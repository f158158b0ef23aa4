#!/usr/bin/env bash
# tests/cli/test_progress.sh -- progress on stderr only when it is a terminal
# (cli_progress.h): run, sweep, paper, phase-diagram and boundary --outside, each
# run once with stderr on a pseudo-terminal (util-linux script) and once with
# stderr a file.  On the terminal: lines rewritten with '\r' and erased at the
# end ('\r' ESC[K, nothing left after it but whole lines); in the file: no
# '\r' and no escape; the tables written are the same both ways.
# Usage: bash test_progress.sh <path-to-vesflow>
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"
if ! command -v script >/dev/null; then
  echo "script (util-linux) not found: cannot make a terminal"; exit 1
fi
esc=$(printf '\033')
# after_erase_ok <file>: what follows the last '\r' ESC[K is empty or whole
# lines without another '\r' (the progress line left nothing behind)
after_erase_ok() {
  local c t
  c=$(cat "$1"; echo x); c=${c%x}
  t=${c##*$'\r\e[K'}
  t=${t//$'\r\n'/$'\n'} # the terminal's own line ends (onlcr)
  [ "$t" != "$c" ] && [[ "$t" != *$'\r'* ]] && { [ -z "$t" ] || [ "${t: -1}" = $'\n' ]; }
}

# case <name> <label> <table in $work/<dir>> <args...>
case_() {
  local name=$1 label=$2 table=$3; shift 3
  mkdir -p "$work/$name.tty" "$work/$name.file"
  local args_tty=() args_file=()
  for a in "$@"; do args_tty+=("${a//@/$work/$name.tty}"); args_file+=("${a//@/$work/$name.file}"); done
  # the typescript of script (its own header) goes to a file of the test folder
  script -qec "$(printf '%q ' "$bin" "${args_tty[@]}")" "$work/$name.typescript" \
    >"$work/$name.tty.out" 2>&1 </dev/null
  check "$name on a terminal: exit 0" test $? -eq 0
  "$bin" "${args_file[@]}" 2>"$work/$name.err" >"$work/$name.stdout"
  check "$name, stderr a file: exit 0" test $? -eq 0
  check "$name on a terminal: a progress line '\\r$label: ...' is drawn" \
    grep -q "$(printf '\r')$label: " "$work/$name.tty.out"
  check "$name on a terminal: the line is erased at the end ('\\r' ESC[K)" \
    bash -c "tr -d '\n' <'$work/$name.tty.out' | grep -q \"\$(printf '\r\033\\\\[K')\""
  check "$name on a terminal: after the last erase only whole lines, no '\\r'" \
    after_erase_ok "$work/$name.tty.out"
  check "$name, stderr a file: no '\\r' and no escape in it" \
    bash -c "! grep -q \"[$(printf '\r')$esc]\" '$work/$name.err'"
  check "$name: the same table with and without a terminal" \
    cmp "$work/$name.tty/$table" "$work/$name.file/$table"
}

case_ run run r.tsv run --vstar 0.785 --shear 2.385 --t-end 5 -o @/r.tsv
case_ sweep sweep s.tsv sweep --vstar 0.785 --x eta-in --x-range 2.385:6.115:3 --y-range 0.37:23.3:3 \
  --log-y --threads 1 -o @/s.tsv
case_ paper paper fig3_inset.tsv paper --quick --only fig3-inset -o @
case_ phase phase-diagram pd.tsv phase-diagram --vstar 0.9 --n-visc 2 --scan-shear 2 --refine 0 -o @/pd
case_ boundary boundary bd_curves.tsv boundary --vstar 0.9 --outside -o @/bd
cli_test_done
