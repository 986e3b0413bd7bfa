#pragma once
// Running the `lvdot` command as a user does, for the command-line tests.
#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace lvdot::test {

struct Result {
  int code;
  std::string output;
};

// `env`: assignments put before the command ("NAME=value ...").
inline Result run(const std::string& args, const std::string& env = "") {
  const std::string cmd =
      (env.empty() ? "" : env + " ") + std::string(LVDOT_CLI_PATH) + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf{};
  while (pipe && fgets(buf.data(), buf.size(), pipe.get())) out += buf.data();
  const int status = pclose(pipe.release());
  return {WEXITSTATUS(status), out};
}

inline std::string tempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("lvdot_cli_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace lvdot::test
