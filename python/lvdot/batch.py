"""Many bags through ``lvdot run`` at once, on a Dask distributed cluster.

    python3 -m lvdot.batch BAG... --out DIR [--workers N] [--processes] [--scheduler ADDRESS]
        [--det2d-name det2d.jsonl] [--mode MODE] [--config FILE]

Each bag is one task. Without --scheduler, N local workers run them: threads of this
process under Dask's threaded scheduler (the C++ code releases the GIL), or with
--processes a dask.distributed local cluster of worker processes. With --scheduler, the
dask.distributed cluster at ADDRESS (``dask-scheduler`` and ``dask-worker ADDRESS`` on
each machine: the bags, DIR and lvdot must be at the same paths on every machine). Each
bag's output goes to ``DIR/<bag's folder name>_<bag file stem>/`` — tracks.jsonl,
timing.json and summary.json, as ``lvdot run --bag BAG --out that-folder`` writes them
(the same code). A det2d file (--det2d-name) beside a bag is replayed as its 2D boxes
(``--det2d``). When truth.json lies beside bags, their metrics and all of them combined
go to DIR/metrics.json and a table is printed. A bag that fails is reported with its error
and does not stop the others; the exit code is 1 when some failed.
"""

import time

_STARTED = time.monotonic()  # the start-up (imports, workers) is reported

import argparse
import json
import os
import sys
from concurrent.futures import ThreadPoolExecutor

import lvdot
from lvdot import _lvdot


def output_name(bag):
    """``<bag's folder name>_<bag file stem>`` (a rosbag2 folder: its parent's and its own)."""
    path = os.path.abspath(bag).rstrip(os.sep)
    folder = os.path.basename(os.path.dirname(path))
    stem = os.path.basename(path)
    if not os.path.isdir(path):
        stem = os.path.splitext(stem)[0]
    return f"{folder}_{stem}"


def run_one(bag, out, det2d, mode, config_values):
    """One bag, on a worker: ``lvdot run`` into `out`. Never raises: errors are returned."""
    start = time.monotonic()
    result = {"bag": bag, "out": out, "error": None, "frames": 0}
    try:
        config = None if config_values is None else lvdot.Config._from_values(config_values)
        raw = _lvdot.run_bag_raw(bag, det2d, mode, lvdot._config_text(config), out, False, False)
        result["error"] = raw["error"]
        result["frames"] = raw["summary"].get("frames_out", 0)
    except Exception as e:  # a bag that cannot be opened, a det2d file that cannot be read
        result["error"] = f"{bag}: {e}"
    result["seconds"] = time.monotonic() - start
    return result


class ProgressBar:
    """Bags done out of all on stderr: one redrawn line on a terminal, else a line per bag."""

    def __init__(self, total, stream=sys.stderr):
        self.total, self.done, self.failed = total, 0, 0
        self.stream, self.tty = stream, stream.isatty()
        self.start = time.monotonic()

    def update(self, result):
        self.done += 1
        self.failed += result["error"] is not None
        width = 30
        filled = int(width * self.done / max(self.total, 1) + 0.5)
        line = (f"[{'#' * filled}{'.' * (width - filled)}] {self.done}/{self.total} bags, "
                f"{self.failed} failed, {time.monotonic() - self.start:.1f} s")
        if self.tty:
            self.stream.write("\r" + line + ("\n" if self.done == self.total else ""))
        else:
            self.stream.write(f"{line}: {os.path.basename(result['out'])}\n")
        self.stream.flush()


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="python3 -m lvdot.batch",
                                 description="Runs `lvdot run` on many bags on a Dask cluster.")
    ap.add_argument("bags", nargs="+", metavar="BAG",
                    help="ROS1 bag, MCAP file, rosbag2 .db3 or folder")
    ap.add_argument("--out", required=True, metavar="DIR", help="output folder")
    ap.add_argument("--workers", type=int, default=2, metavar="N",
                    help="local workers (default 2)")
    ap.add_argument("--processes", action="store_true",
                    help="local workers as processes of a dask.distributed cluster (default: "
                         "threads of this process; the C++ code releases the GIL)")
    ap.add_argument("--scheduler", metavar="ADDRESS",
                    help="a running Dask scheduler (tcp://host:8786) instead of a local cluster")
    ap.add_argument("--det2d-name", default="det2d.jsonl", metavar="NAME",
                    help="2D boxes beside a bag replayed as its --det2d (default det2d.jsonl)")
    ap.add_argument("--mode", default="fused", help="lidar, camera or fused (default fused)")
    ap.add_argument("--config", metavar="FILE", help="YAML configuration read over the defaults")
    args = ap.parse_args(argv)
    if args.workers < 1:
        ap.error("--workers must be at least 1")
    if args.mode not in ("lidar", "camera", "fused"):
        ap.error(f"--mode: unknown mode {args.mode!r} (expected lidar, camera or fused)")
    return args


