"""Per-call overhead of lvdot.Pipeline.add_lidar over the C++ stage, on 20,000-point scans.

Each add_lidar call is timed around the Python call and, inside, around the C++
Pipeline::process it makes (Pipeline.last_process_seconds): the difference is the
binding's cost (argument checks, the copy into the pipeline's cloud, the GIL, the frames
made into dicts), and freeing the dicts when the caller drops them is added to it. The
odometry runs ahead of the scans, so each scan is processed inside its own add_lidar call.

Two ways of using the frames, each on a fresh Pipeline, alternated over --rounds:
- stream: each call's frames are read and dropped (a planner, a live node);
- keep: every frame is kept (a recorder): Python's heap grows by the frames' objects, and
  its new pages cost page faults (20-24 a frame here, about 0.3 ms) in the call.
Prints each round's medians and the median of the rounds.

Usage: PYTHONPATH=build/python python3 python/bench/bench_add_lidar.py [--scans N]
    [--rounds N] [--mode lidar]
"""

import argparse
import math
import resource
import statistics
import time

import numpy as np

import lvdot

BODY_Z = 1.0


def scene_scan(t, rng, n=20000):
    """A 10 × 8 m room (walls), a cart and three walkers, as LiDAR-frame float32 points."""
    parts = []
    walls = n // 2
    side = rng.integers(0, 4, walls)
    u = rng.uniform(-1, 1, walls)
    x = np.where(side < 2, 5.0 * u, np.where(side == 2, -5.0, 5.0))
    y = np.where(side < 2, np.where(side == 0, -4.0, 4.0), 4.0 * u)
    parts.append(np.stack([x, y, rng.uniform(0.0, 2.5, walls)], 1))
    per = (n - walls) // 4
    for k, (x0, y0, vx, vy) in enumerate([(-3, -2, 1.0, 0.3), (2, 2, -0.8, 0), (0, -3, 0, 0.9)]):
        a = rng.uniform(0, 2 * math.pi, per)
        cx, cy = x0 + vx * t, y0 + vy * t
        parts.append(np.stack([cx + 0.25 * np.cos(a), cy + 0.25 * np.sin(a),
                               rng.uniform(0.05, 1.75, per)], 1))
    rest = n - walls - 3 * per
    parts.append(np.stack([rng.uniform(1.0, 1.8, rest), rng.uniform(-1.5, -1.0, rest),
                           rng.uniform(0.0, 0.9, rest)], 1))
    pts = np.concatenate(parts)
    pts[:, 2] -= BODY_Z
    return pts.astype(np.float32)


def page_faults():
    return resource.getrusage(resource.RUSAGE_SELF).ru_minflt


def run(scans, mode, keep):
    """One pass over the scans; per call: (call, C++ stage, overhead, free, page faults)."""
    pipeline = lvdot.Pipeline(mode=mode)
    odom_t = 0.0
    rows, kept, obstacles = [], [], []
    for i, points in enumerate(scans):
        stamp = 100.0 + i * 0.1
        while odom_t <= i * 0.1 + 0.02:  # the pose after the scan is known: it runs at once
            pipeline.add_odometry(100.0 + odom_t, [0.0, 0.0, BODY_Z], [0.0, 0.0, 0.0, 1.0])
            odom_t = round(odom_t + 0.01, 6)
        faults = page_faults()
        start = time.perf_counter()
        frames = pipeline.add_lidar(stamp, points)
        call = time.perf_counter() - start
        faults = page_faults() - faults
        inner = pipeline.last_process_seconds()
        if i >= 5 and not frames:
            raise SystemExit(f"scan {i}: no frame out (the pose did not run ahead)")
        obstacles += [len(f["obstacles"]) for f in frames]
        if keep:
            kept += frames
        start = time.perf_counter()
        del frames  # stream: the dicts are freed here
        free = time.perf_counter() - start
        rows.append((call, inner, call - inner + free, free, faults))
    return rows[10:], statistics.median(obstacles)  # the first scans fill the tracker


def input_side(scans, mode):
    """Scans given before any pose: the C++ call only queues them and no frame comes out
    (the argument checks, the copy into a cloud, the GIL)."""
    queued = lvdot.Pipeline(mode=mode)
    out = []
    for i, points in enumerate(scans[:50]):
        start = time.perf_counter()
        queued.add_lidar(100.0 + i * 0.1, points)
        out.append(time.perf_counter() - start - queued.last_process_seconds())
    return statistics.median(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scans", type=int, default=200)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--mode", default="lidar")
    args = ap.parse_args()
    rng = np.random.default_rng(7)
    scans = [scene_scan(i * 0.1, rng) for i in range(args.scans)]
    med = statistics.median
    print(f"{args.scans - 10} scans of {scans[0].shape[0]} points a round, mode {args.mode}; "
          "medians over the calls, ms")
    print("round  use      call  C++ stage  overhead  (free)  faults  overhead/C++")
    ratios = {"stream": [], "keep": []}
    for r in range(args.rounds):
        for use in ("stream", "keep"):
            rows, obstacles = run(scans, args.mode, use == "keep")
            call, inner, over, free, faults = (med(c) for c in zip(*rows))
            ratio = med(row[2] / row[1] for row in rows)
            ratios[use].append(ratio)
            print(f"{r + 1:5d}  {use:6s} {1e3 * call:6.3f}  {1e3 * inner:9.3f}  "
                  f"{1e3 * over:8.3f}  {1e3 * free:6.3f}  {faults:6.0f}  {100 * ratio:10.2f} %")
    for use in ("stream", "keep"):
        print(f"{use}: overhead {100 * med(ratios[use]):.2f} % of the C++ stage (median of "
              f"{args.rounds} rounds)")
    inp = input_side(scans, args.mode)
    print(f"input side alone (checks, copy, GIL): {1e3 * inp:.3f} ms; frames of "
          f"{obstacles:.0f} obstacles with predicted paths")


if __name__ == "__main__":
    main()
