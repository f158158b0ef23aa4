#!/usr/bin/env bash
# tests/cli/test_fuzz.sh -- random option combinations drawn from the real
# option tables (parsed from each command's --help, which cli_parse prints
# from the same table it enforces), with a fixed seed: valid values,
# the ends of each range, values outside it, malformed and missing values.
# Every case runs in its own empty folder under a time limit and must:
#   end (no hang: 124 from timeout) without a crash (no signal),
#   exit 0, 1 or 2 only,
#   write no nan/inf into any table it leaves,
#   on exit 2 print exactly one stderr line naming an option, nothing on
#   stdout, and leave its folder empty.
# Options that set the amount of work (end times, steps, grid sizes,
# tolerances) are drawn from cheap values only, so that the whole test
# stays well under a minute or two; their out-of-range and malformed
# values are drawn like any other's.
# Usage: bash test_fuzz.sh <path-to-vesflow> [cases] [seed]
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$1"
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin") # the cases run in their folders
ncases=${2:-200}
RANDOM=${3:-20261216}
# per-case limit; VESFLOW_TEST_SLOWDOWN scales it for instrumented builds
limit=$((20 * ${VESFLOW_TEST_SLOWDOWN:-1}))

# The base of each command: cheap, valid, every required option given.
declare -A base=(
  [shape]="--vstar 0.78 --points 5"
  [run]="--vstar 0.78 --eta-mb 2.9 --shear 3.1 --t-end 0.5 --max-steps 100000"
  [fixed-points]="--vstar 0.83 --shear 1.37"
  [continue]="--vstar 0.78 --vary shear --from 1 --to 2.5 --max-points 40"
  [sweep]="--vstar 0.78 --x eta-mb --x-range 0:2.9:2 --y-range 3:3:1 --ics 1 --threads 1 --max-steps 20000"
  [boundary]="--vstar 0.85 --shear-range 0.5:20"
  [fig1b]="--strain-end 2 --strain-every 0.5"
)
commands=(shape run fixed-points continue sweep boundary fig1b)
# cheap valid values of the options that set the work
declare -A cheap=(
  [t-end]="0.01 0.3 1.7" [points]="2 3 17" [max-points]="10 25"
  [strain-end]="0.5 2.3" [strain-every]="0.1 0.77" [output-every]="0.05 0.13"
  [dt]="1e-3 2.5e-3" [h-max]="0 0.01 0.3" [rtol]="1e-8 1e-10" [atol]="1e-12 1e-9"
  [step-max]="0.02 0.1 1.3" [x-range]="0:2.9:2 1:1:1 0.3:7:2" [y-range]="1:3:2 0.5:0.5:1 2:20:2"
  [ics]="1 2" [threads]="1" [max-steps]="1000 100000"
  [shear-range]="0.5:20 1:10" [visc-range]="0:10 1:3.7" [from]="1 0.7" [to]="2.5 3.1"
)
malformed=("abc" "1e" "" "nan" "inf" "-inf" "1e-310" "1e400" "0x" "1,2" "--" "1:" ":1" "1:2:" "2:1:3" "1:2:0" "1.5.2")

# option table of a command: "name kind lo hi" per line (kind: flag, choice,
# num, list; lo/hi from "range [a, b]" or "each value in [a, b]", else -)
option_table() {
  "$bin" "$1" --help | awk '
    /^ +(-[a-z], )?--[a-zA-Z0-9-]+/ {
      line = $0; sub(/^ +(-[a-z], )?/, "", line)
      split(line, w, " "); name = substr(w[1], 3)
      if (name == "help" || name == "output" || name == "outdir" || name == "special") next
      kind = "num"
      if (w[2] !~ /^[A-Z0-9:,.]+$/) kind = "flag"
      else if (w[2] ~ /:/) kind = "list"
      if (name ~ /^(method|f3|reset-rule|vary|x|y|plane)$/) kind = "choice"
      lo = "-"; hi = "-"
      if (match(line, /(range|each value in) [[(][-0-9.e]+, [-0-9.einf]+[])]/)) {
        r = substr(line, RSTART, RLENGTH); sub(/^[a-z ]+[[(]/, "", r); sub(/[])]$/, "", r)
        split(r, b, ", "); lo = b[1]; hi = b[2]
      }
      print name, kind, lo, hi
    }'
}

