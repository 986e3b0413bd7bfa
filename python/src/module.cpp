// lvdot._lvdot: the C++ side of the Python package lvdot (python/lvdot/__init__.py).
#include "bindings.hpp"
#include "lvdot/core/memory.hpp"

PYBIND11_MODULE(_lvdot, m) {
  m.doc() = "lvdot's C++ pipeline, bag runner and metrics (use the package lvdot).";
  // As the executables do: freed frame memory is kept, not returned to the kernel per frame.
  lvdot::keepFreedMemory();
  lvdot::python::bindConfig(m);
  lvdot::python::bindPipeline(m);
  lvdot::python::bindRunBag(m);
  lvdot::python::bindEvaluate(m);
  lvdot::python::bindFrames(m);
}
