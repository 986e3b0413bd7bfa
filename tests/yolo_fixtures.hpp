#pragma once
// Shared by the YOLO tests: the darknet package's person.jpg and where its person is,
// the model's presence, and a fixture with a fresh folder for model files.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "lvdot/color/yolo_detector.hpp"

namespace lvdot::testing {
namespace fs = std::filesystem;

inline const char* const kPersonJpg = "/usr/share/darknet/data/person.jpg";

// person.jpg (640 × 424), measured by eye: the person's hat top is near y = 98, the boots
// end near y = 373, the jacket's left edge near x = 191 and the right glove near x = 275;
// the dog spans about x 70–200, y 262–345; the horse x 405–600, y 140–345.
inline void expectPersonBox(const Detection2D& d) {
  EXPECT_EQ(d.label, "person");
  EXPECT_GE(d.score, 0.5);
  const double cx = 0.5 * (d.box.x1 + d.box.x2), cy = 0.5 * (d.box.y1 + d.box.y2);
  EXPECT_GT(cx, 215);
  EXPECT_LT(cx, 250);
  EXPECT_GT(cy, 215);
  EXPECT_LT(cy, 260);
  EXPECT_GT(d.box.x1, 165);
  EXPECT_LT(d.box.x1, 210);
  EXPECT_GT(d.box.x2, 255);
  EXPECT_LT(d.box.x2, 300);
  EXPECT_GT(d.box.y1, 65);
  EXPECT_LT(d.box.y1, 125);
  EXPECT_GT(d.box.y2, 345);
  EXPECT_LT(d.box.y2, 400);
}

inline ColorImage personImage() {
  return {12.5, cv::imread(kPersonJpg, cv::IMREAD_COLOR)};
}

// The model ships with lvdot and the photo comes with scripts/install-deps: either one
// missing is a failure, not a reason to skip.
#define REQUIRE_MODEL()                                                                   \
  do {                                                                                    \
    std::string why; /* the warning lists where it looked */                              \
    if (findModelDir({}).empty() && !makeYoloDetector({}, &why)) FAIL() << why;           \
    if (!fs::exists(kPersonJpg))                                                          \
      FAIL() << kPersonJpg << " missing: install package darknet (scripts/install-deps)"; \
  } while (0)

// A fresh folder per test (and per process: other build folders may run these tests too).
class YoloModel : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("lvdot_yolo_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void writeFile(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
  }
  // Copies the model file `name` in; `bytes` >= 0 keeps only that many leading bytes.
  void copyModelFile(const std::string& name, long bytes = -1) const {
    const std::string src = (fs::path(findModelDir(YoloConfig{})) / name).string();
    std::ifstream in(src, std::ios::binary);
    std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes >= 0) data.resize(static_cast<std::size_t>(bytes));
    writeFile(name, data);
  }
  YoloConfig localConfig() const {
    YoloConfig c;
    c.model_dir = dir_.string();
    return c;
  }
  // The ModelError message of building a detector from `config` ("" if none was thrown).
  static std::string modelError(const YoloConfig& config) {
    try {
      makeYoloDetector(config, nullptr);
    } catch (const ModelError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

// Restores an environment variable when the test ends.
class EnvGuard {
 public:
  explicit EnvGuard(const char* name) : name_(name) {
    const char* v = std::getenv(name);
    had_ = v != nullptr;
    if (had_) old_ = v;
  }
  ~EnvGuard() { had_ ? ::setenv(name_, old_.c_str(), 1) : ::unsetenv(name_); }

 private:
  const char* name_;
  bool had_ = false;
  std::string old_;
};

}  // namespace lvdot::testing
