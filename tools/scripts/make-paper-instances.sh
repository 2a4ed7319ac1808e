#!/usr/bin/env bash
# Regenerates instances/paper/ (both kinds, n = 5, 10, 15, 20, 25, seeds 1..10, narrow and wide
# exits: 200 files), the bundled default instance instances/default.json and the obstacle room
# instances/obstacles.json, all with
# `mrcr generate`, and rewrites instances/paper/README.md with the room statistics that
# `mrcr stats` measures on the files just written (blocked share, longest blocking chain,
# single-trip cost, and their spread over the ten seeds). The generator is deterministic, so running this again
# gives the same bytes (a `git diff` after it is empty).
#   tools/scripts/make-paper-instances.sh            # uses build/release/mrcr (built if missing)
#   MRCR=path/to/mrcr tools/scripts/make-paper-instances.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
mrcr=${MRCR:-build/release/mrcr}
if [ ! -x "$mrcr" ]; then
  cmake --preset release >/dev/null
  cmake --build --preset release -j2 --target mrcr
fi
out=instances/paper
mkdir -p "$out"
kinds=(cluttered scattered)
sizes=(5 10 15 20 25)
for kind in "${kinds[@]}"; do
  for n in "${sizes[@]}"; do
    for seed in $(seq 1 10); do
      "$mrcr" generate --kind "$kind" --objects "$n" --seed "$seed" --exit narrow -o "$out/$kind-n$n-s$seed.json" >/dev/null
      "$mrcr" generate --kind "$kind" --objects "$n" --seed "$seed" --exit wide -o "$out/$kind-n$n-s$seed-wide.json" >/dev/null
    done
  done
done
# The quick start's room: one pile in a corner, four of ten objects blocked, dp solves it at
# once for k = 2.
"$mrcr" generate --kind cluttered --objects 10 --seed 6 --exit narrow -o instances/default.json >/dev/null
# The bundled room with static obstacles: a pile behind a wall segment, two pillars, another segment.
"$mrcr" generate --kind cluttered --objects 10 --seed 2 --obstacles 4 -o instances/obstacles.json >/dev/null

# One table row per kind and n: the statistics of `mrcr stats` over the ten narrow rooms (a wide
# room holds the same objects), as "mean (sd)" over the seeds, and the coefficient of variation
# of the mean trip cost.
row() {
  "$mrcr" stats --json "$@" | python3 -c '
import json, sys
s = json.load(sys.stdin)["summary"]
b, c, t, d = s["blocked_share"], s["chain_depth"], s["trip_mean"], s["trip_sd"]
print("%.1f%% (%.1f) | %.1f (%.1f) | %.2f (%.2f) | %.3f | %.2f (%.2f) |" % (100 * b["mean"], 100 * b["sd"],
      c["mean"], c["sd"], t["mean"], t["sd"], t["cv"], d["mean"], d["sd"]))'
}
{
  cat <<'HEAD'
# instances/paper: the bundled instance sets

Made by `tools/scripts/make-paper-instances.sh` with `mrcr generate` (deterministic: the script
gives the same bytes on every machine). The paper's two test environments (Sec. V, Fig. 7) in the
generator's default room (MODEL.md: 10 x 10 m, r = 0.3, v = 1, pick = drop = 5 s, reach 0.1, one
south exit at offset 5). How each kind is drawn (pile count, spread and placement, object sizes)
is documented in `instances/generator/ObjectLayouts.hpp`, `ClutteredLayout.cpp` and
`LayoutSampling.hpp`.

Naming: `KIND-nN-sSEED.json` with the narrow exit (width 1.0, capacity 1) and
`KIND-nN-sSEED-wide.json` with the wide exit (width 2.0, capacity 2), for KIND in `cluttered`,
`scattered`, N in 5, 10, 15, 20, 25 and SEED in 1..10: 200 files. The instance's `name` field is
the file name without `.json`. A narrow and a wide file of one kind, n and seed hold the same
objects (the exit is not part of the random stream), so the two exits compare on equal rooms.
The sweeps (`experiments/paper/`) generate the n that are not bundled (6..9, 11..14) with the
same generator.

`../default.json` (the quick start's instance) is `cluttered-n10-s6`.

The cluttered rooms of earlier releases (one tight pile of about 15 objects against the far wall,
the same in every seed, so every trip cost nearly the same) are `mrcr generate --kind pile`,
byte for byte except the name.

Statistics of `mrcr stats` over the ten narrow rooms of each row, as mean (sd) over the seeds:
the share of objects unreachable at the start, the longest blocking chain (o1 blocked by o2
blocked by ...), the mean single-trip cost `2 d(o, S) / v + pick + drop` over the reachable objects
and its coefficient of variation across the seeds, and the spread (sd) of trip costs inside a room.

| kind | n | blocked share | longest chain | mean trip cost (s) | cv of mean trip | trip sd in a room (s) |
|---|---|---|---|---|---|---|
HEAD
  for kind in "${kinds[@]}"; do
    for n in "${sizes[@]}"; do
      files=()
      for seed in $(seq 1 10); do files+=("$out/$kind-n$n-s$seed.json"); done
      printf '| %s | %d | %s\n' "$kind" "$n" "$(row "${files[@]}")"
    done
  done
} >"$out/README.md"
echo "wrote $(ls "$out"/*.json | wc -l) instances to $out, instances/default.json and $out/README.md"
