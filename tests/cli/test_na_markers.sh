#!/usr/bin/env bash
# tests/cli/test_na_markers.sh -- a number that does not apply to a row is the
# marker "-" (cli_tsv.h CLI_TSV_NA), never 0: l1 on fold points and a on Hopf
# points of `boundary`, omega at LP and coef at BP of `continue --special`;
# and where it applies it is a number (l1 = 0 would be a value: GH).
# Usage: bash test_na_markers.sh <path-to-vesflow>
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

# by_name <file> <awk program>: the program sees col["name"] from "# columns:"
by_name() {
  awk -F'\t' '/^# columns:\t/ { for (i = 2; i <= NF; i++) col[$i] = i - 1; next }
              /^#/ { next } '"$2" "$1"
}

"$bin" boundary --vstar 0.78 -o "$work/d" 2>"$work/d.err"
check "boundary exits 0" test $? -eq 0
c="$work/d_curves.tsv"
check "boundary: the header names the marker" grep -q '^# .*- = not defined at the point' "$c"
check "boundary: fold rows: l1 is -, a a number (count)" by_name "$c" \
  '$col["kind"] == 1 { n++; if ($col["l1"] != "-" || $col["a"] !~ /^-?[0-9]/) bad++ }
   END { printf "%d rows, %d bad", n, bad; exit !(n > 0 && bad == 0) }'
check "boundary: Hopf rows: a is -, l1 a number where det J > 1e-6" by_name "$c" \
  '$col["kind"] == 2 { n++; if ($col["a"] != "-") bad++
     if ($col["det"] > 1e-6 && $col["l1"] !~ /^-?[0-9]/) bad++
     if ($col["det"] <= 0 && $col["l1"] != "-") bad++ }
   END { printf "%d rows, %d bad", n, bad; exit !(n > 0 && bad == 0) }'

"$bin" continue --vstar 0.78 --vary eta-in --from 1 --to 8 --shear 4.3 -o "$work/br.tsv" \
  --special "$work/sp.tsv" 2>"$work/c.err"
check "continue exits 0" test $? -eq 0
check "continue: LP rows: omega is -, coef a number; HB rows: both numbers" by_name "$work/sp.tsv" \
  '$col["label"] == "LP" { lp++; if ($col["omega"] != "-" || $col["coef"] !~ /^-?[0-9]/) bad++ }
   $col["label"] == "HB" { hb++; if ($col["omega"] !~ /^[0-9]/ || $col["coef"] !~ /^-?[0-9]/) bad++ }
   $col["label"] == "BP" { if ($col["omega"] != "-" || $col["coef"] != "-") bad++ }
   END { printf "%d LP, %d HB, %d bad", lp, hb, bad; exit !(lp > 0 && hb > 0 && bad == 0) }'
check "continue: no 0 in omega or coef" by_name "$work/sp.tsv" \
  '$col["omega"] == "0" || $col["coef"] == "0" { bad++ } END { exit bad > 0 }'
cli_test_done
