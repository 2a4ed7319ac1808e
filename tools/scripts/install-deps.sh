#!/usr/bin/env bash
# Installs what the engine needs from Debian 12's packages, only if something is missing.
# Usage: tools/scripts/install-deps.sh [--with-slurm] [--with-plot] [--with-fuzz] [--with-lint]
set -euo pipefail
# chromium: the plan viewer's test opens `mrcr view` pages in it, headless (tests/browser).
pkgs=(g++ cmake ninja-build ccache libtbb-dev libeigen3-dev libboost-dev libboost-graph-dev catch2
      nlohmann-json3-dev libcli11-dev python3 chromium)
for a in "$@"; do
  case "$a" in
    --with-slurm) pkgs+=(slurm-wlm munge) ;;
    --with-plot) pkgs+=(python3-matplotlib python3-pandas) ;;
    --with-fuzz) pkgs+=(clang-14 libclang-rt-14-dev) ;;  # libFuzzer + sanitizers: tools/scripts/fuzz.sh
    --with-lint) pkgs+=(clang-format-14 clang-tidy-14 clang-tools-14) ;;  # tools/scripts/format.sh, lint.sh
    *) echo "install-deps.sh: unknown option $a" >&2; exit 2 ;;
  esac
done
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then exit 0; fi
echo "install-deps.sh: installing ${missing[*]}" >&2
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
