// Fuzz target: det2d.jsonl (docs/formats.md §2) for two cameras, as `lvdot run --det2d`
// reads it. A bad line is skipped and counted; nothing may throw once the file opened.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "lvdot/io/det2d_jsonl.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static lvdot::fuzz::InputFile file(".jsonl");
  lvdot::readDet2d(file.write(data, size), {{{640, 480}}, {{320, 240}}});
  return 0;
}
