// lvdot.Pipeline: the C++ pipeline fed with numpy arrays. Arrays are checked (dtype, shape,
// C-contiguous memory) and copied into the pipeline's types with the GIL held; the pipeline
// then runs with the GIL released, one call at a time per Pipeline.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <array>
#include <chrono>
#include <cmath>
#include <mutex>
#include <opencv2/imgproc.hpp>

#include "bindings.hpp"
#include "lvdot/depth/depth_image.hpp"
#include "lvdot/io/run_report.hpp"
#include "lvdot/pipeline/pipeline.hpp"

namespace lvdot::python {

namespace {

double checkedStamp(double stamp) {
  if (!std::isfinite(stamp))
    throw py::value_error("stamp: must be finite, got " + std::to_string(stamp));
  return stamp;
}

int checkedCamera(int camera) {
  if (camera < 0) throw py::value_error("camera: must be ≥ 0, got " + std::to_string(camera));
  return camera;
}

// `array` as an ndarray of `dtype` with `ndim` dimensions and C-contiguous memory, or a
// TypeError / ValueError naming `name`.
py::array checkedArray(const py::handle& array, const char* name, const py::dtype& dtype,
                       const char* dtype_name, int ndim, const char* shape) {
  if (!py::isinstance<py::array>(array))
    throw py::type_error(std::string(name) + ": expected a numpy array " + shape + " of " +
                         dtype_name + ", got " + py::str(array.get_type()).cast<std::string>());
  py::array a = py::reinterpret_borrow<py::array>(array);
  if (!a.dtype().is(dtype))
    throw py::type_error(std::string(name) + ": expected dtype " + dtype_name + ", got " +
                         py::str(a.dtype()).cast<std::string>());
  if (a.ndim() != ndim)
    throw py::value_error(std::string(name) + ": expected shape " + shape + ", got " +
                          std::to_string(a.ndim()) + " dimensions");
  if (!(a.flags() & py::array::c_style))
    throw py::value_error(std::string(name) +
                          ": memory must be C-contiguous (numpy.ascontiguousarray)");
  return a;
}

class PyPipeline {
 public:
  PyPipeline(const py::object& config, const std::string& mode)
      : pipeline_(configFrom(config), parseMode(mode)) {}

  py::list addOdometry(double stamp, const std::array<double, 3>& position,
                       const std::array<double, 4>& quaternion_xyzw) {
    OdometryMsg msg;
    msg.stamp = checkedStamp(stamp);
    for (double v : position)
      if (!std::isfinite(v)) throw py::value_error("position: must be 3 finite numbers");
    Eigen::Quaterniond q(quaternion_xyzw[3], quaternion_xyzw[0], quaternion_xyzw[1],
                         quaternion_xyzw[2]);
    const double norm = q.norm();
    if (!std::isfinite(norm) || norm < 1e-9)
      throw py::value_error("quaternion_xyzw: must be 4 finite numbers, not all zero");
    q.normalize();
    msg.pose = makePose(Eigen::Vector3d(position[0], position[1], position[2]), q);
    return process(msg);
  }

  py::list addLidar(double stamp, const py::handle& points) {
    LidarScan scan;
    scan.stamp = checkedStamp(stamp);
    const py::array a =
        checkedArray(points, "points", py::dtype::of<float>(), "float32", 2, "N×3 or N×4");
    const auto n = static_cast<std::size_t>(a.shape(0));
    const auto cols = static_cast<std::size_t>(a.shape(1));
    if (cols != 3 && cols != 4)
      throw py::value_error("points: expected shape N×3 or N×4, got N×" + std::to_string(cols));
    const float* data = static_cast<const float*>(a.data());
    scan.points.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      scan.points[i] = Point(data[i * cols], data[i * cols + 1], data[i * cols + 2]);
    return process(std::move(scan));
  }

  py::list addDepth(double stamp, const py::handle& depth, int camera) {
    checkedStamp(stamp);
    checkedCamera(camera);
    if (!py::isinstance<py::array>(depth))
      throw py::type_error("depth: expected a numpy array H×W of uint16 (mm) or float32 (m)");
    const py::array any = py::reinterpret_borrow<py::array>(depth);
    const bool mm = any.dtype().is(py::dtype::of<std::uint16_t>());
    const py::array a =
        mm ? checkedArray(depth, "depth", py::dtype::of<std::uint16_t>(), "uint16", 2, "H×W")
           : checkedArray(depth, "depth", py::dtype::of<float>(), "uint16 or float32", 2, "H×W");
    const int height = static_cast<int>(a.shape(0)), width = static_cast<int>(a.shape(1));
    const std::size_t step = static_cast<std::size_t>(width) * (mm ? 2 : 4);
    DepthFrame frame;
    try {  // the bag reader's decoding: invalid depths become 0 (no return)
      frame = decodeDepth(mm ? "16UC1" : "32FC1", width, height, step,
                          static_cast<const std::uint8_t*>(a.data()),
                          step * static_cast<std::size_t>(height), false, stamp);
    } catch (const DepthFormatError& e) {
      throw py::value_error(std::string("depth: ") + e.what());
    }
    frame.camera = camera;
    return process(std::move(frame));
  }

