#!/usr/bin/env bash
# tests/cli/test_paper.sh -- a reduced `vesflow paper --quick` writes every
# table and figure with self-describing headers, the PNGs are real PNGs
# with their gnuplot scripts, the phase-diagram table has both kinds of
# line and no NaN, the Kantsler-Steinberg points are classified as
# observed; bad input to `paper` and `phase-diagram` exits 2 and writes
# nothing.
# Usage: bash test_paper.sh <path-to-vesflow>
set -u
bin=${1:?usage: test_paper.sh <path-to-vesflow>}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
pass=0 fail=0
check() {
  local what=$1 out rc; shift
  out=$("$@" 2>&1); rc=$?
  [ -n "$out" ] && what="$what  ($(echo $out | head -c 300))"
  if [ $rc -eq 0 ]; then echo "ok   $what"; pass=$((pass + 1));
  else echo "FAIL $what"; fail=$((fail + 1)); fi
}
columns() { awk -F'\t' '$1 == "# columns:" { for (i = 2; i <= NF; i++) printf "%s ", $i; exit }' "$1"; }
has_columns() { # file col...
  local f=$1; shift
  local have; have=" $(columns "$f")"
  for c in "$@"; do case "$have" in *" $c "*) ;; *) echo "missing column $c"; return 1;; esac; done
}
is_png() { head -c 8 "$1" | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a'; }
no_nan() { ! grep -v '^#' "$1" | grep -qiE 'nan|inf'; }

out="$work/res"
"$bin" paper -o "$out" --quick --threads 2 >"$work/stdout" 2>"$work/stderr"
check "paper --quick exits 0" test $? -eq 0
check "paper reports its wall time" grep -qE "paper: all [0-9]+ steps in" "$work/stderr"

for f in fig1b_shear1.8 fig1b_shear3 fig1b_shear10 fig2_etamb2.9 fig2_etamb4.1 \
         fig3 fig3_inset fig4a fig4b ks_points; do
  check "$f.tsv written" test -s "$out/$f.tsv"
  check "$f.tsv starts with the version line" bash -c "head -1 '$out/$f.tsv' | grep -q '^# vesflow '"
  check "$f.tsv has a columns line" grep -q $'^# columns:\t' "$out/$f.tsv"
  check "$f.tsv has no NaN/inf" no_nan "$out/$f.tsv"
done
for f in fig1b fig2 fig3 fig3_inset fig4a fig4b; do
  check "$f.png is a PNG" is_png "$out/$f.png"
  check "$f.gp kept" test -s "$out/$f.gp"
done
check "no temporary files left" bash -c "! ls -A '$out' | grep -q tmp"

check "fig2 columns" has_columns "$out/fig2_etamb2.9.tsv" shear f_KS ratio_exact ratio_rk4 \
  ratio_noise ratio_noise_se seed_first n_runs
check "fig2 header records eta_mb 2.9 and the seed" bash -c \
  "grep -q '^# eta_mb: 2.9$' '$out/fig2_etamb2.9.tsv' && grep -q '^# base_seed: ' '$out/fig2_etamb2.9.tsv'"
check "fig2 (4.1) header records eta_mb 4.1" grep -q '^# eta_mb: 4.1$' "$out/fig2_etamb4.1.tsv"
check "fig3 columns" has_columns "$out/fig3.tsv" shear state alpha_amp theta_amp frequency
check "fig3 header: V* 0.9, eta_in 6, eta_mb 0" bash -c \
  "grep -q '^# vstar: 0.9$' '$out/fig3.tsv' && grep -q '^# eta_in: 6$' '$out/fig3.tsv' && grep -q '^# eta_mb: 0$' '$out/fig3.tsv'"
check "inset has the three V*" bash -c \
  "[ \"\$(grep -v '^#' '$out/fig3_inset.tsv' | cut -f1 | sort -u | tr '\n' ' ')\" = '0.78 0.85 0.9 ' ]"
check "fig4a is the eta-mb plane" grep -q '^# plane: eta-mb:shear$' "$out/fig4a.tsv"
check "fig4b is the eta-in plane" grep -q '^# plane: eta-in:shear$' "$out/fig4b.tsv"
for f in fig4a fig4b; do
  check "$f columns" has_columns "$out/$f.tsv" vstar line series visc shear label flag
  check "$f has tank-treading boundary rows (line 1)" bash -c "grep -v '^#' '$out/$f.tsv' | awk -F'\t' '\$2 == 1' | grep -q ."
  check "$f plot draws dashed boundaries" grep -q 'dt 2' "$out/$f.gp"
  check "$f plot has a log shear axis" grep -q 'set logscale y' "$out/$f.gp"
done
check "fig4b has tumbling-to-swinging rows (line 2)" bash -c "grep -v '^#' '$out/fig4b.tsv' | awk -F'\t' '\$2 == 2' | grep -q ."
# Kantsler-Steinberg: (eta_in 6, shear 17) swings (state 3/4); (8.4, 4.5) tumbles (2)
check "K-S point eta_in 6, shear 17 swings" bash -c \
  "grep -v '^#' '$out/ks_points.tsv' | awk -F'\t' '\$2 == 6 && \$3 == 0 && \$4 == 17 && (\$5 == 3 || \$5 == 4)' | grep -q ."
check "K-S point eta_in 8.4, shear 4.5 tumbles" bash -c \
  "grep -v '^#' '$out/ks_points.tsv' | awk -F'\t' '\$2 == 8.4 && \$3 == 0 && \$4 == 4.5 && \$5 == 2' | grep -q ."

# bad input: exit 2, nothing written
bad() { # description, args...
  local what=$1; shift
  "$bin" "$@" >/dev/null 2>"$work/err"
  local rc=$?
  check "$what exits 2" test $rc -eq 2
  check "$what says why" test -s "$work/err"
}
bad "paper --threads -1" paper -o "$work/bad1" --threads -1
check "paper --threads -1 wrote nothing" test ! -e "$work/bad1"
bad "paper --outdir under a file" paper -o "$work/stdout/x" --quick
bad "paper --only with an unknown step" paper -o "$work/bad2" --only fig2,fig9
check "paper --only fig9 wrote nothing" test ! -e "$work/bad2"
bad "phase-diagram --vstar 0.3" phase-diagram --vstar 0.3 -o "$work/pd1"
bad "phase-diagram --vstar 0.9,abc" phase-diagram --vstar 0.9,abc -o "$work/pd2"
bad "phase-diagram --visc-range 5:2" phase-diagram --visc-range 5:2 -o "$work/pd3"
bad "phase-diagram --shear-range 0:10" phase-diagram --shear-range 0:10 -o "$work/pd4"
bad "phase-diagram --eta-in in the eta-in plane" phase-diagram --plane eta-in:shear --eta-in 2 -o "$work/pd5"
bad "phase-diagram --plane foo" phase-diagram --plane foo -o "$work/pd6"
bad "phase-diagram -o in a missing directory" phase-diagram --vstar 0.9 -o "$work/missing/dir/pd"
check "phase-diagram bad input wrote nothing" bash -c "! ls '$work' | grep -q '^pd'"
check "phase-diagram --help exits 0" "$bin" phase-diagram --help
check "paper --help exits 0" "$bin" paper --help

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
