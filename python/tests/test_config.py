"""lvdot.Config: every key of the C++ table, attribute access, errors naming the key."""

import os
import subprocess
import unittest

import lvdot
from fixtures import cli, tmpdir


class ConfigTest(unittest.TestCase):
    def test_defaults_and_attribute_access(self):
        cfg = lvdot.Config()
        self.assertEqual(cfg.tracker.size_window, lvdot.Config().to_dict()["tracker"]["size_window"])
        self.assertAlmostEqual(cfg.lidar.dbscan.radius, 0.3)
        self.assertEqual(cfg.topics.lidar, "/livox/lidar")
        self.assertIsInstance(cfg.rig.cameras, list)
        self.assertIn("size_window", dir(cfg.tracker))
        self.assertTrue(lvdot.Config.describe("lidar.dbscan.radius"))

    def test_every_key_of_the_dump(self):
        # The keys are those `lvdot config --dump` prints: one table, two views.
        dump = subprocess.run([cli(), "config", "--dump"], check=True, capture_output=True,
                              text=True).stdout
        yaml = os.path.join(tmpdir("dump"), "dump.yaml")
        with open(yaml, "w") as f:
            f.write(dump)
        self.assertEqual(lvdot.load_config(yaml), lvdot.Config())

    def test_set_and_validate(self):
        cfg = lvdot.Config()
        cfg.tracker.size_window = 7
        self.assertEqual(cfg.tracker.size_window, 7)
        cfg.lidar.dbscan.radius = 0.25
        self.assertEqual(cfg.lidar.dbscan.radius, 0.25)
        with self.assertRaisesRegex(lvdot.ConfigError, "tracker.no_such_key"):
            cfg.tracker.no_such_key = 1
        with self.assertRaisesRegex(ValueError, "lidar.dbscan.radius"):
            cfg.lidar.dbscan.radius = -1.0
        self.assertEqual(cfg.lidar.dbscan.radius, 0.25)  # a rejected change leaves it be
        with self.assertRaisesRegex(ValueError, "tracker.size_window"):
            cfg.tracker.size_window = "many"
        with self.assertRaisesRegex(AttributeError, "tracker.nothing"):
            cfg.tracker.nothing
        with self.assertRaisesRegex(ValueError, "nosection"):
            lvdot.Config({"nosection": {"a": 1}})
        self.assertEqual(lvdot.Config(tracker={"size_window": 9}).tracker.size_window, 9)

    def test_load_config(self):
        folder = tmpdir("config")
        good = os.path.join(folder, "good.yaml")
        with open(good, "w") as f:
            f.write("tracker:\n  size_window: 4\n")
        self.assertEqual(lvdot.load_config(good).tracker.size_window, 4)
        bad = os.path.join(folder, "bad.yaml")
        with open(bad, "w") as f:
            f.write("tracker:\n  size_windw: 4\n")
        with self.assertRaises(lvdot.ConfigError) as err:
            lvdot.load_config(bad)
        self.assertIn("tracker.size_windw", str(err.exception))
        self.assertIn("bad.yaml", str(err.exception))
        with self.assertRaises(FileNotFoundError):
            lvdot.load_config(os.path.join(folder, "missing.yaml"))


if __name__ == "__main__":
    unittest.main()
