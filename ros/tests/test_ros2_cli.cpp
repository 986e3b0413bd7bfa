// `lvdot sim --format bag|mcap|db3` then `lvdot run` and `lvdot eval`, as a user does: the
// same scene from a ROS1 bag, an MCAP file and a rosbag2 folder scores the same, with
// byte-identical tracks.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../../tests/cli_fixtures.hpp"

namespace {

using lvdot::test::Result;
using lvdot::test::run;

std::string text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(Ros2Cli, SimInEachFormatTracksAndScoresTheSame) {
  const std::string dir = lvdot::test::tempDir("ros2_formats");
  std::map<std::string, std::string> tracks;
  std::map<std::string, nlohmann::json> metrics;
  for (const std::string format : {"bag", "mcap", "db3"}) {
    SCOPED_TRACE(format);
    const std::string sim = dir + "/sim_" + format, out = dir + "/run_" + format;
    const Result s =
        run("sim --scenario office --seed 2 --duration 4 --format " + format + " --out " + sim);
    ASSERT_EQ(s.code, 0) << s.output;
    const std::string scene = format == "db3" ? sim + "/scene" : sim + "/scene." + format;
    ASSERT_TRUE(std::filesystem::exists(scene)) << s.output;
    if (format == "db3") {
      EXPECT_TRUE(std::filesystem::exists(sim + "/scene/metadata.yaml"));
      EXPECT_TRUE(std::filesystem::exists(sim + "/scene/scene_0.db3"));
    }
    const Result r = run("run --bag " + scene + " --det2d " + sim + "/det2d.jsonl --out " + out);
    ASSERT_EQ(r.code, 0) << r.output;
    const Result e =
        run("eval --json --truth " + sim + "/truth.json --tracks " + out + "/tracks.jsonl");
    ASSERT_EQ(e.code, 0) << e.output;
    metrics[format] = nlohmann::json::parse(e.output);
    tracks[format] = text(out + "/tracks.jsonl");
    EXPECT_GT(tracks[format].size(), 1000u);
  }
  EXPECT_EQ(tracks["mcap"], tracks["bag"]);
  EXPECT_EQ(tracks["db3"], tracks["bag"]);
  EXPECT_EQ(metrics["mcap"], metrics["bag"]);
  EXPECT_EQ(metrics["db3"], metrics["bag"]);
}

TEST(Ros2Cli, UnknownFormatIsRefused) {
  const Result r = run("sim --duration 1 --format ros3 --out " + lvdot::test::tempDir("ros3"));
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("ros3"), std::string::npos) << r.output;
}
