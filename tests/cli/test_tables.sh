#!/usr/bin/env bash
# tests/cli/test_tables.sh -- good `shape` and `run` invocations produce
# self-describing TSV: the version/command line, every parameter, one
# "# columns:" line, rows with that many finite numeric fields, no nan/inf;
# -o FILE gives the same bytes as stdout; the run table starts at the
# requested initial state.
# Usage: bash test_tables.sh <path-to-vesflow>
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"

# columns_ok <file> <ncol>: header line count and every row's field count,
# every field a finite number.
columns_ok() {
  awk -F'\t' -v n="$2" '
    /^# columns:/ { ncl++; if (NF - 1 != n) bad = 1; next }
    /^#/ { next }
    { rows++; if (NF != n) bad = 1
      for (i = 1; i <= NF; i++)
        if ($i !~ /^-?[0-9]+(\.[0-9]+)?([eE][-+]?[0-9]+)?$/) bad = 1 }
    END { exit !(ncl == 1 && rows > 0 && !bad) }' "$1"
}
no_nonfinite() { ! grep -v '^#' "$1" | grep -Eiq 'nan|inf'; }
has_line() { grep -qxF -- "$2" "$1"; }
nrows() { grep -vc '^#' "$1"; }

# --- shape -----------------------------------------------------------------
"$bin" shape --vstar 0.85 --points 37 --eta-in 2.385 --eta-mb 1.7 --f3 full \
  >"$work/shape.tsv" 2>"$work/err"
check "shape exits 0" test $? -eq 0
check "shape: version line first" \
  test "$(head -1 "$work/shape.tsv")" = "# vesflow $("$bin" --version | cut -d' ' -f2) shape"
check "shape: parameter vstar recorded" has_line "$work/shape.tsv" "# vstar: 0.85"
check "shape: parameter eta_in recorded" has_line "$work/shape.tsv" "# eta_in: 2.385"
check "shape: parameter eta_mb recorded" has_line "$work/shape.tsv" "# eta_mb: 1.7"
check "shape: parameter f3 recorded" has_line "$work/shape.tsv" "# f3: full"
check "shape: columns line names the 13 columns" has_line "$work/shape.tsv" \
  "$(printf '# columns:\talpha_D\ta1\ta2\ta3\tF_8pi\tdF_dalpha\tP_dF_dalpha\tf0\tf1\tf2\tf3\tB\ts')"
check "shape: 13 finite numeric fields in every row" columns_ok "$work/shape.tsv" 13
check "shape: no nan/inf" no_nonfinite "$work/shape.tsv"
check "shape: --points 37 gives 37 rows" test "$(nrows "$work/shape.tsv")" -eq 37
check "shape: alpha_D increasing, inside (0, alpha_max)" awk -F'\t' '
  /^# alpha_max: / { amax = $0; sub(/.*: /, "", amax) }
  /^#/ { next }
  { if ($1 <= prev || $1 <= 0 || $1 >= amax + 0) bad = 1; prev = $1 }
  END { exit bad }' "$work/shape.tsv"
check "shape: stderr empty" test ! -s "$work/err"
"$bin" shape --vstar 0.85 --points 37 --eta-in 2.385 --eta-mb 1.7 --f3 full \
  -o "$work/shape_o.tsv"
check "shape: -o FILE identical to stdout" cmp -s "$work/shape.tsv" "$work/shape_o.tsv"
check "shape: -o leaves no temporary file" test "$(ls -A "$work" | grep -c tmp)" -eq 0
"$bin" shape --vstar 0.9 --points 2 >"$work/shape2.tsv"
check "shape: --points 2 (smallest) gives 2 rows" test "$(nrows "$work/shape2.tsv")" -eq 2

# --- run ---------------------------------------------------------------------
"$bin" run --vstar 0.78 --eta-in 1.37 --eta-mb 2.9 --shear 3.1 --t-end 2.5 \
  --method rk4 --dt 1e-3 --output-every 0.125 --alpha0 0.3851 --theta0 0.4137 \
  >"$work/run.tsv" 2>"$work/err"
check "run exits 0" test $? -eq 0
check "run: version line first" \
  test "$(head -1 "$work/run.tsv")" = "# vesflow $("$bin" --version | cut -d' ' -f2) run"
for kv in "vstar: 0.78" "eta_in: 1.37" "eta_mb: 2.9" "shear: 3.1" "kT: 0" \
          "method: rk4" "dt: 0.001" "t_end: 2.5" "alpha0: 0.3851" "theta0: 0.4137"; do
  check "run: parameter '$kv' recorded" has_line "$work/run.tsv" "# $kv"
done
check "run: columns line" has_line "$work/run.tsv" "$(printf '# columns:\tt\talpha_D\ttheta\tresets')"
check "run: 4 finite numeric fields in every row" columns_ok "$work/run.tsv" 4
check "run: no nan/inf" no_nonfinite "$work/run.tsv"
check "run: 21 rows (t = 0, 0.125, ..., 2.5)" test "$(nrows "$work/run.tsv")" -eq 21
# alpha_D goes through s = sqrt(alpha_max - alpha_D) and back: 1e-14
check "run: first row is the initial state" awk -F'\t' '!/^#/ { d = $2 - 0.3851; if (d < 0) d = -d
  exit !($1 == 0 && d < 1e-14 && $3 == 0.4137 && $4 == 0) }' "$work/run.tsv"
