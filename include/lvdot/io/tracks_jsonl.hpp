#pragma once
// JSON Lines files (docs/formats.md §3, §4): tracks.jsonl written and read, det3d.jsonl read.
// Readers skip a malformed line and count it, so one bad line does not lose a whole run.
#include <Eigen/Core>
#include <fstream>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "lvdot/core/types.hpp"

namespace lvdot {

// What a line-by-line reader met: lines kept, lines skipped and why (first few only).
struct ReadReport {
  static constexpr std::size_t kMaxMessages = 10;
  long lines = 0;                     // non-blank lines seen
  long skipped = 0;                   // malformed lines (not JSON, missing field, wrong type)
  std::vector<std::string> messages;  // e.g. `tracks.jsonl:17: missing "stamp"`
};

// One tracks.jsonl line (no trailing newline). Doubles are written in their shortest
// round-trip form, so stamps like 1700000000.1234 survive exactly. NaN is written as null
// (and such a line is rejected by readTracks).
std::string toJsonLine(const ObstacleFrame& frame);
// The line as a JSON value (toJsonLine is its dump).
nlohmann::json toJson(const ObstacleFrame& frame);
// A predicted point as a line holds it: its centre to 0.1 mm, its covariance to 0.01 mm²
// (the Python module's dicts hold the same values).
PathPoint writtenPathPoint(const PathPoint& point);

// Appends one line per frame to a new (truncated) file. Each line is flushed as it is
// written: a crash loses nothing already written.
class TracksWriter {
 public:
  explicit TracksWriter(const std::string& path);  // throws std::runtime_error naming path
  void write(const ObstacleFrame& frame);          // throws if the write fails
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
};

// Reads tracks.jsonl. Required per line: "stamp", "obstacles"; per obstacle: "id",
// "center", "size", "dynamic". "frame_id", "velocity", "acceleration", "person", "age"
// default when absent but must have the right type when present. `report` may be null.
// Throws std::runtime_error naming the path if the file cannot be opened.
std::vector<ObstacleFrame> readTracks(const std::string& path, ReadReport* report = nullptr);
// One parsed tracks.jsonl line (the Python module's dicts); throws std::runtime_error with
// a short message (`obstacles[2]: missing "id"`).
ObstacleFrame parseTracksLine(const nlohmann::json& line);

// Reads det3d.jsonl into boxes (Detection::box and ::visible; no points). Required per
// line: "stamp", "boxes"; per box: "center", "size". "score" defaults to 1, "class" to
// "person" (Detection::person is class == "person"); "frame_id" defaults to "map".
std::vector<DetectionFrame> readDetections3d(const std::string& path, ReadReport* report = nullptr);

// One det3d.jsonl line for a detection frame (to hand boxes to another tool or a test).
std::string toDet3dLine(const DetectionFrame& frame, const std::string& frame_id = "map");

// Field readers shared by this folder's JSON readers. Each throws std::runtime_error with
// a short message (`missing "stamp"`, `"size" must be 3 numbers`) that callers prefix with
// the file and location.
namespace json_fields {
const nlohmann::json& require(const nlohmann::json& obj, const char* key);
double number(const nlohmann::json& obj, const char* key);
int integer(const nlohmann::json& obj, const char* key);
bool boolean(const nlohmann::json& obj, const char* key);
Eigen::Vector3d vec3(const nlohmann::json& obj, const char* key);
const nlohmann::json& array(const nlohmann::json& obj, const char* key);
// Optional variants: `fallback` when the key is absent, an error when it has a bad type.
Eigen::Vector3d vec3Or(const nlohmann::json& obj, const char* key, const Eigen::Vector3d& fallback);
bool booleanOr(const nlohmann::json& obj, const char* key, bool fallback);
int integerOr(const nlohmann::json& obj, const char* key, int fallback);
double numberOr(const nlohmann::json& obj, const char* key, double fallback);
std::string stringOr(const nlohmann::json& obj, const char* key, const std::string& fallback);
}  // namespace json_fields

}  // namespace lvdot
