// Fuzz target: truth.json (docs/formats.md §5), as `lvdot eval` reads it. Bad input must
// end in a std::runtime_error naming the file and the place.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "fuzz_input.hpp"
#include "lvdot/io/truth_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static lvdot::fuzz::InputFile file(".json");
  try {
    lvdot::readTruth(file.write(data, size));
  } catch (const std::runtime_error&) {
  }
  return 0;
}
