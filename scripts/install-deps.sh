#!/usr/bin/env bash
# Installs the Debian packages vesflow needs, only those that are missing.
# Safe to run any number of times.  Needs root (or sudo) only when something
# is actually missing.
set -euo pipefail
pkgs=(build-essential cmake pkg-config libgsl-dev liblapacke-dev liblapack-dev
      libblas-dev libarpack2-dev libsuitesparse-dev gnuplot-nox help2man
      libopenmpi-dev openmpi-bin)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" \
    || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#pkgs[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
