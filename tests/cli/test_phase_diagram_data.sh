#!/usr/bin/env bash
# tests/cli/test_phase_diagram_data.sh -- the tables of data/ are what
# data/README.md says: the project's TSV convention, and transcriptions
# that satisfy the sources' own relations (volume of the Keller-Skalak
# ellipsoids, the Tran-Son-Tay angle relation, Eq. (10) of the paper, the
# rigid flipping period).  Checks the copies, not the sources.
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"
data="$(dirname "$0")/../../data"

for f in "$data"/*.tsv; do
  name=$(basename "$f")
  check "$name: first line names it" grep -q '^# vesflow-data 1 ' <(head -1 "$f")
  check "$name: has a source" grep -q '^# source: ' "$f"
  check "$name: rows complete" fields_ok "$f"
  check "$name: no NaN" no_nan "$f"
  check "$name: named in data/README.md" grep -qF "\`$name\`" "$data/README.md"
done

check "Keller-Skalak Table 1: (4/3) pi a1 a2 a3 = 95 um^3 to 0.1 %" \
  awk -F'\t' '!/^#/ {v = 4 / 3 * 3.141592653589793 * $1 * $2 * $3; d = v / 95 - 1
    if (d < 0) d = -d; if (d > w) w = d; n++}
    END {printf "%d rows, worst %.2g\n", n, w; exit !(n == 6 && w < 1e-3)}' \
  "$data/keller_skalak_1982_table1.tsv"
check "Keller-Skalak Table 1: a1 >= a3 >= a2" \
  awk -F'\t' '!/^#/ && !($1 >= $3 && $3 >= $2) {bad = 1} END {exit bad}' \
  "$data/keller_skalak_1982_table1.tsv"
check "Keller-Skalak: K T = pi (r2 + 1/r2) for the oblate r3 = 1 shape" \
  awk -F'\t' '!/^#/ && $2 == "oblate_r3_1" {kt = 3.141592653589793 * ($4 + 1 / $4)
    printf "%.4f vs %s\n", kt, $8; d = kt - $8; exit !(d < 0.005 && d > -0.005)}' \
  "$data/keller_skalak_1982_thresholds.tsv"
check "Tran-Son-Tay young cells: Eq. (10) gives theta to 0.3 degrees" \
  awk -F'\t' '!/^#/ {a = $4; b = $5; c = (a * a + b * b - 4 * a * b * $2 / $1) / (a * a - b * b)
    th = 0.5 * atan2(sqrt(1 - c * c), c) * 180 / 3.141592653589793; d = th - $7
    if (d < 0) d = -d; if (d > w) w = d; n++}
    END {printf "%d rows, worst %.2f deg\n", n, w; exit !(n == 5 && w < 0.3)}' \
  "$data/tran-son-tay_1984_young.tsv"
check "Tran-Son-Tay: old cells at the young cells' shear rates" \
  cmp -s <(awk -F'\t' '!/^#/ {print $1}' "$data/tran-son-tay_1984_young.tsv") \
         <(awk -F'\t' '!/^#/ {print $1}' "$data/tran-son-tay_1984_old.tsv")
check "Kantsler-Steinberg: one swinging and one tumbling observation" \
  test "$(awk -F'\t' '!/^#/ {printf "%s %s %s %s %s;", $1, $2, $3, $4, $5}' \
          "$data/kantsler_steinberg_2006.tsv")" = "0.9 6 0.1 17 swinging;0.9 8.4 0.1 4.5 tumbling;"

cli_test_done
