"""Wall time of `python3 -m lvdot.batch` against `lvdot run` on the same bags one after another.

Both sides are whole commands timed from outside (process start to exit), on the same bags
with the same work: `lvdot run --bag B --det2d B's det2d.jsonl --out DIR` per bag, one
after another, against one `python3 -m lvdot.batch BAGS --out DIR --workers N`. The bags
are linked into folders of their own without their truth.json, so the batch does not score
them either (`lvdot run` does not). Rounds alternate which side goes first, since the
machine's load drifts; each round checks that both sides wrote the same tracks.jsonl.
As a reference for what two cores give here, a third side runs the same `lvdot run`
commands as N streams of processes side by side (bags dealt round-robin), no Python.
Prints each round, the medians and the load average.

Usage: PYTHONPATH=build/python python3 python/bench/bench_batch.py [--lvdot build/lvdot]
    [--bags DIR] [--rounds 3] [--workers 2] [-- extra lvdot.batch arguments]
DIR holds the bags, one folder each (scene.bag, det2d.jsonl); missing, it is made with
`lvdot sim --scenario S --seed 1 --duration 20` for office, corridor, crowd, moving_robot.
"""

import argparse
import filecmp
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import threading
import time

SCENARIOS = ("office", "corridor", "crowd", "moving_robot")


def make_bags(lvdot, folder):
    for s in SCENARIOS:
        out = os.path.join(folder, s)
        if not os.path.isfile(os.path.join(out, "scene.bag")):
            subprocess.run([lvdot, "sim", "--scenario", s, "--seed", "1", "--duration", "20",
                            "--out", out], check=True, capture_output=True)
    return [os.path.join(folder, s) for s in SCENARIOS]


def linked(folders, work):
    """Each bag and its det2d.jsonl linked into WORK/<name>/, without truth.json."""
    bags = []
    for folder in folders:
        dest = os.path.join(work, "bags", os.path.basename(folder))
        os.makedirs(dest)
        for name in ("scene.bag", "det2d.jsonl"):
            os.symlink(os.path.abspath(os.path.join(folder, name)), os.path.join(dest, name))
        bags.append(os.path.join(dest, "scene.bag"))
    return bags


def timed(cmd, **kwargs):
    start = time.monotonic()
    done = subprocess.run(cmd, capture_output=True, text=True, **kwargs)
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(cmd)}: exit {done.returncode}\n{done.stderr}")
    return time.monotonic() - start, done


def run_each(lvdot, bags, out):
    for bag in bags:
        folder = os.path.dirname(bag)
        timed([lvdot, "run", "--bag", bag, "--det2d", os.path.join(folder, "det2d.jsonl"),
               "--out", os.path.join(out, os.path.basename(folder) + "_scene")])


def sequential(lvdot, bags, out):
    start = time.monotonic()
    run_each(lvdot, bags, out)
    return time.monotonic() - start


def streams(lvdot, bags, out, n):
    """The same commands as n streams side by side (bag i in stream i mod n)."""
    start = time.monotonic()
    threads = [threading.Thread(target=run_each, args=(lvdot, bags[i::n], out)) for i in range(n)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return time.monotonic() - start


def batch(bags, out, workers, extra):
    seconds, done = timed([sys.executable, "-m", "lvdot.batch", *bags, "--out", out,
                           "--workers", str(workers), *extra])
    started = [l for l in done.stderr.splitlines() if "started in" in l]
    return seconds, started[0].split(": ", 1)[1] if started else ""


def load():
    return os.getloadavg()[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lvdot", default="build/lvdot", help="the lvdot command")
    ap.add_argument("--bags", help="folder of bag folders (made when missing)")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("extra", nargs="*", help="more lvdot.batch arguments (after --)")
    args = ap.parse_args()
    work = tempfile.mkdtemp(prefix="lvdot_bench_batch_")
    try:
        folders = make_bags(args.lvdot, args.bags or os.path.join(work, "sim"))
        bags = linked(folders, work)
        print(f"{len(bags)} bags ({', '.join(os.path.basename(f) for f in folders)}), "
              f"--workers {args.workers} {' '.join(args.extra)}")
        print("round  first       sequential  batch   batch/seq  streams/seq  load   "
              "(batch's start-up)")
        seq_s, batch_s, ratios, stream_ratios, loads = [], [], [], [], []
        for r in range(args.rounds):
            seq_out, batch_out = os.path.join(work, f"seq{r}"), os.path.join(work, f"batch{r}")
            load_before = load()
            if r % 2 == 0:
                s = sequential(args.lvdot, bags, seq_out)
                b, started = batch(bags, batch_out, args.workers, args.extra)
            else:
                b, started = batch(bags, batch_out, args.workers, args.extra)
                s = sequential(args.lvdot, bags, seq_out)
            p = streams(args.lvdot, bags, os.path.join(work, f"streams{r}"), args.workers)
            loads.append((load_before + load()) / 2)
            for name in sorted(os.listdir(seq_out)):
                if not filecmp.cmp(os.path.join(seq_out, name, "tracks.jsonl"),
                                   os.path.join(batch_out, name, "tracks.jsonl"), shallow=False):
                    raise SystemExit(f"round {r + 1}: {name}: tracks.jsonl differ")
            seq_s.append(s)
            batch_s.append(b)
            ratios.append(b / s)
            stream_ratios.append(p / s)
            first = "sequential" if r % 2 == 0 else "batch"
            print(f"{r + 1:5d}  {first:10s}  {s:8.2f} s  {b:5.2f} s  {b / s:8.2f}×  "
                  f"{p / s:10.2f}×  {loads[-1]:4.1f}   {started}")
            for folder in (seq_out, batch_out, os.path.join(work, f"streams{r}")):
                shutil.rmtree(folder)
        med = statistics.median
        print(f"medians: sequential {med(seq_s):.2f} s, batch {med(batch_s):.2f} s, "
              f"batch/sequential {med(ratios):.2f}× (rounds' ratios), {args.workers} streams of "
              f"lvdot run {med(stream_ratios):.2f}×, load average {med(loads):.1f}; "
              "tracks.jsonl identical in every round")
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
