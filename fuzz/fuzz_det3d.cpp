// Fuzz target: det3d.jsonl (docs/formats.md §3), as `lvdot run --det3d` reads it. Bad input
// must end in a std::runtime_error naming the file and line.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "fuzz_input.hpp"
#include "lvdot/io/tracks_jsonl.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static lvdot::fuzz::InputFile file(".jsonl");
  try {
    lvdot::ReadReport report;
    lvdot::readDetections3d(file.write(data, size), &report);
  } catch (const std::runtime_error&) {
  }
  return 0;
}
