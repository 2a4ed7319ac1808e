#!/usr/bin/env bash
# Regenerates instances/paper/ (issue #2 item 4: both kinds, n = 5, 10, 15, 20, 25, seeds 1..10,
# narrow and wide exits: 200 files) and the bundled default instance instances/default.json,
# all with `mrcr generate`, and rewrites instances/paper/README.md with the unreachable shares
# measured on the files just written. The generator is deterministic, so running this again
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
declare -A blocked   # "kind n" -> unreachable objects summed over the seeds (narrow exits)
for kind in "${kinds[@]}"; do
  for n in "${sizes[@]}"; do
    blocked["$kind $n"]=0
    for seed in $(seq 1 10); do
      for exit in narrow wide; do
        suffix=""
        if [ "$exit" = wide ]; then suffix="-wide"; fi
        file="$out/$kind-n$n-s$seed$suffix.json"
        # Prints "FILE: NAME, N objects, K unreachable at the start (X%)".
        line=$("$mrcr" generate --kind "$kind" --objects "$n" --seed "$seed" --exit "$exit" -o "$file")
        k=$(sed -E 's/.* ([0-9]+) unreachable at the start.*/\1/' <<<"$line")
        # Narrow and wide rooms of a seed hold the same objects; count each room once.
        if [ "$exit" = narrow ]; then blocked["$kind $n"]=$((blocked["$kind $n"] + k)); fi
      done
    done
  done
done
"$mrcr" generate --kind cluttered --objects 10 --seed 1 --exit narrow -o instances/default.json >/dev/null

{
  cat <<'HEAD'
# instances/paper: the bundled instance sets (issue #2 item 4)

Made by `tools/scripts/make-paper-instances.sh` with `mrcr generate` (deterministic: the script
gives the same bytes on every machine). The paper's two test environments (Sec. V, Fig. 7) in the
generator's default room (MODEL.md: 10 x 10 m, r = 0.3, v = 1, pick = drop = 5 s, reach 0.1, one
south exit at offset 5).

Naming: `KIND-nN-sSEED.json` with the narrow exit (width 1.0, capacity 1) and
`KIND-nN-sSEED-wide.json` with the wide exit (width 2.0, capacity 2), for KIND in `cluttered`,
`scattered`, N in 5, 10, 15, 20, 25 and SEED in 1..10: 200 files. The instance's `name` field is
the file name without `.json`. A narrow and a wide file of one kind, n and seed hold the same
objects (the exit is not part of the random stream), so the two exits compare on equal rooms.

`../default.json` (the quick start's instance) is `cluttered-n10-s1`.

Share of objects unreachable at the start (every object present), averaged over the 10 seeds
(the same for both exits), as measured by the motion oracle when the files were written.
The issue asks for at least 25% (cluttered, n >= 10) and at most 5% (scattered).

| kind | n | unreachable objects (10 rooms) | average share |
|---|---|---|---|
HEAD
  for kind in "${kinds[@]}"; do
    for n in "${sizes[@]}"; do
      k=${blocked["$kind $n"]}
      printf '| %s | %d | %d of %d | %s%% |\n' "$kind" "$n" "$k" $((10 * n)) \
        "$(awk -v k="$k" -v t=$((10 * n)) 'BEGIN { printf "%.1f", 100 * k / t }')"
    done
  done
} >"$out/README.md"
echo "wrote $(ls "$out"/*.json | wc -l) instances to $out, instances/default.json and $out/README.md"
