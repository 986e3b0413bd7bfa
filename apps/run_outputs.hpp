#pragma once
// `lvdot run --video FILE --record FILE`: the sinks for a bag, built from what it holds.
#include <string>

#include "lvdot/config.hpp"
#include "lvdot_ros/bag_reader.hpp"
#include "run_sinks.hpp"

namespace lvdot::cli {

// The sinks of the run: a video at `video` and a results bag at `record` (each when not
// empty). The primary camera's color images are drawn into when the bag has them, else its
// depth frames. Throws std::runtime_error or ros1::BagError naming a file that cannot be
// created, and std::invalid_argument for a record file that is not a .bag.
RunSinks makeRunSinks(const std::string& video, int video_height, const std::string& record,
                      const Config& config, const ros1::BagReader& reader, bool fixed);

}  // namespace lvdot::cli
