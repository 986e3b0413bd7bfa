#include "lvdot/core/executable.hpp"

#include <filesystem>

namespace lvdot {

std::string executablePath() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? "" : exe.string();
}

}  // namespace lvdot
