#pragma once
/// \file Where the object could be moved, ignoring the agent: connected components of its free
/// positions on a grid and the grid distance to the goal around the obstacles (RNDh's reachability
/// filter and ranking).
#include <queue>
#include <vector>

#include "collision/collision_world.h"

namespace regrasp {

/// The object's free centre positions on a grid over its bounds (origin at the bounds' low corner,
/// spacing `voxel` m), 4-connected. Immutable after construction but for distances_to().
class ObjectReachability final {
 public:
  /// Labels the free grid points (CollisionWorld::object_free) by connected component.
  ObjectReachability(const CollisionWorld& world, double voxel);
  /// Computes the grid distance to `goal` (m along 4-connected free grid points; infinite where the
  /// goal cannot be reached, or everywhere if no free grid point lies inside the goal).
  void distances_to(const Rect& goal);
  /// distances_to()'s distance at the free grid point nearest p within two cells (infinite if none,
  /// or before distances_to()).
  [[nodiscard]] double distance_to_goal(const Vec2& p) const;
  /// Component of the free grid point nearest p within two cells (-2 if there is none: p is in a
  /// passage narrower than the grid resolves). Equal components: the object can slide from one to
  /// the other on the grid.
  [[nodiscard]] int component(const Vec2& p) const;

 private:
  template <class Visit>
  void flood(std::queue<int>& q, Visit visit);
  [[nodiscard]] int nearest(const Vec2& p) const;

  double voxel_;
  Vec2 origin_;
  int nx_ = 0, ny_ = 0;
  std::vector<int> label_;  ///< component per grid point, -2 = object collides
  std::vector<double> to_goal_;
};

}  // namespace regrasp
