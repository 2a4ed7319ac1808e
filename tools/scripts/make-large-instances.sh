#!/usr/bin/env bash
# Regenerates instances/large/ (README.md there says what and why): scattered rooms of n = 100,
# 200, 500, 1000 and 2000 objects at the density of the paper's densest rooms (side 2 sqrt(n) m,
# to 0.1 m), with 1, 2 and 4 exits, without and with 10 static obstacles: 30 files, each one
# `mrcr generate` call. The generator is deterministic, so running this again gives the same
# bytes (a `git diff` after it is empty; ctest `large:regenerate` checks one room).
#   tools/scripts/make-large-instances.sh              # uses build/release/mrcr (built if missing)
#   MRCR=path/to/mrcr tools/scripts/make-large-instances.sh [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
mrcr=${MRCR:-build/release/mrcr}
out=${1:-instances/large}
if [ ! -x "$mrcr" ]; then
  cmake --preset release >/dev/null
  cmake --build --preset release -j2 --target mrcr
fi
mkdir -p "$out"
declare -A side=([100]=20 [200]=28.3 [500]=44.7 [1000]=63.2 [2000]=89.4)
for n in 100 200 500 1000 2000; do
  for exits in 1 2 4; do
    for obstacles in 0 10; do
      # The file name is the generator's room name (mrcr generate prints it; RunGrid.cpp uses it).
      name="scattered-n$n-s1-w${side[$n]}"
      [ "$obstacles" -gt 0 ] && name+="-m$obstacles"
      [ "$exits" -gt 1 ] && name+="-e$exits"
      "$mrcr" generate --kind scattered --objects "$n" --size "${side[$n]}" --seed 1 --exits "$exits" \
        --obstacles "$obstacles" -o "$out/$name.json" >/dev/null
    done
  done
done
