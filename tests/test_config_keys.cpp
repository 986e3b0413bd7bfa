// docs/config.md's key table is generated from src/io/config_fields.hpp, the one
// description of each key (as the dump is): it cannot drift from the code.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "lvdot/io/config_yaml.hpp"

using namespace lvdot;

namespace {

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(ConfigKeys, TableHasEveryKeyOnceWithDefaultRangeAndDescription) {
  const std::string table = configKeyTable();
  EXPECT_EQ(count(table, "| `lidar.dbscan.radius` | `0.3` | > 0 | m, neighbourhood radius"), 1u)
      << table;
  EXPECT_EQ(count(table, "| `rig.lidar_fov.min_elevation_deg` | `-7.0` | [-90.0, 90.0] |"), 1u);
  EXPECT_EQ(count(table, "| `rig.cameras[i].name` | `\"front\"` |  | unique name"), 1u);
  EXPECT_EQ(count(table, "| `rig.cameras` | 1 item(s) |"), 1u);
  // One row per key of the dump (its lines with a comment, less the list's own line).
  const std::string dump = dumpConfig(Config{});
  EXPECT_EQ(count(table, "\n| `"), count(dump, " # ") + 0u);
}

TEST(ConfigKeys, DocsTableIsTheGeneratedOne) {
  std::ifstream in(std::string(LVDOT_SOURCE_DIR) + "/docs/config.md");
  ASSERT_TRUE(in) << "docs/config.md missing";
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find(configKeyTable()), std::string::npos)
      << "docs/config.md is out of date: regenerate its table with `build/lvdot config --keys`";
}
