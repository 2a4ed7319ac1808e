#!/usr/bin/env bash
# The large-instance figures in one run, each as a whole `mrcr` process measured by GNU time
# (wall, CPU, peak resident memory), every plan validated:
#   - inspect and greedy (k = 20) on the bundled n = 1000 room with 4 exits and 10 obstacles,
#     greedy (k = 20) on the n = 2000 one (instances/large/);
#   - astar, k = 2, on generated n = 12 rooms with 2 exits (scattered and cluttered, seed 1);
#   - crp-dp on generated n = 25 rooms with 2 exits (scattered and cluttered, seeds 1-3): the
#     several-exit T1 (heuristics/SeveralExitDp.hpp) and its split over the robots.
# lns on n = 200 is tools/scripts/lns-large.sh, the loose-bound analysis lns-subrooms.sh, and the
# speed-up over exits exits-speedup.sh.
# Usage: tools/scripts/large-figures.sh [SECONDS [THREADS]]   (defaults 60 2: the time limit of
#        every solve, and its threads)
set -euo pipefail
cd "$(dirname "$0")/../.."
secs=${1:-60}; threads=${2:-2}
B=build/release/mrcr
[ -x "$B" ] || { echo "large-figures.sh: build the release preset first ($B is missing)" >&2; exit 2; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
printf '%-44s %-8s %-9s %9s %9s %9s  %s\n' room command status "wall s" "cpu s" "peak MB" result
measure() {  # measure LABEL WHAT ROOM COMMAND...: runs the command under GNU time, prints one row
  local name=$1 what=$2 room=$3; shift 3
  local out="$dir/out.txt" t="$dir/time.txt"
  local rc=0
  /usr/bin/time -f '%e %U %S %M' -o "$t" "$@" >"$out" 2>&1 || rc=$?
  read -r wall user sys kb <"$t"
  local status result
  if [ "$1" = "$B" ] && [ "$2" = inspect ]; then
    status=$([ "$rc" = 0 ] && echo ok || echo "rc=$rc")
    result=$(grep -c . "$out") && result="$result lines"
  else
    status=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['status'])" "$dir/plan.json" 2>/dev/null || echo "rc=$rc")
    result=$(tail -1 "$out" | sed 's/^[a-z-]*: [a-z_]*, //')
    if [ -f "$dir/plan.json" ]; then
      "$B" validate "$room" "$dir/plan.json" >/dev/null || status="$status,INVALID"
    fi
  fi
  printf '%-44s %-8s %-9s %9.2f %9.2f %9.0f  %s\n' "$name" "$what" "$status" "$wall" "$(awk "BEGIN{print $user + $sys}")" \
    "$(awk "BEGIN{print $kb / 1024}")" "$result"
  rm -f "$dir/plan.json"
}
solve() {  # solve ROOM PLANNER ROBOTS
  measure "$(basename "$1" .json) k=$3" "$2" "$1" "$B" solve "$1" -o "$dir/plan.json" -p "$2" --robots "$3" \
    --time-limit "$secs" --threads "$threads"
}
big=instances/large/scattered-n1000-s1-w63.2-m10-e4.json
huge=instances/large/scattered-n2000-s1-w89.4-m10-e4.json
measure "$(basename "$big" .json)" inspect "$big" "$B" inspect "$big"
solve "$big" greedy 20
solve "$huge" greedy 20
for kind in scattered cluttered; do
  "$B" generate --kind "$kind" --objects 12 --seed 1 --exits 2 -o "$dir/$kind-n12-e2.json" >/dev/null
  solve "$dir/$kind-n12-e2.json" astar 2
done
for kind in scattered cluttered; do
  for seed in 1 2 3; do
    "$B" generate --kind "$kind" --objects 25 --seed "$seed" --exits 2 -o "$dir/$kind-n25-s$seed-e2.json" >/dev/null
    solve "$dir/$kind-n25-s$seed-e2.json" crp-dp 2
  done
done
