#!/usr/bin/env bash
# tests/cli/test_boundary.sh -- `vesflow boundary`: the exact
# tumbling-to-swinging line as a curve of the boundary table (--ts-curve),
# the special column filled by the library, and the plane's default
# viscosity range.
#   - --ts-curve: one curve of kind 3 (label 8), whose (visc, shear) rows are
#     those of `vesflow tsline` for the same plane (the same line, seeded and
#     continued the same way), its two ends END rows of the special table;
#     without --ts-curve no kind-3 row;
#   - special column: every row naming special point k is the point of that
#     special point (its curve and point columns), and every BT, CP, GH point
#     is named by its row;
#   - visc_lo: 1 in the eta-in plane, 0 in the eta-mb plane (library default).
# Usage: bash test_boundary.sh <path-to-vesflow>
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

"$bin" boundary --vstar 0.78 --plane eta-mb:shear --eta-in 1 --ts-curve -o "$work/b" 2>"$work/b.err"
check "--ts-curve: exit 0 ($(cat "$work/b.err"))" test $? -eq 0
check "--ts-curve: curves table without nan/inf" no_nan "$work/b_curves.tsv"
ncurve=$(grep -v '^#' "$work/b_curves.tsv" | awk -F'\t' '$2 == 3 {print $1}' | sort -u | wc -l)
check "--ts-curve: one curve of kind 3 ($ncurve)" test "$ncurve" -eq 1
check "--ts-curve: its rows are labelled 8 (ts-line)" \
  bash -c "! grep -v '^#' '$work/b_curves.tsv' | awk -F'\t' '\$2 == 3 && \$3 != 8' | grep -q ."
"$bin" tsline --vstar 0.78 --plane eta-mb:shear --eta-in 1 -o "$work/t.tsv"
check "tsline: exit 0" test $? -eq 0
grep -v '^#' "$work/b_curves.tsv" | awk -F'\t' '$2 == 3 {print $8 "\t" $9}' | sort > "$work/b_line"
grep -v '^#' "$work/t.tsv" | awk -F'\t' '{print $3 "\t" $4}' | sort > "$work/t_line"
check "--ts-curve: the curve's $(wc -l < "$work/b_line") points are the $(wc -l < "$work/t_line") of vesflow tsline" \
  cmp -s "$work/b_line" "$work/t_line"
tsc=$(grep -v '^#' "$work/b_curves.tsv" | awk -F'\t' '$2 == 3 {print $1; exit}')
nend=$(grep -v '^#' "$work/b_special.tsv" | awk -F'\t' -v c="$tsc" '$2 == 5 && $3 == c' | wc -l)
check "--ts-curve: two END rows for curve $tsc ($nend)" test "$nend" -eq 2
check "--ts-curve: the curve comment names its ends" \
  grep -q "^# curve $tsc: TS line, .* points, first end: connection undefined beyond (tank-treading boundary), last end: box edge" "$work/b_curves.tsv"
check "--help lists --ts-curve" bash -c "'$bin' boundary --help | grep -q -- '--ts-curve'"

"$bin" boundary --vstar 0.78 -o "$work/d" 2>/dev/null
check "default: exit 0" test $? -eq 0
check "default: no kind-3 row" bash -c "! grep -v '^#' '$work/d_curves.tsv' | awk -F'\t' '\$2 == 3' | grep -q ."
check "eta-in plane: visc_lo = 1" test "$(param "$work/d_curves.tsv" visc_lo)" = 1
check "eta-mb plane: visc_lo = 0" test "$(param "$work/b_curves.tsv" visc_lo)" = 0
# special column <-> special table: row k of the special table is (curve, point)
for p in d b; do
  bad_rows=$(awk -F'\t' '
    FNR == 1 { file++ }
    /^#/ { next }
    file == 1 { type[$1] = $2; sc[$1] = $3; sp[$1] = $5; next }
    { n[$1]++; if ($7 >= 0 && (sc[$7] != $1 || sp[$7] != n[$1] - 1)) bad++;
      if ($7 >= 0) named[$7] = 1 }
    END { for (k in type) if ((type[k] == 1 || type[k] == 2 || type[k] == 3) && !named[k]) bad++;
          print bad + 0 }' "$work/${p}_special.tsv" "$work/${p}_curves.tsv")
  check "$p: special column names its special point's (curve, point); every BT/CP/GH named ($bad_rows wrong)" \
    test "$bad_rows" -eq 0
done
cli_test_done
