// The YOLO model: where it is found (config, environment, beside the executable) and
// what a missing, truncated or garbled model file gives.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "lvdot/color/yolo_detector.hpp"

#include "yolo_fixtures.hpp"

namespace lvdot {
namespace {

using namespace lvdot::testing;
namespace fs = std::filesystem;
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
