#!/usr/bin/env bash
# A first look at "adding exits must help" (several exits, MODEL.md "Instance"): greedy's makespan
# for k robots on the generated n-object cluttered room with 1, 2 and 4 exits (the same seed, so
# the same objects whenever the first layout keeps clear of the further homes; the instance name
# and the objects' count say which). Prints one line per exit count: exits, makespan, lower
# bound, wall seconds, and how many trips come home at each exit; every plan is validated.
# Usage: tools/scripts/exits-greedy.sh [OBJECTS [ROBOTS [SIZE [SEED]]]]   (defaults 200 20 28.3 1)
set -euo pipefail
cd "$(dirname "$0")/../.."
n=${1:-200}; k=${2:-20}; size=${3:-28.3}; seed=${4:-1}
B=build/release/mrcr
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
echo "greedy, cluttered n=$n, size $size m, seed $seed, k=$k"
for e in 1 2 4; do
  "$B" generate --kind cluttered --objects "$n" --size "$size" --seed "$seed" --exits "$e" -o "$dir/e$e.json" >/dev/null
  line=$("$B" solve "$dir/e$e.json" --robots "$k" --planner greedy --time-limit 600 -o "$dir/e$e.plan.json")
  "$B" validate "$dir/e$e.json" "$dir/e$e.plan.json" >/dev/null
  per_exit=$(python3 -c 'import json,sys,collections; p=json.load(open(sys.argv[1])); c=collections.Counter(t["exit"] for t in p["trips"]); print(" ".join(f"{e}:{c[e]}" for e in sorted(c)))' "$dir/e$e.plan.json")
  echo "exits=$e  $line  trips per exit {$per_exit}"
done
