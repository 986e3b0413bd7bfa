"""Shared by the tests: the lvdot command and small simulated bags made with it."""

import atexit
import os
import shutil
import subprocess
import tempfile

import lvdot

_TMP = tempfile.mkdtemp(prefix="lvdot_py_tests_")
atexit.register(shutil.rmtree, _TMP, True)
_SIMS = {}


def cli():
    """The lvdot command: $LVDOT_CLI (ctest sets it), else the build tree's, beside python/."""
    path = os.environ.get("LVDOT_CLI")
    if not path:
        here = os.path.dirname(os.path.abspath(lvdot.__file__))  # BUILD/python/lvdot
        path = os.path.join(here, "..", "..", "lvdot")
    if not os.access(path, os.X_OK):
        raise RuntimeError(f"the lvdot command is not at {path}: set LVDOT_CLI")
    return path


def run_cli(*args):
    return subprocess.run([cli(), *args], check=True, capture_output=True, text=True)


def tmpdir(name):
    path = tempfile.mkdtemp(prefix=name + "_", dir=_TMP)
    return path


def sim(scenario="office", seed=1, duration=4, fmt="bag", compressed=False):
    """The folder of `lvdot sim` (scene.bag, det2d.jsonl, truth.json), made once per key;
    `compressed`: images as image_transport's compressed and compressedDepth topics."""
    key = (scenario, seed, duration, fmt, compressed)
    if key not in _SIMS:
        out = os.path.join(_TMP, f"sim_{scenario}_{seed}_{duration}_{fmt}_{int(compressed)}")
        run_cli("sim", "--scenario", scenario, "--seed", str(seed), "--duration", str(duration),
                "--format", fmt, "--out", out, *(["--compressed"] if compressed else []))
        _SIMS[key] = out
    return _SIMS[key]
