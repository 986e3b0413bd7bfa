// Fuzz target: a rosbag2 sqlite3 file (its tables and CDR blobs) read whole by BagReader, as `lvdot
// run --bag` does: the summary, camera_info and /tf_static up front, then every message decoded.
// Bad input must end in one BagError naming the file.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "lvdot_ros/bag_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static lvdot::fuzz::InputFile file(".db3");
  try {
    lvdot::ros1::BagReader reader(file.write(data, size));
    while (reader.next()) {
    }
  } catch (const lvdot::ros1::BagError&) {
  }
  return 0;
}
