#!/usr/bin/env bash
# Quick start, command 2 (and CI's .ci/run): installs what is missing, builds Release, ASan+UBSan
# and TSan, and runs the whole test suite in Release and under ASan+UBSan, the parallel code's
# tests under TSan (a build of just them: mrcr_parallel_tests), and the Slurm end-to-end test on
# a single-node cluster it starts itself. Every build treats compiler warnings as errors.
# First, "Format and lint": the tree must be formatted (tools/scripts/format.sh --check) and the
# C++ files the change touches must have no clang-tidy finding (tools/scripts/lint.sh; the change
# is what differs from ${MRCR_LINT_BASE:-HEAD~1}, e.g. MRCR_LINT_BASE=main for a whole branch).
# After ASan it fuzzes the loaders of every input file, each for at least 60 s of a core, all at once
# (tools/scripts/fuzz.sh: 90 s for 3 loaders on 2 cores).
# MRCR_SKIP_SLURM=1 skips the Slurm test (e.g. on a laptop without root).
set -euo pipefail
cd "$(dirname "$0")/.."
extra=(--with-plot --with-fuzz --with-lint)
[ "${MRCR_SKIP_SLURM:-0}" = 1 ] || extra+=(--with-slurm)
tools/scripts/install-deps.sh "${extra[@]}"
jobs=$(nproc)
start=$SECONDS
# CPU seconds (user + sys) of every finished child so far: on a shared machine, CPU / cores
# estimates what a stage takes on a quiet one.
# (`times` must run in this shell, not in a pipe's subshell, so it writes to a file.)
times_file=$(mktemp); trap 'rm -f "$times_file"' EXIT
stage() {
  times >"$times_file"
  local cpu; cpu=$(awk 'NR == 2 { for (i = 1; i <= 2; i++) { split($i, t, /[ms]/); n += t[1] * 60 + t[2] } printf "%.0f", n }' "$times_file")
  echo "== [$((SECONDS - start)) s, CPU $cpu s] $*"
}

# ctest runs the tests it knows to be long first when the build's Testing/Temporary/CTestCostData.txt
# says which they are; a clean clone has none, so the sanitizer runs get the Release run's (the
# same test names, costs in the same proportions), and a long test no longer starts last and
# runs alone on one core.
seed_test_costs() {
  local from=build/release/Testing/Temporary/CTestCostData.txt
  [ -f "$from" ] && mkdir -p "$1/Testing/Temporary" && cp "$from" "$1/Testing/Temporary/"
  return 0
}

stage "Format and lint (clang-format of the tree; clang-tidy of the files changed since ${MRCR_LINT_BASE:-HEAD~1})"
tools/scripts/format.sh --check
tools/scripts/lint.sh  # configures build/lint (Release, not unity) for its compile_commands.json

stage "Release build"
cmake --preset release >/dev/null
cmake --build --preset release -j"$jobs"
stage "Release tests"
ctest --preset release -j"$jobs"

# The Slurm test mostly waits on the cluster's daemons (about 13 s of wall for 1 s of CPU), so it
# runs beside the ASan build; its output is shown, and its result checked, at the end.
slurm_pid=""
slurm_log=$(mktemp)
trap 'rm -f "$times_file" "$slurm_log"' EXIT
if [ "${MRCR_SKIP_SLURM:-0}" != 1 ] && [ -x tools/scripts/slurm-test.sh ]; then
  stage "Slurm end-to-end test: started in the background"
  tools/scripts/slurm-test.sh build/release/mrcr >"$slurm_log" 2>&1 &
  slurm_pid=$!
fi

stage "ASan + UBSan build"
cmake --preset asan >/dev/null
cmake --build --preset asan -j"$jobs" --target mrcr mrcr_tests  # benches are built (and kept compiling) by Release
stage "ASan + UBSan tests"
seed_test_costs build/asan
ctest --preset asan -j"$jobs"

stage "Fuzzing (libFuzzer + ASan + UBSan, 60 s of a core per loader, side by side: instance, plan, sweep config)"
tools/scripts/fuzz.sh 60

stage "TSan build (the engine and the test files with [parallel] tests)"
cmake --preset tsan >/dev/null
cmake --build --preset tsan -j"$jobs" --target mrcr_parallel_tests
stage "TSan tests: every test tagged [parallel]"
seed_test_costs build/tsan
ctest --preset tsan -j"$jobs" -L parallel

if [ -n "$slurm_pid" ]; then
  stage "Slurm end-to-end test: its output"
  slurm_rc=0
  wait "$slurm_pid" || slurm_rc=$?
  cat "$slurm_log"
  [ "$slurm_rc" -eq 0 ] || { echo "check.sh: the Slurm end-to-end test failed (exit $slurm_rc)" >&2; exit 1; }
fi
stage "all checks passed"