declare -A table
for c in "${commands[@]}"; do table[$c]=$(option_table "$c"); done

# bash reseeds RANDOM in every subshell, so a function run inside $(...)
# first reseeds from sub_seed, which the caller draws from the parent's
# (seeded) sequence: the cases are the same on every run.
pick() { RANDOM=$sub_seed; local a=("$@"); echo "${a[RANDOM % ${#a[@]}]}"; }

# a value for option $2 (kind $3, range $4..$5) of command $1 and its class
value_for() {
  RANDOM=$sub_seed
  local name=$2 kind=$3 lo=$4 hi=$5 r=$((RANDOM % 10))
  if [ "$kind" = choice ]; then
    case $name in
      method) sub_seed=$RANDOM; pick adaptive rk4 heun euler "" ;;
      f3) sub_seed=$RANDOM; pick deviatoric full partial ;;
      reset-rule) sub_seed=$RANDOM; pick nearest paper upward ;;
      vary) sub_seed=$RANDOM; pick shear eta-in eta-mb alpha ;;
      x) sub_seed=$RANDOM; pick eta-in eta-mb shear ;;
      y) sub_seed=$RANDOM; pick shear eta-in ;;
      plane) sub_seed=$RANDOM; pick eta-in:shear eta-mb:shear shear:shear ;;
      *) sub_seed=$RANDOM; pick a b ;;
    esac
    return
  fi
  if [ "$r" -lt 2 ]; then sub_seed=$RANDOM; pick "${malformed[@]}"; return; fi
  if [ -n "${cheap[$name]:-}" ] && [ "$r" -lt 6 ]; then sub_seed=$RANDOM; pick ${cheap[$name]}; return; fi
  if [ "$lo" = - ] || [ "$hi" = - ]; then
    if [ -n "${cheap[$name]:-}" ]; then sub_seed=$RANDOM; pick ${cheap[$name]}; else sub_seed=$RANDOM; pick 0 1 2.385 -1 1e-300; fi
    return
  fi
  # the ends of the range and just outside, or a value inside
  local v u=$((RANDOM % 1000))
  v=$(awk -v lo="$lo" -v hi="$hi" -v r="$r" -v u="$u" 'BEGIN {
        if (hi == "inf") hi = (lo > 0 ? lo * 10 : 10)
        d = (hi - lo) * 1e-3; if (d == 0) d = 1e-3
        if (r == 6) v = lo; else if (r == 7) v = hi
        else if (r == 8) v = lo - d - (lo < 0 ? -lo : lo) * 1e-9
        else if (r == 9) v = hi + d
        else v = lo + (hi - lo) * u / 1000
        printf "%.10g", v }')
  if [ "$kind" = list ]; then
    local n=$((1 + RANDOM % 2)) b
    b=$(awk -v lo="$lo" -v hi="$hi" -v v="$v" 'BEGIN {
          if (hi == "inf") hi = v * 2 + 1
          w = v + (hi - v) * 0.01; printf "%.10g", w }')
    if [ "$n" -eq 1 ]; then echo "$v:$v:1"; else echo "$v:$b:2"; fi
    return
  fi
  # long options take integers
  case $name in points|max-points|seed|threads|ics|max-steps|n-visc|scan-shear|refine)
    awk -v v="$v" 'BEGIN {printf "%d", (v < 0 ? v - 0.5 : v + 0.5)}' ;;
  *) echo "$v" ;;
  esac
}