check "run: last row at t_end" awk -F'\t' '!/^#/ { t = $1 } END { exit !(t == 2.5) }' "$work/run.tsv"
check "run: stderr empty" test ! -s "$work/err"
"$bin" run --vstar 0.78 --eta-in 1.37 --eta-mb 2.9 --shear 3.1 --t-end 2.5 \
  --method rk4 --dt 1e-3 --output-every 0.125 --alpha0 0.3851 --theta0 0.4137 \
  -o "$work/run_o.tsv"
check "run: -o FILE identical to stdout" cmp -s "$work/run.tsv" "$work/run_o.tsv"
for m in adaptive heun; do
  "$bin" run --vstar 0.9 --eta-in 6 --eta-mb 0 --shear 17 --t-end 1 --method $m \
    --kT 0.4 --seed 7 >"$work/run_$m.tsv" 2>"$work/err_$m" || true
done
check "run --method adaptive --kT 0.4 refused (noise needs heun)" test ! -s "$work/run_adaptive.tsv"
check "run --method heun: 4 finite fields per row" columns_ok "$work/run_heun.tsv" 4
"$bin" run --vstar 0.9 --eta-in 6 --eta-mb 0 --shear 17 --t-end 1 --method heun \
  --kT 0.4 --seed 7 >"$work/run_heun2.tsv"
check "run --method heun: same seed, same bytes" cmp -s "$work/run_heun.tsv" "$work/run_heun2.tsv"
"$bin" run --vstar 0.9 --eta-in 6 --eta-mb 0 --shear 17 --t-end 1 --method heun \
  --kT 0.4 --seed 8 >"$work/run_heun3.tsv"
check "run --method heun: other seed, other trajectory" bash -c "! cmp -s '$work/run_heun.tsv' '$work/run_heun3.tsv'"
"$bin" run --vstar 0.9 --eta-in 6 --eta-mb 0 --shear 17 --t-end 1 --method adaptive \
  >"$work/run_ad.tsv"
check "run --method adaptive: 4 finite fields per row" columns_ok "$work/run_ad.tsv" 4
check "run --method adaptive: tolerances recorded" bash -c \
  "grep -qx '# rtol: 1e-10' '$work/run_ad.tsv' && grep -qx '# atol: 1e-12' '$work/run_ad.tsv'"
"$bin" run --vstar 0.9 --eta-in 6 --eta-mb 0 --shear 17 --t-end 1 >"$work/run_def.tsv"
check "run: the default method is adaptive (same table as --method adaptive)" \
  cmp "$work/run_def.tsv" "$work/run_ad.tsv"

# --- units: every table of these commands states them in a "# units:" line
# (tau for times, radians for angles, the dimensionless columns named) -------
units_has() { # units_has <file> <word>...: the units line names each word
  local f=$1 u; shift
  u=$(grep '^# units: ' "$f") || return 1
  for w in "$@"; do [[ "$u" == *"$w"* ]] || { echo "no '$w' in: $u"; return 1; }; done
}
"$bin" shape --vstar 0.785 --points 5 -o "$work/u_shape.tsv" 2>/dev/null
check "units: shape (kappa, dimensionless)" units_has "$work/u_shape.tsv" "kappa" "dimensionless"
"$bin" run --vstar 0.785 --shear 2.385 --t-end 0.5 -o "$work/u_run.tsv" 2>/dev/null
check "units: run (tau, radians)" units_has "$work/u_run.tsv" "tau = eta0 R_S^3/kappa" "radians" "dimensionless"
"$bin" fixed-points --vstar 0.785 --shear 2.385 -o "$work/u_fp.tsv" 2>/dev/null
check "units: fixed-points (radians, 1/tau)" units_has "$work/u_fp.tsv" "radians" "1/tau" "1/tau^2" "dimensionless"
"$bin" sweep --vstar 0.785 --x eta-in --x-range 2.385:2.385:1 --y-range 1.7:1.7:1 --ics 1 \
  -o "$work/u_sw.tsv" 2>/dev/null
check "units: sweep (radians, tau, 1/tau)" units_has "$work/u_sw.tsv" "radians" "tau = eta0 R_S^3/kappa" "1/tau" "dimensionless"
"$bin" tsline --vstar 0.78 --plane eta-mb:shear --visc-range 2:4 --shear-range 1:10 \
  -o "$work/u_ts.tsv" 2>/dev/null
check "units: tsline (dimensionless)" units_has "$work/u_ts.tsv" "dimensionless"
"$bin" fig1b --outdir "$work/u_fig1b" --strain-end 2 >/dev/null 2>&1
check "units: fig1b (tau, radians)" units_has "$work/u_fig1b/fig1b_shear3.tsv" "tau = eta0 R_S^3/kappa" "radians"
"$bin" paper --quick --only fig2,fig3,fig3-inset,ks-points -o "$work/u_paper" >/dev/null 2>&1
check "units: paper Fig. 2 (1/tau, tau)" units_has "$work/u_paper/fig2_etamb2.9.tsv" "1/tau" "in tau" "dimensionless"
check "units: paper Fig. 3 (radians, 1/tau)" units_has "$work/u_paper/fig3.tsv" "radians" "1/tau" "dimensionless"
check "units: paper Fig. 3 inset (dimensionless)" units_has "$work/u_paper/fig3_inset.tsv" "dimensionless" "8 pi kappa"
check "units: paper ks_points (radians, 1/tau)" units_has "$work/u_paper/ks_points.tsv" "radians" "1/tau" "dimensionless"
cli_test_done
