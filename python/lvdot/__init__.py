"""lvdot: LiDAR-visual dynamic obstacle detection and tracking (LV-DOT) from Python.

The C++ pipeline of the ``lvdot`` command, on numpy arrays or on whole bags:

- ``run_bag(path, det2d=None, mode="fused", config=None)``: the frames ``lvdot run``
  writes to tracks.jsonl, each a dict shaped as a tracks.jsonl line (docs/formats.md §4).
- ``Pipeline(config=None, mode="fused")``: messages in one by one (``add_odometry``,
  ``add_lidar``, ``add_depth``, ``add_color``, ``add_boxes``), ready frames out; ``flush()``.
- ``load_config(path)`` and ``Config``: every key of docs/formats.md §10 with attribute
  access (``cfg.tracker.size_window``); a bad key or value raises ``ConfigError`` (a
  ValueError) naming the key.
- ``evaluate(truth, frames)``: the metrics of ``lvdot eval --json`` (docs/formats.md §6).
- ``python3 -m lvdot.batch``: many bags on a Dask cluster (see lvdot/batch.py).

The C++ code runs with the GIL released.
"""

import copy
import json
import os

from . import _lvdot
from ._lvdot import ConfigError

__all__ = ["Config", "ConfigError", "Pipeline", "evaluate", "load_config", "run_bag"]

_MODEL_FOLDER = "yolo-fastest-1.1"


class _Section:
    """One section of a Config (``cfg.tracker``): attribute access to its keys."""

    __slots__ = ("_root", "_path")

    def __init__(self, root, path):
        object.__setattr__(self, "_root", root)
        object.__setattr__(self, "_path", path)

    def _values(self):
        node = self._root._values
        for part in self._path:
            node = node[part]
        return node

    def __getattr__(self, name):
        values = self._values()
        if name.startswith("_") or name not in values:
            raise AttributeError(f"{_dotted(self._path + (name,))}: no such configuration key")
        return _wrap(self._root, self._path + (name,), values[name])

    def __setattr__(self, name, value):
        self._root._set(self._path + (name,), value)

    def __dir__(self):
        return sorted(self._values())

    def __eq__(self, other):
        return isinstance(other, _Section) and self.to_dict() == other.to_dict()

    def __repr__(self):
        return f"<lvdot config section {_dotted(self._path)}: {self.to_dict()!r}>"

    def to_dict(self):
        """The section's values as plain nested dicts and lists (a copy)."""
        return copy.deepcopy(self._values())


class Config:
    """The configuration of docs/formats.md §10: every key with its default.

    ``Config()`` holds the defaults; ``Config({"tracker": {"size_window": 5}})`` or
    ``Config(tracker={"size_window": 5})`` sets keys over them, as a YAML file would.
    Sections and keys are attributes (``cfg.lidar.dbscan.radius = 0.25``); every change is
    checked by the same code as a YAML file, and a key that does not exist or a value out
    of range raises ``ConfigError`` (a ValueError) naming the key.
    """

    def __init__(self, values=None, **sections):
        object.__setattr__(self, "_values", _lvdot.config_defaults())
        updates = {}
        if values is not None:
            if isinstance(values, Config):
                values = values.to_dict()
            if not isinstance(values, dict):
                raise TypeError(f"values: expected a dict, got {type(values).__name__}")
            updates.update(values)
        updates.update(sections)
        if updates:
            merged = _merge(self._values, updates)
            object.__setattr__(self, "_values", _lvdot.check_config(json.dumps(merged)))

    @classmethod
    def _from_values(cls, values):
        cfg = cls.__new__(cls)
        object.__setattr__(cfg, "_values", values)
        return cfg

    def __getattr__(self, name):
        if name.startswith("_") or name not in self._values:
            raise AttributeError(f"{name}: no such configuration section")
        return _wrap(self, (name,), self._values[name])

    def __setattr__(self, name, value):
        self._set((name,), value)

    def __dir__(self):
        return sorted(self._values) + ["copy", "to_dict", "to_json", "describe"]

    def __eq__(self, other):
        return isinstance(other, Config) and self._values == other._values

    def __repr__(self):
        return "<lvdot.Config: " + ", ".join(sorted(self._values)) + ">"

    def _set(self, path, value):
        if not isinstance(value, (bool, int, float, str, list, tuple, dict)):
            # numpy arrays and scalars: their Python values
            if hasattr(value, "tolist"):
                value = value.tolist()
            else:
                raise TypeError(f"{_dotted(path)}: {type(value).__name__} is not a config value")
        node = {}
        top = node
        for part in path[:-1]:
            node[part] = {}
            node = node[part]
        node[path[-1]] = value
        merged = _merge(self._values, top)
        object.__setattr__(self, "_values", _lvdot.check_config(json.dumps(merged)))

    def copy(self):
        """An independent copy."""
        return Config._from_values(copy.deepcopy(self._values))

    def to_dict(self):
        """Every key's value as plain nested dicts and lists (a copy)."""
        return copy.deepcopy(self._values)

    def to_json(self):
        """The configuration as JSON text (which is also a valid YAML configuration)."""
        return json.dumps(self._values)

    @staticmethod
    def describe(key):
        """The comment of a dotted key (``"tracker.size_window"``), as ``lvdot config --dump``."""
        node = _lvdot.config_docs()
        for part in key.split("."):
            if not isinstance(node, dict) or part not in node:
                raise ConfigError(f"{key}: no such configuration key")
            node = node[part]
        return node if isinstance(node, str) else json.dumps(node)