def plan(args):
    """The tasks: (bag, out folder, det2d or "", truth.json or None) per bag."""
    tasks, seen = [], {}
    for bag in args.bags:
        if not os.path.exists(bag):
            raise SystemExit(f"lvdot.batch: {bag}: no such file or folder")
        name = output_name(bag)
        if name in seen:
            raise SystemExit(f"lvdot.batch: {bag} and {seen[name]} would both write "
                             f"{os.path.join(args.out, name)}")
        seen[name] = bag
        # On a cluster the workers have other working folders: paths are made absolute.
        path = os.path.abspath(bag) if args.scheduler else bag
        folder = os.path.dirname(path)
        det2d = os.path.join(folder, args.det2d_name)
        truth = os.path.join(folder, "truth.json")
        out = os.path.join(os.path.abspath(args.out) if args.scheduler else args.out, name)
        tasks.append((path, out, det2d if os.path.isfile(det2d) else "",
                      truth if os.path.isfile(truth) else None))
    return tasks


def started(workers):
    print(f"lvdot.batch: {workers} started in {time.monotonic() - _STARTED:.2f} s",
          file=sys.stderr)


def run_threads(tasks, args, config, done):
    """The bags on threads of this process under Dask's threaded scheduler; done(result) is
    called on this thread as each bag finishes. Dask's local scheduler starts in no time;
    a dask.distributed cluster in this process cost about 2 s of start-up here (importing
    it and starting its scheduler and workers), a fifth of a batch of four 20 s bags."""
    import dask
    from dask.callbacks import Callback

    class Finished(Callback):
        def _posttask(self, key, result, dsk, state, worker_id):
            done(result)

    runs = [dask.delayed(run_one, pure=False)(bag, out, det2d, args.mode, config,
                                              dask_key_name=f"lvdot-{os.path.basename(out)}")
            for bag, out, det2d, _ in tasks]
    started(f"{args.workers} local worker thread(s)")
    with Finished():
        dask.compute(*runs, scheduler="threads", num_workers=args.workers)


def run_distributed(tasks, args, config, done):
    """The bags on a dask.distributed cluster: the one at --scheduler, or local worker
    processes (--processes; each imports lvdot and Dask first)."""
    from dask.distributed import Client, LocalCluster, as_completed

    if args.scheduler:
        client, cluster = Client(args.scheduler), None
    else:
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        started(f"{len(client.scheduler_info()['workers'])} worker(s) of {client.scheduler.address}")
        futures = [client.submit(run_one, bag, out, det2d, args.mode, config, pure=False,
                                 key=f"lvdot-{os.path.basename(out)}")
                   for bag, out, det2d, _ in tasks]
        for future in as_completed(futures):
            try:
                result = future.result()
            except Exception as e:  # the worker died (out of memory, killed)
                bag, out = next((b, o) for (b, o, _, _), f in zip(tasks, futures) if f is future)
                result = {"bag": bag, "out": out, "error": f"{bag}: worker failed: {e}",
                          "frames": 0, "seconds": 0.0}
            done(result)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    config = None
    if args.config:
        try:
            config = lvdot.load_config(args.config).to_dict()
        except (OSError, ValueError) as e:
            print(f"lvdot.batch: {e}", file=sys.stderr)
            return 2
    tasks = plan(args)
    os.makedirs(args.out, exist_ok=True)
    start = time.monotonic()
    # Each finished bag with a truth.json is scored here while the others still run (the
    # C++ scoring releases the GIL); the scores stay in C++ to be combined at the end.
    scoring = ThreadPoolExecutor(max_workers=1)
    scores, results = {}, {}
    truth_of = {out: truth for _, out, _, truth in tasks}
    bar = ProgressBar(len(tasks))

    def done(result):
        out = result["out"]
        results[out] = result
        if truth_of[out] and not result["error"]:
            scores[out] = scoring.submit(_lvdot.evaluate_run, truth_of[out],
                                         os.path.join(out, "tracks.jsonl"))
        bar.update(result)

    execute = run_distributed if args.scheduler or args.processes else run_threads
    execute(tasks, args, config, done)

    failed = [results[out] for _, out, _, _ in tasks if results[out]["error"]]
    for _, out, _, _ in tasks:
        r = results[out]
        state = f"error: {r['error']}" if r["error"] else f"{r['frames']} frames"
        print(f"{os.path.basename(out)}: {r['seconds']:.1f} s, {state}")
    runs = []
    for _, out, _, _ in tasks:
        if out in scores:
            try:
                runs.append((os.path.basename(out), scores[out].result()))
            except Exception as e:  # a truth.json that cannot be read
                print(f"lvdot.batch: {out}: not scored: {e}", file=sys.stderr)
    scoring.shutdown()
    if runs:
        combined = _lvdot.combine_runs(runs)
        metrics = {"runs": {name: run.metrics for name, run in runs}, "all": combined["all"]}
        with open(os.path.join(args.out, "metrics.json"), "w") as f:
            json.dump(metrics, f, indent=2)
            f.write("\n")
        print(combined["table"], end="")
        print(f"wrote {os.path.join(args.out, 'metrics.json')} ({len(runs)} bags scored)")
    wall = time.monotonic() - start
    print(f"lvdot.batch: {len(tasks)} bags in {wall:.1f} s, {len(failed)} failed")
    for r in failed:
        print(f"lvdot.batch: failed: {r['error']}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
