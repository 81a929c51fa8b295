#pragma once
// A hand-made plan for scenes/test/pusher_doorway.yaml (robots/pusher_yaw.urdf, a 0.15 x 0.5 m box that
// turns): turn by pi/2 to pass the 0.3 m doorway, come under the box, push it up into the goal while
// turning by 0.3 rad more, back off. With `turn` false every yaw is 0: the pusher is too wide for the
// doorway. Used by box_agent_replay_test.cpp and replay_cli_test.cpp.
#include <cmath>
#include <numbers>
#include <vector>

#include "core/plan.h"

namespace regrasp::test {

/// One keyframe of the agent: time (s), centre (m), yaw (rad).
struct Key final {
  double t, x, y, yaw;
};

/// Waypoints every 0.05 s through the keyframes, a cosine (zero end velocity) profile between each two.
inline std::vector<Waypoint> through(const std::vector<Key>& keys) {
  std::vector<Waypoint> out;
  for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
    const Key &a = keys[k], &b = keys[k + 1];
    const int n = std::max(2, static_cast<int>(std::round((b.t - a.t) / 0.05)));
    for (int i = k == 0 ? 0 : 1; i <= n; ++i) {
      const double tau = static_cast<double>(i) / n, s = 0.5 * (1.0 - std::cos(std::numbers::pi * tau));
      out.push_back({a.t + tau * (b.t - a.t), a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), a.yaw + s * (b.yaw - a.yaw)});
    }
  }
  return out;
}

inline Plan pusher_doorway_plan(bool turn = true) {
  const double q = turn ? std::numbers::pi / 2 : 0.0, q1 = turn ? q + 0.3 : 0.0;
  // The grasp: the pusher's front face (x = +0.075 in its frame, facing +y at yaw pi/2) 1 mm below the
  // box's bottom face (y = -0.6): the agent 0.176 m below the box centre.
  const Vec2 grasp{0.0, -0.176};
  // The end of the push: the box centre at (0.9, 0.5), 0.176 m ahead of the agent along its forward.
  const Vec2 forward{std::cos(q1), std::sin(q1)};
  const Vec2 end = Vec2(0.9, 0.5) - (turn ? 0.176 * forward : Vec2(0.0, 0.176));
  const Vec2 back = end - 0.2 * (turn ? forward : Vec2(0.0, 1.0));
  Plan plan;
  plan.with_yaw = true;
  plan.phases.push_back(Phase(PhaseKind::kTransit, std::nullopt,
                              through({{0.0, -0.8, 0.0, 0.0},
                                       {2.5, -0.45, 0.0, q},
                                       {5.5, 0.5, 0.0, q},
                                       {7.5, 0.45, -0.73, q},
                                       {9.0, 0.9, -0.73, q},
                                       {10.0, 0.9, -0.676, q}})));
  plan.phases.push_back(Phase(PhaseKind::kTransfer, grasp,
                              through({{10.05, 0.9, -0.676, q}, {14.05, end.x(), end.y(), q1}})));
  plan.phases.push_back(Phase(PhaseKind::kTransit, std::nullopt,
                              through({{14.1, end.x(), end.y(), q1}, {15.6, back.x(), back.y(), q1}})));
  return plan;
}

}  // namespace regrasp::test