def load_config(path):
    """Reads a YAML configuration file over the defaults (as ``lvdot run --config``).

    Raises FileNotFoundError for a missing file and ConfigError (a ValueError) naming the
    file and the key of a bad value.
    """
    path = os.fspath(path)
    if not os.path.isfile(path):
        raise FileNotFoundError(f"config: {path}: no such file")
    return Config._from_values(_lvdot.load_config_values(path))


def _dotted(path):
    return ".".join(path)


def _wrap(root, path, value):
    return _Section(root, path) if isinstance(value, dict) else copy.deepcopy(value)


def _merge(base, updates):
    out = copy.deepcopy(base)
    for key, value in updates.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = _merge(out[key], value)
        else:
            out[key] = value
    return out


def _model_dir():
    """The YOLO model beside the package (build tree) or in <prefix>/share/lvdot/models."""
    here = os.path.dirname(os.path.abspath(__file__))
    candidates = [os.path.join(here, "models", _MODEL_FOLDER)]
    # <prefix>/lib/python3/dist-packages/lvdot -> <prefix>/share/lvdot/models
    prefix = here
    for _ in range(4):
        prefix = os.path.dirname(prefix)
        candidates.append(os.path.join(prefix, "share", "lvdot", "models", _MODEL_FOLDER))
    for c in candidates:
        if os.path.isdir(c):
            return c
    return ""


def _config_text(config, name="config"):
    """The configuration for the C++ side: None (defaults) or JSON text of the values."""
    if config is None:
        values = _lvdot.config_defaults()
    elif isinstance(config, Config):
        values = config.to_dict()
    elif isinstance(config, dict):
        values = Config(config).to_dict()
    elif isinstance(config, (str, os.PathLike)):
        values = load_config(config).to_dict()
    else:
        raise TypeError(f"{name}: expected a lvdot.Config, a dict, a YAML path or None, "
                        f"got {type(config).__name__}")
    # The command finds the model beside its executable; the package beside itself.
    if not values["color"]["model_dir"] and not os.environ.get("LVDOT_MODEL_DIR"):
        values["color"]["model_dir"] = _model_dir()
    return json.dumps(values)


def _path(value, name):
    if not isinstance(value, (str, os.PathLike)):
        raise TypeError(f"{name}: expected a path, got {type(value).__name__}")
    return os.fspath(value)


def run_bag(path, det2d=None, mode="fused", config=None):
    """Runs a bag through the pipeline exactly as ``lvdot run --bag PATH`` does.

    path: a ROS1 .bag, an MCAP file, a rosbag2 .db3 or folder. det2d: a det2d.jsonl whose
    2D boxes are replayed (``--det2d``), or None. mode: "lidar", "camera" or "fused".
    config: a Config, a dict of keys over the defaults, a YAML path, or None.
    Returns the frames, each a dict shaped as a tracks.jsonl line (docs/formats.md §4).
    Raises FileNotFoundError, ValueError (bad mode, config or det2d) or RuntimeError (a
    bag that cannot be read, or that breaks off: the message names where).
    """
    path = _path(path, "path")
    if not os.path.exists(path):
        raise FileNotFoundError(f"path: {path}: no such file or folder")
    det2d = "" if det2d is None else _path(det2d, "det2d")
    if det2d and not os.path.isfile(det2d):
        raise FileNotFoundError(f"det2d: {det2d}: no such file")
    result = _lvdot.run_bag_raw(path, det2d, _mode(mode), _config_text(config), "", True, False)
    if result["error"]:
        raise RuntimeError(result["error"])
    return result["frames"]


def _mode(mode):
    if not isinstance(mode, str):
        raise TypeError(f"mode: expected a str, got {type(mode).__name__}")
    if mode not in ("lidar", "camera", "fused"):
        raise ValueError(f"mode: unknown mode {mode!r} (expected lidar, camera or fused)")
    return mode


class Pipeline(_lvdot.Pipeline):
    """The LV-DOT pipeline fed message by message, as ``lvdot_node`` is.

    Pipeline(config=None, mode="fused"): config a Config, a dict, a YAML path or None.
    Each stream in its own stamp order, the streams interleaved in any order; every add_*
    returns the frames that became ready (dicts shaped as tracks.jsonl lines) and flush()
    the rest. A message waits for the body pose at its stamp (the odometry after it).
    Arrays must have the dtype and shape given and C-contiguous memory: else TypeError or
    ValueError naming the argument.
    """

    def __init__(self, config=None, mode="fused"):
        super().__init__(_config_text(config), _mode(mode))


def evaluate(truth, frames, max_gap=0.06, all_obstacles=False):
    """The metrics of ``lvdot eval --json`` (docs/formats.md §6) as a dict.

    truth: a truth.json path or its content as a dict. frames: a tracks.jsonl path or its
    lines as dicts (what run_bag and Pipeline return). max_gap: s, truth frame to the
    nearest output frame. all_obstacles: score every obstacle, not only dynamic ones.
    """
    if isinstance(truth, os.PathLike):
        truth = os.fspath(truth)
    if isinstance(frames, os.PathLike):
        frames = os.fspath(frames)
    for name, value in (("truth", truth), ("frames", frames)):
        if isinstance(value, str) and not os.path.isfile(value):
            raise FileNotFoundError(f"{name}: {value}: no such file")
    max_gap = float(max_gap)
    if not max_gap > 0:
        raise ValueError(f"max_gap: must be > 0, got {max_gap}")
    return _lvdot.evaluate_raw(truth, frames, max_gap, bool(all_obstacles))