declare -A count=([0]=0 [1]=0 [2]=0)
crashes=0 hangs=0 nanfiles=0 contract=0 other=0
for ((k = 0; k < ncases; k++)); do
  sub_seed=$RANDOM; cmd=$(pick "${commands[@]}")
  dir="$work/c$k"; mkdir -p "$dir"
  # the base options, then 1..3 drawn ones replacing or adding to them (one
  # case in 20 repeats an option instead: refused as given twice)
  declare -A val=() flag=()
  read -ra words <<<"${base[$cmd]}"
  order=()
  for ((i = 0; i < ${#words[@]}; i += 2)); do
    val[${words[i]}]=${words[i + 1]}; order+=("${words[i]}")
  done
  mapfile -t opts <<<"${table[$cmd]}"
  nmut=$((1 + RANDOM % 3))
  missing=0 repeat=()
  for ((m = 0; m < nmut; m++)); do
    read -r name kind lo hi <<<"${opts[RANDOM % ${#opts[@]}]}"
    if [ "$kind" = flag ]; then flag[--$name]=1; continue; fi
    if [ $((RANDOM % 20)) -eq 0 ]; then missing=$name; continue; fi
    sub_seed=$RANDOM; v=$(value_for "$cmd" "$name" "$kind" "$lo" "$hi")
    if [ $((RANDOM % 20)) -eq 0 ]; then repeat=("--$name" "$v"); continue; fi
    [ -n "${val[--$name]+x}" ] || order+=("--$name")
    val[--$name]=$v
  done
  args=()
  for o in "${order[@]}"; do args+=("$o" "${val[$o]}"); done
  for o in "${!flag[@]}"; do args+=("$o"); done
  args+=("${repeat[@]}")
  unset val flag
  if [ "$cmd" = fig1b ]; then args+=(--outdir "$dir/fig"); else args+=(-o "$dir/out"); fi
  [ "$missing" != 0 ] && args+=("--$missing")   # a value-taking option with no value
  (cd "$dir" && timeout "$limit" "$bin" "$cmd" "${args[@]}" >"$work/out.$k" 2>"$work/err.$k")
  rc=$?
  what="vesflow $cmd ${args[*]}"
  if [ "$rc" -eq 124 ]; then hangs=$((hangs + 1)); bad "hang (> ${limit}s): $what"; continue; fi
  # a signal, or a sanitizer report (their exit status may be 1) is a crash
  if [ "$rc" -gt 2 ] || grep -qE 'Sanitizer|runtime error:' "$work/err.$k"; then
    crashes=$((crashes + 1)); bad "exit $rc: $what: $(head -c 300 "$work/err.$k")"; continue
  fi
  count[$rc]=$((count[$rc] + 1))
  # a numerical failure is allowed; say which, so that the log shows why
  [ "$rc" -eq 1 ] && echo "exit 1: vesflow $cmd ${args[*]:0:12}...: $(head -c 200 "$work/err.$k")"
  # no nan/inf in any table left behind (data lines), nor on stdout
  for f in $(find "$dir" -type f -name '*.tsv') "$work/out.$k"; do
    if grep -v '^#' "$f" | grep -qiE '(^|[^a-z])(nan|inf)([^a-z]|$)'; then
      nanfiles=$((nanfiles + 1)); bad "nan/inf in $f: $what"
    fi
  done
  if [ "$rc" -eq 2 ]; then
    lines=$(wc -l <"$work/err.$k")
    left=$(find "$dir" -mindepth 1 | head -3)
    if [ "$lines" -ne 1 ] || ! grep -qE -- "--[a-zA-Z]|option|-o" "$work/err.$k" ||
       [ -n "$left" ] || [ -s "$work/out.$k" ]; then
      contract=$((contract + 1))
      bad "exit 2 contract ($lines stderr lines, left '$left'): $what: $(head -c 300 "$work/err.$k")"
    fi
  fi
  rm -rf "$dir"
done
echo "fuzz: $ncases cases (seed ${3:-20261216}): exit 0: ${count[0]}, exit 1: ${count[1]}, exit 2: ${count[2]}; crashes $crashes, hangs $hangs, tables with nan/inf $nanfiles, exit-2 contract breaks $contract"
[ $((crashes + hangs + nanfiles + contract)) -eq 0 ] && ok "fuzz: no crash, no hang, no nan/inf, every exit 2 one line naming an option with nothing written"
[ "${count[0]}" -gt 0 ] && [ "${count[2]}" -gt 0 ] && ok "fuzz reached both accepted (${count[0]}) and refused (${count[2]}) inputs"
[ "${count[0]}" -gt 0 ] && [ "${count[2]}" -gt 0 ] || bad "fuzz reached only one class of input"
cli_test_done
