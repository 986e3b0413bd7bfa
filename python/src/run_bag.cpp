// lvdot.run_bag and the batch's task: `lvdot run --bag` itself (apps/bag_run.hpp), run with
// the GIL released.
#include <pybind11/stl.h>

#include "bag_run.hpp"
#include "bindings.hpp"

namespace lvdot::python {

void bindRunBag(py::module_& m) {
  m.def(
      "run_bag_raw",
      [](const std::string& path, const std::string& det2d, const std::string& mode,
         const py::object& config, const std::string& out, bool frames, bool progress) {
        cli::BagRunOptions options;
        options.bag = path;
        options.config = configFrom(config);
        options.mode = parseMode(mode);
        options.det2d = det2d;
        options.out = out;
        options.progress = progress;
        std::vector<ObstacleFrame> kept;
        cli::BagRunResult run;
        {
          py::gil_scoped_release release;
          run = cli::runBagFile(options, [&](const std::vector<ObstacleFrame>& f, const Pipeline&) {
            if (frames) kept.insert(kept.end(), f.begin(), f.end());
          });
        }
        py::dict result;
        py::list frame_list;
        for (const ObstacleFrame& f : kept) frame_list.append(frameToPython(f));
        result["frames"] = frames ? py::object(frame_list) : py::object(py::none());
        result["summary"] = toPython(run.summary);
        result["error"] =
            run.error.empty() ? py::object(py::none()) : py::object(py::str(run.error));
        return result;
      },
      py::arg("path"), py::arg("det2d"), py::arg("mode"), py::arg("config"), py::arg("out"),
      py::arg("frames"), py::arg("progress"),
      R"(`lvdot run --bag PATH` as the command line runs it: {"frames": [...] or None,
"summary": summary.json, "error": the bag's error or None}. With `out`, writes
tracks.jsonl, timing.json and summary.json there. `config` is None or lvdot.Config's JSON
text; det2d and out "" for none.)");
}

}  // namespace lvdot::python
