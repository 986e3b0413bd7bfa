#pragma once
// Simulated sensor frames shared by the benchmarks.
#include "lvdot/config.hpp"
#include "lvdot/sim/simulator.hpp"

namespace lvdot::bench {

struct DepthFixture {
  DepthFrame frame;
  PinholeCamera camera;
  Pose world_from_camera;
};

// Depth frame `k` of the office preset, seed 1, with its camera and pose.
inline DepthFixture officeDepthFrame(int k) {
  const SensorRig rig = Config{}.rig.toRig();
  sim::SimOptions options;
  options.lidar.enabled = false;
  options.color.enabled = false;
  const sim::Simulator sim("office", 1, rig, options);
  DepthFixture out;
  out.frame = sim.depthFrame(k).frame;
  out.frame.stamp = sim.stampOf(sim::Simulator::kDepth, k);
  out.camera = rig.cameras.front().depth;
  out.world_from_camera = sim.world().robotPose(sim.timeOf(sim::Simulator::kDepth, k)) *
                          rig.cameras.front().body_from_depth;
  return out;
}

}  // namespace lvdot::bench
