#pragma once
// The parts of the extension lvdot._lvdot, one file each, and what they share.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>

#include "lvdot/config.hpp"
#include "lvdot/core/types.hpp"

namespace lvdot::python {

namespace py = pybind11;

void bindConfig(py::module_& m);
void bindPipeline(py::module_& m);
void bindRunBag(py::module_& m);
void bindEvaluate(py::module_& m);
void bindFrames(py::module_& m);

// JSON values as Python objects (dict, list, str, int, float, bool, None; a non-finite
// number is None, as the JSON writers write it: null) and back.
py::object toPython(const nlohmann::json& value);
// Throws TypeError naming `what` for a value JSON cannot hold (a set, an object).
nlohmann::json fromPython(const py::handle& value, const std::string& what);

// One output frame as a dict equal to json.loads of its tracks.jsonl line: the same keys in
// the same order, the same floats, None for a non-finite number (null there); made from
// the frame directly (frames.cpp).
py::object frameToPython(const ObstacleFrame& frame);

// The configuration a caller passed: None (the defaults) or the JSON text of a
// lvdot.Config's values (the package's Python side makes it). Throws lvdot.ConfigError
// (a ValueError) naming the key of a bad value.
Config configFrom(const py::object& config);

}  // namespace lvdot::python
