#pragma once
/// \file Sampling a plan's route for the blocker search (blockers.h): where the agent is along its
/// waypoints, whether it carries a given movable there, and a movable's index by name. Internal to
/// regrasp::planners (blockers.cpp, route_blockers.cpp).
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/plan.h"
#include "core/scene.h"

namespace regrasp::detail {

/// True iff `phase` carries the movable `moved` (a transfer naming it, or naming none: the target's).
inline bool carries(const Phase& phase, const std::string& moved) {
  return phase.kind == PhaseKind::kTransfer && phase.grasp && (phase.object.empty() || phase.object == moved);
}

/// Calls `visit(p_WA, held, p_OA)` at points every `sample_m` (m) along the agent's waypoints; `held`
/// says whether `moved` is carried there, with grasp p_OA (zero when not held).
template <class Visit>
void along_route(const Plan& plan, const std::string& moved, double sample_m, Visit&& visit) {
  for (const Phase& phase : plan.phases) {
    const bool held = carries(phase, moved);
    const Vec2 grasp = held ? *phase.grasp : Vec2(0.0, 0.0);
    for (size_t i = 0; i < phase.path.size(); ++i) {
      const Vec2 b(phase.path[i].x, phase.path[i].y);
      const Vec2 a = i == 0 ? b : Vec2(phase.path[i - 1].x, phase.path[i - 1].y);
      const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / sample_m)));
      for (int k = i == 0 ? n : 1; k <= n; ++k) visit(a + (b - a) * (static_cast<double>(k) / n), held, grasp);
    }
  }
}

/// A scene of moving `name` (single_object_scene() at `at`) whose obstacles are only the swept
/// footprints of `routes` (each a plan and the object it moves): the agent disc along every phase
/// and the carried object where held, sampled every `sample_m` (m). Object queries in its world ask
/// how near `name` at a place comes to those routes.
inline Scene swept_scene(const Scene& scene, const std::string& name, const Arrangement& at,
                         const std::vector<std::pair<const Plan*, std::string>>& routes, double sample_m) {
  Scene swept = single_object_scene(scene, name, at);
  swept.obstacles.clear();
  const Shape disc = CylinderShape{scene.agent.radius, std::max(scene.agent.height, 0.05)};
  for (const auto& [route, moved] : routes) {
    const MovableObject* carried = scene.find_movable(moved);
    along_route(*route, moved, sample_m, [&](const Vec2& p_WA, bool held, const Vec2& grasp) {
      swept.obstacles.emplace_back(disc, Pose2{p_WA.x(), p_WA.y(), 0.0});
      if (held) swept.obstacles.emplace_back(carried->shape, Pose2{p_WA.x() - grasp.x(), p_WA.y() - grasp.y(), 0.0});
    });
  }
  return swept;
}

/// Index of the movable `name` in Scene::movables, -1 for the target (or an unknown name).
inline int movable_index(const Scene& scene, const std::string& name) {
  for (size_t i = 0; i < scene.movables.size(); ++i)
    if (scene.movables[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace regrasp::detail
