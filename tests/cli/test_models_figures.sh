#!/bin/bash
# tests/cli/test_models_figures.sh -- --model on fig1b, phase-diagram and
# paper (docs/model_levels.md): the default outputs equal those of --model
# ellipsoid --friction ks byte for byte; phase-diagram on qs-cubic has the
# points of `boundary --model qs-cubic`, on fixed-shape the Keller-Skalak
# threshold, on qs-harmonic its closed-form limit, and says why it has no
# tumbling-to-swinging line; fig1b's tables are `vesflow run --model`'s;
# paper skips the figures a level does not define (one stderr line each)
# and refuses them by name; bad values exit 2 with one line, nothing made.
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

# ---------------------------------------------------------------- bad input
expect_usage "--model" phase-diagram --vstar 0.9 --model spherical
expect_usage "--friction" phase-diagram --vstar 0.9 --model qs-cubic --friction mb
expect_usage "--bisection" phase-diagram --vstar 0.9 --model qs-cubic --bisection
expect_usage "--alpha-reset" phase-diagram --vstar 0.9 --model fixed-shape --alpha-reset 1e-6
expect_usage "--plane" phase-diagram --vstar 0.9 --plane eta-mb:shear --model qs-harmonic
# 0.4 lies below V* 0.78's alpha_max 0.5314 but above V* 0.9's 0.3560
expect_usage "--alpha-fixed" phase-diagram --vstar 0.78,0.9 --model fixed-shape --alpha-fixed 0.4
expect_usage "--model" paper --model qs
expect_usage "--only" paper --model qs-cubic --only fig1b,fig2
expect_usage "--only" paper --model fixed-shape --only fig3-inset
expect_usage "--alpha-fixed" paper --model fixed-shape --alpha-fixed 0.4
# fig1b takes --outdir: refused before the folder is made
for bad_args in "--model sphere" "--model fixed-shape --alpha-fixed 0.6" "--friction none"; do
  # shellcheck disable=SC2086
  "$bin" fig1b --outdir "$work/f1bad" $bad_args >"$work/f1bad.out" 2>"$work/f1bad.err"
  rc=$?
  if [ "$rc" -eq 2 ] && [ "$(wc -l <"$work/f1bad.err")" -eq 1 ] && [ ! -e "$work/f1bad" ]; then
    ok "fig1b $bad_args -> exit 2, one line, no folder: $(cat "$work/f1bad.err")"
  else
    bad "fig1b $bad_args -> exit $rc: $(cat "$work/f1bad.err")"
  fi
done

