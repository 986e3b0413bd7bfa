// lvdot.evaluate: `lvdot eval --json`'s metrics (apps/eval_json.hpp) of frames against the
// truth, and several runs combined for the batch.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "eval_json.hpp"
#include "lvdot/eval/report.hpp"
#include "lvdot/io/tracks_jsonl.hpp"
#include "lvdot/io/truth_json.hpp"

namespace lvdot::python {

namespace {

// truth.json by path, or its content as a dict.
Truth truthFrom(const py::handle& truth) {
  if (py::isinstance<py::str>(truth)) return readTruth(truth.cast<std::string>());
  if (!py::isinstance<py::dict>(truth))
    throw py::type_error("truth: expected a path or a dict shaped as truth.json, got " +
                         py::str(truth.get_type()).cast<std::string>());
  const nlohmann::json j = fromPython(truth, "truth");
  try {
    return parseTruth(j);
  } catch (const std::runtime_error& e) {
    throw py::value_error(std::string("truth: ") + e.what());
  }
}

// tracks.jsonl by path, or its lines as dicts (what run_bag and Pipeline return).
std::vector<ObstacleFrame> framesFrom(const py::handle& frames) {
  if (py::isinstance<py::str>(frames)) {
    ReadReport report;
    auto tracks = readTracks(frames.cast<std::string>(), &report);
    if (report.skipped > 0)
      throw py::value_error("frames: " + std::to_string(report.skipped) + " malformed line(s) in " +
                            frames.cast<std::string>() +
                            (report.messages.empty() ? "" : ", first " + report.messages[0]));
    return tracks;
  }
  if (!py::isinstance<py::list>(frames) && !py::isinstance<py::tuple>(frames))
    throw py::type_error(
        "frames: expected a path or a list of dicts shaped as tracks.jsonl "
        "lines, got " +
        py::str(frames.get_type()).cast<std::string>());
  std::vector<ObstacleFrame> out;
  std::size_t i = 0;
  for (const py::handle& f : frames) {
    const std::string where = "frames[" + std::to_string(i++) + "]";
    try {
      out.push_back(parseTracksLine(fromPython(f, where)));
    } catch (const std::runtime_error& e) {
      throw py::value_error(where + ": " + e.what());
    }
  }
  return out;
}

}  // namespace

void bindEvaluate(py::module_& m) {
  m.def(
      "evaluate_raw",
      [](const py::object& truth, const py::object& frames, double max_gap, bool all_obstacles) {
        const Truth t = truthFrom(truth);
        const std::vector<ObstacleFrame> f = framesFrom(frames);
        cli::EvalRunOptions options;
        options.max_gap = max_gap;
        options.all_obstacles = all_obstacles;
        cli::EvalReport report;
        {
          py::gil_scoped_release release;
          report = cli::evaluateRun(t.frames, f, options);
        }
        return toPython(toJson(report));
      },
      py::arg("truth"), py::arg("frames"), py::arg("max_gap"), py::arg("all_obstacles"),
      "`lvdot eval --json`'s metrics of frames (a tracks.jsonl path or its lines as dicts) "
      "against the truth (a truth.json path or its dict).");
  py::class_<cli::EvalReport>(m, "EvalRun",
                              "One run's scores, kept in C++ so that runs can be combined.")
      .def_property_readonly(
          "metrics", [](const cli::EvalReport& r) { return toPython(toJson(r)); },
          "The metrics of `lvdot eval --json`.");
  m.def(
      "evaluate_run",
      [](const std::string& truth, const std::string& tracks, double max_gap) {
        py::gil_scoped_release release;
        cli::EvalRunOptions options;
        options.max_gap = max_gap;
        return cli::evaluateRun(readTruth(truth).frames, readTracks(tracks), options);
      },
      py::arg("truth"), py::arg("tracks"), py::arg("max_gap") = 0.06,
      "Scores a tracks.jsonl against a truth.json (files), for combine_runs.");
  m.def(
      "combine_runs",
      [](const std::vector<std::pair<std::string, const cli::EvalReport*>>& runs) {
        std::vector<std::pair<std::string, EvalResult>> rows;
        std::vector<EvalResult> results;
        for (const auto& [name, report] : runs) {
          rows.emplace_back(name, report->result);
          results.push_back(report->result);
        }
        py::dict out;
        if (results.empty()) return out;
        rows.emplace_back("all", combine(results));
        out["all"] = toPython(toJson(rows.back().second));
        out["table"] = formatComparison(rows);
        return out;
      },
      py::arg("runs"),
      "Runs [(name, EvalRun)] scored as one (counts summed, rates recomputed): {\"all\": "
      "metrics, \"table\": one row per run and the combined row}.");
}

}  // namespace lvdot::python
