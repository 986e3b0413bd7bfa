"""The frames' dicts, made from the C++ frames directly, are json.loads of their tracks.jsonl
lines: the same keys in the same order, the same types and the same floats bit for bit."""

import json
import math
import os
import struct
import unittest

import lvdot
from lvdot import _lvdot
from fixtures import run_cli, sim, tmpdir
from test_pipeline import run_walker


def assert_identical(test, got, want, where="frame"):
    """got is want: types, key order, list lengths, floats bit for bit (-0.0 is not 0.0)."""
    test.assertIs(type(got), type(want), where)
    if isinstance(want, dict):
        test.assertEqual(list(got), list(want), where)
        for key in want:
            assert_identical(test, got[key], want[key], f"{where}.{key}")
    elif isinstance(want, list):
        test.assertEqual(len(got), len(want), where)
        for i, (g, w) in enumerate(zip(got, want)):
            assert_identical(test, g, w, f"{where}[{i}]")
    elif isinstance(want, float):
        test.assertEqual(struct.pack("<d", got), struct.pack("<d", want), f"{where}: {got!r} {want!r}")
    else:
        test.assertEqual(got, want, where)


class FramesTest(unittest.TestCase):
    def test_run_bag_frames_are_the_cli_lines_parsed(self):
        scene = sim("crowd", 2, 4)
        bag, det2d = os.path.join(scene, "scene.bag"), os.path.join(scene, "det2d.jsonl")
        out = tmpdir("frames_cli")
        run_cli("run", "--bag", bag, "--det2d", det2d, "--out", out)
        with open(os.path.join(out, "tracks.jsonl")) as f:
            lines = [json.loads(line) for line in f if line.strip()]
        frames = lvdot.run_bag(bag, det2d=det2d)
        self.assertGreater(len(lines), 30)
        assert_identical(self, frames, lines, "frames")
        # What the comparison went through: every kind of value a line holds.
        obstacles = [o for f in frames for o in f["obstacles"]]
        self.assertTrue(any(o["dynamic"] for o in obstacles))
        self.assertTrue(any(o["person"] for o in obstacles))
        self.assertTrue(any(abs(o["velocity"][0]) > 0.2 for o in obstacles))
        self.assertTrue(any(o["acceleration"][1] != 0.0 for o in obstacles))
        paths = [p for o in obstacles for p in o.get("prediction", [])]
        self.assertGreater(len(paths), 1000)
        self.assertTrue(any(p["cov"][0][0] > 0.01 for p in paths))
        self.assertEqual(len({p["t"] for p in paths}), 8)  # 0.25 s steps to 2 s

    def test_pipeline_frames_are_their_lines_parsed(self):
        # The walker of test_pipeline: its frames given back and written as lines.
        frames, _ = run_walker(duration=2.0)
        self.assertTrue(any("prediction" in o for f in frames for o in f["obstacles"]))
        for i, frame in enumerate(frames):
            line, again = _lvdot._tracks_line(frame)
            assert_identical(self, frame, json.loads(line), f"frames[{i}]")
            assert_identical(self, again, frame, f"frames[{i}] again")

    def test_edge_values(self):
        frame = {
            "stamp": 1700000000.1234567,
            "frame_id": "odom_é",
            "obstacles": [
                {"id": 2147483647, "center": [-0.0, 5e-324, 1e300], "size": [0.1, 0.2, 0.3],
                 "dynamic": True, "person": False, "age": 0, "velocity": [1.0, -2.5, 0.0],
                 "acceleration": [0.0, 0.0, -0.0],
                 "prediction": [
                     {"t": 0.25, "center": [1.00004999, 2.0, 3.0],
                      "cov": [[float("nan"), 1e-9], [1e-9, float("inf")]]},
                     {"t": 0.5, "center": [1.0, 2.0, 3.0], "cov": [[1.0, 0.0], [0.0, 1.0]]}]},
                {"id": 7, "center": [1.0, 2.0, 3.0], "size": [1.0, 1.0, 1.0], "dynamic": False},
            ],
        }
        line, got = _lvdot._tracks_line(frame)
        want = json.loads(line)
        assert_identical(self, got, want)
        self.assertIn("null", line)  # the non-finite variances
        cov = got["obstacles"][0]["prediction"][0]["cov"]
        self.assertIsNone(cov[0][0])
        self.assertIsNone(cov[1][1])
        self.assertEqual(cov[0][1], 0.0)  # rounded to 0.01 mm², as written
        self.assertEqual(got["obstacles"][0]["prediction"][0]["center"][0], 1.0)
        self.assertEqual(math.copysign(1, got["obstacles"][0]["center"][0]), -1)
        self.assertEqual(got["frame_id"], "odom_é")
        self.assertNotIn("prediction", got["obstacles"][1])
        self.assertEqual(got["obstacles"][1]["velocity"], [0.0, 0.0, 0.0])
        empty = {"stamp": 3.0, "obstacles": []}
        line, got = _lvdot._tracks_line(empty)
        assert_identical(self, got, json.loads(line))
        with self.assertRaisesRegex(ValueError, "frame: .*stamp"):
            _lvdot._tracks_line({"obstacles": []})

    def test_lists_and_dicts_are_never_shared(self):
        # Equal floats are shared within a frame (immutable); lists and dicts never are.
        point = {"t": 0.25, "center": [1.0, 2.0, 3.0], "cov": [[1.0, 0.0], [0.0, 1.0]]}
        box = {"id": 1, "center": [1.0, 2.0, 3.0], "size": [1.0, 2.0, 3.0], "dynamic": True,
               "velocity": [1.0, 2.0, 3.0], "prediction": [point, point]}
        _, got = _lvdot._tracks_line({"stamp": 1.0, "obstacles": [box, dict(box, id=2)]})
        first, second = got["obstacles"]
        first["center"][0] = 99.0
        first["prediction"][0]["cov"][0][0] = 99.0
        first["prediction"][0]["center"].append(4.0)
        self.assertEqual(first["size"], [1.0, 2.0, 3.0])
        self.assertEqual(first["velocity"], [1.0, 2.0, 3.0])
        self.assertEqual(second["center"], [1.0, 2.0, 3.0])
        self.assertEqual(first["prediction"][1], point)
        self.assertEqual(second["prediction"], [point, point])


if __name__ == "__main__":
    unittest.main()
