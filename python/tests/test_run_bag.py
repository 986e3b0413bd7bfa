"""run_bag and evaluate give exactly what `lvdot run` and `lvdot eval --json` give."""

import json
import os
import subprocess
import sys
import unittest

import lvdot
from fixtures import run_cli, sim, tmpdir


def read_lines(path):
    with open(path) as f:
        return [json.loads(line) for line in f if line.strip()]


class RunBagTest(unittest.TestCase):
    def cli_tracks(self, *args):
        out = tmpdir("cli_run")
        run_cli("run", *args, "--out", out)
        return out, read_lines(os.path.join(out, "tracks.jsonl"))

    def test_fused_with_det2d_equals_cli(self):
        scene = sim()
        bag, det2d = os.path.join(scene, "scene.bag"), os.path.join(scene, "det2d.jsonl")
        _, expected = self.cli_tracks("--bag", bag, "--det2d", det2d)
        frames = lvdot.run_bag(bag, det2d=det2d)
        self.assertGreater(len(expected), 30)
        self.assertTrue(any(o["dynamic"] for f in expected for o in f["obstacles"]))
        self.assertEqual(frames, expected)

    def test_compressed_bag_equals_cli(self):
        # compressed and compressedDepth images: the module loads its codec plugin for them
        scene = sim(compressed=True)
        bag, det2d = os.path.join(scene, "scene.bag"), os.path.join(scene, "det2d.jsonl")
        _, expected = self.cli_tracks("--bag", bag, "--det2d", det2d)
        self.assertGreater(len(expected), 30)
        self.assertEqual(lvdot.run_bag(bag, det2d=det2d), expected)

    def test_import_loads_no_image_codecs(self):
        # A fresh interpreter: OpenCV's imgcodecs (and its ~140 libraries) come only with
        # the first compressed image.
        code = ("import lvdot, sys; "
                "sys.exit(int('libopencv_imgcodecs' in open('/proc/self/maps').read()))")
        self.assertEqual(subprocess.run([sys.executable, "-c", code]).returncode, 0)

    def test_lidar_mode_with_config_equals_cli(self):
        scene = sim(fmt="mcap")
        bag = os.path.join(scene, "scene.mcap")
        yaml = os.path.join(tmpdir("config"), "c.yaml")
        with open(yaml, "w") as f:
            f.write("tracker:\n  size_window: 3\nlidar:\n  dbscan:\n    radius: 0.25\n")
        _, expected = self.cli_tracks("--bag", bag, "--mode", "lidar", "--config", yaml)
        default_frames = lvdot.run_bag(bag, mode="lidar")
        self.assertNotEqual(default_frames, expected)  # the configuration matters here
        self.assertEqual(lvdot.run_bag(bag, mode="lidar", config=yaml), expected)
        self.assertEqual(lvdot.run_bag(bag, mode="lidar", config=lvdot.load_config(yaml)), expected)
        cfg = lvdot.Config()
        cfg.tracker.size_window = 3
        cfg.lidar.dbscan.radius = 0.25
        self.assertEqual(lvdot.run_bag(bag, mode="lidar", config=cfg), expected)

    def test_evaluate_equals_cli(self):
        scene = sim()
        bag, det2d = os.path.join(scene, "scene.bag"), os.path.join(scene, "det2d.jsonl")
        truth = os.path.join(scene, "truth.json")
        out, _ = self.cli_tracks("--bag", bag, "--det2d", det2d)
        tracks = os.path.join(out, "tracks.jsonl")
        expected = json.loads(run_cli("eval", "--truth", truth, "--tracks", tracks, "--json").stdout)
        self.assertIn("prediction", expected)
        frames = lvdot.run_bag(bag, det2d=det2d)
        self.assertEqual(lvdot.evaluate(truth, frames), expected)
        self.assertEqual(lvdot.evaluate(truth, tracks), expected)
        with open(truth) as f:
            self.assertEqual(lvdot.evaluate(json.load(f), frames), expected)
        self.assertGreater(expected["thresholds"][0]["f1"], 0.5)

    def test_bad_arguments(self):
        scene = sim()
        bag = os.path.join(scene, "scene.bag")
        with self.assertRaises(FileNotFoundError):
            lvdot.run_bag(os.path.join(scene, "missing.bag"))
        with self.assertRaisesRegex(ValueError, "mode"):
            lvdot.run_bag(bag, mode="radar")
        with self.assertRaisesRegex(TypeError, "path"):
            lvdot.run_bag(3)
        with self.assertRaisesRegex(ValueError, "tracker.size_window"):
            lvdot.run_bag(bag, config={"tracker": {"size_window": -1}})
        not_a_bag = os.path.join(tmpdir("bad"), "x.bag")
        with open(not_a_bag, "w") as f:
            f.write("not a bag")
        with self.assertRaisesRegex(RuntimeError, "x.bag"):
            lvdot.run_bag(not_a_bag)

    def test_evaluate_bad_input(self):
        truth = os.path.join(sim(), "truth.json")
        with self.assertRaisesRegex(ValueError, r"frames\[0\]"):
            lvdot.evaluate(truth, [{"stamp": 1.0}])
        with self.assertRaisesRegex(TypeError, "frames"):
            lvdot.evaluate(truth, 42)
        with self.assertRaisesRegex(ValueError, "truth"):
            lvdot.evaluate({"frames": [{"stamp": 1}]}, [])


if __name__ == "__main__":
    unittest.main()