  py::list addColor(double stamp, const py::handle& rgb, int camera) {
    ColorImage image;
    image.stamp = checkedStamp(stamp);
    image.camera = checkedCamera(camera);
    const py::array a =
        checkedArray(rgb, "rgb", py::dtype::of<std::uint8_t>(), "uint8", 3, "H×W×3");
    if (a.shape(2) != 3)
      throw py::value_error("rgb: expected shape H×W×3, got H×W×" + std::to_string(a.shape(2)));
    const cv::Mat view(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), CV_8UC3,
                       const_cast<void*>(a.data()));
    cv::cvtColor(view, image.image, cv::COLOR_RGB2BGR);  // the pipeline's images are BGR
    return process(std::move(image));
  }

  py::list addBoxes(double stamp, const py::handle& boxes, int camera) {
    Detections2D msg;
    msg.stamp = checkedStamp(stamp);
    msg.camera = checkedCamera(camera);
    const py::array a = checkedArray(boxes, "boxes", py::dtype::of<double>(), "float64", 2,
                                     "N×4 or N×5 (x1, y1, x2, y2[, score])");
    const auto n = static_cast<std::size_t>(a.shape(0));
    const auto cols = static_cast<std::size_t>(a.shape(1));
    if (n > 0 && cols != 4 && cols != 5)
      throw py::value_error("boxes: expected shape N×4 or N×5, got N×" + std::to_string(cols));
    const double* d = static_cast<const double*>(a.data());
    for (std::size_t i = 0; i < n; ++i) {
      const double* row = d + i * cols;
      for (std::size_t c = 0; c < cols; ++c)
        if (!std::isfinite(row[c]))
          throw py::value_error("boxes: row " + std::to_string(i) + " is not finite");
      Detection2D box;
      box.box = Box2{row[0], row[1], row[2], row[3]};
      if (!box.box.valid())
        throw py::value_error("boxes: row " + std::to_string(i) + " needs x1 < x2 and y1 < y2");
      box.score = cols == 5 ? row[4] : 1.0;
      msg.boxes.push_back(box);
    }
    return process(std::move(msg));
  }

  py::list flush() {
    std::vector<ObstacleFrame> frames;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      frames = pipeline_.flush();
    }
    return toList(frames);
  }

  py::object counters() { return toPython(toJson(pipeline_.counters())); }
  py::object timings() { return toPython(toJson(pipeline_.timings())); }
  // The C++ pipeline's own time in the last add_* call: the binding's overhead is the
  // call's time less this (python/bench/bench_add_lidar.py).
  double lastProcessSeconds() const { return last_seconds_; }

 private:
  py::list process(SensorMessage message) {
    std::vector<ObstacleFrame> frames;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      try {
        const auto start = std::chrono::steady_clock::now();
        frames = pipeline_.process(message);
        last_seconds_ =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      } catch (const DepthFormatError& e) {  // a frame that does not fit its camera
        throw py::value_error(std::string("depth: ") + e.what());
      }
    }
    return toList(frames);
  }

  static py::list toList(const std::vector<ObstacleFrame>& frames) {
    py::list out;
    for (const ObstacleFrame& f : frames) out.append(frameToPython(f));
    return out;
  }

  std::mutex mutex_;
  Pipeline pipeline_;
  double last_seconds_ = 0.0;
};

}  // namespace

void bindPipeline(py::module_& m) {
  py::class_<PyPipeline>(m, "Pipeline", R"(The LV-DOT pipeline fed message by message.

Each stream in its own stamp order, streams interleaved in any order. Every add_* call
returns the obstacle frames that became ready (dicts shaped as tracks.jsonl lines);
flush() returns the rest at the end of the input.)")
      .def(py::init<const py::object&, const std::string&>(), py::arg("config") = py::none(),
           py::arg("mode") = "fused")
      .def("add_odometry", &PyPipeline::addOdometry, py::arg("stamp"), py::arg("position"),
           py::arg("quaternion_xyzw"),
           "Body pose in the world: position (x, y, z) m and rotation (x, y, z, w).")
      .def("add_lidar", &PyPipeline::addLidar, py::arg("stamp"), py::arg("points"),
           "One LiDAR scan: float32 N×3 (x, y, z) or N×4 (x, y, z, intensity; ignored) in the "
           "LiDAR's frame (rig.body_from_lidar).")
      .def("add_depth", &PyPipeline::addDepth, py::arg("stamp"), py::arg("depth"),
           py::arg("camera") = 0,
           "One depth image H×W: uint16 millimetres or float32 metres, 0 = no return.")
      .def("add_color", &PyPipeline::addColor, py::arg("stamp"), py::arg("rgb"),
           py::arg("camera") = 0,
           "One color image: uint8 H×W×3 in RGB order, the camera's full resolution (its 2D "
           "person boxes need a detector: the Python Pipeline has none, so use add_boxes).")
      .def("add_boxes", &PyPipeline::addBoxes, py::arg("stamp"), py::arg("boxes"),
           py::arg("camera") = 0,
           "2D person boxes of one color frame: float64 N×4 (x1, y1, x2, y2) or N×5 (with "
           "score) pixels.")
      .def("flush", &PyPipeline::flush, "The frames still waiting (end of input).")
      .def("counters", &PyPipeline::counters,
           "Messages given, processed and skipped by reason (summary.json's \"pipeline\").")
      .def("timings", &PyPipeline::timings, "Per-stage timings (timing.json).")
      .def("last_process_seconds", &PyPipeline::lastProcessSeconds,
           "Seconds the C++ pipeline took inside the last add_* call (without the binding's "
           "conversions).");
}

}  // namespace lvdot::python
