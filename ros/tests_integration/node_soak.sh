#!/usr/bin/env bash
# The node soak (issue 15): a simulated office bag of SECONDS (600) played at 1x through a
# private roscore into lvdot_node (fused, 2D boxes replayed), the camera stopping for
# GAP_LENGTH (20) s at GAP_START (300) s: the bag is played in three parts, the middle one
# with only the LiDAR and odometry, and the gap's 2D boxes are dropped. Checks that every
# scan of the gap still gives a frame (LiDAR-only), that people are labelled again soon after
# the camera returns (the 2D boxes are fused again), that the latency seen from outside the
# node (lvdot_listen: receipt on the bag's clock minus stamp) returns to its level, and that
# the node's peak memory at the end is within 1.2x of its resident size a minute in.
# Run by hand; the default takes about 11 minutes.
# Usage: node_soak.sh LVDOT LVDOT_NODE LVDOT_LISTEN [SECONDS [GAP_START [GAP_LENGTH]]]
#   LVDOT_SOAK_SIM=DIR reuses a simulated folder (scene.bag, det2d.jsonl) of that length.
set -euo pipefail
lvdot=$1 node=$2 listen=$3
seconds=${4:-600} gap_start=${5:-300} gap_length=${6:-20}
export LVDOT_IT_NAME=node_soak
source "$(dirname "$0")/roscore_env.sh"
start_roscore

sim=${LVDOT_SOAK_SIM:-$tmp/sim}
[ -f "$sim/scene.bag" ] ||
  "$lvdot" sim --scenario office --seed 1 --duration "$seconds" --out "$sim" >/dev/null
t0=$(rosbag info -y -k start "$sim/scene.bag")  # what rosbag play's -s counts from
# The 2D boxes of the gap go with the camera.
"$py" - "$sim/det2d.jsonl" "$tmp/det2d.jsonl" "$t0" "$gap_start" "$gap_length" <<'PY'
import json, sys
src, dst = sys.argv[1], sys.argv[2]
t0, start, length = map(float, sys.argv[3:])
with open(dst, "w") as out:
    for line in open(src):
        if not start <= json.loads(line)["stamp"] - t0 < start + length:
            out.write(line)
PY
wait_roscore
rosparam set /use_sim_time true
"$listen" "$tmp/tracks.jsonl" 5 60 "$tmp/latency.txt" >"$tmp/listen.log" 2>&1 &
listen_pid=$!
pids+=($listen_pid)
"$node" _det2d:="$tmp/det2d.jsonl" _mode:=fused >"$tmp/node.log" 2>&1 &
node_pid=$!
pids+=($node_pid)
wait_node
sleep 1.5
# The node's resident size a minute into the bag (a quarter in, for a bag under 4 minutes).
early=$((seconds < 240 ? seconds / 4 : 60))
( sleep "$early"; grep VmRSS "/proc/$node_pid/status" | awk '{print $2}' >"$tmp/rss_early" ) &
gap_end=$((gap_start + gap_length))
play() { rosbag play -q --clock --hz 1000 "$@" >>"$tmp/play.log" 2>&1 || fail "rosbag play $*"; }
play -u "$gap_start" "$sim/scene.bag"
play -s "$gap_start" -u "$gap_length" "$sim/scene.bag" --topics /livox/lidar /odom
play -s "$gap_end" "$sim/scene.bag"
sleep 1.0
peak=$(grep VmHWM /proc/$node_pid/status | awk '{print $2}')
stop "$node_pid"
for i in $(seq 80); do kill -0 "$listen_pid" 2>/dev/null || break; sleep 0.1; done
stop "$listen_pid"
rss_early=$(cat "$tmp/rss_early" 2>/dev/null || echo 0)
grep "lvdot_node" "$tmp/node.log" | sed 's/^\[ INFO\] \[[0-9.]*\]: //' | grep -E "silent|resumed|quiet" || true

"$py" - "$tmp/tracks.jsonl" "$tmp/latency.txt" "$t0" "$gap_start" "$gap_length" "$seconds" \
  "$early" "$rss_early" "$peak" <<'PY'
import json, statistics, sys
tracks, latency = sys.argv[1], sys.argv[2]
t0, start, length, seconds, early, rss_early, peak = map(float, sys.argv[3:])
frames = [json.loads(l) for l in open(tracks)]
lat = [tuple(map(float, l.split())) for l in open(latency)]
rel = lambda s: s - t0
end = start + length
in_gap = [f for f in frames if start <= rel(f["stamp"]) < end]
scans = int(round(length * 10))  # the simulated LiDAR's 10 Hz
person_after = [rel(f["stamp"]) - end for f in frames
                if rel(f["stamp"]) >= end and any(o["person"] for o in f["obstacles"])]
person_late_gap = [f for f in in_gap if rel(f["stamp"]) >= start + 5 and
                   any(o["person"] for o in f["obstacles"])]
def window(a, b):
    v = sorted(ms for s, ms in lat if a <= rel(s) < b)
    return (statistics.median(v), v[int(0.95 * (len(v) - 1))], len(v)) if v else (0, 0, 0)
before, during, after = window(early, start), window(start, end), window(end + 5, seconds)
print(f"node_soak: {len(frames)} frames over {seconds:.0f} s; gap {start:.0f}-{end:.0f} s: "
      f"{len(in_gap)} frames for {scans} scans, {len(person_late_gap)} of them with a person "
      f"5 s into the gap")
first = min(person_after) if person_after else float("nan")
print(f"node_soak: first person label {first:.2f} s after the camera returned")
for name, (med, p95, n) in (("before", before), ("during", during), ("after", after)):
    print(f"node_soak: latency {name} the gap: median {med:.1f} ms, p95 {p95:.1f} ms ({n} frames)")
print(f"node_soak: resident memory {early:.0f} s in {rss_early / 1024:.1f} MB, "
      f"peak at the end {peak / 1024:.1f} MB ({peak / max(rss_early, 1):.2f}x)")
checks = [
    ("a frame for every scan of the gap", len(in_gap) >= scans - 1),
    ("people labelled again within 3 s of the camera's return", first <= 3.0),
    ("latency after the gap back to its level (median within 1.5x + 5 ms)",
     after[0] <= 1.5 * before[0] + 5.0),
    ("peak memory within 1.2x of the early resident size", peak <= 1.2 * rss_early),
]
for name, ok in checks:
    print("node_soak:", "ok  " if ok else "FAIL", name)
sys.exit(0 if all(ok for _, ok in checks) else 1)
PY
echo "node_soak: PASS"
