#pragma once
// Streams simulated sensor messages (odometry, LiDAR, depth, 2D person detections) in the
// order a robot receives them, with ground truth per LiDAR scan. Every frame is a pure
// function of (world, rig, options, frame index, seed): nothing is pre-rendered and memory
// does not grow with duration (apart from the truth frames and one odometry drift knot a
// second). By default the sensors are honest (see SimOptions); SimOptions::oracle() gives
// the earlier exact odometry, exact extrinsics, edge holes without flying pixels and the
// near-oracle 2D detector without latency.
#include <cstdint>
#include <deque>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lvdot/core/messages.hpp"
#include "lvdot/core/rig.hpp"
#include "lvdot/core/types.hpp"
#include "lvdot/sim/calibration_error.hpp"
#include "lvdot/sim/depth_model.hpp"
#include "lvdot/sim/lidar_model.hpp"
#include "lvdot/sim/odometry_error.hpp"
#include "lvdot/sim/person_detector.hpp"
#include "lvdot/sim/world.hpp"

namespace lvdot::sim {

struct SimOptions {
  double duration = 20.0;             // seconds; messages with relative time < duration
  double start_stamp = 1700000000.0;  // stamp of relative time 0 (first LiDAR scan)
  LidarOptions lidar;
  DepthOptions depth;
  DetectorOptions color;
  OdometryOptions odometry;  // noise and drift on by default (odometry_error.hpp)
  // The rig the simulator renders with is the one it was given (and reports) with this
  // calibration error; 0, 0: exact.
  CalibrationErrorOptions calibration;
  int observable_min_lidar_points = 5;    // observable: this many LiDAR returns…
  int observable_min_depth_pixels = 150;  // …or this many pixels in the nearest depth frame

  // Every realism feature off: exact odometry and extrinsics, no flying pixels, the
  // near-oracle 2D detector without latency (the sensors of the figures before issue 11).
  static SimOptions oracle();
};

// Mid-360 on top of the body, one D435i looking forward from (0.1, 0, 0).
SensorRig defaultRig();

class Simulator {
 public:
  enum Stream { kOdometry = 0, kLidar, kDepth, kColor, kNumStreams };  // tie order

  // Throws std::invalid_argument for a non-positive rate or an invalid camera of an
  // enabled sensor.
  Simulator(World world, SensorRig rig, SimOptions options = {});
  // A preset world (see presetNames()) of options.duration seconds.
  Simulator(const std::string& scenario, std::uint64_t seed, const SensorRig& rig = defaultRig(),
            const SimOptions& options = {});

  // The next message in delivery order; none once the duration is over. Every message is
  // delivered at its stamp (ties: odometry, LiDAR, depth, color, cameras in rig order),
  // except the 2D detections: they keep their image's stamp and are delivered
  // deliveryOf() later, after everything stamped before that (as a real detector's boxes
  // reach a consumer late). Stamps are therefore in order within each stream, not across
  // them.
  std::optional<SensorMessage> next();
  // Truth frames, one per emitted scan, in order. A frame appears once the depth frame
  // nearest to its scan has been rendered (at most one depth period later); all are
  // present after next() has returned none.
  const std::vector<TruthFrame>& truth() const { return truth_; }
  // The truth frames so far, moved out (a long run's truth is not copied, or not kept by a
  // caller that does not score); truth() then holds only the frames that come later.
  std::vector<TruthFrame> takeTruth() { return std::exchange(truth_, {}); }
  // Scenario, seed, options, rig and static geometry, for truth.json's "meta".
  nlohmann::json meta() const;

  const World& world() const { return world_; }
  // The rig as given: the one reported (bag tf, meta) and that the pipeline is told of.
  const SensorRig& rig() const { return rig_; }
  // The rig the sensors are rendered with: rig() with the calibration error.
  const SensorRig& trueRig() const { return true_rig_; }
  const SimOptions& options() const { return options_; }

  // Frame `index` of one stream, rendered on demand (the stamps are left at 0 in the
  // results' frames; see stampOf). Depth and color frames are per camera of the rig (all
  // cameras share their stamps); std::out_of_range for a camera the rig does not have.
  LidarResult lidarScan(std::int64_t index) const;
  DepthResult depthFrame(std::int64_t index, int camera = 0) const;
  Detections2D detections(std::int64_t index, int camera = 0) const;
  OdometryMsg odometry(std::int64_t index) const;
  double stampOf(Stream stream, std::int64_t index) const;
  double timeOf(Stream stream, std::int64_t index) const;  // relative to start_stamp
  // When color frame `index`'s boxes are delivered (absolute, as stamps): its stamp plus a
  // latency drawn per frame and camera in [latency_min, latency_max].
  double deliveryOf(std::int64_t index, int camera = 0) const;
  // Frames of the stream within the duration (0 when disabled).
  std::int64_t frameCount(Stream stream) const;

 private:
  struct Schedule {
    std::int64_t period_ns = 0, offset_ns = 0, count = 0, next = 0;
    int camera = 0;  // the next frame's camera (depth and color)
  };
  struct PendingTruth {
    TruthFrame frame;
    std::vector<int> lidar_points;
    std::int64_t depth_index = -1;  // nearest depth frame, -1 when there is none
  };

  struct Delivery {  // a color frame waiting for its delivery time
    std::int64_t ns = 0, index = 0;
    int camera = 0;
  };
  // Generators of the derived draws, apart from every stream's own.
  enum Draw : std::uint64_t { kOdometryDrift = 16, kColorLatency, kCalibration };

  std::int64_t timeNs(Stream s, std::int64_t index) const;
  std::int64_t deliveryNs(std::int64_t index, int camera) const;
  std::int64_t nearestDepthFrame(std::int64_t t_ns) const;
  Rng rngFor(Stream s, std::int64_t index, int camera = 0) const;
  Rng rngFor(std::uint64_t stream, std::int64_t index, int camera) const;
  std::optional<Delivery> nextDelivery();
  const CameraRig& cameraAt(int camera) const;
  SensorMessage emit(Stream s, std::int64_t index, int camera);
  void finalizeTruth(bool all);

  World world_;
  SensorRig rig_;
  SimOptions options_;
  SensorRig true_rig_;
  OdometryError odometry_error_;
  std::vector<Cylinder> decoys_;       // person-like statics for the 2D detector
  std::vector<Delivery> color_queue_;  // color frames past their stamp, not yet delivered
  Schedule schedule_[kNumStreams];
  std::vector<TruthFrame> truth_;
  std::deque<PendingTruth> pending_;
  std::map<std::int64_t, std::vector<int>> depth_pixels_;  // recent depth frames only
  std::int64_t last_depth_ = -1;
};

// The meta block on its own (Simulator::meta uses it); `true_rig`, when given, is the rig
// the sensors were rendered with (written as "true_rig").
nlohmann::json simulationMeta(const World& world, const SensorRig& rig, const SimOptions& options,
                              const SensorRig* true_rig = nullptr);

}  // namespace lvdot::sim
