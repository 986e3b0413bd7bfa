"""Per-call overhead of lvdot.Pipeline.add_lidar over the C++ stage, on 20,000-point scans.

Each add_lidar call is timed around the Python call and, inside, around the C++
Pipeline::process it makes (Pipeline.last_process_seconds): the difference is the
binding's cost (argument checks, the copy into the pipeline's cloud, the GIL, the frames
made into dicts). The odometry runs ahead of the scans, so each scan is processed inside
its own add_lidar call. Prints the medians.

Usage: PYTHONPATH=build/python python3 python/bench/bench_add_lidar.py [--scans N] [--mode lidar]
"""

import argparse
import math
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


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scans", type=int, default=200)
    ap.add_argument("--mode", default="lidar")
    args = ap.parse_args()
    rng = np.random.default_rng(7)
    scans = [scene_scan(i * 0.1, rng) for i in range(args.scans)]
    pipeline = lvdot.Pipeline(mode=args.mode)
    odom_t = 0.0
    call, inner, frames_out = [], [], []
    for i, points in enumerate(scans):
        stamp = 100.0 + i * 0.1
        while odom_t <= i * 0.1 + 0.02:  # the pose after the scan is known: it runs at once
            pipeline.add_odometry(100.0 + odom_t, [0.0, 0.0, BODY_Z], [0.0, 0.0, 0.0, 1.0])
            odom_t = round(odom_t + 0.01, 6)
        start = time.perf_counter()
        frames = pipeline.add_lidar(stamp, points)
        call.append(time.perf_counter() - start)
        frames_out += frames
        inner.append(pipeline.last_process_seconds())
        if i >= 5 and not frames:
            raise SystemExit(f"scan {i}: no frame out (the pose did not run ahead)")
    # The input side alone: scans given before any pose, so the C++ call only queues them
    # and no frame comes out (the argument checks, the copy into a cloud, the GIL).
    queued = lvdot.Pipeline(mode=args.mode)
    input_side = []
    for i, points in enumerate(scans[:50]):
        start = time.perf_counter()
        queued.add_lidar(100.0 + i * 0.1, points)
        input_side.append(time.perf_counter() - start - queued.last_process_seconds())
    obstacles = statistics.median(len(f["obstacles"]) for f in frames_out)
    warm = slice(10, None)  # the first scans fill the tracker
    over = [c - p for c, p in zip(call[warm], inner[warm])]
    ratio = [(c - p) / p for c, p in zip(call[warm], inner[warm])]
    med = statistics.median
    print(f"{len(call[warm])} scans of {scans[0].shape[0]} points, mode {args.mode}")
    print(f"add_lidar call        median {1e3 * med(call[warm]):8.3f} ms")
    print(f"C++ Pipeline::process median {1e3 * med(inner[warm]):8.3f} ms")
    print(f"overhead              median {1e3 * med(over):8.3f} ms = {100 * med(ratio):.2f} % "
          f"of the C++ stage")
    print(f"  of which the input  median {1e3 * med(input_side):8.3f} ms = "
          f"{100 * med(input_side) / med(inner[warm]):.2f} % (checks, copy, GIL); the rest is "
          f"the frame made into dicts ({obstacles:.0f} obstacles with predicted paths)")


if __name__ == "__main__":
    main()
