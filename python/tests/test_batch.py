"""python3 -m lvdot.batch: each bag's output as `lvdot run` writes it, failures reported."""

import json
import os
import shutil
import subprocess
import sys
import unittest

from fixtures import run_cli, sim, tmpdir

import lvdot.batch

# Measured, not compared: they differ between two runs of the same bag.
TIMES = ("wall_seconds", "read_seconds", "read_cpu_seconds", "realtime_factor")


def read(path, mode="rb"):
    with open(path, mode) as f:
        return f.read()


class BatchTest(unittest.TestCase):
    def test_output_name(self):
        self.assertEqual(lvdot.batch.output_name("/data/day1/run_3.bag"), "day1_run_3")
        self.assertEqual(lvdot.batch.output_name("day2/scene.mcap"), "day2_scene")

    def test_bags_as_lvdot_run_writes_them(self):
        # Two good bags in folders of their own (det2d.jsonl, truth.json beside), one broken.
        root = tmpdir("batch")
        bags = []
        for name, scenario, seed in (("office", "office", 1), ("crowd", "crowd", 2)):
            folder = os.path.join(root, name)
            shutil.copytree(sim(scenario, seed, 3), folder)
            bags.append(os.path.join(folder, "scene.bag"))
        os.makedirs(os.path.join(root, "broken"))
        broken = os.path.join(root, "broken", "scene.bag")
        with open(broken, "w") as f:
            f.write("not a bag")
        config = os.path.join(root, "c.yaml")
        with open(config, "w") as f:
            f.write("tracker:\n  size_window: 4\n")
        out = os.path.join(root, "out")
        done = subprocess.run(
            [sys.executable, "-m", "lvdot.batch", *bags, broken, "--out", out, "--workers", "2",
             "--config", config], capture_output=True, text=True, timeout=300)
        self.assertEqual(done.returncode, 1, done.stderr)
        self.assertIn("broken_scene", done.stdout)
        self.assertIn("failed: " + broken, done.stderr)
        self.assertIn("3/3 bags, 1 failed", done.stderr)
        self.assertIn("2 local worker thread(s) started", done.stderr)

        for bag in bags:
            folder = os.path.dirname(bag)
            expected = os.path.join(tmpdir("cli"), "run")
            run_cli("run", "--bag", bag, "--det2d", os.path.join(folder, "det2d.jsonl"),
                    "--config", config, "--out", expected)
            got = os.path.join(out, os.path.basename(folder) + "_scene")
            self.assertEqual(read(os.path.join(got, "tracks.jsonl")),
                             read(os.path.join(expected, "tracks.jsonl")))
            want_summary = read(os.path.join(expected, "summary.json"), "r")
            got_summary = read(os.path.join(got, "summary.json"), "r")
            self.assertEqual(set(json.loads(got_summary)), set(json.loads(want_summary)))
            # Byte for byte but for the measured times (each on a line of its own).
            strip = lambda text: [l for l in text.splitlines() if not any(k in l for k in TIMES)]
            self.assertEqual(strip(got_summary), strip(want_summary))
            self.assertGreater(len(strip(got_summary)), 20)

        metrics = json.loads(read(os.path.join(out, "metrics.json"), "r"))
        self.assertEqual(sorted(metrics["runs"]), ["crowd_scene", "office_scene"])
        self.assertEqual(metrics["all"]["gt_objects"],
                         sum(m["gt_objects"] for m in metrics["runs"].values()))
        self.assertIn("office_scene", done.stdout)  # the printed table

    def test_worker_processes(self):
        # --processes: a dask.distributed local cluster instead of the threaded scheduler.
        folder = os.path.join(tmpdir("batch_processes"), "office")
        shutil.copytree(sim("office", 1, 3), folder)
        bag = os.path.join(folder, "scene.bag")
        out = os.path.join(tmpdir("batch_processes_out"), "out")
        done = subprocess.run([sys.executable, "-m", "lvdot.batch", bag, "--out", out,
                               "--workers", "1", "--processes"],
                              capture_output=True, text=True, timeout=300)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("1 worker(s) of tcp://", done.stderr)
        expected = os.path.join(tmpdir("cli"), "run")
        run_cli("run", "--bag", bag, "--det2d", os.path.join(folder, "det2d.jsonl"), "--out",
                expected)
        self.assertEqual(read(os.path.join(out, "office_scene", "tracks.jsonl")),
                         read(os.path.join(expected, "tracks.jsonl")))

    def test_bad_arguments(self):
        missing = os.path.join(tmpdir("batch_bad"), "none.bag")
        done = subprocess.run([sys.executable, "-m", "lvdot.batch", missing, "--out",
                               tmpdir("batch_out")], capture_output=True, text=True)
        self.assertNotEqual(done.returncode, 0)
        self.assertIn("none.bag", done.stderr)


if __name__ == "__main__":
    unittest.main()
