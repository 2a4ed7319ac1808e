#!/usr/bin/env bash
# An adversarial pass over the `mrcr` binary (COMMON rule: bad input never crashes and never
# loses data). Writes about 200 hostile inputs into a temporary folder -- instances, plans, sweep
# configs, results files, command-line options and output paths -- and runs the Release binary
# on each, checking:
#   - the exit code is the expected one (2 bad input; 1 allowed where a check may fail instead);
#   - on exit 2, stderr is exactly one line "mrcr: error: ..." of at most 600 bytes (exit 1 is
#     the validator's: violations on stdout); no crash signal; no hang (60 s timeout per run);
#   - nothing in the work folder was created, replaced or left behind (temporaries included),
#     and output targets that are not regular files are still what they were.
# Prints one line per failure and a closing "N passed, N failed" line; exits 1 on any failure.
# Usage: tools/scripts/hostile-pass.sh [path/to/mrcr]   (default: build/release/mrcr)
set -uo pipefail

B=$(realpath "${1:-build/release/mrcr}")
[ -x "$B" ] || { echo "hostile-pass: no binary at $B (build the release preset first)" >&2; exit 2; }
T=$(mktemp -d /tmp/mrcr-hostile-XXXXXX)
trap 'rm -rf "$T"' EXIT
W="$T/work"   # everything a command may read; nothing in it may change
mkdir -p "$W" "$T/scratch"
cd "$W"
passed=0 failed=0

"$B" generate --kind cluttered --objects 5 --seed 3 -o "$T/base.json" >/dev/null || exit 2
"$B" solve "$T/base.json" --robots 2 -o "$T/base-plan.json" >/dev/null || exit 2
cp "$T/base.json" "$W/base.json"
cp "$T/base-plan.json" "$W/base-plan.json"

snapshot() { find "$W" -mindepth 1 -printf '%P %y %i %s %T@\n' | sort; }

# run EXPECTED DESCRIPTION -- COMMAND...   (EXPECTED: "2", "1|2" or "0")
run() {
  local expected=$1 what=$2
  shift 3
  local before after rc err lines
  before=$(snapshot)
  local start=$SECONDS
  timeout 60 "$@" >"$T/scratch/out" 2>"$T/scratch/err" </dev/null
  rc=$?
  after=$(snapshot)
  [ $((SECONDS - start)) -lt 10 ] || echo "slow [$what]: $((SECONDS - start)) s"
  err=$(cat "$T/scratch/err")
  lines=$(grep -c '' "$T/scratch/err")
  local why=""
  if [ "$rc" -ge 124 ]; then why="crashed or hung (exit $rc)"
  elif ! [[ "|$expected|" == *"|$rc|"* ]]; then why="exit $rc, expected $expected"
  elif [ "$rc" = 2 ] && [ "$lines" -ne 1 ]; then why="$lines stderr lines"
  elif [ "$rc" = 2 ] && [[ "$err" != "mrcr: error: "* ]]; then why="stderr is not 'mrcr: error: ...'"
  elif [ "$rc" = 2 ] && [ "${#err}" -gt 600 ]; then why="stderr line of ${#err} bytes"
  elif [ "$rc" = 1 ] && [ "$(wc -c <"$T/scratch/out")" -gt 2000000 ]; then why="a failed check printed over 2 MB"
  elif [ "$before" != "$after" ]; then why="the work folder changed: $(diff <(echo "$before") <(echo "$after") | grep '^[<>]' | head -3 | tr '\n' ' ')"
  fi
  if [ -n "$why" ]; then
    failed=$((failed + 1))
    echo "FAIL [$what]: $why :: ${err:0:300}"
  else
    passed=$((passed + 1))
  fi
}

# --- hostile files, written by one generator -------------------------------------------------
python3 - "$W" <<'EOF'
import copy, json, os, sys
W = sys.argv[1]
inst = json.load(open(os.path.join(W, "base.json")))
plan = json.load(open(os.path.join(W, "base-plan.json")))

def put(name, text):
    with open(os.path.join(W, name), "wb") as f:
        f.write(text if isinstance(text, bytes) else text.encode("utf-8", "surrogatepass"))

def mutate(doc, path, value, delete=False):
    d = copy.deepcopy(doc)
    cur = d
    for p in path[:-1]:
        cur = cur[p]
    if delete:
        del cur[path[-1]]
    else:
        cur[path[-1]] = value
    return d

