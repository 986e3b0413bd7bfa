#pragma once
// What a run reports besides its tracks: per-stage timing (like the paper's Table II) and
// the counts of what it read and skipped.
#include <nlohmann/json.hpp>
#include <string>

#include "lvdot/core/timing.hpp"
#include "lvdot/pipeline/pipeline.hpp"

namespace lvdot {

// {"stage": {"count", "mean_ms", "std_ms", "median_ms", "p95_ms"}, ...}
nlohmann::json toJson(const StageTimings& timings);
std::string formatTimingTable(const StageTimings& timings);
nlohmann::json toJson(const PipelineCounters& counters);
// {"odometry": {"received", "out_of_order", ...}, "lidar": ..., "ticks", "carries", "epochs"}
nlohmann::json toJson(const SyncCounters& counters);
// Writes `value` to `path` (pretty-printed); throws std::runtime_error naming the path.
void writeJsonFile(const std::string& path, const nlohmann::json& value);

}  // namespace lvdot
