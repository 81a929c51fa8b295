#pragma once
/// \file Sampling a plan's route for the blocker search (blockers.h): where the agent is along its
/// waypoints, whether it carries a given movable there, and a movable's index by name. Internal to
/// regrasp::planners (blockers.cpp, route_blockers.cpp).
#include <algorithm>
#include <cmath>
#include <string>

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

/// Index of the movable `name` in Scene::movables, -1 for the target (or an unknown name).
inline int movable_index(const Scene& scene, const std::string& name) {
  for (size_t i = 0; i < scene.movables.size(); ++i)
    if (scene.movables[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace regrasp::detail
