#!/usr/bin/env bash
# Quick start, command 1: installs what is missing, builds Release and runs the main job on the
# bundled default instance: reachability, a 2-robot plan, its validation, its execution with
# collision avoidance among the robots (validated as a separated plan), an SVG picture and the
# animated view (out/default.html).
# Output goes to out/ (override with OUT=dir).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)" --target mrcr
out=${OUT:-out}
mkdir -p "$out"
inst=instances/default.json
mrcr=build/release/mrcr
echo "== $inst: reachability at the start"
"$mrcr" inspect "$inst"
echo "== planning with k = 2 robots (dp)"
"$mrcr" solve "$inst" --robots 2 --planner dp --time-limit 60 -o "$out/default.plan.json"
"$mrcr" validate "$inst" "$out/default.plan.json"
echo "== executing the plan with ORCA among the robots (paper Sec. V)"
"$mrcr" execute "$inst" "$out/default.plan.json" -o "$out/default.executed.json"
"$mrcr" validate "$inst" "$out/default.executed.json"
"$mrcr" render "$inst" "$out/default.plan.json" -o "$out/default.svg"
"$mrcr" view "$inst" "$out/default.plan.json" "$out/default.executed.json" -o "$out/default.html"
echo "== wrote $out/default.plan.json, $out/default.executed.json, $out/default.svg and $out/default.html (open it in a browser: planned and executed plan animated side by side)"
