#!/usr/bin/env bash
# results/plot/regenerate.sh VESFLOW [ENGINE_ODE]: one drawing of every kind of
# table `vesflow plot` draws (results/README.md, "Drawings of every kind of
# table").  Run from anywhere; writes into results/plot/ only.  The tables
# of results/ itself are drawn as they are (the paper's commands write them);
# the small tables here are recomputed.  ENGINE_ODE: the example of
# examples/engine-ode, which writes the engine's own tables (optional).
set -eu
v=$(realpath "${1:?usage: regenerate.sh path/to/vesflow [path/to/engine_ode]}")
eng=${2:+$(realpath "$2")}
cd "$(dirname "$0")/.."  # results/

# tables of their own (a few seconds each)
$v continue --vstar 0.78 --vary eta-in --from 1 --to 6 --shear 2.5 -o plot/continue_V0.78_shear2.5.tsv
$v continue --vstar 0.78 --vary shear --from 0.3 --to 60 --eta-in 4.2 --log \
  -o plot/continue_V0.78_eta-in4.2.tsv --special plot/continue_V0.78_eta-in4.2_special.tsv
$v sweep --vstar 0.78 --x eta-in --x-range 1:8:15 --y-range 0.3:30:13 --log-y \
  -o plot/sweep_V0.78_eta-in.tsv 2>/dev/null
$v fixed-points --vstar 0.78 --eta-in 3.615 --eta-mb 0 --shear 2.5 -o plot/fixed_points_V0.78.tsv
$v shape --vstar 0.78 -o plot/shape_V0.78.tsv
$v cycles --vstar 0.78 --vary eta-in --from 4 --to 4.7 --shear 10 \
  -o plot/cycles_V0.78_shear10.tsv --special plot/cycles_V0.78_shear10_special.tsv
$v cycles --vstar 0.78 --vary shear --from 2 --to 12 --eta-in 4.6 --kind tumbling \
  -o plot/cycles_V0.78_eta-in4.6_tumbling.tsv --special plot/cycles_V0.78_eta-in4.6_tumbling_special.tsv
$v run --vstar 0.78 --eta-in 6.2173 --eta-mb 0 --shear 2.385 --t-end 30 -o plot/run_V0.78_tumbling.tsv
for t in plot/*.tsv; do $v plot "$t"; done

# the tables of results/ (drawn beside the others, under plot/)
for t in boundary_V0.78_eta-in_curves boundary_V0.90_eta-mb_curves compare_V0.78_eta-in \
         compare_V0.78_eta-mb_qs-mb phase_diagram fig4a fig4b fig1b_shear1.8 fig1b_shear10 \
         tsline_V0.78_eta-in tsline_V0.78_eta-mb tsline_V0.78_eta-mb_reset1e-7 \
         fig2_etamb2.9 fig2_etamb4.1 fig3 fig3_inset ks_points; do
  $v plot "$t.tsv" -o "plot/$t.png"
done
for t in redcell_ks_arc ks_table1_compare redcell_tran-son-tay_young redcell_tran-son-tay_old; do $v plot "$t.tsv" -o "plot/$t.png"; done

# the engine's own tables
if [ -n "$eng" ]; then
  mkdir -p plot/engine_ode
  "$eng" plot/engine_ode >/dev/null
  for t in plot/engine_ode/*.tsv; do $v plot "$t"; done
fi
