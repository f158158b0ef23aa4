#!/usr/bin/env bash
# mpirun -n N vesflow paper: the members of the Fig. 2 noise ensembles are
# split over the ranks (contiguous blocks, noise.h vf_noise_split; each rank
# computes only its block, the blocks are gathered before the reduction) and
# rank 0 writes the tables byte for byte as the single-process run, for 1, 2
# and 3 ranks; a rank whose members fail makes the run fail (exit 1) instead
# of hanging; rank 0 stopping before Fig. 2 releases the other ranks.
# Usage: paper_ranks.sh <vesflow built with VESFLOW_MPI> <mpirun>
set -u
. "$(dirname "$0")/../cli/lib.sh"
cli_test_init "$1"
mpirun=${2:-mpirun}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi() { local n=$1; shift; timeout 300 "$mpirun" --oversubscribe --allow-run-as-root -n "$n" "$@"; }
# --quick: 4 members per ensemble, 3 shears, two eta_mb: 3 ranks take blocks
# of 2, 1 and 1 members
args=(paper --quick --only fig2 --threads 1)
"$bin" "${args[@]}" -o "$work/one" 2>"$work/one.err"
check "single process: exit 0" test $? -eq 0
check "noise present: kT > 0 in every row, members differ (standard error > 0) in some" \
  bash -c "grep -v '^#' '$work/one/fig2_etamb2.9.tsv' |
    awk -F'\t' '\$10 <= 0 {bad = 1} \$14 > 0 {se++} END {exit bad || !se || NR != 3}'"
for n in 1 2 3; do
  mpi "$n" "$bin" "${args[@]}" -o "$work/n$n" 2>"$work/n$n.err"
  check "mpirun -n $n: exit 0" test $? -eq 0
  for f in fig2_etamb2.9.tsv fig2_etamb4.1.tsv fig2.gp; do
    check "mpirun -n $n: $f byte for byte the single-process one" cmp "$work/one/$f" "$work/n$n/$f"
  done
  check "mpirun -n $n: one report on stderr (rank 0 only)" \
    test "$(grep -c '^paper: fig2 ' "$work/n$n.err")" -eq 1
done
check "only rank 0 wrote: no temporary left" bash -c "[ -z \"\$(ls -A '$work/n3' | grep '^\.')\" ]"

# rank 1 of 3 marks its members failed (test hook): exit 1, no table
mpi 3 -x VESFLOW_MPI_FAIL_RANK=1 "$bin" "${args[@]}" -o "$work/fail" 2>"$work/fail.err"
check "a rank whose members fail: exit 1" test $? -eq 1
check "the failure is named once" test "$(grep -c 'noise ensemble at shear' "$work/fail.err")" -eq 1
check "no Fig. 2 table written" test ! -e "$work/fail/fig2_etamb2.9.tsv"

# steps before and after Fig. 2 run on rank 0 only; rank 0 failing before Fig. 2
# (an --outdir that is a file) releases the other ranks: exit 2, no hang
mpi 2 "$bin" paper --quick --only fig3-inset,fig2 --threads 1 -o "$work/two" 2>"$work/two.err"
check "mpirun -n 2 --only fig3-inset,fig2: exit 0" test $? -eq 0
check "... Fig. 2 tables as the single process's" cmp "$work/one/fig2_etamb4.1.tsv" "$work/two/fig2_etamb4.1.tsv"
: >"$work/afile"
mpi 3 "$bin" "${args[@]}" -o "$work/afile" 2>"$work/file.err"
check "mpirun -n 3 with --outdir a file: exit 2 (not a hang)" test $? -eq 2
cli_test_done
