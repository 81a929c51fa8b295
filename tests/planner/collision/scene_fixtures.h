#pragma once
/// \file Scenes built in code for the collision tests (no YAML loader), and analytic distances.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/scene.h"

namespace regrasp::test {

/// A 4 x 4 m scene with an agent disc of radius `agent_radius` and the given obstacles.
inline Scene make_scene(std::vector<Obstacle> obstacles, Shape object = BoxShape{{0.9, 0.1, 0.1}},
                        double agent_radius = 0.2) {
  Scene s;
  s.name = "test";
  s.file = "test.yaml";
  s.bounds = {{-2.0, -2.0}, {2.0, 2.0}};
  s.agent.name = "disc";
  s.agent.radius = agent_radius;
  s.agent.height = 0.2;
  s.agent.joint_limits = {{-10.0, -10.0}, {10.0, 10.0}};
  s.object.shape = std::move(object);
  s.goal = {{1.0, 1.0}, {1.5, 1.5}};
  s.obstacles = std::move(obstacles);
  return s;
}

/// Exact signed distance from p to a box of full extents (sx, sy) at pose (independent of geometry.cpp).
inline double box_sd(double sx, double sy, const Pose2& pose, const Vec2& p) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const Vec2 d = p - pose.position();
  const double qx = c * d.x() + s * d.y(), qy = -s * d.x() + c * d.y();
  const double dx = std::abs(qx) - 0.5 * sx, dy = std::abs(qy) - 0.5 * sy;
  if (dx > 0.0 || dy > 0.0) return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
  return std::max(dx, dy);
}

/// A regular n-gon prism (circumradius r, height hgt) as a one-part mesh, centred at the origin.
inline MeshShape ngon_prism(int n, double r, double hgt, double phase = 0.0) {
  MeshShape m;
  m.file = "octagon.stl";
  std::vector<Vec3> part;
  for (int k = 0; k < n; ++k) {
    const double a = phase + 2.0 * M_PI * k / n;
    part.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
    part.emplace_back(r * std::cos(a), r * std::sin(a), hgt);
  }
  m.parts.push_back(part);
  return m;
}

}  // namespace regrasp::test
