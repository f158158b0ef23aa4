#!/usr/bin/env bash
# tests/cli/test_output_safety.sh -- what -o (and --special, and names derived
# from a prefix) does to what it names (src/cli/cli_output.h): a regular file
# or new path is replaced atomically, a symbolic link keeps being a link and
# its target is replaced, a FIFO / character device / socket / "-" is written
# straight into, a directory is refused; names that collide or do not fit
# are refused; a temporary never outlives the process.  Everything happens
# in a temporary folder; the only real device used is /dev/full, and only as
# the target of a link or of a shell redirection (never replaceable).
set -u
. "$(dirname "$0")/lib.sh"
cli_test_init "$@"
case $bin in /*) ;; *) bin=$PWD/$bin ;; esac # the cases run in $work
cd "$work" || exit 1

shape() { "$bin" shape --vstar 0.78 --points 5 "$@"; }
# no_temps <dir>: no ".*.tmp.*" left in dir
no_temps() { [ -z "$(find "$1" -name '.*.tmp.*' -print -quit)" ]; }
# one_line_naming <file> <word>: exactly one line, containing word
one_line_naming() { [ "$(wc -l <"$1")" -eq 1 ] && grep -qF -- "$2" "$1"; }
# exit_line <want> <rc> <file> <word>...: rc = want, file one line naming each word
exit_line() {
  local want=$1 rc=$2 file=$3 w; shift 3
  [ "$rc" -eq "$want" ] && [ "$(wc -l <"$file")" -eq 1 ] || return 1
  for w in "$@"; do grep -qF -- "$w" "$file" || return 1; done
}

# --- regular file: replaced atomically, permission bits kept --------------
mkdir reg && echo old >reg/t.tsv && chmod 600 reg/t.tsv
shape -o reg/t.tsv 2>/dev/null; rc=$?
check "regular file: exit 0, replaced by the table (5 rows)" \
  test "$rc" -eq 0 -a "$(rows reg/t.tsv)" = 5
check "regular file: mode 600 kept ($(stat -c %a reg/t.tsv))" test "$(stat -c %a reg/t.tsv)" = 600
check "regular file: no temporary left" no_temps reg

# --- symbolic link to a file: the link stays, the target gets the table ----
mkdir lnk && echo old >lnk/real.tsv && ln -s real.tsv lnk/link.tsv
shape -o lnk/link.tsv 2>/dev/null; rc=$?
check "link to a file: exit 0" test "$rc" -eq 0
check "link to a file: still a link to real.tsv" \
  test -L lnk/link.tsv -a "$(readlink lnk/link.tsv)" = real.tsv
check "link to a file: real.tsv holds the table" test "$(rows lnk/real.tsv)" = 5
# a relative link from another directory, resolved from the link's directory
mkdir lnk/sub && ln -s ../real2.tsv lnk/sub/up.tsv
shape -o lnk/sub/up.tsv 2>/dev/null
check "relative link ../real2.tsv: created next to the link's parent, link kept" \
  test -L lnk/sub/up.tsv -a "$(rows lnk/real2.tsv 2>/dev/null)" = 5
check "links: no temporary left" no_temps lnk

# --- dangling link: its target is created, the link stays ------------------
mkdir dang && ln -s made.tsv dang/d.tsv
shape -o dang/d.tsv 2>/dev/null; rc=$?
check "dangling link: exit 0, still a link" test "$rc" -eq 0 -a -L dang/d.tsv
check "dangling link: its target made.tsv holds the table" test "$(rows dang/made.tsv 2>/dev/null)" = 5

# --- FIFO: written into, never replaced (reader in the background) ---------
mkdir fifo && mkfifo fifo/f && ln -s f fifo/lf
timeout 30 cat fifo/f >fifo/got1 &
reader=$!
timeout 30 "$bin" shape --vstar 0.78 --points 5 -o fifo/f 2>fifo/err; rc=$?
wait "$reader"
check "FIFO: exit $rc (0), still a FIFO" test "$rc" -eq 0 -a -p fifo/f
check "FIFO: the reader got the table ($(rows fifo/got1) rows)" test "$(rows fifo/got1)" = 5
timeout 30 cat fifo/f >fifo/got2 &
reader=$!
timeout 30 "$bin" shape --vstar 0.78 --points 5 -o fifo/lf 2>>fifo/err; rc=$?
wait "$reader"
check "link to a FIFO: exit $rc (0), link and FIFO kept" test "$rc" -eq 0 -a -L fifo/lf -a -p fifo/f
check "link to a FIFO: the reader got the table" test "$(rows fifo/got2)" = 5
check "FIFO: nothing else created" test "$(ls -A fifo | sort | tr '\n' ' ')" = "err f got1 got2 lf "

# --- a link with no textual target, like /dev/stdout -> /proc/self/fd/1 ------
# (a link made here, never the real /dev/stdout): written through the link
# into whatever fd 1 is, the link kept
mkdir self && ln -s /proc/self/fd/1 self/out
n=$("$bin" shape --vstar 0.78 --points 5 -o self/out 2>self/err | rows /dev/stdin); rc=${PIPESTATUS[0]}
check "link to /proc/self/fd/1, stdout a pipe: exit $rc (0), the pipe got the table ($n rows)" \
  test "$rc" -eq 0 -a "$n" = 5
"$bin" shape --vstar 0.78 --points 5 -o self/out >self/got 2>>self/err; rc=$?
check "link to /proc/self/fd/1, stdout a file: exit $rc (0), the file holds the table" \
  test "$rc" -eq 0 -a "$(rows self/got)" = 5
check "link to /proc/self/fd/1: still that link" \
  test -L self/out -a "$(readlink self/out)" = /proc/self/fd/1
check "link to /proc/self/fd/1: no temporary left" no_temps self

# --- character device: a node made in this folder (mknod), else skipped ----
mkdir chr
if mknod chr/null c 1 3 2>/dev/null; then
  shape -o chr/null 2>/dev/null; rc=$?
  check "character device (1,3 made here): exit 0, still that device" \
    test "$rc" -eq 0 -a -c chr/null -a "$(stat -c %t,%T chr/null)" = 1,3
  check "character device: nothing else created" test "$(ls -A chr)" = null
else
  echo "skip character device node: mknod not permitted here"
fi
# /dev/full through a link in this folder: the write error is reported
ln -s /dev/full chr/full.tsv
shape -o chr/full.tsv 2>chr/err; rc=$?
check "link to /dev/full: exit 1, one line naming the file ($(cat chr/err))" \
  exit_line 1 "$rc" chr/err full.tsv
check "link to /dev/full: still a link" test -L chr/full.tsv
check "/dev/full is still a character device" test -c /dev/full

# --- socket: connected and written into ------------------------------------
mkdir sock
if command -v python3 >/dev/null 2>&1; then
  timeout 30 python3 -c '
import socket, sys
s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
s.bind(sys.argv[1]); s.listen(1)
open(sys.argv[2] + ".ready", "w").close()
c, _ = s.accept()
with open(sys.argv[2], "wb") as f:
    while True:
        b = c.recv(65536)
        if not b: break
        f.write(b)
' sock/s sock/got &
  reader=$!
  for _ in $(seq 100); do [ -e sock/got.ready ] && break; sleep 0.1; done
  shape -o sock/s 2>/dev/null; rc=$?
  wait "$reader"
  check "socket: exit $rc (0), still a socket" test "$rc" -eq 0 -a -S sock/s
  check "socket: the listener got the table" test "$(rows sock/got)" = 5
else
  echo "skip socket: python3 not available to listen"
fi

# --- "-" is stdout ----------------------------------------------------------
shape -o - >dash.out 2>/dev/null; rc=$?
check "-o -: exit 0, the table on stdout, no file named '-'" \
  test "$rc" -eq 0 -a "$(rows dash.out)" = 5 -a ! -e ./-

# --- directory: refused before any work, one line naming -o ----------------
mkdir adir
shape -o adir >dir.out 2>dir.err; rc=$?
check "directory: exit 2, one line naming -o ($(cat dir.err))" exit_line 2 "$rc" dir.err "-o"
check "directory: nothing on stdout" test ! -s dir.out
check "directory: left empty" test -z "$(ls -A adir)"

# --- names that collide --------------------------------------------------------
mkdir coll && echo keep >coll/x.tsv && ln -s x.tsv coll/alias.tsv
cont() { (cd coll && "$bin" continue --vstar 0.78 --vary shear --from 1 --to 2 "$@"); }
for special in ./x.tsv alias.tsv ../coll/x.tsv; do
  cont -o x.tsv --special "$special" >coll.out 2>coll.err; rc=$?
  check "continue -o x.tsv --special $special: exit 2, one line naming both ($(cat coll.err))" \
    exit_line 2 "$rc" coll.err "-o" "--special"
done
cont -o new.tsv --special ./new.tsv >coll.out 2>coll.err; rc=$?
check "continue -o new.tsv --special ./new.tsv (both new): exit 2" test "$rc" -eq 2
check "collisions: x.tsv untouched, nothing written" \
  test "$(cat coll/x.tsv)" = keep -a "$(ls -A coll | sort | tr '\n' ' ')" = "alias.tsv x.tsv "

bd() { "$bin" boundary --vstar 0.78 --shear-range 1:2 --visc-range 1:3 "$@"; }
mkdir pfx
for prefix in pfx/ pfx pfx/. ; do
  bd -o "$prefix" >pfx.out 2>pfx.err; rc=$?
  check "boundary -o $prefix (a directory): exit 2, one line naming -o ($(cat pfx.err))" \
    exit_line 2 "$rc" pfx.err "-o"
done
check "boundary -o directory: nothing written" test -z "$(ls -A pfx)"
# the two derived names made the same by a link: refused
mkdir pl && ln -s b_special.tsv pl/b_curves.tsv
bd -o pl/b >pl.out 2>pl.err; rc=$?
check "boundary: PREFIX_curves.tsv a link to PREFIX_special.tsv -> exit 2 ($(cat pl.err))" \
  exit_line 2 "$rc" pl.err "-o" "same file"

# --- long names -------------------------------------------------------------------
# a prefix of 1022 bytes (nested folders of 100 bytes): both derived names are
# longer than 1023 bytes and must stay distinct, both tables written
seg=$(printf 'd%.0s' $(seq 99))
long=$work/long
while [ ${#long} -lt 900 ]; do long=$long/$seg; done
mkdir -p "$long"
rest=$((1022 - ${#long} - 1))
prefix=$long/$(printf 'p%.0s' $(seq $rest))
bd -o "$prefix" >/dev/null 2>long.err; rc=$?
check "boundary -o PREFIX of ${#prefix} bytes: exit 0, both tables written" \
  test "$rc" -eq 0 -a -s "${prefix}_curves.tsv" -a -s "${prefix}_special.tsv"
check "boundary long prefix: the special table is the special one" \
  test "$(param "${prefix}_special.tsv" table)" = special
name255=$(printf 'n%.0s' $(seq 255))
mkdir n255
shape -o "n255/$name255" 2>n255.err; rc=$?
check "a target name of 255 bytes (NAME_MAX): exit 0, written ($(cat n255.err))" \
  test "$rc" -eq 0 -a "$(rows "n255/$name255")" = 5
check "255-byte name: no temporary left" no_temps n255
name250=$(printf 'q%.0s' $(seq 250))
bd -o "pfx/$name250" >/dev/null 2>p250.err; rc=$?
check "boundary -o PREFIX whose derived name exceeds NAME_MAX: exit 2 naming -o ($(cat p250.err))" \
  exit_line 2 "$rc" p250.err "-o" "NAME_MAX"
deep=$(printf 'x/%.0s' $(seq 2100))p
bd -o "$deep" >/dev/null 2>deep.err; rc=$?
check "boundary -o PREFIX beyond PATH_MAX: exit 2 naming -o and PATH_MAX" \
  exit_line 2 "$rc" deep.err "-o" "PATH_MAX"

# --- stdout on /dev/full (a redirection: nothing can be replaced) -------------
for args in "--version" "--help" "shape --help" "shape --vstar 0.78 --points 5"; do
  # shellcheck disable=SC2086
  "$bin" $args >/dev/full 2>full.err; rc=$?
  check "vesflow $args >/dev/full: exit 1 with one line ($(cat full.err))" \
    exit_line 1 "$rc" full.err "No space left"
done

# --- SIGTERM / SIGINT during a long run: no temporary survives --------------------
# (SIGINT in a job-control subshell: a plain background job ignores it)
for sig in TERM INT; do
  mkdir "sig$sig"
  (
    set -m
    "$bin" run --vstar 0.78 --eta-in 1 --eta-mb 0 --shear 1 --t-end 1e6 \
      --output-every 100 -o "sig$sig/out.tsv" 2>/dev/null &
    pid=$!
    for _ in $(seq 200); do
      [ -n "$(find "sig$sig" -name '.out.tsv.tmp.*' -print -quit)" ] && break
      sleep 0.05
    done
    [ -n "$(find "sig$sig" -name '.out.tsv.tmp.*' -print -quit)" ] && echo seen >"sig$sig.seen"
    kill -"$sig" "$pid" 2>/dev/null
    for _ in $(seq 200); do kill -0 "$pid" 2>/dev/null || break; sleep 0.05; done
    kill -KILL "$pid" 2>/dev/null # the signal was not acted on: the checks fail
    wait "$pid"
    echo $? >"sig$sig.rc"
  )
  check "SIG$sig: the temporary existed while running" test -e "sig$sig.seen"
  want=$((128 + $(kill -l "$sig")))
  check "SIG$sig: exit $(cat "sig$sig.rc") (= $want, died of the signal)" \
    test "$(cat "sig$sig.rc")" -eq "$want"
  check "SIG$sig: no temporary left, no table" test -z "$(ls -A "sig$sig")"
done

# --- phase-diagram on a full disk (a small tmpfs): no empty .gp ------------------
# room for exactly the table: the script and the image must then fail cleanly
pd() { "$bin" phase-diagram --vstar 0.9 --n-visc 3 --scan-shear 4 --refine 0 "$@"; }
mnt=$work/mnt
mkdir "$mnt" ref
if mount -t tmpfs -o size=1m tmpfs "$mnt" 2>/dev/null; then
  trap 'umount "$mnt" 2>/dev/null; rm -rf "$work"' EXIT
  pd -o ref/pd >/dev/null 2>&1
  size=$(stat -c %s ref/pd.tsv)
  avail=$(($(stat -f -c '%a * %S' "$mnt")))
  pages=$(((size + 4095) / 4096))
  dd if=/dev/zero of="$mnt/filler" bs=4096 count=$(((avail / 4096) - pages)) 2>/dev/null
  pd -o "$mnt/pd" >/dev/null 2>full.err; rc=$?
  check "phase-diagram, disk full after the table: exit 1 ($(tail -1 full.err))" test "$rc" -eq 1
  check "full disk: the table is complete (cmp with a run on a normal disk)" \
    cmp -s ref/pd.tsv "$mnt/pd.tsv"
  check "full disk: no .gp (empty or not), no .png, no temporary" \
    test ! -e "$mnt/pd.gp" -a ! -e "$mnt/pd.png"
  check "full disk: no temporary left" no_temps "$mnt"
  umount "$mnt"
else
  echo "skip full-disk phase-diagram: cannot mount a tmpfs here (not root?)"
fi

cli_test_done
