/// \file Grasp poses of an agent that is not one disc (see grasps.h body_grasps()).
#include <cmath>
#include <string>

#include "core/error.h"
#include "map/grasps.h"

namespace regrasp {
namespace {

constexpr double kScanStep = 0.002;  // m: the first-contact scan's step (thinner features than 2 mm may be stepped over)
constexpr double kBisect = 1e-10;    // m: the bisection's final bracket

/// The largest t in [t_near, t_far] (scanning down from t_far, where f > 0) with f(t) <= 0, bracketed
/// to kBisect: returns the bracket's upper end (f > 0 there, within kBisect of the first contact), or
/// NaN if f stays > 0 down to t_near.
template <class F>
double first_contact(F f, double t_near, double t_far) {
  double hi = t_far;
  double lo = hi - kScanStep;
  while (lo > t_near && f(lo) > 0.0) {
    hi = lo;
    lo -= kScanStep;
  }
  if (lo <= t_near) {
    lo = t_near;
    if (f(lo) > 0.0) return std::nan("");
  }
  while (hi - lo > kBisect) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0.0 ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace

BodyGrasps body_grasps(const CollisionWorld& world, int count) {
  if (count < 1 || count > 64)
    throw InputError("body grasps: count " + std::to_string(count) + " must be in [1, 64]; ask for 1 to 64 grasps");
  const Scene& scene = world.scene();
  const Footprint object = footprint(scene.object.shape, Pose2{});
  const double far = circumradius(scene.object.shape) + 2.0 * world.agent_radius() + 0.1;
  BodyGrasps out;
  for (int k = 0; k < count; ++k) {
    const double theta = 2.0 * M_PI * k / count;
    const Vec2 u(std::cos(theta), std::sin(theta));
    const double t = first_contact([&](double s) { return signed_distance(object, s * u); }, 0.0, far);
    if (std::isnan(t)) continue;  // the ray from the centre meets no boundary
    const Vec2 b = t * u;
    constexpr double h = 1e-7;  // the normal: the signed distance's gradient at b (central differences)
    const Vec2 g((signed_distance(object, b + Vec2(h, 0)) - signed_distance(object, b - Vec2(h, 0))) / (2 * h),
                 (signed_distance(object, b + Vec2(0, h)) - signed_distance(object, b - Vec2(0, h))) / (2 * h));
    if (!(g.norm() > 0.5)) continue;  // no direction at b (cannot happen for boxes, cylinders, compounds)
    const Vec2 n = g.normalized();
    const double yaw = std::atan2(-n.y(), -n.x());
    const auto gap = [&](double r) {
      const Vec2 p = b + r * n;
      return world.agent_object(Pose2{p.x(), p.y(), yaw}, Pose2{}).distance;
    };
    // From afar down to the centre as deep inside as it is far outside (the hand's palm, at its centre,
    // meets a bar's end with its centre on it; r may come out a hair below 0).
    const double r = first_contact(gap, -far, far);
    if (std::isnan(r)) continue;  // never touches on this line
    const Vec2 p = b + r * n;
    out.poses.push_back(Pose2{p.x(), p.y(), yaw});
    out.normals.push_back(n);
  }
  return out;
}

GraspSet body_grasp_set(const CollisionWorld& world, int count) {
  const BodyGrasps poses = body_grasps(world, count);
  if (poses.poses.empty())
    throw InputError(world.scene().agent.urdf.string() + ": robot: the agent's body touches the object from no direction "
                     "(body grasps: none of " + std::to_string(count) + " rays gives a grasp); check the object's shape and size");
  GraspSet set;
  for (const Pose2& X : poses.poses) {
    set.cluster.push_back(set.size());
    set.anchors.push_back(X.position());
    set.solutions.push_back(X.position());
    set.yaws.push_back(X.yaw);
  }
  return set;
}

}  // namespace regrasp
