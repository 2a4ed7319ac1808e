#!/usr/bin/env bash
# The lns planner on a large room (engine/planners/Lns.cpp), against greedy and mcts: the
# cluttered room of n objects at the paper's density (n = 200 on 28.3 m, as exits-greedy.sh),
# several exits, k robots. Prints each planner's makespan, the plan's lower_bound (MODEL.md
# "Plan file"; heuristics/LowerBounds.hpp) and the gap between them, then lns's best makespan
# after 5, 15, 30 and 60 s of its search (from stats.history; the search starts after greedy's
# start plan). Where the bound is loose: each plan's makespan splits, per robot, into travel,
# pick, drop-queue waits, drop, idle time and the wait after its last drop until the makespan
# (end imbalance); the bound (here the load bound: the objects' least trip times over k) counts
# the least travel (d(o, {o}) to the nearest home, out and back), pick and drop only, so the
# queue, idle and imbalance columns plus travel above the least are the gap. Every plan is
# validated.
# Usage: tools/scripts/lns-large.sh [OBJECTS [ROBOTS [SIZE [SEED [EXITS [SECONDS [THREADS]]]]]]]
#        (defaults 200 10 28.3 1 4 60 2)
set -euo pipefail
cd "$(dirname "$0")/../.."
n=${1:-200}; k=${2:-10}; size=${3:-28.3}; seed=${4:-1}; exits=${5:-4}; secs=${6:-60}; threads=${7:-2}
B=build/release/mrcr
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$B" generate --kind cluttered --objects "$n" --size "$size" --seed "$seed" --exits "$exits" -o "$dir/room.json" >/dev/null
echo "cluttered n=$n, size $size m, seed $seed, exits $exits, k=$k, time limit $secs s, $threads threads"
for planner in greedy mcts lns; do
  "$B" solve "$dir/room.json" --robots "$k" --planner "$planner" --seed 1 --time-limit "$secs" --threads "$threads" \
    -o "$dir/$planner.json" >/dev/null
  "$B" validate "$dir/room.json" "$dir/$planner.json" >/dev/null
  python3 - "$dir/$planner.json" "$planner" <<'EOF'
import json, sys
p = json.load(open(sys.argv[1]))
s = p["stats"]
gap = 100 * (p["makespan"] / p["lower_bound"] - 1)
print(f"{sys.argv[2]:7s} makespan {p['makespan']:9.2f}  lower bound {p['lower_bound']:9.2f}  gap {gap:5.2f} %"
      f"  wall {s['wall_s']:6.1f} s  status {p['status']}")
k, T, trips = p["robots"], p["makespan"], p["trips"]
leg = lambda w: w[-1][2] - w[0][2]
travel = sum(leg(t["path"]) + leg(t["return"]) for t in trips) / k
pick = sum(t["lift"] - t["path"][-1][2] for t in trips) / k
queue = sum(t["drop"][0] - t["return"][-1][2] for t in trips) / k
drop = sum(t["drop"][1] - t["drop"][0] for t in trips) / k
idle = tail = 0.0
for r in range(k):
    mine = sorted((t for t in trips if t["robot"] == r), key=lambda t: t["path"][0][2])
    last = 0.0
    for t in mine:
        idle += t["path"][0][2] - last
        last = t["drop"][1]
    tail += T - last
handling = pick + drop  # every trip picks and drops for exactly pick_time and drop_time
least = p["lower_bound"] - handling  # the load bound's travel share, when the load bound binds
print(f"        per robot: travel {travel:6.1f} (least {least:6.1f})  pick {pick:6.1f}  queue {queue:5.1f}"
      f"  drop {drop:6.1f}  idle {idle / k:5.1f}  end imbalance {tail / k:5.1f}")
if sys.argv[2] == "lns":
    hist = s["history"]
    marks = [t for t in (5, 15, 30, 60) if t <= s["wall_s"] + 1] or [s["wall_s"]]
    for t in marks:
        best = min(m for (at, m) in hist if at <= t)
        print(f"  lns after {t:3d} s: makespan {best:9.2f}  gap {100 * (best / p['lower_bound'] - 1):5.2f} %")
    print(f"  lns: {s['rounds']} rounds, {s['windows']} windows, {s['moves']} moves kept {s['moves_by_kind']},"
          f" {s['windows_cut']} windows cut, stopped by {s['stopped_by']}")
EOF
done
