#!/usr/bin/env bash
# Every C source, benchmark and test in the tree is named in a CMakeLists.txt
# (the build lists its files explicitly; a file that is not listed would be
# silently left out of the libraries or the test suite).
# usage: test_source_lists.sh SOURCE_DIR
root=${1:?usage: test_source_lists.sh SOURCE_DIR}
pass=0 fail=0
check() { # FILE NAME LIST_FILE
  if grep -qw -- "$2" "$3"; then
    pass=$((pass + 1)); echo "ok   $1 listed in ${3#$root/}"
  else
    fail=$((fail + 1)); echo "FAIL $1 not listed in ${3#$root/}"
  fi
}
for f in "$root"/continuation/src/*.c; do check "${f#$root/}" "src/$(basename "$f")" "$root/continuation/CMakeLists.txt"; done
for f in "$root"/src/*.c; do check "${f#$root/}" "$(basename "$f")" "$root/src/CMakeLists.txt"; done
for f in "$root"/src/cli/*.c; do check "${f#$root/}" "cli/$(basename "$f")" "$root/src/CMakeLists.txt"; done
for f in "$root"/bench/bench_*.c; do check "${f#$root/}" "$(basename "$f" .c)" "$root/bench/CMakeLists.txt"; done
for f in "$root"/tests/cont/test_*.c "$root"/tests/vf/test_*.c "$root"/tests/cli/test_*.sh; do
  n=$(basename "$f"); check "${f#$root/}" "${n%.*}" "$root/tests/CMakeLists.txt"
done
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
