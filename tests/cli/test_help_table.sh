#!/usr/bin/env bash
# tests/cli/test_help_table.sh -- every command's --help against the library:
# each prints the library's V* range; each option's default and range, as
# --help prints them from the option table, are the library's values
# (read here from the headers, the one source) and the same in every command
# that has the option, except the differences listed below with their reason.
# Usage: bash test_help_table.sh <path-to-vesflow>
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"
inc="$(dirname "$0")/../../include/vesflow"
src="$(dirname "$0")/../../src"

# A library constant: the value of "#define NAME value" (a UL suffix dropped).
define() { awk -v k="$2" '$1 == "#define" && $2 == k { sub(/UL$/, "", $3); print $3 }' "$inc/$1"; }
vmin=$(define shape_table.h VF_VSTAR_MIN) vmax=$(define shape_table.h VF_VSTAR_MAX)
eta=$(define model.h VF_ETA_MAX) shear=$(define model.h VF_SHEAR_MAX) kt=$(define model.h VF_KT_MAX)
dyn_steps=$(define dynamics.h VF_DYN_MAX_STEPS_DEFAULT)
cls_steps=$(define classify.h VF_CLASSIFY_MAX_STEPS_DEFAULT)
nic=$(define classify.h VF_COEXIST_NIC)
# vf_params_default (model.c): "p->eta_in = 1.0;" -> 1
pdef() { awk -v k="p->$1" '$1 == k && $2 == "=" { v = $3; sub(/;$/, "", v); print v + 0 }' "$src/model.c"; }
eta_in_def=$(pdef eta_in) eta_mb_def=$(pdef eta_mb)
check "library constants read from the headers" \
  test -n "$vmin" -a -n "$vmax" -a -n "$eta" -a -n "$shear" -a -n "$kt" -a -n "$dyn_steps" \
       -a -n "$cls_steps" -a -n "$nic" -a -n "$eta_in_def" -a -n "$eta_mb_def"

commands=$("$bin" --help | awk '/^commands:/ {on = 1; next} on && /^  [a-z]/ {print $1} on && /^$/ {on = 0}')
check "vesflow --help lists the commands" test "$(echo $commands | wc -w)" -ge 11

# One line per (command, option): command, option, default ("-" none),
# range ("-" none), as --help prints them.
table="$work/table"
for c in $commands; do
  "$bin" "$c" --help >"$work/$c.help" 2>&1
  check "$c --help: exit 0" test $? -eq 0
  check "$c --help prints the library's V* range [$vmin, $vmax]" \
    grep -qF "V* in [$vmin, $vmax] (shape_table.h)" "$work/$c.help"
  sed -n 's/^  \(-., \|    \)--\([A-Za-z0-9-]*\).*/\2/p' "$work/$c.help" | grep -v '^help$' |
    while read -r opt; do
      line=$(grep -E -- "^  (-., |    )--$opt( |$)" "$work/$c.help")
      def=$(echo "$line" | sed -n 's/.*; default \([^;]*\).*/\1/p' | sed 's/ (required)$//')
      rng=$(echo "$line" | sed -n 's/.*; \(range\|each value in\) \([[(][^])]*[])]\).*/\2/p')
      printf '%s\t%s\t%s\t%s\n' "$c" "$opt" "${def:--}" "${rng:--}"
    done
done >"$table"
check "options parsed from every --help" test "$(wc -l <"$table")" -ge 60

# Entries of another form, checked on their own: phase-diagram's --vstar is a
# list (below); its --shear-range is limited by vf_pd_params_check (figures.h).
skip=" phase-diagram:vstar phase-diagram:shear-range "
# want <option> <default> <range> [command]: the library's values
want() {
  local opt=$1 def=$2 rng=$3 only=${4:-} n=0 badl=""
  while IFS=$'\t' read -r c o d r; do
    [ "$o" = "$opt" ] || continue
    case "$skip" in *" $c:$o "*) continue ;; esac
    [ -n "$only" ] && [ "$c" != "$only" ] && continue
    n=$((n + 1))
    { [ "$def" = "*" ] || [ "$d" = "$def" ]; } && [ "$r" = "$rng" ] || badl="$badl $c:($d|$r)"
  done <"$table"
  if [ "$n" -gt 0 ] && [ -z "$badl" ]; then
    ok "--$opt${only:+ ($only)}: default $def, range $rng in $n command(s)"
  else
    bad "--$opt${only:+ ($only)}: want default $def, range $rng; got$badl (n = $n)"
  fi
}
want vstar - "[$vmin, $vmax]"
want eta-in "$eta_in_def" "[0, $eta]"
want eta-mb "$eta_mb_def" "[0, $eta]"
want kT 0 "[0, $kt]"
want threads 0 "[0, 1024]"
want f3 deviatoric -
want reset-rule nearest -
want ics "$nic" "[1, $nic]"
want max-steps "$dyn_steps" "[1000, 10000000000]" run
want max-steps "$cls_steps" "[1000, 10000000000]" sweep
# --shear: (0, max] where a flow is needed; run also integrates the
# relaxation without flow, so its range includes 0
want shear "*" "(0, $shear]" fixed-points
want shear "*" "(0, $shear]" continue
want shear "*" "[0, $shear]" run
want shear-range 0.1:100 "(0, $shear]" boundary
want shear-range 0.1:100 "(0, $shear]" tsline
want visc-range "*" "[0, $eta]"
check "phase-diagram --vstar: each value in the library's range" \
  grep -qF "each in [$vmin, $vmax]" "$work/phase-diagram.help"

# Every option the commands share: one default and one range, except the
# entries of $skip and
#   output, outdir: a file, a prefix or a directory by command (no range);
#   shear, max-steps: per command above (library values for each);
#   alpha-reset: phase-diagram draws the reset-level reading beside the exact
#     line by default, tsline traces the exact line (0) unless asked;
#   max-points: a point of a cycle branch is a collocation solve, one of an
#     equilibrium branch a 3 x 3 Newton step (cycles vs continue).
exceptions=" output outdir shear max-steps alpha-reset max-points "
for opt in $(cut -f2 "$table" | sort | uniq -d); do
  case "$exceptions" in *" $opt "*) continue ;; esac
  rows=$(awk -F'\t' -v o="$opt" -v skip="$skip" 'BEGIN { split(skip, s, " "); for (k in s) no[s[k]] = 1 }
                                                  $2 == o && !(($1 ":" $2) in no)' "$table")
  n=$(echo "$rows" | cut -f3,4 | sort -u | wc -l)
  check "--$opt: the same default and range in $(echo "$rows" | cut -f1 | tr '\n' ' ')" \
    bash -c "[ $n -eq 1 ] || { echo '$rows' | tr '\t' ' '; exit 1; }"
done
cli_test_done