DEL = object()
instance_cases = [
    (["format"], DEL), (["name"], DEL), (["workspace"], DEL), (["exits"], DEL), (["robot"], DEL),
    (["objects"], DEL), (["workspace", "width"], DEL), (["robot", "radius"], DEL),
    (["robot", "max_speed"], DEL), (["objects", 0, "id"], DEL), (["objects", 0, "center"], DEL),
    (["objects", 0, "size"], DEL), (["objects", 0, "yaw"], DEL), (["exits", 0, "side"], DEL),
    (["exits", 0, "offset"], DEL), (["exits", 0, "width"], DEL),
    (["format"], "mrcr-instance/2"), (["format"], 1), (["name"], None), (["name"], ["a"]),
    (["workspace"], []), (["workspace", "width"], "10"), (["workspace", "width"], 0),
    (["workspace", "width"], -1), (["workspace", "width"], 1e300), (["workspace", "height"], 1e-300),
    (["robot", "radius"], 1e-300), (["robot", "radius"], 100), (["robot", "max_speed"], 1e-300),
    (["robot", "max_speed"], 1e300), (["robot", "pick_time"], 1e308), (["robot", "drop_time"], -0.0),
    (["robot", "reach"], 1e300), (["robot", "extra"], 1), (["exits"], []), (["exits", 0, "side"], "up"),
    (["exits", 0, "side"], "south\nmrcr: error: forged"), (["exits", 0, "capacity"], 0),
    (["exits", 0, "capacity"], 10**12), (["exits", 0, "capacity"], 1.5), (["exits", 0, "width"], 1e300),
    (["exits", 0, "offset"], -5), (["objects", 0, "id"], -1), (["objects", 0, "id"], 10**30),
    (["objects", 0, "id"], 2.5), (["objects", 0, "center"], [1]), (["objects", 0, "center"], [1e300, 1e300]),
    (["objects", 0, "size"], [0, 1]), (["objects", 0, "size"], [1e7, 1e7]), (["objects", 0, "yaw"], "0"),
    (["objects", 0], "object"), (["objects"], [{}] * 3), (["objects"], [inst["objects"][0]] * 300),
    (["name"], "x" * 20_000_000), (["objects", 0, "bad\nkey"], 1),
]
for i, (path, value) in enumerate(instance_cases):
    doc = mutate(inst, path, None, delete=True) if value is DEL else mutate(inst, path, value)
    put("inst-%03d.json" % i, json.dumps(doc))
