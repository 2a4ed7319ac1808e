#!/usr/bin/env bash
# Where the lower bound is loose on lns's large room (tools/scripts/lns-large.sh): exact optima
# of sub-rooms cut from it, against the same bound (heuristics/LowerBounds.hpp) and against lns
# and greedy. On the n = 200 room with 4 exits and k = 10, lns ends about 6.6 % above the bound,
# and its plans lose that time mostly in queues at the exits (10 robots on 4 exits of capacity
# 1, busy about 80 % of the makespan dropping). A bound that charges no queueing is loose by
# whatever queueing an optimal plan cannot avoid; a planner is worse by what it could avoid.
# Sub-rooms small enough for astar to prove their optimum tell the two apart.
#
# A sub-room keeps the room's walls, robot and obstacles, E of its exits (south first, then
# north, west, east: the generator's order) and `m` objects drawn (seeded) from those whose
# centre is nearest, in the plane, to a kept exit's home (the objects the full plan mostly drops
# there). With k robots on E exits the drops keep an exit busy about as in the full room when
# k / E is near its 2.5 robots per exit: the table's utilisation column is m drop_time / (E x the
# optimum). Objects are renumbered 0..m-1; objects the full room had blocking them are gone, so
# a sub-room is a room of its own, not a part of the full plan.
# Prints per sub-room: the bound, astar's proven optimum (status must be solved), lns and greedy,
# and the gaps optimum / bound - 1 and lns / optimum - 1. Every plan is validated.
# Usage: tools/scripts/lns-subrooms.sh [OBJECTS_PER_SUBROOM [SEEDS [CONFIGS [SECONDS]]]]
#        defaults: 12 "1 2 3 4 5" "1:2 1:3 2:4" 300  (CONFIGS: exits:robots pairs)
set -euo pipefail
cd "$(dirname "$0")/../.."
m=${1:-12}; seeds=${2:-1 2 3 4 5}; configs=${3:-1:2 1:3 2:4}; secs=${4:-300}
B=build/release/mrcr
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$B" generate --kind cluttered --objects 200 --size 28.3 --seed 1 --exits 4 -o "$dir/room.json" >/dev/null
echo "sub-rooms of m = $m objects cut from cluttered n=200, size 28.3 m, seed 1, 4 exits (lns-large.sh's room)"
printf '%-6s %2s %2s %4s | %8s %8s %8s %8s | %8s %8s %6s\n' subroom E k seed bound optimum lns greedy "opt/LB-1" "lns/opt-1" util
for config in $configs; do
  exits=${config%%:*}; k=${config##*:}
  for seed in $seeds; do
    sub="$dir/sub-e$exits-s$seed.json"
    python3 - "$dir/room.json" "$sub" "$exits" "$m" "$seed" <<'EOF'
import json, math, random, sys
room, out, exits, m, seed = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), int(sys.argv[5])
inst = json.load(open(room))
W, H = inst["workspace"]["width"], inst["workspace"]["height"]
def home(x):  # the exit's home: its centre on the wall (MODEL.md "Instance")
    s, off = x["side"], x["offset"]
    return {"south": (off, 0.0), "north": (off, H), "west": (0.0, off), "east": (W, off)}[s]
homes = [home(x) for x in inst["exits"]]
nearest = [min(range(len(homes)), key=lambda j: math.dist(o["center"], homes[j])) for o in inst["objects"]]
pool = [o for o, e in zip(inst["objects"], nearest) if e < exits]
if len(pool) < m:
    sys.exit(f"lns-subrooms.sh: only {len(pool)} objects are nearest the first {exits} exits, {m} asked")
chosen = random.Random(seed).sample(pool, m)
inst["name"] = f"{inst['name']}-sub-e{exits}-m{m}-s{seed}"
inst["exits"] = inst["exits"][:exits]
inst["objects"] = [dict(o, id=i) for i, o in enumerate(chosen)]
json.dump(inst, open(out, "w"), indent=1)
EOF
    for planner in astar lns greedy; do
      "$B" solve "$sub" --robots "$k" --planner "$planner" --seed 1 --threads 1 --time-limit "$secs" \
        -o "$dir/$planner.json" >/dev/null
      "$B" validate "$sub" "$dir/$planner.json" >/dev/null
    done
    python3 - "$dir" "$exits" "$k" "$seed" "$m" <<'EOF'
import json, sys
d, exits, k, seed, m = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4], int(sys.argv[5])
p = {n: json.load(open(f"{d}/{n}.json")) for n in ("astar", "lns", "greedy")}
opt = p["astar"]["makespan"]
bound = p["greedy"]["lower_bound"]  # the engine's bound before any search (greedy proves nothing)
mark = "" if p["astar"]["status"] == "solved" else f' ({p["astar"]["status"]}: not proven)'
drop = json.load(open(f"{d}/sub-e{exits}-s{seed}.json"))["robot"]["drop_time"]
print(f'{"sub":6s} {exits:2d} {k:2d} {seed:>4s} | {bound:8.2f} {opt:8.2f} {p["lns"]["makespan"]:8.2f} '
      f'{p["greedy"]["makespan"]:8.2f} | {100 * (opt / bound - 1):7.2f}% {100 * (p["lns"]["makespan"] / opt - 1):7.2f}% '
      f'{m * drop / (exits * opt):6.2f}{mark}')
EOF
  done
done
