#!/usr/bin/env bash
# Coverage-guided fuzzing of everything the engine reads (tests/fuzz): builds the `fuzz` preset
# (clang-14, libFuzzer + ASan + UBSan) and runs each target for SECONDS (default 60) on a copy of
# its seed corpus in a temporary folder, all targets at once (longer when there are more targets
# than cores, so that each gets SECONDS of a core); nothing is written into the repository.
# Exits non-zero on any finding (crash, sanitizer report, uncaught exception other than the
# engine's InputError, timeout, out of memory), printing the input's path and the command that
# reproduces it. A finding that is fixed is kept as a regression input under
# tests/fuzz/regressions/<target>/, which tests/test_fuzz_regressions.cpp replays in every build.
# Usage: tools/scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/../.."
secs=${1:-60}
case "$secs" in ''|*[!0-9]*) echo "fuzz.sh: SECONDS must be a whole number, got '$secs'" >&2; exit 2 ;; esac

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j"$(nproc)"

# -max_len: nlohmann-json's parser is iterative, but copying and dump()ing a value recurse, so a
# deeply nested value overflows the stack (measured under ASan: a sweep config whose "name" is
# 16000 nested arrays overflows in JsonFields::shown's dump(); 8180 levels, the most 16 KiB of
# balanced brackets can hold, do not). Refusing deep nesting up front is the loaders' job (a depth
# limit before the DOM parse); this bound keeps the fuzzers on other faults meanwhile. 16 KiB is
# eight times the largest seed.
max_len=16384
# -timeout: one input, seconds; the loaders read a file of this size in well under a millisecond.
# -rss_limit_mb: a loader that allocates far beyond its input is a finding too.
limits=(-max_len=$max_len -timeout=10 -rss_limit_mb=2048)

work=$(mktemp -d "${TMPDIR:-/tmp}/mrcr-fuzz.XXXXXX")
seeds() {
  case "$1" in
    fuzz_instance) echo instances/default.json instances/paper/*.json ;;
    fuzz_plan) echo tests/fuzz/corpus/plan/*.json ;;
    fuzz_sweep_config) echo experiments/paper/*.json experiments/quick/*.json ;;
  esac
}

# One target: libFuzzer in the foreground of this function, its exit code left in $dir/rc.
fuzz_target() {
  local target=$1 bin=build/fuzz/tests/fuzz/$1 dir=$work/$1 rc=0
  mkdir -p "$dir/corpus" "$dir/findings"
  # shellcheck disable=SC2046  # the seed list is globbed on purpose
  cp $(seeds "$target") "$dir/corpus/"
  for r in tests/fuzz/regressions/"${target#fuzz_}"/*; do [ -f "$r" ] && cp "$r" "$dir/corpus/"; done
  echo "== fuzz.sh: $target for $secs s (corpus $(ls "$dir/corpus" | wc -l) files, log $dir/log)"
  "$bin" "${limits[@]}" -max_total_time="$secs" -print_final_stats=1 \
         -dict="tests/fuzz/dict/${target#fuzz_}.dict" -artifact_prefix="$dir/findings/" \
         "$dir/corpus" >"$dir/log" 2>&1 || rc=$?
  echo "$rc" >"$dir/rc"
}

# Each libFuzzer process uses one core. All targets run at once; with more targets than cores,
# each runs SECONDS x targets / cores (rounded up) so that it still gets SECONDS of a core's time
# and no core sits idle (3 targets on 2 cores: 90 s, against 120 s for two and then the third).
targets=(fuzz_instance fuzz_plan fuzz_sweep_config)
cores=$(nproc)
if [ "${#targets[@]}" -gt "$cores" ]; then
  secs=$(( (secs * ${#targets[@]} + cores - 1) / cores ))
fi
for target in "${targets[@]}"; do
  fuzz_target "$target" &
done
wait

failed=0
for target in "${targets[@]}"; do
  bin=build/fuzz/tests/fuzz/$target
  dir=$work/$target
  rc=$(cat "$dir/rc" 2>/dev/null || echo 1)
  echo "== fuzz.sh: $target"
  grep -E '^#[0-9]+[[:space:]]+DONE|stat::number_of_executed_units|stat::average_exec_per_sec' "$dir/log" || true
  findings=("$dir"/findings/*)
  if [ "$rc" -ne 0 ] || [ -e "${findings[0]}" ]; then
    failed=1
    echo "fuzz.sh: $target: FINDING (libFuzzer exit code $rc); log: $dir/log" >&2
    grep -E 'ERROR: |SUMMARY: |runtime error|terminate called' "$dir/log" | head -5 >&2 || true
    for f in "${findings[@]}"; do
      [ -e "$f" ] || continue
      echo "  input: $f" >&2
      echo "  reproduce: $bin ${limits[*]} $f" >&2
    done
  fi
done
if [ "$failed" -ne 0 ]; then
  echo "fuzz.sh: findings kept in $work" >&2
  exit 1
fi
rm -rf "$work"
echo "fuzz.sh: no findings"
