// Scenes (core/scene.h): their derived bounds and views, and load_scene(), which hands a file to the
// YAML reader (scene_yaml.cpp) or the rai .g reader (rai_scene.cpp).
#include "core/scene.h"

#include <stdexcept>

#include "core/rai_g.h"
#include "core/scene_check.h"
#include "core/scene_yaml.h"

namespace regrasp {

Rect Scene::agent_center_bounds() const {
  return detail::intersect(bounds.shrunk(agent.radius), agent.joint_limits);
}

void require_round_agent(const AgentModel& agent, const std::string& what) {
  if (agent.round()) return;
  throw InputError(agent.urdf.string() + ": robot: the agent's collision geometry is " + describe(*agent.body) +
                   " below the yaw joint, not one disc centred on its joints; " + what +
                   " is not supported for it yet (its grasps and regrasp maps are built, `regrasp map` works, but the "
                   "refinement's trajectory NLPs of a box or several-shape agent are not: `regrasp info`, `render`, "
                   "`view`, `map` and `replay` work for it); "
                   "plan with a disc agent (one <cylinder> on the yaw joint's child link, robots/disc_agent_yaw.urdf)");
}

Rect Scene::object_center_bounds() const { return movable_center_bounds(object); }

Rect Scene::movable_center_bounds(const MovableObject& m) const {
  const Rect box = detail::bounding_box(footprint(m.shape, Pose2{}));
  return {bounds.lo - box.lo, bounds.hi - box.hi};
}

const MovableObject* Scene::find_movable(const std::string& wanted) const {
  if (object.name == wanted) return &object;
  for (const auto& m : movables)
    if (m.name == wanted) return &m;
  return nullptr;
}

std::vector<Goal> Scene::targets() const {
  if (!goals.empty()) return goals;
  return {Goal{object.name, goal}};
}

Arrangement Scene::start_arrangement() const {
  Arrangement a;
  a.p_WO = object.start;
  for (const auto& m : movables) a.p_WM.push_back(m.start);
  return a;
}

Scene single_object_scene(const Scene& scene, const std::string& moved, const Arrangement& at) {
  if (at.p_WM.size() != scene.movables.size())
    throw std::invalid_argument("single_object_scene: the arrangement places " + std::to_string(at.p_WM.size()) +
                                " movables, the scene has " + std::to_string(scene.movables.size()));
  if (!scene.find_movable(moved)) throw std::invalid_argument("single_object_scene: no movable '" + moved + "'");
  Scene out = scene;
  out.movables.clear();
  out.goals.clear();
  if (moved != scene.object.name) out.goal_yaw.reset();  // the target's orientation, not the blocker's
  auto rest = [&out](const MovableObject& m, const Vec2& p) {
    out.obstacles.push_back(Obstacle{m.shape, Pose2{p.x(), p.y(), 0.0}, m.name, m.name});
  };
  const auto place = [&](const MovableObject& m, const Vec2& p) {
    if (m.name == moved) {
      out.object = m;
      out.object.start = p;
    } else {
      rest(m, p);
    }
  };
  place(scene.object, at.p_WO);
  for (std::size_t i = 0; i < scene.movables.size(); ++i) place(scene.movables[i], at.p_WM[i]);
  return out;
}

Scene movables_as_obstacles(const Scene& scene) {
  if (scene.movables.empty()) return scene;
  return single_object_scene(scene, scene.object.name, scene.start_arrangement());
}

std::optional<std::string> goal_yaw_unreachable(const Scene& scene) {
  if (!scene.goal_yaw || scene.goal_yaw->met_by(scene.object.yaw)) return std::nullopt;
  const GoalYaw& g = *scene.goal_yaw;
  const double turn = std::remainder(g.yaw - scene.object.yaw, 2.0 * M_PI);
  const double needed = std::abs(turn) - g.tolerance;
  char line[400];
  std::snprintf(line, sizeof line,
                "the goal asks for yaw %.4f rad (tolerance %.4f) and the object starts at yaw %.4f rad: it needs "
                "a turn of %.4f rad (%.1f deg, %.4f rad beyond the tolerance), and %s",
                g.yaw, g.tolerance, scene.object.yaw, turn, turn * 180.0 / M_PI, needed,
                scene.agent.yaw ? "the agent's yaw joint is held at its start value on a scene with movables "
                                  "besides the target (the planners turn what the agent carries only without them)"
                                : "the agent (two prismatic joints) cannot turn what it carries");
  return std::string(line);
}

Scene load_scene(const std::filesystem::path& file) {
  const std::string f = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(f + ": scene file not found; check the path");
  if (std::filesystem::is_directory(file, ec)) throw InputError(f + ": is a directory; name a .yaml scene file");
  if (file.extension() == ".g") return load_rai_scene(file);
  return detail::read_yaml_scene(file);
}

}  // namespace regrasp
