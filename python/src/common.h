#pragma once
/// \file Shared pieces of the Python module `regrasp` (python/src): conversions to Python values,
/// arrays (NumPy arrays when NumPy is importable, else memoryviews: the module needs no NumPy),
/// running C++ work with the GIL released, pictures as PNG bytes.
#include <pybind11/pybind11.h>

#include <array>
#include <atomic>
#include <cstddef>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/geometry.h"
#include "core/scene.h"

namespace regrasp::python {

namespace py = pybind11;

/// A scene as the module holds it: shared by the maps and results made from it.
using SceneHandle = std::shared_ptr<const Scene>;

/// (x, y) as a Python tuple of floats.
[[nodiscard]] py::tuple to_py(const Vec2& p);
/// (xmin, ymin, xmax, ymax), as `bounds` in the scene file.
[[nodiscard]] py::tuple rect_to_py(const Rect& r);
/// A shape as in the scene file: {"box": (sx, sy, sz)}, {"cylinder": (r, h)} or
/// {"mesh": {"file": str, "scale": float, "parts": int}}.
[[nodiscard]] py::dict to_py(const Shape& shape);
/// JSON as plain Python values (dict, list, str, float, int, bool, None).
[[nodiscard]] py::object to_py(const nlohmann::json& j);

/// Memory that `owner` keeps alive, described for Python's buffer protocol (the module's class
/// regrasp._regrasp._Buffer): what memoryview() and numpy.asarray() read without a copy.
struct BufferView final {
  py::object owner;
  const void* data = nullptr;
  py::ssize_t itemsize = 0;
  std::string format;                ///< struct-module format of one item, e.g. "d"
  std::vector<py::ssize_t> shape;
  std::vector<py::ssize_t> strides;  ///< bytes
  bool readonly = true;
};

/// `view` as an array: a NumPy array (no copy; read-only iff view.readonly) when NumPy can be
/// imported, else a memoryview with the same shape, strides and format (indexing m[i, j], len(),
/// .shape and .tolist() work on it).
[[nodiscard]] py::object as_array(BufferView view);

/// A read-only view of `data` (no copy) with the given shape and byte strides; `owner` is kept
/// alive as long as the array (and views of it) live.
template <class T, size_t N>
[[nodiscard]] py::object readonly_view(const T* data, const std::array<py::ssize_t, N>& shape,
                                       const std::array<py::ssize_t, N>& strides, py::handle owner) {
  return as_array({py::reinterpret_borrow<py::object>(owner), data, static_cast<py::ssize_t>(sizeof(T)),
                   py::format_descriptor<T>::format(), {shape.begin(), shape.end()},
                   {strides.begin(), strides.end()}, true});
}

/// A writable C-ordered array of `shape` that owns `values` (their count is the product of shape).
template <class T, size_t N>
[[nodiscard]] py::object owned_array(std::vector<T> values, const std::array<py::ssize_t, N>& shape) {
  auto* heap = new std::vector<T>(std::move(values));
  py::capsule owner(heap, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  std::vector<py::ssize_t> strides(N);
  py::ssize_t stride = sizeof(T);
  for (size_t i = N; i-- > 0;) {
    strides[i] = stride;
    stride *= shape[i];
  }
  return as_array({std::move(owner), heap->data(), static_cast<py::ssize_t>(sizeof(T)),
                   py::format_descriptor<T>::format(), {shape.begin(), shape.end()}, std::move(strides), false});
}

/// Registers regrasp._regrasp._Buffer (BufferView) and `has_numpy()`.
void bind_arrays(py::module_& m);

/// Runs `work` on a worker thread while the calling thread waits with the GIL released, so that
/// other Python threads run meanwhile. With `solver_lock`, work holds the process-wide solver mutex
/// (Ipopt 3.11 is not thread-safe: one solve at a time in the process). The waiting thread checks
/// Python's signal handlers every 50 ms; on an exception there (Ctrl-C: KeyboardInterrupt) it sets
/// `cancel`, waits for `work` to return, and raises that exception. C++ exceptions of `work` are
/// rethrown in the calling thread (and become Python exceptions there).
void run_released(const std::function<void(const std::atomic<bool>& cancel)>& work, bool solver_lock);

/// The bytes of a PNG that `draw(path)` writes to `path` (a temporary file, removed afterwards).
[[nodiscard]] py::bytes png_bytes(const std::function<void(const std::filesystem::path&)>& draw);

void bind_scene(py::module_& m);
void bind_map(py::module_& m);
void bind_plan(py::module_& m);

}  // namespace regrasp::python
