#!/usr/bin/env bash
# "Adding exits must help" on the bundled large rooms (instances/large/, MODEL.md "Instance":
# robot i starts at exit i mod E, each exit drops one object at a time). For the n-object room
# with 1, 2 and 4 exits (the same objects: the rooms differ only in their exits), with or
# without its 10 obstacles, plans every k of a list with one planner and prints a table: per k
# and exit count the makespan, the plan's lower bound (heuristics/LowerBounds.hpp) and the
# speed-up over the first k of the list in the same room (k = 1 by default: makespan at k = 1 /
# makespan at k). Where the speed-up stops growing with k, the exits' drop capacity binds: n drops
# of drop_time each shared by E exits, which the lower bound's exit-throughput term shows. Every
# plan is validated.
# Usage: tools/scripts/exits-speedup.sh [OBJECTS [KS [PLANNER [OBSTACLES [SECONDS]]]]]
#        (defaults 200 "1 2 5 10 20" greedy 0 60; OBSTACLES is 0 or 10, the bundled variants)
set -euo pipefail
cd "$(dirname "$0")/../.."
n=${1:-200}; ks=${2:-1 2 5 10 20}; planner=${3:-greedy}; obstacles=${4:-0}; secs=${5:-60}
B=build/release/mrcr
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
room() {  # the bundled room of n objects with $1 exits (instances/large/README.md names them)
  local m="" e=""
  [ "$obstacles" = 0 ] || m="-m$obstacles"
  [ "$1" = 1 ] || e="-e$1"
  local f
  f=$(ls instances/large/scattered-n"$n"-s1-w*"$m$e".json 2>/dev/null | grep -E -- "-w[0-9.]+$m$e\.json$" || true)
  [ -n "$f" ] || { echo "exits-speedup.sh: no bundled room for n=$n, $obstacles obstacles, $1 exits in instances/large/" >&2; exit 2; }
  echo "$f"
}
echo "planner $planner, n = $n, $obstacles obstacles; speed-up = makespan(first k) / makespan(k) in the same room"
printf '%4s' k
for e in 1 2 4; do printf ' | %9s %9s %7s' "E=$e" "bound" "speedup"; done
echo
declare -A base
for k in $ks; do
  printf '%4s' "$k"
  for e in 1 2 4; do
    f=$(room "$e")
    out="$dir/e$e-k$k.json"
    "$B" solve "$f" --robots "$k" --planner "$planner" --seed 1 --time-limit "$secs" -o "$out" >/dev/null
    "$B" validate "$f" "$out" >/dev/null
    read -r ms lb < <(python3 -c 'import json,sys; p=json.load(open(sys.argv[1])); print(p["makespan"], p["lower_bound"])' "$out")
    [ -n "${base[$e]:-}" ] || base[$e]=$ms
    printf ' | %9.1f %9.1f %6.2fx' "$ms" "$lb" "$(python3 -c "print(${base[$e]} / $ms)")"
  done
  echo
done
