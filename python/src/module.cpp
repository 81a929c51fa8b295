// The extension module regrasp._regrasp (re-exported by python/regrasp/__init__.py).
#include "common.h"
#include "core/error.h"

PYBIND11_MODULE(_regrasp, m) {
  namespace py = pybind11;
  using namespace regrasp::python;
  m.doc() = "regrasp: sequential manipulation planning with regrasp maps, validated in Bullet physics";
  // The same messages as the `regrasp` command prints after "error: " (exit code 2) or "time limit: " (1).
  py::register_exception<regrasp::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<regrasp::TimeLimitReached>(m, "TimeLimitReached", PyExc_RuntimeError);
  bind_arrays(m);
  bind_scene(m);
  bind_map(m);
  bind_plan(m);
  m.attr("__version__") = REGRASP_VERSION;
  m.attr("SOURCE_DIR") = REGRASP_SOURCE_DIR;
  m.attr("DATA_FROM_PACKAGE") = REGRASP_DATA_FROM_PACKAGE;
}
