#!/usr/bin/env bash
# mpirun -n N vesflow sweep: the table is byte for byte the single-process one
# for 1, 2 and 3 ranks (cells split cyclically over the ranks, written by
# rank 0); a failing rank is named, its cells marked, the others' kept.
# Usage: sweep_ranks.sh <vesflow built with VESFLOW_MPI> <mpirun>
set -u
. "$(dirname "$0")/../cli/lib.sh"
cli_test_init "$1"
mpirun=${2:-mpirun}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
mpi() { local n=$1; shift; "$mpirun" --oversubscribe --allow-run-as-root -n "$n" "$@"; }
# a small grid across the tank-treading / tumbling / swinging boundaries,
# parameters not exactly representable
args=(sweep --vstar 0.785 --x eta-in --x-range 2.385:6.115:5 --y-range 0.37:23.3:4 --log-y
      --threads 1)
"$bin" "${args[@]}" -o "$work/one.tsv" 2>"$work/one.err"
check "single process (no mpirun): exit 0, 20 rows" \
  bash -c "[ \$(grep -vc '^#' '$work/one.tsv') -eq 20 ]"
check "the map has more than one state (a real test of the split)" \
  bash -c "[ \$(grep -v '^#' '$work/one.tsv' | cut -f3 | sort -u | wc -l) -ge 2 ]"
for n in 1 2 3; do
  mpi "$n" "$bin" "${args[@]}" -o "$work/n$n.tsv" 2>"$work/n$n.err"
  check "mpirun -n $n: exit 0" test $? -eq 0
  check "mpirun -n $n: table byte for byte the single-process one" cmp "$work/one.tsv" "$work/n$n.tsv"
done
check "only rank 0 wrote: no temporary left beside the table" \
  bash -c "[ -z \"\$(ls -A '$work' | grep '^\.')\" ]"

# rank 1 of 2 fails its part (test hook): exit 1, one line naming the rank,
# its cells marked (status != 0), every other cell as in the full table
mpi 2 -x VESFLOW_MPI_FAIL_RANK=1 "$bin" "${args[@]}" -o "$work/fail.tsv" 2>"$work/fail.err"
check "a failing rank: exit 1" test $? -eq 1
check "a failing rank is named with its cells" grep -q "rank 1 of 2 failed .* 10 of its 10 cells" "$work/fail.err"
check "its cells (odd grid cells) carry a failure status, rank 0's are kept as computed" \
  bash -c "paste <(grep -v '^#' '$work/one.tsv') <(grep -v '^#' '$work/fail.tsv') |
    awk -F'\t' -v nc=\$(grep '^# columns:' '$work/one.tsv' | awk -F'\t' '{print NF-1}') '
      { k = NR - 1; same = 1; for (i = 1; i <= nc; i++) if (\$i != \$(i + nc)) same = 0
        if (k % 2 == 0 && !same) bad++; if (k % 2 == 1 && \$(2 * nc) == 0) bad++ }
      END { exit bad > 0 || NR != 20 }'"
check "the failure is recorded in the table" grep -q '^# error: 10 cells failed' "$work/fail.tsv"
cli_test_done
