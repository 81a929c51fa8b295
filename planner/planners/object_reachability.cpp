// Object reachability on a grid: components and grid distance to the goal (breadth-first search).
#include "planners/object_reachability.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace regrasp {

/// Breadth-first search from the queued grid points: `visit(u, v)` is called for every free
/// 4-neighbour v of a dequeued point u and returns true to enqueue v.
template <class Visit>
void ObjectReachability::flood(std::queue<int>& q, Visit visit) {
  while (!q.empty()) {
    const int u = q.front();
    q.pop();
    const int i = u % nx_, j = u / nx_;
    const int nb[4][2] = {{i + 1, j}, {i - 1, j}, {i, j + 1}, {i, j - 1}};
    for (const auto& n : nb) {
      if (n[0] < 0 || n[1] < 0 || n[0] >= nx_ || n[1] >= ny_) continue;
      const int v = n[1] * nx_ + n[0];
      if (label_[static_cast<size_t>(v)] != -2 && visit(u, v)) q.push(v);
    }
  }
}

ObjectReachability::ObjectReachability(const CollisionWorld& world, double voxel) : voxel_(voxel) {
  const Rect b = world.scene().object_center_bounds();
  origin_ = b.lo;
  nx_ = std::max(1, static_cast<int>(std::floor(b.size().x() / voxel)) + 1);
  ny_ = std::max(1, static_cast<int>(std::floor(b.size().y() / voxel)) + 1);
  label_.assign(static_cast<size_t>(nx_) * ny_, -2);
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i)
      if (world.object_free(origin_ + voxel * Vec2(i, j))) label_[j * nx_ + i] = -1;
  int next = 0;
  for (size_t c = 0; c < label_.size(); ++c) {
    if (label_[c] != -1) continue;
    std::queue<int> q;
    q.push(static_cast<int>(c));
    label_[c] = next;
    flood(q, [&](int, int v) {
      if (label_[v] != -1) return false;
      label_[v] = next;
      return true;
    });
    ++next;
  }
}

void ObjectReachability::distances_to(const Rect& goal) {
  to_goal_.assign(label_.size(), std::numeric_limits<double>::infinity());
  std::queue<int> q;
  for (int j = 0; j < ny_; ++j)
    for (int i = 0; i < nx_; ++i)
      if (label_[j * nx_ + i] >= 0 && goal.contains(origin_ + voxel_ * Vec2(i, j))) {
        to_goal_[j * nx_ + i] = 0.0;
        q.push(j * nx_ + i);
      }
  flood(q, [&](int u, int v) {
    if (std::isfinite(to_goal_[v])) return false;
    to_goal_[v] = to_goal_[u] + voxel_;
    return true;
  });
}

double ObjectReachability::distance_to_goal(const Vec2& p) const {
  const int c = nearest(p);
  return c < 0 || to_goal_.empty() ? std::numeric_limits<double>::infinity() : to_goal_[static_cast<size_t>(c)];
}

int ObjectReachability::component(const Vec2& p) const {
  const int c = nearest(p);
  return c < 0 ? -2 : label_[static_cast<size_t>(c)];
}

/// Index of the free grid point nearest p within two cells, -1 if none.
int ObjectReachability::nearest(const Vec2& p) const {
  const double fi = (p.x() - origin_.x()) / voxel_, fj = (p.y() - origin_.y()) / voxel_;
  const int ci = static_cast<int>(std::lround(fi)), cj = static_cast<int>(std::lround(fj));
  int best = -1;
  double best_d = 1e18;
  for (int j = cj - 2; j <= cj + 2; ++j)
    for (int i = ci - 2; i <= ci + 2; ++i) {
      if (i < 0 || j < 0 || i >= nx_ || j >= ny_ || label_[j * nx_ + i] < 0) continue;
      const double d = (i - fi) * (i - fi) + (j - fj) * (j - fj);
      if (d < best_d) {
        best_d = d;
        best = j * nx_ + i;
      }
    }
  return best;
}

}  // namespace regrasp
