#!/usr/bin/env bash
# Integration test of lvdot_node: a simulated office bag played through a private roscore
# into the node, its /lvdot/obstacles recorded by lvdot_listen, scored against the truth and
# against `lvdot run` on the same bag.
# Usage: ros_integration.sh LVDOT LVDOT_NODE LVDOT_LISTEN   (LVDOT_KEEP=1 keeps the folder)
set -euo pipefail
lvdot=$1 node=$2 listen=$3
source "$(dirname "$0")/roscore_env.sh"
start_roscore

# While roscore starts (~4 s): the bag, and the reference run on it.
# LVDOT_IT_SIM_ARGS adds options, e.g. "--camera-rate 30" for a 30 Hz camera.
"$lvdot" sim --scenario office --seed 1 --duration 8 --out "$tmp/sim" ${LVDOT_IT_SIM_ARGS:-} >/dev/null
"$lvdot" run --bag "$tmp/sim/scene.bag" --det2d "$tmp/sim/det2d.jsonl" --out "$tmp/run" >/dev/null

wait_roscore

# The bag's clock for everyone, so that latency is receipt (or publication) minus stamp.
rosparam set /use_sim_time true
mkdir -p "$tmp/live"
"$listen" "$tmp/live/tracks.jsonl" 3 60 >"$tmp/listen.log" 2>&1 &
listen_pid=$!
pids+=($listen_pid)
"$node" _det2d:="$tmp/sim/det2d.jsonl" _mode:=fused >"$tmp/node.log" 2>&1 &
node_pid=$!
pids+=($node_pid)
wait_node
sleep 1.5  # rosbag play waits only 0.2 s for its subscribers

start=$(date +%s%N)
rosbag play -q --clock --hz 1000 "$tmp/sim/scene.bag" >"$tmp/play.log" 2>&1 ||
  fail "rosbag play failed"
echo "ros_integration: played the bag in $((($(date +%s%N) - start) / 1000000)) ms"
sleep 1.0                                     # let the node empty its queues
stop "$node_pid"                              # it flushes and publishes what it holds
for i in $(seq 60); do kill -0 "$listen_pid" 2>/dev/null || break; sleep 0.1; done  # idle exit
stop "$listen_pid"
grep -q "added latency" "$tmp/node.log" || fail "no latency summary in the node's log"
grep -q "query: [1-9][0-9]* obstacles, ordered" "$tmp/listen.log" ||
  fail "the service query gave no dynamic obstacles in order: $(grep query "$tmp/listen.log")"
grep query "$tmp/listen.log"
grep latency "$tmp/listen.log" || fail "no latency from lvdot_listen"
grep -q "stamp to publication" "$tmp/node.log" || fail "no stamp-to-publication latency in the log"
grep "lvdot_node" "$tmp/node.log" | sed 's/^\[ INFO\] \[[0-9.]*\]: //' | grep -E "messages|latency|^  *[a-z]" || true
grep -A8 "per-stage timing" "$tmp/node.log" | tail -n +2 || true

score() {  # score TRACKS → "F1@0.3 ID_SWITCHES"
  "$lvdot" eval --truth "$tmp/sim/truth.json" --tracks "$1" --json | "$py" -c '
import json, sys
d = json.load(sys.stdin)
t = [x for x in d["thresholds"] if abs(x["iou"] - 0.3) < 1e-9][0]
print(t["f1"], d["id_switches"])'
}
read -r run_f1 run_ids < <(score "$tmp/run/tracks.jsonl")
read -r live_f1 live_ids < <(score "$tmp/live/tracks.jsonl")
same=$("$py" - "$tmp/run/tracks.jsonl" "$tmp/live/tracks.jsonl" <<'PY'
import json, sys
def frames(path):  # the message has no acceleration: compare the rest
    out = [json.loads(line) for line in open(path)]
    for f in out:
        for o in f["obstacles"]:
            o.pop("acceleration", None)
    return out
a, b = frames(sys.argv[1]), frames(sys.argv[2])
print(sum(x == y for x, y in zip(a, b)))
PY
)
run_n=$(wc -l <"$tmp/run/tracks.jsonl")
live_n=$(wc -l <"$tmp/live/tracks.jsonl")
echo "ros_integration: lvdot run: $run_n frames, F1@0.3 $run_f1, $run_ids ID switches"
echo "ros_integration: live node: $live_n frames, F1@0.3 $live_f1, $live_ids ID switches;" \
  "$same frames identical to lvdot run's (acceleration aside)"

"$py" - "$run_n" "$live_n" "$run_f1" "$live_f1" "$live_ids" <<'PY' || exit 1
import sys
run_n, live_n, run_f1, live_f1, live_ids = map(float, sys.argv[1:])
checks = [
    ("live F1@0.3 >= 0.7", live_f1 >= 0.7),
    ("live ID switches <= 3", live_ids <= 3),
    ("frames within 5% of lvdot run", abs(live_n - run_n) <= 0.05 * run_n),
    ("F1@0.3 within 0.05 of lvdot run", abs(live_f1 - run_f1) <= 0.05),
]
bad = [name for name, ok in checks if not ok]
for name, ok in checks:
    print("ros_integration:", "ok  " if ok else "FAIL", name)
sys.exit(1 if bad else 0)
PY
echo "ros_integration: PASS"
