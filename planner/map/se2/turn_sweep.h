#pragma once
/// \file The conservative swept check of a turn (issue 30): an object held by grasp u turns with the
/// agent about the agent's centre p_WA from one yaw bin to the next. The check is conservative: it
/// never calls a turn free whose swept area comes closer than the clearance to an obstacle or leaves
/// the scene bounds (tests/planner/map/se2 cross-checks it against dense exact Bullet checks).
///
/// How. A turn of Delta = 2 pi / bins is checked at checks + 1 yaws, both ends included, delta =
/// Delta / checks apart. Between two checked yaws every point of the object runs along an arc about
/// p_WA of radius at most R (the farthest footprint point from the pivot: a polygon vertex or a disc's
/// rim) and angle delta, so it stays within 2 R sin(delta / 4) (the chord to the arc's middle) of its
/// place at the nearer checked yaw: the turn is free if the object at every checked yaw keeps
/// clearance + 2 R sin(delta / 4) from the obstacles and its centre that far inside its bounds.
/// Symmetric by construction: a turn and its reverse check the same yaws. An agent that is not one
/// disc turns with the object about its own centre: its body is checked the same way.
#include <vector>

#include "collision/collision_world.h"
#include "core/geometry.h"
#include "core/scene.h"

namespace regrasp {

/// The scene's object at checks * bins yaws, theta_i = 2 pi i / (checks * bins) relative to its start
/// shape (MovableObject::shape), each as a collision world. Immutable; const members are safe to
/// call from several threads at once.
class TurnSweep final {
 public:
  /// `scene`: the unturned scene (object at its start yaw); bins >= 1, checks >= 1; clearance (m, >=
  /// 0) is the map's (FeasibilityOptions::clearance_m). Throws InputError on a bad count.
  TurnSweep(const Scene& scene, int bins, int checks, double clearance);

  [[nodiscard]] int bins() const { return bins_; }
  [[nodiscard]] int checks() const { return checks_; }
  [[nodiscard]] double clearance() const { return clearance_; }
  /// The scene with the object turned to bin b (b * 2 pi / bins from its start): bin 0 is the scene.
  [[nodiscard]] const Scene& bin_scene(int b) const { return scenes_[static_cast<size_t>(b) * checks_]; }
  /// The collision world of bin_scene(b).
  [[nodiscard]] const CollisionWorld& bin_world(int b) const { return worlds_[static_cast<size_t>(b) * checks_]; }
  /// Yaw (rad) of bin b relative to the start: 2 pi b / bins.
  [[nodiscard]] double bin_turn(int b) const;

  /// True iff the object held by `u_start` (the anchor p_OA in the start frame, m) can turn about the
  /// agent centre p_WA from bin `from` to bin from + direction (direction +1 or -1, bins wrap), under
  /// the check above. The agent itself is not checked (a disc turning in place).
  [[nodiscard]] bool turn_free(const Vec2& p_WA, const Vec2& u_start, int from, int direction) const;
  /// The same for an agent that is not one disc (AgentModel::body), at yaw `grasp_yaw` (rad) in the
  /// start frame when holding u_start (GraspSet::yaws): the agent's body turns in place about p_WA with
  /// the object, a rigidly carried part checked like it, at the same yaws against the obstacles with
  /// clearance + 2 R_A sin(delta / 4) (R_A: the body's circumradius about p_WA, AgentModel::radius).
  /// For a disc agent the call above.
  [[nodiscard]] bool turn_free(const Vec2& p_WA, const Vec2& u_start, double grasp_yaw, int from,
                               int direction) const;
  /// The object's centre (m) with the agent at p_WA holding u_start, the object turned by `turn` rad.
  [[nodiscard]] static Vec2 object_center(const Vec2& p_WA, const Vec2& u_start, double turn);

 private:
  int bins_ = 1;
  int checks_ = 1;
  double clearance_ = 0.0;
  Footprint shape_;                    ///< the object at the start, centre at the origin
  std::vector<Scene> scenes_;          ///< per checked yaw i (bins * checks)
  std::vector<CollisionWorld> worlds_; ///< per checked yaw i
  std::vector<Rect> center_bounds_;    ///< per checked yaw: Scene::object_center_bounds()
};

}  // namespace regrasp