text = json.dumps(inst)
raw = {
    "empty": "", "null": "null", "array": "[]", "object": "{}", "number": "1", "string": '"x"',
    "deep-array": "[" * 100000 + "]" * 100000, "deep-object": '{"a":' * 100000 + "1" + "}" * 100000,
    "deep-unclosed": "[" * 200000, "trailing": text + " x", "two-docs": text + text,
    "comment": "// c\n" + text, "truncated": text[: len(text) // 2], "nul": text[:10] + "\0" + text[10:],
    "bad-utf8": b'{"format": "mrcr-instance/1", "name": "\xff\xfe"}',
    "dup-key": text.replace('"radius"', '"radius": 0.3, "radius"', 1),
    "dup-top": text[:-1] + ', "name": "again"}', "overflow": text.replace('"max_speed": ', '"max_speed": 1e999', 1),
    "neg-overflow": text.replace('"yaw": ', '"yaw": -1e999', 1), "big-int": text.replace('"id": 0', '"id": 123456789012345678901234567890', 1),
    "control": text.replace('"name": "', '"name": "\\u0000\\u001b[31m', 1), "lone-surrogate": text.replace('"name": "', '"name": "\\ud800', 1),
}
for k, v in raw.items():
    put("inst-raw-%s.json" % k, v)

plan_cases = [
    (["format"], "mrcr-plan/0"), (["status"], "bogus"), (["status"], "solved\nmrcr: error: x"),
    (["robots"], 10**20), (["robots"], -3), (["makespan"], None), (["makespan"], "1"), (["trips"], {}),
    (["trips", 0, "robot"], 99), (["trips", 0, "object"], 10**9), (["trips", 0, "path"], [[0, 0]]),
    (["trips", 0, "path"], "x"), (["trips", 0, "drop"], [1]), (["trips", 0, "lift"], None),
    (["trips", 0, "extra"], 1), (["stats"], []), (["planner"], "p" * 10_000_000), (["instance"], 5),
    (["lower_bound"], "inf"), (["trips"], [plan["trips"][0]] * 5000),
]
for i, (path, value) in enumerate(plan_cases):
    put("plan-%03d.json" % i, json.dumps(mutate(plan, path, value)))
ptext = json.dumps(plan)
for k, v in {"deep": "[" * 100000 + "]" * 100000, "deep-stats": ptext.replace('"stats": {', '"stats": {"a":' + "[" * 100000 + "]" * 100000 + ",", 1),
             "dup": ptext.replace('"makespan"', '"makespan": 1, "makespan"', 1),
             "overflow": ptext.replace('"makespan": ', '"makespan": 1e400', 1), "empty": "", "truncated": ptext[:100]}.items():
    put("plan-raw-%s.json" % k, v)

cfg = {"families": [{"kind": "cluttered", "objects": [3], "seeds": [1]}], "robots": [2],
       "planners": ["greedy"], "time_limit_s": 20}
cfg_cases = [
    (["robots"], [65]), (["robots"], [0]), (["robots"], {"from": 1, "to": 2000000000}), (["robots"], [2, 2]),
    (["robots"], [10**20]), (["planners"], [{"name": "astar", "options": {"incumbent": "bogus"}}]),
    (["planners"], [{"name": "astar", "options": {"batch": 0}}]), (["planners"], [{"name": "mcts", "options": {"nope": 1}}]),
    (["planners"], [{"name": "greedy", "options": {"x": 1}}]), (["planners"], [{"name": "dp-pareto", "options": {"front_cap": 1000}}]),
    (["planners"], ["bogus"]), (["planners"], [{"name": "greedy", "options": {"a": [1]}}]),
    (["name"], "../../x"), (["name"], "a/b"), (["name"], ""), (["name"], "a\nb"), (["name"], ".."), (["name"], "x" * 5000),
    (["time_limit_s"], 1e300), (["time_limit_s"], -1), (["time_limit_s"], "10"), (["memory_limit_mb"], 0),
    (["memory_limit_mb"], 10**15), (["threads"], 100000), (["repetitions"], 10**9), (["grace_s"], 1e300),
    (["families", 0, "objects"], [100000]), (["families", 0, "objects"], {"from": 1, "to": 10**9}),
    (["families", 0, "seeds"], [-1]), (["families", 0, "kind"], "messy"), (["families", 0, "exit"], "door"),
    (["families"], []), (["unknown"], 1), (["instances_dir"], "/nonexistent/dir"), (["instances_dir"], "base.json"),
]
for i, (path, value) in enumerate(cfg_cases):
    put("cfg-%03d.json" % i, json.dumps(mutate(cfg, path, value)))
ctext = json.dumps(cfg)
for k, v in {"deep": "[" * 100000 + "]" * 100000, "dup": ctext.replace('"robots"', '"robots": [1], "robots"', 1),
             "overflow": ctext.replace('"time_limit_s": 20', '"time_limit_s": 1e400'), "empty": "", "array": "[]"}.items():
    put("cfg-raw-%s.json" % k, v)

good = '{"sweep": "s", "run": "r%d", "status": "solved"}'
res = {
    "deep-middle": good % 1 + "\n" + "[" * 100000 + "]" * 100000 + "\n" + good % 2 + "\n",
    "dup-key": '{"sweep": "s", "run": "a", "run": "b"}\n' + good % 2 + "\n",
    "not-object": "[1]\n" + good % 2 + "\n", "run-number": '{"sweep": "s", "run": 1}\n' + good % 2 + "\n",
    "no-sweep": '{"run": "a"}\n' + good % 2 + "\n", "twice": good % 1 + "\n" + good % 1 + "\n",
    "bad-utf8": b'{"sweep": "s", "run": "\xff"}\n' + (good % 2 + "\n").encode(),
    "overflow": '{"sweep": "s", "run": "a", "x": 1e999}\n' + good % 2 + "\n",
    "garbage-middle": good % 1 + "\nnot json\n" + good % 2 + "\n",
    "newline-run": '{"sweep": "s", "run": "a\\nmrcr: error: forged"}\n' * 2,
}
put("good-results.jsonl", good % 1 + "\n" + good % 2 + "\n")
put("good-sweep.json", json.dumps(cfg))
for k, v in res.items():
    put("res-%s.jsonl" % k, v)
EOF

# --- special files ---------------------------------------------------------------------------
mkdir -p "$W/dir.json" "$W/outdir"
mkfifo "$W/fifo.json"
ln -s loop-b.json "$W/loop-a.json"; ln -s loop-a.json "$W/loop-b.json"
ln -s outdir "$W/link-to-dir"
ln -s /nonexistent/plan.json "$W/dangling.json"

for f in inst-*.json; do
  run 2 "instance $f" -- "$B" solve "$f" --robots 2 -o "$T/scratch/plan.json"
  rm -f "$T/scratch/plan.json"
done
for f in inst-raw-deep-array.json inst-raw-dup-key.json inst-raw-overflow.json inst-004.json; do
  run 2 "inspect $f" -- "$B" inspect "$f"
  run 2 "render $f" -- "$B" render "$f" -o "$T/scratch/x.svg"
done
for f in dir.json fifo.json loop-a.json missing.json /dev/zero /proc/self/mem; do
  run 2 "instance path $f" -- "$B" solve "$f" -o "$T/scratch/plan.json"
done
for f in plan-*.json; do run "1|2" "plan $f" -- "$B" validate base.json "$f"; done
for f in cfg-*.json; do run 2 "sweep config $f" -- "$B" sweep "$f" -o "$T/scratch/sweep-out"; done
for f in cfg-012.json cfg-013.json; do run 2 "sweep config $f, default folder" -- "$B" sweep "$f"; done
for f in res-*.jsonl; do
  run 2 "report $f" -- "$B" report "$f"
  run 2 "merge $f" -- "$B" merge -o "$T/scratch/merged.jsonl" "$f"
done

# --- command-line options --------------------------------------------------------------------
S=("$B" solve base.json -o "$T/scratch/plan.json")
while IFS= read -r line; do
  # shellcheck disable=SC2086 # each line is a list of arguments
  run 2 "option $line" -- "${S[@]}" $line
done <<'EOF'
--robots 0
--robots -1
--robots 65
--robots 1e3
--robots 2.5
--robots abc
--robots 99999999999999999999
--time-limit 0
--time-limit -1
--time-limit nan
--time-limit inf
--time-limit 1e400
--time-limit 12abc
--time-limit 1e12
--memory-limit -1
--memory-limit nan
--memory-limit inf
--threads 0
--threads 100000
--seed -1
--seed 1.5
--seed 18446744073709551616
--t1 abc
--t1 -5
--t1 nan
--t1 0
--t1 12abc
--option =x
--option novalue
--option x=1
--planner bogus
--planner astar --option incumbent=bogus
--planner astar --option batch=0
--planner astar --option heuristic=nope
--planner mcts --option iterations=-1
--planner dp-pareto --option front_cap=999
--planner dp --option motion=teleport
--lookahead maybe
--planner greedy --option a=1 --option a=2
EOF
run 2 "option with a newline" -- "${S[@]}" --option $'a\nmrcr: error: forged=1'
run 2 "planner with a newline" -- "${S[@]}" --planner $'greedy\nmrcr: error: forged'
run 2 "planner name of 100 kB" -- "${S[@]}" --planner "$(head -c 100000 /dev/zero | tr '\0' x)"
for args in "--objects 0" "--objects 100000" "--size nan" "--size 1e9" "--seed -4" "--kind messy"; do
  # shellcheck disable=SC2086
  run 2 "generate $args" -- "$B" generate $args -o "$T/scratch/g.json"
done
for args in "--jobs 0" "--max-array 0" "--shard 5/2" "--shard abc" "--shard -1/2" "--jobs 1e9"; do
  # shellcheck disable=SC2086
  run 2 "sweep $args" -- "$B" sweep good-sweep.json $args -o "$T/scratch/sweep-out"
done

# --- output paths ----------------------------------------------------------------------------
run 2 "-o FIFO" -- "$B" solve base.json -o fifo.json
run 2 "-o directory" -- "$B" solve base.json -o outdir
run 2 "-o link to a directory" -- "$B" solve base.json -o link-to-dir
run 2 "-o dangling link into a missing folder" -- "$B" solve base.json -o dangling.json
run 2 "-o link loop" -- "$B" solve base.json -o loop-a.json
run 2 "-o empty" -- "$B" solve base.json -o ""
run 2 "-o missing folder" -- "$B" solve base.json -o no/such/dir/plan.json
run 2 "generate -o FIFO" -- "$B" generate -o fifo.json
run 2 "render -o directory" -- "$B" render base.json base-plan.json -o outdir
run 2 "merge -o directory" -- "$B" merge -o outdir good-results.jsonl
run 0 "-o /dev/null" -- "$B" solve base.json -o /dev/null
[ -c /dev/null ] || { failed=$((failed + 1)); echo "FAIL [-o /dev/null]: /dev/null is no longer a device"; }
[ -p "$W/fifo.json" ] || { failed=$((failed + 1)); echo "FAIL [fifo]: the FIFO was replaced"; }

left=$(find "$W" "$T/scratch" -name '*.tmp*' | head -3)
[ -z "$left" ] || { failed=$((failed + 1)); echo "FAIL [temporaries]: left behind: $left"; }
echo "hostile-pass: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
