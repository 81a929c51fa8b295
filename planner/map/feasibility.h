#pragma once
/// \file Grasp feasibility scores (paper Eq. 2): phi(q, u) is the fraction of B perturbed grasps
/// p_b (within epsilon of the anchor u) at which the agent disc, centred at q + p_b, lies inside
/// Scene::agent_center_bounds() and is collision-free against the static obstacles in Bullet.
/// An ESDF answers the certain cases (all B samples of an anchor certainly free / certainly colliding,
/// the object certainly free / colliding, with its guaranteed error bound), so the collision world is
/// asked only near obstacle boundaries; the answers are identical to collision-world-only answers
/// (tests/planner/map checks this on every cell of every named scene).
#include <cstdint>
#include <vector>

#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "core/clearance.h"
#include "core/geometry.h"

namespace regrasp {

/// Options of the feasibility score. Defaults: B = 16 samples spread evenly (sunflower pattern,
/// seeded rotation) over the disc of radius epsilon = 0.02 m around each anchor. 0.02 m is 10-13 %
/// of the agent radius of our scenes: a grasp keeps a score near 1 only if small errors of the
/// grasp position (as the trajectory NLP will make) stay collision-free.
struct FeasibilityOptions final {
  int samples = 16;          ///< B in [1, 255]
  double epsilon = 0.02;     ///< perturbation radius (m), >= 0
  std::uint64_t seed = 1;    ///< rotates the sample pattern; the same offsets for every cell
  /// A sample (agent disc) or object cell is free only with this clearance from the static obstacles
  /// (m, >= 0): the refiner's smallest clearance (core/clearance.h), so that the map never calls a
  /// state feasible that the NLP cannot attempt.
  double clearance_m = clearance::kNarrowM;
  /// The agent samples are free down to clearance_m - agent_relax_m (m, >= 0; a penetration of up to
  /// agent_relax_m - clearance_m); the object cells keep clearance_m. 0 (the default): the same
  /// clearance for both. The contact model's map sets it per level to the cell's half diagonal
  /// (MapOptions::relax_agent_by_cell, core/clearance.h).
  double agent_relax_m = 0.0;
};

/// Counters of one or many queries (how often the ESDF decided and how often Bullet was asked).
struct CheckStats final {
  long long esdf_decided = 0;   ///< agent or object checks decided by the ESDF alone
  long long bullet_calls = 0;   ///< checks sent to the collision world (agent or object free, clearance)
  void add(const CheckStats& o) { esdf_decided += o.esdf_decided; bullet_calls += o.bullet_calls; }
};

/// Axis-aligned bounding rectangle of a footprint (m).
[[nodiscard]] Rect footprint_bounds(const Footprint& f);

/// B offsets (m) within `epsilon` of the origin: a sunflower spiral rotated by a seeded angle.
[[nodiscard]] std::vector<Vec2> perturbation_offsets(int samples, double epsilon, std::uint64_t seed);

/// Evaluates object_free(q) and phi(q, u_k) for all anchors. Immutable; const members are safe to call
/// from several threads at once. Keeps references to `world`, `anchors` and `esdf` (which may be null:
/// then every check goes to Bullet).
class FeasibilityChecker final {
 public:
  FeasibilityChecker(const CollisionWorld& world, const std::vector<Vec2>& anchors,
                     const FeasibilityOptions& options, const Esdf* esdf);
  /// The same for an agent that is not one disc (AgentModel::body): the agent at anchor k stands at
  /// yaw `yaws[k]` (rad, world frame; a grasp of map/grasps.h body_grasps() with the object at its
  /// start yaw), its body checked there in Bullet; the ESDF decides only where that is exact: every
  /// sample certainly free when the disc of the agent's circumradius is, certainly colliding when an
  /// obstacle enters the disc inside its body (inradius). Kept by reference as `anchors`; sizes match.
  /// For a disc agent the yaws change nothing (the first constructor's answers).
  FeasibilityChecker(const CollisionWorld& world, const std::vector<Vec2>& anchors, const std::vector<double>& yaws,
                     const FeasibilityOptions& options, const Esdf* esdf);

  /// The object at p_WO is inside Scene::object_center_bounds() and collision-free.
  [[nodiscard]] bool object_free(const Vec2& p_WO, CheckStats* stats = nullptr) const;
  /// Number of free perturbed samples (0..B) of anchor k with the object at p_WO.
  [[nodiscard]] int free_samples(const Vec2& p_WO, int k, CheckStats* stats = nullptr) const;
  /// free_samples() for every anchor; counts has size K.
  void scores(const Vec2& p_WO, std::uint8_t* counts, CheckStats* stats = nullptr) const;

  /// True iff the object can translate along the segment a -> b (both endpoints already free)
  /// without collision. Proven by clearance: a body with clearance d can move by up to d, so the
  /// segment is free if clearance(a) + clearance(b) >= |b - a| (ESDF lower bounds first, then exact
  /// Bullet distances); otherwise it is split at its midpoint (which must be free) down to pieces of
  /// 1 mm. Keeps the grid from jumping through obstacles thinner than a voxel.
  [[nodiscard]] bool object_path_free(const Vec2& a, const Vec2& b, CheckStats* stats = nullptr) const;

  [[nodiscard]] int samples() const { return static_cast<int>(offsets_.size()); }
  [[nodiscard]] int grasps() const { return static_cast<int>(anchors_.size()); }
  [[nodiscard]] const std::vector<Vec2>& offsets() const { return offsets_; }

 private:
  /// free_samples() of the agent's body at anchor k's yaw, its perturbed centres about `centre`.
  [[nodiscard]] int body_free_samples(const Vec2& centre, int k, CheckStats* stats) const;
  /// -1 certainly colliding, +1 certainly free, 0 unknown: every agent disc centred within `slack` of p.
  [[nodiscard]] int esdf_agent(const Vec2& p, double slack) const;
  /// Lower bound (m) of the object's clearance at p_WO from the ESDF (-inf without an ESDF).
  [[nodiscard]] double object_clearance_bound(const Vec2& p_WO) const;
  /// Exact clearance from Bullet, capped at `cutoff`.
  [[nodiscard]] double object_clearance(const Vec2& p_WO, double cutoff, CheckStats* stats) const;
  [[nodiscard]] bool segment_free(const Vec2& a, const Vec2& b, double clear_a, double clear_b,
                                  CheckStats* stats) const;

  const CollisionWorld& world_;
  const std::vector<Vec2>& anchors_;
  const std::vector<double>* yaws_ = nullptr;  ///< per anchor, for an agent that is not one disc; else null
  double inner_radius_ = 0.0;                   ///< the disc inside the agent's body about its centre (m)
  const Esdf* esdf_;
  std::vector<Vec2> offsets_;
  double epsilon_ = 0.0;
  double radius_ = 0.0;     ///< agent radius plus the agent's clearance (m)
  double clearance_ = 0.0;  ///< the object's clearance (m)
  double agent_clearance_ = 0.0;  ///< clearance_ - FeasibilityOptions::agent_relax_m (m)
  double esdf_error_ = 0.0;
  Rect agent_bounds_;
  Rect object_bounds_;
  /// Discs (centre in the object frame, radius) whose union covers the object footprint, and discs
  /// inside the footprint: the object is certainly free if every cover disc is, and certainly
  /// colliding if an obstacle enters an inner disc.
  std::vector<std::pair<Vec2, double>> cover_;
  std::vector<std::pair<Vec2, double>> inner_;
};

}  // namespace regrasp
