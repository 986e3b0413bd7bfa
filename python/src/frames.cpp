// Output frames as Python dicts, made straight from the C++ ObstacleFrame through the C API:
// the same keys in the same order, the same numbers and the same None for a non-finite one
// as json.loads of the frame's tracks.jsonl line (src/io/tracks_jsonl.cpp) gives. Building
// the writer's JSON first and converting it cost a third of the LiDAR stage on a frame of
// 17 obstacles with predicted paths (python/bench/bench_add_lidar.py).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "bindings.hpp"
#include "lvdot/io/tracks_jsonl.hpp"

namespace lvdot::python {

namespace {

// A new reference, or the pending Python error (out of memory) thrown.
PyObject* checked(PyObject* o) {
  if (o == nullptr) throw py::error_already_set();
  return o;
}

// The keys, interned once: they repeat in every obstacle and path point. Made on the first
// frame (with the GIL held) and kept for the interpreter's life.
struct Keys {
  PyObject* acceleration = intern("acceleration");
  PyObject* age = intern("age");
  PyObject* center = intern("center");
  PyObject* cov = intern("cov");
  PyObject* dynamic = intern("dynamic");
  PyObject* frame_id = intern("frame_id");
  PyObject* id = intern("id");
  PyObject* obstacles = intern("obstacles");
  PyObject* person = intern("person");
  PyObject* prediction = intern("prediction");
  PyObject* size = intern("size");
  PyObject* stamp = intern("stamp");
  PyObject* t = intern("t");
  PyObject* velocity = intern("velocity");

  static PyObject* intern(const char* key) { return checked(PyUnicode_InternFromString(key)); }
};

const Keys& keys() {
  static const Keys k;
  return k;
}

// The floats of one frame, each value (bit for bit) made once and shared: floats are
// immutable, so a shared one reads as a copy would. A frame's numbers repeat much (the path
// times, a path's height, its two equal variances, zeros, the same covariances for tracks
// of the same age): on the bench's frames a third of them are distinct, and each float not
// made is one less to allocate and to free.
class Floats {
 public:
  PyObject* get(double v) {                 // a new reference
    if (!std::isfinite(v)) Py_RETURN_NONE;  // the writers write null
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    // Open addressing over a table kept at most half full; past that, floats are made.
    std::size_t i = (bits * 0x9E3779B97F4A7C15ULL) >> (64 - kBits);
    for (; slots_[i].object; i = (i + 1) & (kSlots - 1))
      if (slots_[i].bits == bits) return slots_[i].object.inc_ref().ptr();
    auto made = py::reinterpret_steal<py::object>(checked(PyFloat_FromDouble(v)));
    if (used_ < kSlots / 2) {
      ++used_;
      slots_[i] = {bits, made};
    }
    return made.release().ptr();
  }

 private:
  static constexpr int kBits = 11;
  static constexpr std::size_t kSlots = std::size_t{1} << kBits;
  struct Slot {
    std::uint64_t bits = 0;
    py::object object;
  };
  std::vector<Slot> slots_ = std::vector<Slot>(kSlots);
  std::size_t used_ = 0;
};

PyObject* boolean(bool v) {
  return PyBool_FromLong(v ? 1 : 0);
}

PyObject* integer(int v) {
  return checked(PyLong_FromLong(v));
}

// dict[key] = value, the new reference `value` given up.
void set(PyObject* dict, PyObject* key, PyObject* value) {
  const auto owned = py::reinterpret_steal<py::object>(value);
  if (PyDict_SetItem(dict, key, value) != 0) throw py::error_already_set();
}

// A list of n items filled by `item(i)` (new references). A list not yet full is freed
// whole if an item fails: PyList_New's empty slots are null.
template <typename Item>
PyObject* list(std::size_t n, Item item) {
  auto out = py::reinterpret_steal<py::object>(checked(PyList_New(static_cast<Py_ssize_t>(n))));
  for (std::size_t i = 0; i < n; ++i)
    PyList_SET_ITEM(out.ptr(), static_cast<Py_ssize_t>(i), item(i));  // steals the item
  return out.release().ptr();
}

PyObject* vec3(const Eigen::Vector3d& v, Floats& floats) {
  return list(3, [&](std::size_t i) { return floats.get(v[static_cast<int>(i)]); });
}

// Each dict's keys are set in the order of the JSON line's (sorted) keys.

PyObject* pathPoint(const PathPoint& point, Floats& floats) {
  const Keys& k = keys();
  const PathPoint p = writtenPathPoint(point);
  auto dict = py::reinterpret_steal<py::object>(checked(PyDict_New()));
  set(dict.ptr(), k.center, vec3(p.center, floats));
  set(dict.ptr(), k.cov, list(2, [&](std::size_t r) {
        return list(2, [&](std::size_t c) {
          return floats.get(p.cov(static_cast<int>(r), static_cast<int>(c)));
        });
      }));
  set(dict.ptr(), k.t, floats.get(p.t));
  return dict.release().ptr();
}

PyObject* obstacle(const Obstacle& o, Floats& floats) {
  const Keys& k = keys();
  auto dict = py::reinterpret_steal<py::object>(checked(PyDict_New()));
  set(dict.ptr(), k.acceleration, vec3(o.acceleration, floats));
  set(dict.ptr(), k.age, integer(o.age));
  set(dict.ptr(), k.center, vec3(o.box.center, floats));
  set(dict.ptr(), k.dynamic, boolean(o.dynamic));
  set(dict.ptr(), k.id, integer(o.id));
  set(dict.ptr(), k.person, boolean(o.person));
  if (!o.prediction.empty())  // as the writer: no key when prediction is off
    set(dict.ptr(), k.prediction, list(o.prediction.size(), [&](std::size_t i) {
          return pathPoint(o.prediction[i], floats);
        }));
  set(dict.ptr(), k.size, vec3(o.box.size, floats));
  set(dict.ptr(), k.velocity, vec3(o.velocity, floats));
  return dict.release().ptr();
}

}  // namespace

py::object frameToPython(const ObstacleFrame& frame) {
  const Keys& k = keys();
  Floats floats;
  auto dict = py::reinterpret_steal<py::object>(checked(PyDict_New()));
  // Invalid UTF-8 replaced, as the writer's dump does.
  set(dict.ptr(), k.frame_id,
      checked(PyUnicode_DecodeUTF8(frame.frame_id.data(),
                                   static_cast<Py_ssize_t>(frame.frame_id.size()), "replace")));
  set(dict.ptr(), k.obstacles, list(frame.obstacles.size(), [&](std::size_t i) {
        return obstacle(frame.obstacles[i], floats);
      }));
  set(dict.ptr(), k.stamp, floats.get(frame.stamp));
  return dict;
}

void bindFrames(py::module_& m) {
  m.def(
      "_tracks_line",
      [](const py::handle& frame) {
        ObstacleFrame parsed;
        try {  // as lvdot.evaluate reads a frame given as a dict
          parsed = parseTracksLine(fromPython(frame, "frame"));
        } catch (const std::runtime_error& e) {
          throw py::value_error(std::string("frame: ") + e.what());
        }
        return py::make_tuple(toJsonLine(parsed), frameToPython(parsed));
      },
      py::arg("frame"),
      "For the tests: a frame given as a dict, parsed, as (its tracks.jsonl line, the dict "
      "Pipeline and run_bag would return for it).");
}

}  // namespace lvdot::python
