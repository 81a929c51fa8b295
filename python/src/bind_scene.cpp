// regrasp.Scene: a loaded scene file (DESIGN.md section 2) with its fields as Python values.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "common.h"
#include "viz/canvas.h"

namespace regrasp::python {

namespace {

py::dict agent_to_py(const AgentModel& a) {
  py::dict d;
  d["urdf"] = a.urdf.string();
  d["name"] = a.name;
  d["radius"] = a.radius;
  d["height"] = a.height;
  d["mass"] = a.mass;
  d["joint_limits"] = rect_to_py(a.joint_limits);
  d["max_velocity"] = a.max_velocity;
  d["max_effort"] = a.max_effort;
  if (a.yaw) {
    py::dict y;
    y["name"] = a.yaw->name;
    y["continuous"] = a.yaw->continuous;
    y["lower"] = a.yaw->lower;
    y["upper"] = a.yaw->upper;
    y["max_velocity"] = a.yaw->max_velocity;
    y["max_effort"] = a.yaw->max_effort;
    d["yaw"] = y;
  } else {
    d["yaw"] = py::none();
  }
  return d;
}

py::dict goal_to_py(const Rect& goal) {
  py::dict d;
  d["center"] = to_py(goal.center());
  d["size"] = to_py(goal.size());
  return d;
}

py::dict movable_to_py(const MovableObject& o) {
  py::dict d;
  d["name"] = o.name;
  d["shape"] = to_py(o.shape);
  d["start"] = to_py(o.start);
  d["yaw"] = o.yaw;
  d["mass"] = o.mass;
  return d;
}

py::bytes scene_png(const Scene& scene, int width_px) {
  return png_bytes([&](const std::filesystem::path& path) {
    viz::Canvas canvas(viz::scene_view(scene), width_px, path);
    viz::draw_scene(canvas, scene);
    canvas.save();
  });
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<Scene, std::shared_ptr<Scene>>(m, "Scene",
                                              "A loaded and validated scene (immutable). Lengths in metres, "
                                              "angles in radians; fields as in the scene file.")
      .def_static(
          "load", [](const std::filesystem::path& path) { return std::make_shared<Scene>(load_scene(path)); },
          py::arg("path"),
          "Loads and validates a scene file (YAML). Raises InputError naming the file, the key and the fix.")
      .def_readonly("name", &Scene::name)
      .def_property_readonly("file", [](const Scene& s) { return s.file.string(); }, "the scene file as given")
      .def_property_readonly("bounds", [](const Scene& s) { return rect_to_py(s.bounds); },
                             "(xmin, ymin, xmax, ymax) (m)")
      .def_property_readonly(
          "goal",
          [](const Scene& s) {
            py::dict d = goal_to_py(s.goal);
            if (s.goal_yaw) {
              d["yaw"] = s.goal_yaw->yaw;
              d["yaw_tolerance"] = s.goal_yaw->tolerance;
            }
            return d;
          },
          "{'center': (x, y), 'size': (w, h)} (m): the object centre must end inside; with a goal yaw also "
          "'yaw' and 'yaw_tolerance' (rad): the object's yaw must end within the tolerance of it")
      .def_property_readonly(
          "goal_rect", [](const Scene& s) { return rect_to_py(s.goal); }, "the goal as (xmin, ymin, xmax, ymax) (m)")
      .def_property_readonly(
          "goals",
          [](const Scene& s) {
            py::list l;
            for (const Goal& g : s.targets()) {
              py::dict d = goal_to_py(g.region);
              d["object"] = g.object;
              l.append(d);
            }
            return l;
          },
          "every goal, [{'object': NAME, 'center': (x, y), 'size': (w, h)}, ...]; the first is `goal` (the "
          "target's); several from a YAML `goals:` list or a rai .lgp terminal")
      .def_property_readonly(
          "obstacles",
          [](const Scene& s) {
            py::list l;
            for (const Obstacle& o : s.obstacles) {
              py::dict d;
              d["shape"] = to_py(o.shape);
              d["pose"] = py::make_tuple(o.pose.x, o.pose.y, o.pose.yaw);
              l.append(d);
            }
            return l;
          },
          "list of {'shape': {...}, 'pose': (x, y, yaw)}")
      .def_property_readonly(
          "object",
          [](const Scene& s) { return movable_to_py(s.object); },
          "the target: {'name', 'shape': {...}, 'start': (x, y) (m), 'yaw': rad, 'mass': kg}; 'shape' is the shape "
          "as it lies at the start, already turned by 'yaw' (the file's third start number, 0 without it)")
      .def_property_readonly(
          "movables",
          [](const Scene& s) {
            py::list l;
            for (const MovableObject& o : s.movables) l.append(movable_to_py(o));
            return l;
          },
          "the movables besides the target (blockers), each as `object`; empty for a single-object scene")
      .def_property_readonly("agent", [](const Scene& s) { return agent_to_py(s.agent); },
                             "{'urdf', 'name', 'radius', 'height', 'mass', 'joint_limits', 'max_velocity', "
                             "'max_effort', 'yaw'} of the agent's URDF; 'yaw': None for a 2-DoF disc, else its yaw "
                             "joint {'name', 'continuous', 'lower', 'upper' (rad), 'max_velocity' (rad/s), "
                             "'max_effort' (N m)}")
      .def_property_readonly("agent_start", [](const Scene& s) { return to_py(s.agent_start); }, "(x, y) (m)")
      .def("picture", &scene_png, py::arg("width") = 900, "A picture of the scene as PNG bytes.")
      .def("_repr_png_", [](const Scene& s) { return scene_png(s, 600); })
      .def("__repr__", [](const Scene& s) {
        return "<regrasp.Scene '" + s.name + "' from " + s.file.string() + ": " + std::to_string(s.obstacles.size()) +
               " obstacles>";
      });
}

}  // namespace regrasp::python
