#!/usr/bin/env bash
# Quick start, command 2 (and CI's .ci/run): installs what is missing, builds Release, ASan+UBSan
# and TSan, and runs the whole test suite in Release and under ASan+UBSan, the parallel code's
# tests under TSan, and the Slurm end-to-end test on a single-node cluster it starts itself.
# MRCR_SKIP_SLURM=1 skips the Slurm test (e.g. on a laptop without root).
set -euo pipefail
cd "$(dirname "$0")/.."
extra=(--with-plot)
[ "${MRCR_SKIP_SLURM:-0}" = 1 ] || extra+=(--with-slurm)
tools/scripts/install-deps.sh "${extra[@]}"
jobs=$(nproc)
start=$SECONDS
stage() { echo "== [$((SECONDS - start)) s] $*"; }

stage "Release build"
cmake --preset release >/dev/null
cmake --build --preset release -j"$jobs"
stage "Release tests"
ctest --preset release -j"$jobs"

stage "ASan + UBSan build"
cmake --preset asan >/dev/null
cmake --build --preset asan -j"$jobs" --target mrcr mrcr_tests  # benches are built (and kept compiling) by Release
stage "ASan + UBSan tests"
ctest --preset asan -j"$jobs"

stage "TSan build (parallel code)"
cmake --preset tsan >/dev/null
cmake --build --preset tsan -j"$jobs" --target mrcr_tests mrcr
stage "TSan tests: every test tagged [parallel]"
ctest --preset tsan -j"$jobs" -L parallel

if [ "${MRCR_SKIP_SLURM:-0}" != 1 ] && [ -x tools/scripts/slurm-test.sh ]; then
  stage "Slurm end-to-end test"
  tools/scripts/slurm-test.sh build/release/mrcr
fi
stage "all checks passed"
