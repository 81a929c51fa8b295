// Arrays without a NumPy dependency (common.h): a buffer-protocol class, NumPy when importable.
#include "common.h"

namespace regrasp::python {

namespace {

/// numpy.asarray, or None when NumPy cannot be imported (looked up once per process).
py::object numpy_asarray() {
  static py::object* asarray = [] {
    try {
      return new py::object(py::module_::import("numpy").attr("asarray"));
    } catch (const py::error_already_set&) {
      return new py::object(py::none());
    }
  }();
  return *asarray;
}

}  // namespace

py::object as_array(BufferView view) {
  py::object buffer = py::cast(std::move(view));
  py::object memory = py::reinterpret_steal<py::object>(PyMemoryView_FromObject(buffer.ptr()));
  if (!memory) throw py::error_already_set();
  const py::object asarray = numpy_asarray();
  return asarray.is_none() ? memory : asarray(memory);
}

void bind_arrays(py::module_& m) {
  py::class_<BufferView>(m, "_Buffer", py::buffer_protocol(),
                         "memory of the C++ library for memoryview() and numpy.asarray() (no copy)")
      .def_buffer([](BufferView& b) {
        return py::buffer_info(const_cast<void*>(b.data), b.itemsize, b.format, static_cast<py::ssize_t>(b.shape.size()),
                               b.shape, b.strides, b.readonly);
      });
  m.def("has_numpy", [] { return !numpy_asarray().is_none(); },
        "True iff NumPy was importable: arrays are then NumPy arrays, else memoryviews");
}

}  // namespace regrasp::python
