/// \file The swept check of a turn (see turn_sweep.h).
#include "map/se2/turn_sweep.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace regrasp {

TurnSweep::TurnSweep(const Scene& scene, int bins, int checks, double clearance)
    : bins_(bins), checks_(checks), clearance_(clearance) {
  if (bins < 1 || bins > 1024)
    throw InputError("se2 map: yaw bins = " + std::to_string(bins) + " must be in [1, 1024]; pass --yaw-bins 16");
  if (checks < 1 || checks > 64)
    throw InputError("se2 map: turn checks = " + std::to_string(checks) + " must be in [1, 64]; pass --turn-checks 4");
  if (!(clearance >= 0.0)) throw InputError("se2 map: clearance must be >= 0 m");
  shape_ = footprint(scene.object.shape, Pose2{});
  const int n = bins * checks;
  scenes_.reserve(n);
  worlds_.reserve(n);
  for (int i = 0; i < n; ++i) {
    Scene s = scene;
    if (i > 0) s.object.shape = turned(scene.object.shape, 2.0 * M_PI * i / n);
    s.object.yaw = scene.object.yaw + 2.0 * M_PI * i / n;
    center_bounds_.push_back(s.object_center_bounds());
    worlds_.emplace_back(s);
    scenes_.push_back(std::move(s));
  }
}

double TurnSweep::bin_turn(int b) const { return 2.0 * M_PI * b / bins_; }

Vec2 TurnSweep::object_center(const Vec2& p_WA, const Vec2& u_start, double turn) {
  const double c = std::cos(turn), s = std::sin(turn);
  return p_WA - Vec2(c * u_start.x() - s * u_start.y(), s * u_start.x() + c * u_start.y());
}

bool TurnSweep::turn_free(const Vec2& p_WA, const Vec2& u_start, int from, int direction) const {
  return turn_free(p_WA, u_start, 0.0, from, direction);
}

bool TurnSweep::turn_free(const Vec2& p_WA, const Vec2& u_start, double grasp_yaw, int from, int direction) const {
  const int n = bins_ * checks_;
  const bool body = !worlds_.front().agent_round();
  const double delta = 2.0 * M_PI / n;
  // R: the farthest point of the footprint from the pivot (a polygon's vertex or a disc's rim).
  double R = 0.0;
  for (const auto& polygon : shape_.polygons)
    for (const Vec2& v : polygon) R = std::max(R, (v - u_start).norm());
  for (const auto& [c, r] : shape_.discs) R = std::max(R, (c - u_start).norm() + r);
  const double widen = 2.0 * R * std::sin(delta / 4.0) + 1e-9;  // the chord to the arc's middle
  const double widen_agent = 2.0 * worlds_.front().agent_radius() * std::sin(delta / 4.0) + 1e-9;
  // The middle first: a turn that collides most often does so halfway.
  for (int j = checks_ / 2, tried = 0; tried <= checks_; ++tried, j = (j + 1) % (checks_ + 1)) {
    const int i = ((from * checks_ + direction * j) % n + n) % n;
    const Vec2 p_WO = object_center(p_WA, u_start, delta * i);
    if (!center_bounds_[i].shrunk(widen).contains(p_WO)) return false;
    if (!worlds_[i].object_free(p_WO, clearance_ + widen)) return false;
    if (body && !worlds_[i].agent_free(Pose2{p_WA.x(), p_WA.y(), grasp_yaw + delta * i}, clearance_ + widen_agent))
      return false;
  }
  return true;
}

}  // namespace regrasp
