#!/usr/bin/env bash
# tests/cli/test_small_things.sh -- details of the command line a user trips
# on: write errors on stdout are reported, "(N rows written)" counts only rows
# that reached the output, the log grid prints its end points as given, zero
# is printed as 0 (never -0), list options refuse empty elements, repeated
# options are refused, `paper --only` reports what it made.
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"
case $bin in /*) ;; *) bin=$PWD/$bin ;; esac # the cases run in $work
cd "$work" || exit 1

# exit_line <want> <rc> <file> <word>...: rc = want, file one line naming each word
exit_line() {
  local want=$1 rc=$2 file=$3 w; shift 3
  [ "$rc" -eq "$want" ] && [ "$(wc -l <"$file")" -eq 1 ] || return 1
  for w in "$@"; do grep -qF -- "$w" "$file" || return 1; done
}

# --- rows written: a table larger than one buffer, stdout on /dev/full --------
# (the first flush fails: nothing reached the output, whatever was formatted)
"$bin" shape --vstar 0.78 --points 2000 >/dev/full 2>rows.err; rc=$?
check "shape --points 2000 >/dev/full: exit 1, '(0 rows written)' ($(cat rows.err))" \
  exit_line 1 "$rc" rows.err "(0 rows written)"
"$bin" run --vstar 0.78 --eta-in 1 --eta-mb 0 --shear 1 --t-end 100 >/dev/full 2>run.err; rc=$?
check "run >/dev/full: exit 1, '(0 rows written to stdout)'" \
  exit_line 1 "$rc" run.err "(0 rows written to stdout)"
# and a count that is not zero: the table on a file, all rows counted in it
"$bin" shape --vstar 0.78 --points 2000 -o big.tsv 2>/dev/null
check "shape --points 2000 -o big.tsv: 2000 rows" test "$(rows big.tsv)" = 2000

# --- the log grid's end points are the values given -----------------------------
"$bin" sweep --vstar 0.78 --x eta-in --x-range 1:1:1 --y-range 0.1:2.385:3 --log-y --ics 1 \
  -o sweep.tsv 2>/dev/null
first=$(grep -v '^#' sweep.tsv | head -1 | cut -f2)
last=$(grep -v '^#' sweep.tsv | tail -1 | cut -f2)
check "sweep --log-y 0.1:2.385:3: first shear prints '$first' = header shear_min '$(param sweep.tsv shear_min)'" \
  test "$first" = 0.1 -a "$(param sweep.tsv shear_min)" = 0.1
check "sweep --log-y: last shear prints '$last' = 2.385" test "$last" = 2.385
mid=$(grep -v '^#' sweep.tsv | sed -n 2p | cut -f2)
check "sweep --log-y: middle shear $mid = sqrt(0.1 * 2.385) to 1e-15" \
  awk -v m="$mid" 'BEGIN {w = sqrt(0.1 * 2.385); d = (m - w) / w; exit !(d < 1e-15 && d > -1e-15)}'

# --- zero is printed as 0 --------------------------------------------------------
"$bin" run --vstar 0.78 --eta-in 1 --eta-mb 0 --shear 1 --t-end 1 --theta0 -0 -o zero.tsv 2>/dev/null
check "run --theta0 -0: header says theta0 = 0 (got '$(param zero.tsv theta0)')" \
  test "$(param zero.tsv theta0)" = 0
check "run --theta0 -0: no field -0 anywhere in the table" \
  bash -c "! grep -qE '(^|[[:space:]])-0([[:space:]]|\$)' zero.tsv"

# --- empty list elements ----------------------------------------------------------
mkdir pd
(cd pd && "$bin" phase-diagram --vstar 0.78, -o x >../pd.out 2>../pd.err); rc=$?
check "phase-diagram --vstar 0.78, -> exit 2 naming --vstar ($(cat pd.err))" \
  exit_line 2 "$rc" pd.err "--vstar"
check "phase-diagram --vstar 0.78,: nothing written" test -z "$(ls -A pd)" -a ! -s pd.out
"$bin" paper --quick --only fig1b, -o paperbad >/dev/null 2>only.err; rc=$?
check "paper --only fig1b, -> exit 2 naming --only ($(cat only.err))" \
  exit_line 2 "$rc" only.err "--only"
check "paper --only fig1b,: no folder made" test ! -e paperbad

# --- repeated options are refused, naming the option ------------------------------
dup() { # dup <word> <args...>: exit 2, one line naming <word>, nothing written
  local word=$1 dir=dup$((pass + fail)); shift
  mkdir -p "$dir"
  (cd "$dir" && "$bin" "$@" >../dup.out 2>../dup.err); local rc=$?
  check "vesflow $* -> exit 2 naming $word ($(cat dup.err))" exit_line 2 "$rc" dup.err "$word"
  check "  ... nothing written" test -z "$(ls -A "$dir")" -a ! -s dup.out
}
dup --vstar shape --vstar 0.78 --vstar 0.8
dup --output shape --vstar 0.78 -o a.tsv -o b.tsv
dup --output shape --vstar 0.78 --output a.tsv -o b.tsv
dup --log continue --vstar 0.78 --vary shear --from 1 --to 2 --log --log
dup --shear fixed-points --vstar 0.78 --eta-in 1 --eta-mb 0 --shear 1 --shear 1

# --- paper --only reports what it made ----------------------------------------------
"$bin" paper --quick --only fig1b -o paper >/dev/null 2>paper.err; rc=$?
summary=$(tail -1 paper.err)
check "paper --only fig1b: exit 0, summary names fig1b and not 'all' ($summary)" \
  bash -c "[ $rc -eq 0 ] && grep -q fig1b <<<'$summary' && ! grep -qw all <<<'$summary'"
check "paper --only fig1b: made fig1b.png and nothing of the other steps" \
  test -s paper/fig1b.png -a ! -e paper/fig2.png -a ! -e paper/ks_points.tsv

cli_test_done
