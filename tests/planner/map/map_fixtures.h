#pragma once
/// \file Scenes built in code for the map tests.
#include <utility>
#include <vector>

#include "core/scene.h"

namespace regrasp::test {

/// A scene with bounds `bounds`, a disc agent of radius `agent_radius`, the object `object` starting
/// at `start`, and the goal rectangle `goal`.
inline Scene map_scene(std::vector<Obstacle> obstacles, Shape object, Vec2 start, Rect goal,
                       Rect bounds = {{-2.0, -2.0}, {2.0, 2.0}}, double agent_radius = 0.15) {
  Scene s;
  s.name = "map-test";
  s.file = "map-test.yaml";
  s.bounds = bounds;
  s.agent.name = "disc";
  s.agent.radius = agent_radius;
  s.agent.height = 0.2;
  s.agent.joint_limits = {{-10.0, -10.0}, {10.0, 10.0}};
  s.agent_start = bounds.lo + Vec2(agent_radius + 0.01, agent_radius + 0.01);
  s.object.shape = std::move(object);
  s.object.start = start;
  s.goal = goal;
  s.obstacles = std::move(obstacles);
  return s;
}

inline Obstacle wall(double x, double y, double sx, double sy) {
  return {BoxShape{{sx, sy, 0.3}}, Pose2{x, y, 0.0}};
}

}  // namespace regrasp::test
