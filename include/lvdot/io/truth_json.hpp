#pragma once
// Ground truth file truth.json (docs/formats.md §5): free-form "meta" and one frame per scan.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lvdot/core/types.hpp"

namespace lvdot {

struct Truth {
  nlohmann::json meta = nlohmann::json::object();
  std::vector<TruthFrame> frames;
};

// Writes truth.json, one frame per line so the file stays readable and diffable.
// Throws std::runtime_error naming the path if it cannot be written.
void writeTruth(const std::string& path, const std::vector<TruthFrame>& frames,
                const nlohmann::json& meta = nlohmann::json::object());

// Reads truth.json. Required per frame: "stamp", "objects"; per object: "id", "center",
// "size". "class" defaults to "person", "velocity" to zero, "observable" to true.
// Malformed input throws std::runtime_error naming the file and the place, e.g.
// `truth.json: frames[3].objects[0]: "size" must be 3 numbers`.
Truth readTruth(const std::string& path);
// The same from parsed JSON (the Python module's dicts); messages name the place only.
Truth parseTruth(const nlohmann::json& j);

}  // namespace lvdot
