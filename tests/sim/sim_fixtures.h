#pragma once
// Hand-built scene and plans for the replay tests (no YAML loader needed), and the same scene as YAML.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "core/plan.h"
#include "core/scene.h"

namespace regrasp::test {


inline const std::filesystem::path kUrdf = std::filesystem::path(REGRASP_SOURCE_DIR) / "robots/disc_agent.urdf";
constexpr double kHalf = 0.1;     // object: 0.2 x 0.2 x 0.1 box
constexpr double kRadius = 0.15;  // disc_agent.urdf
constexpr double kGap = 0.001;    // planned grasps leave 1 mm between agent and object

/// 4 x 4 m arena; object box at (0, dy), goal around (1, dy), agent at (-1, dy); a short wall across
/// y = 1 at x = -0.6 (0.1 x 0.6 m), which the plan at dy = 0 never reaches and the plan at dy = 1 crosses.
inline Scene make_scene(double dy = 0.0) {
  Scene s;
  s.name = "sim_test";
  s.bounds = {{-2, -2}, {2, 2}};
  s.agent.urdf = kUrdf;
  s.agent.name = "disc_agent";
  s.agent.radius = kRadius;
  s.agent.height = 0.2;
  s.agent.mass = 1.5;
  s.agent.joint_limits = {{-3, -3}, {3, 3}};
  s.agent.max_velocity = 2.0;
  s.agent.max_effort = 100.0;
  s.agent_start = {-1.0, dy};
  s.object.shape = BoxShape{{2 * kHalf, 2 * kHalf, 0.1}};
  s.object.start = {0.0, dy};
  s.object.mass = 0.5;
  s.goal = {{0.9, dy - 0.1}, {1.1, dy + 0.1}};
  s.obstacles.push_back({BoxShape{{0.1, 0.6, 0.4}}, {-0.6, 1.0, 0.0}});
  return s;
}

/// Appends waypoints every 0.05 s from `a` to `b` over `duration` s with a cosine (zero end velocity)
/// profile, starting at time t0 (the first waypoint at t0).
inline void add_motion(Phase& phase, double t0, Vec2 a, Vec2 b, double duration) {
  const int n = std::max(2, static_cast<int>(std::round(duration / 0.05)));
  for (int i = 0; i <= n; ++i) {
    const double tau = static_cast<double>(i) / n;
    const double s = 0.5 * (1.0 - std::cos(std::numbers::pi * tau));
    const Vec2 p = a + s * (b - a);
    phase.path.push_back({t0 + tau * duration, p.x(), p.y()});
  }
}

inline Phase transit(double t0, Vec2 a, Vec2 b, double duration) {
  Phase p;
  p.kind = PhaseKind::kTransit;
  add_motion(p, t0, a, b, duration);
  return p;
}

inline Phase transfer(double t0, Vec2 a, Vec2 b, double duration, Vec2 grasp) {
  Phase p;
  p.kind = PhaseKind::kTransfer;
  p.grasp = grasp;
  add_motion(p, t0, a, b, duration);
  return p;
}

/// Transit to touch the object from the left, grasp it, carry it `carry` m to the right, release,
/// transit back 0.35 m. With carry = 1 the object ends at the goal centre.
inline Plan make_plan(double dy = 0.0, double carry = 1.0, double approach_gap = kGap) {
  const Vec2 grasp{-(kHalf + kRadius + kGap), 0.0};
  const Vec2 start{-1.0, dy};
  const Vec2 touch{-(kHalf + kRadius + approach_gap), dy};
  const Vec2 drop = touch + Vec2(carry, 0.0);
  Plan plan;
  plan.phases.push_back(transit(0.0, start, touch, 2.5));
  plan.phases.push_back(transfer(2.55, touch, drop, 3.0, grasp));
  plan.phases.push_back(transit(5.6, drop, drop - Vec2(0.35, 0.0), 1.5));
  return plan;
}

/// make_scene(0) as a scene file; `robot` is written as an absolute path.
inline std::string scene_yaml(const std::string& name = "sim_test") {
  return "name: " + name + "\nbounds: [-2.0, -2.0, 2.0, 2.0]\nrobot: " + kUrdf.string() +
         "\nagent_start: [-1.0, 0.0]\nobject:\n  shape: {box: [0.2, 0.2, 0.1]}\n  start: [0.0, 0.0]\n"
         "  mass: 0.5\ngoal: {center: [1.0, 0.0], size: [0.2, 0.2]}\nobstacles:\n"
         "  - {shape: {box: [0.1, 0.6, 0.4]}, pose: [-0.6, 1.0]}\n";
}

}  // namespace regrasp::test
