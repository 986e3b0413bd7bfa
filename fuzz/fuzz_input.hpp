#pragma once
// What the fuzz targets share: the input as a file (for readers that take a path) and as a
// serialized message in either wire format. A target accepts only the named errors its
// reader documents; anything else (another exception, a crash, a sanitizer report) is a
// finding.
#include <unistd.h>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace lvdot::fuzz {

// A file in the temp folder holding the current input, removed at exit. One per target and
// process (the pid in its name), so parallel fuzzers do not share it.
class InputFile {
 public:
  explicit InputFile(const std::string& suffix)
      : path_((std::filesystem::temp_directory_path() /
               ("lvdot_fuzz_" + std::to_string(::getpid()) + suffix))
                  .string()) {}
  ~InputFile() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  const std::string& write(const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path_;
  }

 private:
  std::string path_;
};

}  // namespace lvdot::fuzz
