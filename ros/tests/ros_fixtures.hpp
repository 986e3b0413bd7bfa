#pragma once
// Shared by the bag tests: a temporary folder, the short simulated run they write, and
// reading a whole bag.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "lvdot/sim/simulator.hpp"
#include "lvdot_ros/bag_reader.hpp"
#include "lvdot_ros/bag_writer.hpp"

namespace lvdot::ros1::testing {

// A fresh folder under the system's temporary directory, removed with its contents.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("lvdot_ros_" + std::to_string(::getpid()) + "_" + (info ? info->name() : "x"));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// The office scene, seed 1, 2 s: about 25 MB of bag.
inline sim::Simulator officeRun() {
  sim::SimOptions options;
  options.duration = 2.0;
  return sim::Simulator("office", 1, sim::defaultRig(), options);
}

// Per stream, the stamps of a message sequence (index = SensorMessage alternative).
struct Stamps {
  std::vector<double> of[std::variant_size_v<SensorMessage>];
  long total = 0;

  void add(const SensorMessage& m) {
    of[m.index()].push_back(stampOf(m));
    ++total;
  }
};

// Reads `path` to its end; `error` gets the BagError text if one ends the reading.
inline Stamps readAll(BagReader& reader, std::string* error = nullptr) {
  Stamps stamps;
  try {
    while (const auto m = reader.next()) stamps.add(*m);
  } catch (const BagError& e) {
    if (!error) throw;
    *error = e.what();
  }
  return stamps;
}

}  // namespace lvdot::ros1::testing
