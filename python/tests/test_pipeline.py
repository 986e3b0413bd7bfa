"""lvdot.Pipeline on numpy arrays: a walker tracked, and bad input refused by name."""

import math
import threading
import unittest

import numpy as np

import lvdot

BODY_Z = 1.0  # the body (and the LiDAR, rig.body_from_lidar = identity) 1 m above the floor


def walker_scan(t, rng, intensity=False):
    """A person-sized cylinder at x = 2 + t (1 m/s), y = 1, seen by the LiDAR at the body."""
    n = 600
    angle = rng.uniform(-math.pi / 2, math.pi / 2, n) + math.pi  # the side facing the LiDAR
    z = rng.uniform(0.05, 1.7, n)
    x = 2.0 + t + 0.25 * np.cos(angle)
    y = 1.0 + 0.25 * np.sin(angle)
    cols = [x, y, z - BODY_Z] + ([np.ones(n)] if intensity else [])
    return np.stack(cols, axis=1).astype(np.float32)


def run_walker(intensity=False, duration=3.0):
    pipeline = lvdot.Pipeline(mode="lidar")
    rng = np.random.default_rng(1)
    frames = []
    for i in range(int(duration * 100) + 11):
        t = i * 0.01
        if i % 10 == 0 and t <= duration:
            frames += pipeline.add_lidar(1000.0 + t, walker_scan(t, rng, intensity))
        frames += pipeline.add_odometry(1000.0 + t, [0.0, 0.0, BODY_Z], [0.0, 0.0, 0.0, 1.0])
    return frames + pipeline.flush(), pipeline


class PipelineTest(unittest.TestCase):
    def test_walker_is_tracked(self):
        frames, pipeline = run_walker()
        self.assertGreaterEqual(len(frames), 25)
        last = frames[-1]
        self.assertAlmostEqual(last["stamp"], 1003.0)
        self.assertEqual(len(last["obstacles"]), 1)
        o = last["obstacles"][0]
        self.assertLess(math.dist(o["center"][:2], [5.0, 1.0]), 0.3)
        self.assertAlmostEqual(o["velocity"][0], 1.0, delta=0.3)
        self.assertAlmostEqual(o["velocity"][1], 0.0, delta=0.3)
        self.assertIn("prediction", o)
        self.assertEqual(pipeline.counters()["scans_processed"], 31)
        self.assertIn("lidar", str(pipeline.timings()))

    def test_deterministic_and_intensity_ignored(self):
        self.assertEqual(run_walker()[0], run_walker(intensity=True)[0])

    def test_threads_share_a_pipeline_safely(self):
        pipeline = lvdot.Pipeline(mode="lidar")
        errors = []

        def feed(offset):
            try:
                for i in range(50):
                    pipeline.add_odometry(offset + i * 0.01, [0, 0, 1], [0, 0, 0, 1])
            except Exception as e:  # out-of-order stamps are counted, never a crash
                errors.append(e)

        threads = [threading.Thread(target=feed, args=(k,)) for k in (0.0, 0.005)]
        for th in threads:
            th.start()
        for th in threads:
            th.join()
        self.assertEqual(errors, [])
        self.assertEqual(pipeline.counters()["odometry"], 100)

    def test_bad_input_names_the_argument(self):
        p = lvdot.Pipeline()
        pts = np.zeros((10, 3), np.float32)
        with self.assertRaisesRegex(TypeError, "points.*float32"):
            p.add_lidar(1.0, pts.astype(np.float64))
        with self.assertRaisesRegex(ValueError, "points.*N×3 or N×4"):
            p.add_lidar(1.0, np.zeros((10, 5), np.float32))
        with self.assertRaisesRegex(ValueError, "points.*shape"):
            p.add_lidar(1.0, np.zeros(30, np.float32))
        with self.assertRaisesRegex(ValueError, "points.*contiguous"):
            p.add_lidar(1.0, np.zeros((10, 6), np.float32)[:, ::2])
        with self.assertRaisesRegex(TypeError, "points"):
            p.add_lidar(1.0, [[0.0, 0.0, 0.0]])
        with self.assertRaisesRegex(ValueError, "stamp"):
            p.add_lidar(float("nan"), pts)
        with self.assertRaisesRegex(ValueError, "stamp"):
            p.add_odometry(float("inf"), [0, 0, 0], [0, 0, 0, 1])
        with self.assertRaisesRegex(ValueError, "quaternion_xyzw"):
            p.add_odometry(1.0, [0, 0, 0], [0, 0, 0, 0])
        with self.assertRaisesRegex(ValueError, "position"):
            p.add_odometry(1.0, [0, float("nan"), 0], [0, 0, 0, 1])
        with self.assertRaises(TypeError):
            p.add_odometry(1.0, [0, 0], [0, 0, 0, 1])
        with self.assertRaisesRegex(TypeError, "depth.*uint16 or float32"):
            p.add_depth(1.0, np.zeros((480, 640), np.int32))
        with self.assertRaisesRegex(ValueError, "depth.*H×W"):
            p.add_depth(1.0, np.zeros((480, 640, 1), np.uint16))
        with self.assertRaisesRegex(ValueError, "depth.*contiguous"):
            p.add_depth(1.0, np.zeros((480, 640), np.float32).T)
        with self.assertRaisesRegex(ValueError, "camera"):
            p.add_depth(1.0, np.zeros((480, 640), np.uint16), camera=-1)
        with self.assertRaisesRegex(TypeError, "rgb.*uint8"):
            p.add_color(1.0, np.zeros((480, 640, 3), np.float32))
        with self.assertRaisesRegex(ValueError, "rgb.*H×W×3"):
            p.add_color(1.0, np.zeros((480, 640, 4), np.uint8))
        with self.assertRaisesRegex(ValueError, "boxes.*x1 < x2"):
            p.add_boxes(1.0, np.array([[10.0, 10.0, 5.0, 20.0]]))
        with self.assertRaisesRegex(TypeError, "boxes.*float64"):
            p.add_boxes(1.0, np.array([[1, 2, 3, 4]], np.int64))
        with self.assertRaisesRegex(ValueError, "mode"):
            lvdot.Pipeline(mode="sonar")
        with self.assertRaisesRegex(ValueError, "tracker.size_window"):
            lvdot.Pipeline(config={"tracker": {"size_window": -2}})
        with self.assertRaisesRegex(TypeError, "config"):
            lvdot.Pipeline(config=3)

    def test_depth_of_the_wrong_size_is_a_value_error(self):
        p = lvdot.Pipeline(mode="camera")
        p.add_odometry(0.9, [0, 0, 1], [0, 0, 0, 1])
        with self.assertRaisesRegex(ValueError, "depth"):
            p.add_depth(1.0, np.zeros((7, 9), np.uint16))
        with self.assertRaisesRegex(ValueError, "camera"):
            p.add_depth(1.0, np.zeros((480, 640), np.uint16), camera=5)


if __name__ == "__main__":
    unittest.main()
