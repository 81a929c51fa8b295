#pragma once
/// \file Where a transfer carries its object: the object's pose at a waypoint of the phase, from the
/// grasp and the agent's turn since the pick (PLAN.json's convention, as the replay reads it).
#include <cmath>

#include "core/geometry.h"
#include "core/plan.h"

namespace regrasp {

/// `v` turned counter-clockwise by `yaw` (rad): R(yaw) v.
[[nodiscard]] inline Vec2 rotated(double yaw, const Vec2& v) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// The carried object's pose (centre, m; yaw relative to its start shape, rad) at waypoint `w` of
/// transfer `ph`: yaw = `yaw_at_pick` + the agent's turn since the phase's first waypoint, centre =
/// agent - R(yaw) grasp (the grasp p_OA in the object's frame). A phase without a grasp: the agent's
/// centre.
[[nodiscard]] inline Pose2 carried_pose(const Phase& ph, double yaw_at_pick, const Waypoint& w) {
  const double yaw = yaw_at_pick + (ph.path.empty() ? 0.0 : w.yaw - ph.path.front().yaw);
  const Vec2 r = rotated(yaw, ph.grasp.value_or(Vec2::Zero()));
  return {w.x - r.x(), w.y - r.y(), yaw};
}

}  // namespace regrasp
