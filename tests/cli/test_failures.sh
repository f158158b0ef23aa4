#!/usr/bin/env bash
# tests/cli/test_failures.sh -- a failure while computing (not bad input)
# exits with status 1 and one message line; for `run` the message names the
# last good point.  The failure is provoked by writing to /dev/full: the
# table writer then refuses the next row and the integration stops through
# the same path (a fatal sample callback, VF_ECALLBACK) as any other
# failure during the run.  (No input is known that makes the library itself
# fail, so that path is exercised only this way.)
# Usage: bash test_failures.sh <path-to-vesflow>
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

if [ ! -w /dev/full ]; then
  echo "# skipped: /dev/full is not available here"
  echo "0 passed, 0 failed"; exit 0
fi
"$bin" run --vstar 0.78 --eta-in 1.37 --eta-mb 2.9 --shear 3.1 --t-end 20 >/dev/full 2>"$work/err"
rc=$?
check "run to a full device: exit status 1" test $rc -eq 1
check "run to a full device: one message line" test "$(wc -l <"$work/err")" -eq 1
check "run to a full device: message names the last good point" grep -q "last good point t = " "$work/err"
check "run to a full device: message names the write error" grep -q "write error" "$work/err"
"$bin" shape --vstar 0.85 --points 3000 >/dev/full 2>"$work/err"
rc=$?
check "shape to a full device: exit status 1" test $rc -eq 1
check "shape to a full device: one message line" test "$(wc -l <"$work/err")" -eq 1
cli_test_done
