#pragma once
// `lvdot run --record` as a user runs it: the command line, and a scratch folder per test.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace lvdot::ros1::testing {

struct Result {
  int code;
  std::string output;
};

inline Result shell(const std::string& cmd) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen((cmd + " 2>&1").c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf{};
  while (pipe && fgets(buf.data(), buf.size(), pipe.get())) out += buf.data();
  const int status = pclose(pipe.release());
  return {WEXITSTATUS(status), out};
}

inline Result lvdot(const std::string& args) {
  return shell(std::string(LVDOT_CLI_PATH) + " " + args);
}

struct Recorded {
  std::string dir =
      (std::filesystem::temp_directory_path() / ("lvdot_record_" + std::to_string(getpid())))
          .string();
  Recorded() {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~Recorded() { std::filesystem::remove_all(dir); }
};

}  // namespace lvdot::ros1::testing
