// Conversions to Python values and pictures as PNG bytes (common.h).
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <system_error>
#include <variant>

#include <nlohmann/json.hpp>

#include "common.h"
#include "core/error.h"

namespace regrasp::python {

py::tuple to_py(const Vec2& p) { return py::make_tuple(p.x(), p.y()); }

py::tuple rect_to_py(const Rect& r) { return py::make_tuple(r.lo.x(), r.lo.y(), r.hi.x(), r.hi.y()); }

py::dict to_py(const Shape& shape) {
  py::dict d;
  if (const auto* b = std::get_if<BoxShape>(&shape)) {
    d["box"] = py::make_tuple(b->size.x(), b->size.y(), b->size.z());
  } else if (const auto* c = std::get_if<CylinderShape>(&shape)) {
    d["cylinder"] = py::make_tuple(c->radius, c->height);
  } else if (const auto* compound = std::get_if<CompoundShape>(&shape)) {
    py::list parts;
    for (const auto& part : compound->parts) {
      py::dict p = to_py(part_shape(part));
      p["pose"] = py::make_tuple(part.pose.x, part.pose.y, part.pose.yaw);
      parts.append(p);
    }
    d["compound"] = parts;
  } else {
    const auto& m = std::get<MeshShape>(shape);
    py::dict mesh;
    mesh["file"] = m.file.string();
    mesh["scale"] = m.scale;
    mesh["parts"] = m.parts.size();
    d["mesh"] = mesh;
  }
  return d;
}

py::object to_py(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [key, value] : j.items()) d[py::str(key)] = to_py(value);
      return d;
    }
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& value : j) l.append(to_py(value));
      return l;
    }
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<long long>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<unsigned long long>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    default: return py::none();
  }
}

py::bytes png_bytes(const std::function<void(const std::filesystem::path&)>& draw) {
  std::random_device rd;
  std::ostringstream name;
  name << "regrasp-picture-" << std::hex << rd() << rd() << ".png";
  const std::filesystem::path path = std::filesystem::temp_directory_path() / name.str();
  struct Remove {
    std::filesystem::path p;
    ~Remove() {
      std::error_code ec;
      std::filesystem::remove(p, ec);
    }
  } remove{path};
  draw(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": the picture was not written (is the temporary folder writable?)");
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return py::bytes(data);
}

}  // namespace regrasp::python
