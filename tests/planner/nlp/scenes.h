#pragma once
// Test scenes for the NLP layer: built in code (independent of the YAML loader) or loaded by name.
#include <memory>
#include <string>

#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "core/scene.h"
#include "nlp/lgp.h"

namespace regrasp::test {

/// A scene with its collision world and ESDF, owning all three.
struct Loaded {
  Scene scene;
  std::unique_ptr<CollisionWorld> world;
  std::unique_ptr<Esdf> esdf;
  [[nodiscard]] Problem problem() const { return {&scene, world.get(), esdf.get()}; }
};

inline Loaded finish(Scene scene, bool with_esdf = true) {
  Loaded l;
  l.scene = std::move(scene);
  l.world = std::make_unique<CollisionWorld>(l.scene);
  if (with_esdf) l.esdf = std::make_unique<Esdf>(l.scene, 0.02);
  return l;
}

/// 4 x 4 m arena, 0.15 m disc agent, a 0.5 x 0.1 m stick at the origin, a wall and two posts.
inline Scene open_scene() {
  Scene s;
  s.name = "open";
  s.bounds = {{-2.0, -2.0}, {2.0, 2.0}};
  s.agent = load_agent_urdf(std::string(REGRASP_SOURCE_DIR) + "/robots/disc_agent.urdf");
  s.agent_start = {-1.4, -1.4};
  s.object.shape = BoxShape{{0.5, 0.1, 0.1}};
  s.object.start = {0.0, 0.0};
  s.goal = {{1.1, 1.1}, {1.5, 1.5}};
  s.obstacles.push_back({BoxShape{{0.1, 1.6, 0.3}}, Pose2{0.8, 0.2, 0.0}});     // wall
  s.obstacles.push_back({CylinderShape{0.05, 0.3}, Pose2{-0.6, -0.5, 0.0}});    // posts
  s.obstacles.push_back({CylinderShape{0.05, 0.3}, Pose2{0.3, -0.9, 0.0}});
  return s;
}

/// The open scene with the goal walled off by a closed box of walls around it.
inline Scene walled_goal_scene() {
  Scene s = open_scene();
  s.name = "walled";
  const Vec2 c = s.goal.center();
  const double h = 0.45;  // half size of the enclosure (inner)
  s.obstacles.push_back({BoxShape{{2 * h + 0.2, 0.1, 0.3}}, Pose2{c.x(), c.y() + h + 0.05, 0.0}});
  s.obstacles.push_back({BoxShape{{2 * h + 0.2, 0.1, 0.3}}, Pose2{c.x(), c.y() - h - 0.05, 0.0}});
  s.obstacles.push_back({BoxShape{{0.1, 2 * h, 0.3}}, Pose2{c.x() - h - 0.05, c.y(), 0.0}});
  s.obstacles.push_back({BoxShape{{0.1, 2 * h, 0.3}}, Pose2{c.x() + h + 0.05, c.y(), 0.0}});
  return s;
}

inline Loaded load_named(const std::string& file) {
  return finish(load_scene(std::string(REGRASP_SOURCE_DIR) + "/scenes/" + file));
}

}  // namespace regrasp::test
