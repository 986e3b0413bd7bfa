// `lvdot eval`: score tracks.jsonl against truth.json (docs/formats.md §6).
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "eval_json.hpp"
#include "lvdot/eval/report.hpp"
#include "lvdot/io/tracks_jsonl.hpp"
#include "lvdot/io/truth_json.hpp"

namespace lvdot::cli {

namespace {

struct EvalArgs {
  std::string truth, tracks;
  bool json = false;
  bool all_obstacles = false;
  double max_gap = 0.06;
};

int runEval(const EvalArgs& a) {
  const Truth truth = readTruth(a.truth);
  ReadReport report;
  const std::vector<ObstacleFrame> tracks = readTracks(a.tracks, &report);
  for (const std::string& m : report.messages) std::cerr << "lvdot eval: skipped " << m << "\n";
  if (report.skipped > 0)
    std::cerr << "lvdot eval: skipped " << report.skipped << " malformed line(s) of "
              << report.lines << " in " << a.tracks << "\n";
  EvalRunOptions options;
  options.max_gap = a.max_gap;
  options.all_obstacles = a.all_obstacles;
  const EvalReport scores = evaluateRun(truth.frames, tracks, options);
  if (a.json) {
    std::cout << toJson(scores).dump(2) << "\n";
  } else {
    std::cout << formatTable(scores.result);
    if (scores.paths) std::cout << formatPredictionTable(scores.path_errors);
  }
  return 0;
}

}  // namespace

Command addEvalCommand(CLI::App& app) {
  auto a = std::make_shared<EvalArgs>();
  app.add_option("--truth", a->truth, "truth.json (docs/formats.md §5)")->required();
  app.add_option("--tracks", a->tracks, "tracks.jsonl (docs/formats.md §4)")->required();
  app.add_flag("--json", a->json, "print the metrics as JSON");
  app.add_flag("--all-obstacles", a->all_obstacles,
               "score every obstacle, not only dynamic ones (another detector's boxes)");
  app.add_option("--max-gap", a->max_gap, "s, truth frame to nearest output frame")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  return [a] { return runEval(*a); };
}

}  // namespace lvdot::cli
