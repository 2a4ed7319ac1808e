#!/usr/bin/env bash
# The Slurm end-to-end test of the experiment runner: starts a single-node
# Slurm cluster on this machine (munge, slurmctld, slurmd on localhost), writes a small sweep's
# sbatch array + merge scripts with `mrcr sweep --emit-slurm`, submits them, waits for the merge
# job, and checks the merged results against the same sweep run locally: the same run ids, the
# same statuses, and equal makespans (the planners here are deterministic). Stops what it started.
#
# Usage: tools/scripts/slurm-test.sh [MRCR_BINARY]    (default build/release/mrcr; needs root or
# sudo, and installs slurm-wlm and munge with tools/scripts/install-deps.sh when missing)
# Facts of Debian 12's slurm-wlm 22.05 this relies on: /run/munge must be created by hand;
# SlurmctldHost must be `hostname -s`; without cgroups, ProctrackType=proctrack/linuxproc and
# TaskPlugin=task/none; no accounting storage, so job states come from squeue/scontrol, not sacct.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
mrcr=$(realpath "${1:-$root/build/release/mrcr}")
[ -x "$mrcr" ] || { echo "slurm-test: no mrcr binary at $mrcr (build it first)" >&2; exit 2; }
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo -n"
"$here/install-deps.sh" --with-slurm

start=$SECONDS
say() { echo "slurm-test [$((SECONDS - start)) s]: $*"; }
work=$(mktemp -d /tmp/mrcr-slurm.XXXXXX)
chmod 755 "$work"
host=$(hostname -s)
# Ports of our own, so a Slurm that already runs on this machine is left alone.
ctld_port=$((20000 + $$ % 20000))
slurmd_port=$((ctld_port + 1))
started_munged=0
munged_pid=/run/munge/mrcr-slurm-test.$$.pid
pids=()

