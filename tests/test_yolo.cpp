// YOLO person detector (OpenCV DNN, Yolo-Fastest 1.1): letterbox geometry, detections on
// the darknet package's person.jpg, model discovery and corrupt model files.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "lvdot/color/letterbox.hpp"
#include "lvdot/color/yolo_detector.hpp"

namespace lvdot {
namespace {

namespace fs = std::filesystem;

const char* const kPersonJpg = "/usr/share/darknet/data/person.jpg";

// person.jpg (640 × 424), measured by eye: the person's hat top is near y = 98, the boots
// end near y = 373, the jacket's left edge near x = 191 and the right glove near x = 275;
// the dog spans about x 70–200, y 262–345; the horse x 405–600, y 140–345.
void expectPersonBox(const Detection2D& d) {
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

ColorImage personImage() {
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

TEST(YoloLetterbox, PointMapsBackToItself) {
  // 640 × 424 into 320: scale 1/2, resized 320 × 212, centred 54 px down.
  const Letterbox wide = letterboxFor({640, 424}, 320);
  EXPECT_EQ(wide.width, 320);
  EXPECT_EQ(wide.height, 212);
  EXPECT_EQ(wide.pad_x, 0);
  EXPECT_EQ(wide.pad_y, 54);
  const cv::Point2d q = wide.toInput({100, 200});
  EXPECT_DOUBLE_EQ(q.x, 50);
  EXPECT_DOUBLE_EQ(q.y, 154);
  const cv::Point2d p = wide.toImage(q);
  EXPECT_DOUBLE_EQ(p.x, 100);
  EXPECT_DOUBLE_EQ(p.y, 200);

  // 300 × 600 into 416: scale 416/600, resized 208 × 416, centred 104 px right; the image
  // centre lands on the input centre.
  const Letterbox tall = letterboxFor({300, 600}, 416);
  EXPECT_EQ(tall.width, 208);
  EXPECT_EQ(tall.pad_x, 104);
  EXPECT_EQ(tall.pad_y, 0);
  const cv::Point2d c = tall.toInput({150, 300});
  EXPECT_NEAR(c.x, 208, 1e-9);
  EXPECT_NEAR(c.y, 208, 1e-9);
  const cv::Point2d corner = tall.toImage(tall.toInput({299, 17.25}));
  EXPECT_NEAR(corner.x, 299, 1e-9);
  EXPECT_NEAR(corner.y, 17.25, 1e-9);
}

TEST(YoloLetterbox, ImageSitsCentredOnGrey) {
  // A uniform red 64 × 32 image into 32: rows 8–23 red, the rest grey.
  const cv::Mat red(32, 64, CV_8UC3, cv::Scalar(0, 0, 255));
  const cv::Mat out = letterboxImage(red, letterboxFor(red.size(), 32));
  ASSERT_EQ(out.size(), cv::Size(32, 32));
  ASSERT_EQ(out.type(), CV_8UC3);
  for (int y : {0, 7, 24, 31}) EXPECT_EQ(out.at<cv::Vec3b>(y, 5), cv::Vec3b(127, 127, 127));
  for (int y : {8, 15, 23}) EXPECT_EQ(out.at<cv::Vec3b>(y, 0), cv::Vec3b(0, 0, 255));
}

TEST(YoloLetterbox, DegenerateSizesStayDefined) {
  // A 1000 × 1 strip would round to 0 rows: it keeps one.
  const Letterbox strip = letterboxFor({1000, 1}, 320);
  EXPECT_EQ(strip.width, 320);
  EXPECT_EQ(strip.height, 1);
  EXPECT_EQ(strip.pad_y, 159);
  const cv::Mat out = letterboxImage(cv::Mat(1, 1000, CV_8UC3, cv::Scalar::all(0)), strip);
  EXPECT_EQ(out.at<cv::Vec3b>(159, 10), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(out.at<cv::Vec3b>(158, 10), cv::Vec3b(127, 127, 127));
  // An empty image gives a grey canvas, not a crash.
  EXPECT_EQ(letterboxImage(cv::Mat(), letterboxFor({0, 0}, 32)).size(), cv::Size(32, 32));
}

TEST(YoloDetector, FindsThePersonAt320) {
  REQUIRE_MODEL();
  YoloDetector yolo;
  const Detections2D out = yolo.detect(personImage());
  EXPECT_DOUBLE_EQ(out.stamp, 12.5);
  ASSERT_EQ(out.boxes.size(), 1u);  // dog and horse are not kept classes
  expectPersonBox(out.boxes[0]);
}

TEST(YoloDetector, FindsThePersonAt416) {
  REQUIRE_MODEL();
  YoloConfig config;
  config.input_size = 416;
  YoloDetector yolo(config);
  const Detections2D out = yolo.detect(personImage());
  ASSERT_EQ(out.boxes.size(), 1u);
  expectPersonBox(out.boxes[0]);
}

TEST(YoloDetector, BodyModelFindsThePerson) {
  REQUIRE_MODEL();
  YoloConfig config;
  config.cfg = "yolo-fastest-1.1_body.cfg";
  config.weights = "yolo-fastest-1.1_body.weights";
  config.names = "body.names";
  config.classes = {"body"};
  YoloDetector yolo(config);
  const Detections2D out = yolo.detect(personImage());
  ASSERT_EQ(out.boxes.size(), 1u);
  Detection2D d = out.boxes[0];
  EXPECT_EQ(d.label, "body");
  d.label = "person";
  expectPersonBox(d);
}

TEST(YoloDetector, KeepsTheConfiguredClassesSortedByScore) {
  REQUIRE_MODEL();
  YoloConfig config;
  // Yolo-Fastest calls the white horse a sheep (0.93; "horse" stays below 0.4): either
  // label is accepted there, as one box.
  config.classes = {"person", "dog", "horse", "sheep"};
  YoloDetector yolo(config);
  const Detections2D out = yolo.detect(personImage());
  int persons = 0, dogs = 0, horses = 0;
  for (std::size_t i = 0; i < out.boxes.size(); ++i) {
    const Detection2D& d = out.boxes[i];
    if (i > 0) {
      EXPECT_GE(out.boxes[i - 1].score, d.score);
    }
    EXPECT_GE(d.score, config.confidence);
    const double cx = 0.5 * (d.box.x1 + d.box.x2), cy = 0.5 * (d.box.y1 + d.box.y2);
    if (d.label == "person") {
      ++persons;
    } else if (d.label == "dog") {
      ++dogs;
      EXPECT_NEAR(cx, 135, 25);
      EXPECT_NEAR(cy, 305, 25);
    } else if (d.label == "horse" || d.label == "sheep") {
      ++horses;
      EXPECT_NEAR(cx, 505, 30);
      EXPECT_NEAR(cy, 240, 30);
    } else {
      ADD_FAILURE() << "unexpected label " << d.label;
    }
  }
  EXPECT_EQ(persons, 1);
  EXPECT_EQ(dogs, 1);
  EXPECT_EQ(horses, 1);
}

TEST(YoloDetector, IsDeterministicAndQuietOnBlankImages) {
  REQUIRE_MODEL();
  YoloDetector yolo;
  const Detections2D a = yolo.detect(personImage());
  const Detections2D b = yolo.detect(personImage());
  ASSERT_EQ(a.boxes.size(), b.boxes.size());
  for (std::size_t i = 0; i < a.boxes.size(); ++i) {
    EXPECT_EQ(a.boxes[i].box.x1, b.boxes[i].box.x1);
    EXPECT_EQ(a.boxes[i].box.y2, b.boxes[i].box.y2);
    EXPECT_EQ(a.boxes[i].score, b.boxes[i].score);
  }
  const ColorImage grey{1.0, cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(90))};
  EXPECT_TRUE(yolo.detect(grey).boxes.empty());
  // Extreme shapes give a defined (empty or in-image) result.
  for (const cv::Size& s : {cv::Size(1, 1), cv::Size(3, 2000), cv::Size(2000, 3)}) {
    const Detections2D out = yolo.detect({0.0, cv::Mat(s, CV_8UC3, cv::Scalar(20, 200, 90))});
    for (const Detection2D& d : out.boxes) {
      EXPECT_GE(d.box.x1, 0);
      EXPECT_LE(d.box.x2, s.width);
      EXPECT_GE(d.box.y1, 0);
      EXPECT_LE(d.box.y2, s.height);
    }
  }
}

TEST(YoloDetector, RejectsImagesThatAreNotBgr8) {
  REQUIRE_MODEL();
  YoloDetector yolo;
  EXPECT_THROW(yolo.detect({0.0, cv::Mat()}), std::invalid_argument);
  for (int type : {CV_8UC1, CV_8UC4, CV_32FC3, CV_16UC3}) {
    try {
      yolo.detect({0.0, cv::Mat(48, 64, type, cv::Scalar::all(0))});
      ADD_FAILURE() << "no exception for type " << type;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("CV_8UC3"), std::string::npos) << e.what();
    }
  }
}

TEST(YoloDetector, RejectsBadConfig) {
  YoloConfig config;
  config.input_size = 300;  // not a multiple of 32: checked before any file is read
  EXPECT_THROW(YoloDetector{config}, std::invalid_argument);
  config.input_size = 320;
  config.confidence = 1.5;
  EXPECT_THROW(YoloDetector{config}, std::invalid_argument);
}

TEST_F(YoloModel, MissingModelGivesNullptrAndAWarning) {
  YoloConfig config = localConfig();  // an empty folder
  std::string warning;
  EXPECT_EQ(makeYoloDetector(config, &warning), nullptr);
  EXPECT_EQ(warning.rfind("color detection off: no YOLO model found (looked in ", 0), 0u)
      << warning;
  EXPECT_NE(warning.find(dir_.string()), std::string::npos) << warning;
  EXPECT_NE(warning.find("LVDOT_MODEL_DIR"), std::string::npos) << warning;
  EXPECT_EQ(makeYoloDetector(config, nullptr), nullptr);  // no warning wanted: still fine
  // The constructor itself reports the missing file.
  try {
    YoloDetector yolo(config);
    ADD_FAILURE() << "no ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("yolo-fastest-1.1.cfg"), std::string::npos);
  }
  // A cfg without its weights is also "not found".
  writeFile("yolo-fastest-1.1.cfg", "[net]\n");
  EXPECT_EQ(makeYoloDetector(config, &warning), nullptr);
  EXPECT_NE(warning.find(path("yolo-fastest-1.1.weights")), std::string::npos) << warning;
}

TEST_F(YoloModel, FindModelDirTakesConfigThenEnvThenSearchList) {
  EnvGuard guard("LVDOT_MODEL_DIR");
  const std::string with_cfg = dir_.string();
  writeFile("yolo-fastest-1.1.cfg", "[net]\n");
  fs::create_directories(dir_ / "empty");
  const std::string empty = path("empty");
  YoloConfig config;
  ::setenv("LVDOT_MODEL_DIR", empty.c_str(), 1);
  config.model_dir = with_cfg;
  EXPECT_EQ(findModelDir(config), with_cfg);  // the configuration wins over the variable
  config.model_dir = empty;
  EXPECT_EQ(findModelDir(config), "");  // an explicit folder is not replaced by the search
  config.model_dir = "";
  EXPECT_EQ(findModelDir(config), "");  // nor is the variable
  ::setenv("LVDOT_MODEL_DIR", with_cfg.c_str(), 1);
  EXPECT_EQ(findModelDir(config), with_cfg);
  ::setenv("LVDOT_MODEL_DIR", "", 1);  // empty counts as unset
  EXPECT_EQ(modelDirCandidates(config, "/opt/lvdot/bin/lvdot"),
            (std::vector<std::string>{"/opt/lvdot/bin/models/yolo-fastest-1.1",
                                      "/opt/lvdot/share/lvdot/models/yolo-fastest-1.1"}));
  EXPECT_EQ(modelDirCandidates(config, "b/./lvdot"),
            (std::vector<std::string>{"b/models/yolo-fastest-1.1",
                                      "share/lvdot/models/yolo-fastest-1.1"}));
  EXPECT_TRUE(modelDirCandidates(config, "").empty());
  config.model_dir = with_cfg;  // the executable matters only to the search
  EXPECT_EQ(modelDirCandidates(config, "/opt/lvdot/bin/lvdot"), std::vector<std::string>{with_cfg});
}

TEST(YoloModelDir, FindsTheShippedModelBesideTheExecutable) {
  EnvGuard guard("LVDOT_MODEL_DIR");
  ::unsetenv("LVDOT_MODEL_DIR");
  // The build tree: this test program sits beside the link CMake made to the source's
  // models/, and that is the folder found (from any working directory).
  const fs::path exe = executablePath(), cwd = fs::current_path();
  EXPECT_EQ(exe.filename(), "lvdot_tests");
  fs::current_path(fs::temp_directory_path());
  const std::string found = findModelDir({});
  fs::current_path(cwd);
  EXPECT_EQ(found, (exe.parent_path() / "models" / kModelFolder).string());
  const fs::path shipped = fs::path(LVDOT_SOURCE_DIR) / "models" / kModelFolder;
  std::error_code ec;
  EXPECT_TRUE(fs::equivalent(found, shipped, ec)) << found << " is not " << shipped;
  for (const char* f : {"yolo-fastest-1.1.cfg", "yolo-fastest-1.1.weights", "coco.names", "LICENSE",
                        "yolo-fastest-1.1_body.weights", "body.names"})
    EXPECT_TRUE(fs::is_regular_file(shipped / f)) << shipped / f;
}

TEST_F(YoloModel, TruncatedWeightsThrowModelErrorNamingTheFile) {
  REQUIRE_MODEL();
  copyModelFile("yolo-fastest-1.1.cfg");
  copyModelFile("coco.names");
  const long full = static_cast<long>(
      fs::file_size(fs::path(findModelDir(YoloConfig{})) / "yolo-fastest-1.1.weights"));
  // Half a file, all but the last float, a header cut short: OpenCV itself accepts the
  // first two silently (it reads past the end), the size check does not.
  for (long bytes : {full / 2, full - 4, 10L}) {
    copyModelFile("yolo-fastest-1.1.weights", bytes);
    const std::string error = modelError(localConfig());
    EXPECT_NE(error.find(path("yolo-fastest-1.1.weights")), std::string::npos)
        << bytes << " bytes: '" << error << "'";
  }
  // The weights of another network (the one-class body model) under the COCO cfg.
  copyModelFile("yolo-fastest-1.1_body.weights");
  fs::rename(path("yolo-fastest-1.1_body.weights"), path("yolo-fastest-1.1.weights"));
  EXPECT_NE(modelError(localConfig()).find("yolo-fastest-1.1.weights"), std::string::npos);
  // The complete copy loads.
  copyModelFile("yolo-fastest-1.1.weights");
  EXPECT_NE(makeYoloDetector(localConfig(), nullptr), nullptr);
}

TEST_F(YoloModel, GarbageCfgThrowsModelErrorNamingTheFile) {
  REQUIRE_MODEL();
  copyModelFile("yolo-fastest-1.1.weights");
  copyModelFile("coco.names");
  for (const std::string& text :
       {std::string("this is not a darknet cfg\n[net\nwidth 320\n"), std::string(),
        std::string("\x7f\x45\x4c\x46\x02\x01\x01\x00\x00\x00", 10)}) {
    writeFile("yolo-fastest-1.1.cfg", text);
    const std::string error = modelError(localConfig());
    EXPECT_NE(error.find(path("yolo-fastest-1.1.cfg")), std::string::npos) << "'" << error << "'";
  }
}

TEST_F(YoloModel, NamesMustHoldTheClassesAndMatchTheNetwork) {
  REQUIRE_MODEL();
  const std::string dir = findModelDir(YoloConfig{});
  YoloConfig config;
  config.model_dir = dir;
  config.classes = {"person", "unicorn"};
  std::string error = modelError(config);
  EXPECT_NE(error.find("coco.names"), std::string::npos) << error;
  EXPECT_NE(error.find("unicorn"), std::string::npos) << error;
  // One name for a network with 80 classes.
  config.names = "body.names";
  config.classes = {"body"};
  error = modelError(config);
  EXPECT_NE(error.find("body.names"), std::string::npos) << error;
  // A missing names file.
  config.names = "nope.names";
  EXPECT_NE(modelError(config).find("nope.names"), std::string::npos);
}

}  // namespace
}  // namespace lvdot
