# tests/cli/lib.sh -- the harness shared by the tests/cli/test_*.sh scripts
# (sourced, not run; not a test itself: CTest globs test_*.sh only).
#
#   set -u
#   . "$(dirname "$0")/lib.sh"
#   cli_test_init "$@"        # bin = $1 (the vesflow binary), work = temp dir
#   check "what" cmd args...  # one "ok"/"FAIL" line per assertion
#   cli_test_done             # "N passed, M failed"; exit status 0 iff M = 0
#
# Like tests/check.h: one assertion per output line, the tally in two shell
# variables of the script (pass, fail), nothing else global.

# cli_test_init <path-to-vesflow>: sets bin, work (removed on exit), pass, fail.
cli_test_init() {
  bin=${1:?usage: $(basename "$0") <path-to-vesflow>}
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  pass=0 fail=0
}

cli_test_done() {
  echo "$pass passed, $fail failed"
  [ "$fail" -eq 0 ]
  exit
}

ok()  { echo "ok   $*"; pass=$((pass + 1)); }
bad() { echo "FAIL $*"; fail=$((fail + 1)); }

# check <description> <command...>: passes if the command exits 0; whatever
# it prints (a measured value) is appended in parentheses.
check() {
  local what=$1 out rc; shift
  out=$("$@" 2>&1); rc=$?
  [ -n "$out" ] && what="$what  ($(echo $out))"
  if [ $rc -eq 0 ]; then ok "$what"; else bad "$what"; fi
}

# --- reading tables (conventions of src/cli/cli_tsv.h) -------------------------
# param <file> <name>: the value of a "# name: value" header line
param() { awk -v k="$2:" '$1 == "#" && $2 == k { print $3; exit }' "$1"; }
# rows <file>: number of data rows
rows() { grep -v '^#' "$1" | grep -c .; }
# ncols <file>: number of names on the "# columns:" line
ncols() { grep '^# columns:' "$1" | awk -F'\t' '{print NF - 1}'; }
# The table checks below fail on a missing or empty file, so that a command
# that wrote nothing cannot pass them vacuously.
# no_nan <file>: no data field spells nan or inf
no_nan() { [ -s "$1" ] && ! grep -v '^#' "$1" | grep -qiE 'nan|inf'; }
# fields_ok <file>: every data row has as many fields as there are columns
fields_ok() {
  local n; n=$(ncols "$1")
  [ -n "$n" ] || return 1
  grep -v '^#' "$1" | awk -F'\t' -v n="$n" 'NF != n {bad = 1} END {exit bad}'
}
# near <a> <b> <tol>: |a - b| <= tol (fails if a or b is empty)
near() {
  [ -n "$1" ] && [ -n "$2" ] &&
    awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN {d = a - b; if (d < 0) d = -d; exit !(d <= t)}'
}

# expect_usage <word> <command> <args...>: vesflow <command> -o FILE <args...>
# into an empty directory must exit 2 with exactly one stderr line containing
# <word>, print nothing on stdout and leave the directory empty.
expect_usage() {
  local word=$1 cmd=$2; shift 2
  local dir="$work/case$((pass + fail))"
  mkdir -p "$dir"
  "$bin" "$cmd" -o "$dir/out.tsv" "$@" >"$dir.stdout" 2>"$dir.stderr"
  local rc=$? lines left
  lines=$(wc -l <"$dir.stderr")
  left=$(ls -A "$dir")
  if [ "$rc" -eq 2 ] && [ "$lines" -eq 1 ] && grep -qF -- "$word" "$dir.stderr" \
     && [ -z "$left" ] && [ ! -s "$dir.stdout" ]; then
    ok "vesflow $cmd $* -> exit 2, one line naming '$word': $(cat "$dir.stderr")"
  else
    bad "vesflow $cmd $* -> exit $rc, $lines stderr line(s), files '$left': $(cat "$dir.stderr")"
  fi
}