cleanup() {
  local rc=$?
  for pid in "${pids[@]}"; do $SUDO kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do $SUDO kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
  if [ "$started_munged" = 1 ] && [ -f "$munged_pid" ]; then
    $SUDO kill "$(cat "$munged_pid")" 2>/dev/null || true
    $SUDO rm -f "$munged_pid"
  fi
  if [ "$rc" -ne 0 ]; then
    echo "slurm-test: FAILED (exit $rc); logs:" >&2
    for log in "$work"/*.log "$work"/slurm/logs/*.log; do
      [ -f "$log" ] && { echo "--- $log" >&2; tail -n 20 "$log" >&2; }
    done
  fi
  $SUDO rm -rf "$work"
  exit "$rc"
}
trap cleanup EXIT INT TERM

# --- munge: reuse a running munged, else start one on the default socket Slurm looks for.
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  $SUDO mkdir -p /run/munge /var/log/munge /var/lib/munge
  $SUDO chown munge:munge /run/munge /var/log/munge /var/lib/munge
  $SUDO chmod 755 /run/munge
  if [ ! -s /etc/munge/munge.key ]; then
    $SUDO sh -c 'dd if=/dev/urandom of=/etc/munge/munge.key bs=128 count=1 status=none'
    $SUDO chown munge:munge /etc/munge/munge.key
    $SUDO chmod 400 /etc/munge/munge.key
  fi
  # munged runs as munge, so its pid file goes where munge may write.
  $SUDO runuser -u munge -- munged --pid-file="$munged_pid" 2>"$work/munged.log" ||
    { cat "$work/munged.log" >&2; exit 1; }
  started_munged=1
  for _ in $(seq 50); do munge -n 2>/dev/null | unmunge >/dev/null 2>&1 && break; sleep 0.1; done
  munge -n | unmunge >/dev/null
fi
say "munge works"

# --- slurm.conf for one node: this machine, as `slurmd -C` sees it.
node=$(slurmd -C | head -n 1)
mkdir -p "$work/state" "$work/spool"
cat >"$work/slurm.conf" <<EOF
ClusterName=mrcrtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
MinJobAge=600
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=mrcr Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$work/slurm.conf"

$SUDO env SLURM_CONF="$SLURM_CONF" slurmctld -D -i -f "$SLURM_CONF" >"$work/slurmctld.out.log" 2>&1 &
pids+=($!)
$SUDO env SLURM_CONF="$SLURM_CONF" slurmd -D -f "$SLURM_CONF" >"$work/slurmd.out.log" 2>&1 &
pids+=($!)
for _ in $(seq 150); do
  state=$(sinfo -h -n "$host" -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || { echo "slurm-test: node $host did not become idle (state '$state')" >&2; exit 1; }
say "slurmctld and slurmd up, node $host idle"

# --- the sweep: 16 runs of two deterministic planners, grouped into at most 5 array tasks.
cat >"$work/sweep.json" <<EOF
{
  "name": "slurm-e2e",
  "description": "tools/scripts/slurm-test.sh: small sweep run on Slurm and locally",
  "families": [{"kind": "cluttered", "objects": [4, 5], "seeds": [1, 2]}],
  "robots": [1, 2],
  "planners": ["greedy", "crp-dp"],
  "time_limit_s": 30,
  "memory_limit_mb": 512
}
EOF
"$mrcr" sweep "$work/sweep.json" --emit-slurm "$work/slurm" -o "$work/cluster" --max-array 5 \
  >"$work/emit.json"
say "emitted: $(cat "$work/emit.json")"
submitted=$(bash "$work/slurm/submit.sh")
array=$(sed -n 's/.*array=\([0-9]*\).*/\1/p' <<<"$submitted")
merge=$(sed -n 's/.*merge=\([0-9]*\).*/\1/p' <<<"$submitted")
say "submitted array job $array and merge job $merge"

# The local twin meanwhile (the cluster's tasks use one core each; this waits its turn).
"$mrcr" sweep "$work/sweep.json" -o "$work/local" --jobs 1 >"$work/local.json"
say "local sweep done: $(cat "$work/local.json")"

for _ in $(seq 450); do
  [ -z "$(squeue -h -j "$array,$merge" -o %i 2>/dev/null)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h -j "$array,$merge" -o %i)" ] || { squeue >&2; echo "slurm-test: jobs still queued" >&2; exit 1; }
merge_state=$(scontrol show job "$merge" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
tasks_done=$(scontrol show job "$array" | grep -c "JobState=COMPLETED" || true)
tasks=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['tasks'])" "$work/emit.json")
say "array tasks completed: $tasks_done of $tasks; merge job: $merge_state"
[ "$merge_state" = COMPLETED ] || { echo "slurm-test: merge job ended $merge_state" >&2; exit 1; }
[ "$tasks_done" = "$tasks" ] || { echo "slurm-test: only $tasks_done of $tasks array tasks completed" >&2; exit 1; }

# --- compare: same runs, same statuses, same makespans.
python3 - "$work/cluster/results.jsonl" "$work/local/results.jsonl" <<'EOF'
import json, sys
def load(path):
    runs = {}
    for line in open(path):
        rec = json.loads(line)
        assert rec["run"] not in runs, f"{path}: run {rec['run']} twice"
        runs[rec["run"]] = rec
    return runs
cluster, local = load(sys.argv[1]), load(sys.argv[2])
assert set(cluster) == set(local), f"run ids differ: {sorted(set(cluster) ^ set(local))}"
assert len({r["sweep"] for r in cluster.values()} | {r["sweep"] for r in local.values()}) == 1
for run, c in cluster.items():
    l = local[run]
    assert c["status"] == l["status"], f"{run}: status {c['status']} on Slurm, {l['status']} locally"
    if c["makespan"] is None or l["makespan"] is None:
        assert c["makespan"] == l["makespan"], f"{run}: makespan {c['makespan']} vs {l['makespan']}"
    else:
        assert abs(c["makespan"] - l["makespan"]) <= 1e-9 * max(1.0, abs(l["makespan"])), \
            f"{run}: makespan {c['makespan']} on Slurm, {l['makespan']} locally"
statuses = {}
for r in cluster.values():
    statuses[r["status"]] = statuses.get(r["status"], 0) + 1
print(f"slurm-test: {len(cluster)} runs agree with the local sweep (statuses {statuses})")
EOF
say "passed"
