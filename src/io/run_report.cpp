#include "lvdot/io/run_report.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace lvdot {

nlohmann::json toJson(const StageTimings& timings) {
  nlohmann::json out = nlohmann::json::object();
  for (const std::string& stage : timings.stages()) {
    const TimingSummary s = timings.summary(stage);
    out[stage] = {{"count", s.count},
                  {"mean_ms", s.mean_ms},
                  {"std_ms", s.std_ms},
                  {"median_ms", s.median_ms},
                  {"p95_ms", s.p95_ms}};
  }
  return out;
}

std::string formatTimingTable(const StageTimings& timings) {
  std::ostringstream out;
  char line[160];
  std::snprintf(line, sizeof line, "%-20s %7s %9s %9s %9s %9s\n", "stage", "count", "mean ms",
                "std ms", "median ms", "p95 ms");
  out << line;
  for (const std::string& stage : timings.stages()) {
    const TimingSummary s = timings.summary(stage);
    std::snprintf(line, sizeof line, "%-20s %7zu %9.3f %9.3f %9.3f %9.3f\n", stage.c_str(), s.count,
                  s.mean_ms, s.std_ms, s.median_ms, s.p95_ms);
    out << line;
  }
  return out.str();
}

nlohmann::json toJson(const PipelineCounters& c) {
  return {{"odometry", c.odometry},
          {"odometry_rejected", c.odometry_rejected},
          {"scans", c.scans},
          {"scans_processed", c.scans_processed},
          {"scans_skipped_no_pose", c.scans_no_pose},
          {"scans_skipped_out_of_order", c.scans_out_of_order},
          {"non_finite_points_dropped", c.non_finite_points},
          {"depth_frames", c.depth_frames},
          {"depth_processed", c.depth_processed},
          {"depth_skipped_no_pose", c.depth_no_pose},
          {"depth_skipped_out_of_order", c.depth_out_of_order},
          {"color_images", c.color_images},
          {"color_images_without_detector", c.color_images_undetected},
          {"boxes_frames", c.boxes_frames},
          {"boxes_processed", c.boxes_processed},
          {"boxes_skipped_no_pose", c.boxes_no_pose},
          {"boxes_skipped_out_of_order", c.boxes_out_of_order},
          {"ticks_with_visual", c.ticks_with_visual},
          {"ticks_with_boxes", c.ticks_with_boxes},
          {"visual_fused", c.visual_fused},
          {"visual_dropped", c.visual_dropped},
          {"visual_kept", c.visual_kept},
          {"splits", c.splits},
          {"persons", c.persons},
          {"frames_out", c.frames_out},
          {"frames_extrapolated", c.frames_extrapolated},
          {"floor_fits", c.floor_fits},
          {"floor_misses", c.floor_misses}};
}

nlohmann::json toJson(const SyncCounters& c) {
  const auto stream = [](const StreamCounters& s) -> nlohmann::json {
    return {{"received", s.received},     {"out_of_order", s.out_of_order},
            {"no_pose", s.no_pose},       {"late", s.late},
            {"far_stamp", s.far_stamp},   {"unused", s.unused},
            {"waited_out", s.waited_out}, {"silences", s.silences}};
  };
  return {{"odometry", stream(c.odometry)}, {"lidar", stream(c.lidar)}, {"depth", stream(c.depth)},
          {"color", stream(c.color)},       {"boxes", stream(c.boxes)}, {"ticks", c.ticks},
          {"carries", c.carries},           {"epochs", c.epochs}};
}

void writeJsonFile(const std::string& path, const nlohmann::json& value) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << value.dump(2) << "\n";
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace lvdot