# same_files <dirA> <dirB>: the same names, every file equal byte for byte
same_files() {
  [ "$(ls "$1")" = "$(ls "$2")" ] || return 1
  for f in "$1"/*; do cmp -s "$f" "$2/$(basename "$f")" || return 1; done
}

# ------------------------------------------------------- default = ellipsoid
mkdir -p "$work/pd_def" "$work/pd_ell"
"$bin" phase-diagram --vstar 0.9 -o "$work/pd_def/pd" >/dev/null 2>&1
"$bin" phase-diagram --vstar 0.9 --model ellipsoid --friction ks -o "$work/pd_ell/pd" >/dev/null 2>&1
check "phase-diagram: default = --model ellipsoid --friction ks, byte for byte" \
  same_files "$work/pd_def" "$work/pd_ell"
check "phase-diagram: the default header has no model line" \
  bash -c "! grep -q '^# model:' '$work/pd_def/pd.tsv'"
"$bin" fig1b --outdir "$work/f1_def" --strain-end 4 >/dev/null 2>&1
"$bin" fig1b --outdir "$work/f1_ell" --strain-end 4 --model ellipsoid --friction ks >/dev/null 2>&1
check "fig1b: default = --model ellipsoid --friction ks, byte for byte" \
  same_files "$work/f1_def" "$work/f1_ell"
"$bin" paper --quick --only fig1b,fig3-inset,ks-points -o "$work/pa_def" >/dev/null 2>&1
"$bin" paper --quick --only fig1b,fig3-inset,ks-points --model ellipsoid -o "$work/pa_ell" \
  >/dev/null 2>&1
check "paper: default = --model ellipsoid, byte for byte (fig1b, inset, ks-points)" \
  same_files "$work/pa_def" "$work/pa_ell"

# ------------------------------------------------------ qs-cubic = boundary
"$bin" phase-diagram --vstar 0.9 --model qs-cubic -o "$work/qc" >/dev/null 2>"$work/qc.err"
check "phase-diagram --model qs-cubic: exit 0, no NaN" no_nan "$work/qc.tsv"
check "qs-cubic: header names the level" test "$(param "$work/qc.tsv" model)" = qs-cubic
check "qs-cubic: header says why there is no tumbling-to-swinging line" \
  grep -q '^# tumbling-to-swinging line: not computed for this level (' "$work/qc.tsv"
check "qs-cubic: no rows of lines 2, 3, 5" \
  bash -c "! grep -v '^#' '$work/qc.tsv' | awk -F'\t' '\$2 == 2 || \$2 == 3 || \$2 == 5' | grep -q ."
"$bin" boundary --vstar 0.9 --model qs-cubic --shear-range 0.1:100 --visc-range 1:10 \
  -o "$work/qcb" >/dev/null 2>&1
# every boundary = 1 point of boundary's curves is a line-1 row (same doubles) and back
match=$(awk -F'\t' '
  FNR == NR { if ($0 !~ /^#/ && $2 == 1) { a[$4 " " $5] = 1; n1++ }; next }
  /^# columns:/ { for (i = 2; i <= NF; i++) c[$i] = i - 1; next }
  !/^#/ && $(c["boundary"]) == 1 { m++; if (($(c["visc"]) " " $(c["shear"])) in a) hit++ }
  END { print n1 + 0, m + 0, hit + 0 }' "$work/qc.tsv" "$work/qcb_curves.tsv")
read -r n1 nb hit <<<"$match"
check "qs-cubic: line 1 = boundary --model qs-cubic's boundary points ($n1 rows, $nb points, $hit equal)" \
  test "$n1" -ge 20 -a "$n1" -eq "$nb" -a "$hit" -eq "$nb"

# --------------------------------------------------- fixed shape, harmonic
"$bin" phase-diagram --vstar 0.78 --model fixed-shape -o "$work/fs" >/dev/null 2>&1
worst=$(awk -F'\t' '!/^#/ && $2 == 1 { n++; d = $4 - 3.97805; if (d < 0) d = -d; if (d > w) w = d }
                    END { printf "%d %.3g\n", n, w }' "$work/fs.tsv")
read -r nfs wfs <<<"$worst"
check "fixed-shape V* 0.78: $nfs line-1 rows at eta_in^c = 3.97805 (max |diff| $wfs)" \
  awk -v n="$nfs" -v w="$wfs" 'BEGIN { exit !(n >= 2 && w <= 5e-6) }'
"$bin" phase-diagram --vstar 0.9 --model qs-harmonic -o "$work/qh" >/dev/null 2>&1
# eta_c = (30/alpha_max - 32)/23, alpha_max = sqrt(15/2pi)/2 sqrt(Delta_S)/2
want=$(awk 'BEGIN { pi = atan2(0, -1); ds = 4 * pi * (0.9 ^ (-2 / 3) - 1)
                    am = sqrt(15 / (2 * pi)) / 2 * sqrt(ds) / 2; printf "%.17g", (30 / am - 32) / 23 }')
got=$(awk -F'\t' '!/^#/ && $2 == 1 && $7 == -1 { n++; v = $4 } END { print n + 0, v }' "$work/qh.tsv")
read -r nqh vqh <<<"$got"
check "qs-harmonic V* 0.9: two limit rows ($nqh)" test "$nqh" -eq 2
check "qs-harmonic V* 0.9: at the closed form (30/alpha_max - 32)/23 = $want ($vqh)" \
  near "$vqh" "$want" 1e-12

# ------------------------------------------------------- fig1b = run --model
"$bin" fig1b --outdir "$work/f1q" --model qs-cubic --strain-end 4 >/dev/null 2>&1
check "fig1b --model qs-cubic: exit 0, three tables and the plot" \
  test -s "$work/f1q/fig1b_shear3.tsv" -a -s "$work/f1q/fig1b.png"
for g in 1.8 3 10; do
  f=$work/f1q/fig1b_shear$g.tsv
  "$bin" run --vstar 0.78 --eta-in 1 --eta-mb 2.9 --shear "$g" --model qs-cubic \
    --t-end "$(param "$f" t_end)" --output-every "$(param "$f" output_every)" \
    -o "$work/run$g.tsv" >/dev/null 2>&1
  check "fig1b --model qs-cubic, shear $g: = vesflow run --model qs-cubic, byte for byte" \
    cmp -s "$f" "$work/run$g.tsv"
done
check "fig1b --model qs-cubic: tables record the level, no NaN" \
  bash -c "[ \"\$(awk '\$2 == \"model:\" {print \$3}' '$work/f1q/fig1b_shear3.tsv')\" = qs-cubic ] && \
           ! grep -v '^#' '$work/f1q/fig1b_shear10.tsv' | grep -qi nan"

# ------------------------------------------------------ paper on qs-cubic
"$bin" paper --quick --model qs-cubic -o "$work/pq" >/dev/null 2>"$work/pq.err"
rc=$?
check "paper --quick --model qs-cubic: exit 0 ($rc)" test "$rc" -eq 0
nskip=$(grep -c '^paper: [a-z0-9-]* *skipped: not defined for --model qs-cubic (' "$work/pq.err")
check "paper --model qs-cubic: fig2, fig3, fig4a skipped, one line each ($nskip)" \
  bash -c "[ $nskip -eq 3 ] && grep -q 'fig2 .*skipped' '$work/pq.err' && \
           grep -q 'fig3 .*skipped' '$work/pq.err' && grep -q 'fig4a .*skipped' '$work/pq.err'"
check "paper --model qs-cubic: no fig2, fig3, fig4a files" \
  bash -c "! ls '$work/pq' | grep -qE '^(fig2|fig3\.|fig4a)'"
for f in fig1b_shear3 fig3_inset fig4b ks_points; do
  check "paper --model qs-cubic: $f.tsv names the level, no NaN" \
    bash -c "[ \"\$(awk '\$2 == \"model:\" {print \$3; exit}' '$work/pq/$f.tsv')\" = qs-cubic ] && \
             ! grep -v '^#' '$work/pq/$f.tsv' | grep -qiE 'nan|inf'"
done
# the inset's end rows: F/8pi at the circle's end = (8 pi + 6 Delta_S)/(8 pi), V* 0.9
fend=$(awk -F'\t' '!/^#/ && $1 == 0.9 && $4 == 1 { print $3 }' "$work/pq/fig3_inset.tsv")
want=$(awk 'BEGIN { pi = atan2(0, -1); ds = 4 * pi * (0.9 ^ (-2 / 3) - 1); printf "%.17g", 1 + 6 * ds / (8 * pi) }')
check "paper --model qs-cubic inset: F at the circle's end = 1 + 6 Delta_S/8pi ($fend)" \
  near "$fend" "$want" 1e-14

cli_test_done
