// Grasp poses of agents that are not one disc (map/grasps.h body_grasps): each touches the object from
// outside facing its normal; the pusher lies flush on a box face, the hand holds a bar's end between
// its fingers, against independent geometry (the footprints' separation and the shapes' sizes).
#include <catch2/catch.hpp>

#include <cmath>

#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "map/feasibility.h"
#include "map/grasps.h"

using namespace regrasp;

namespace {

const std::filesystem::path kSource = REGRASP_SOURCE_DIR;

/// Every pose touches the object from outside, by the footprints' separation (core/geometry.h), and
/// faces the normal.
void check_touching(const Scene& s, const BodyGrasps& g) {
  for (std::size_t i = 0; i < g.poses.size(); ++i) {
    const Pose2& X = g.poses[i];
    const double d = separation(footprint(*s.agent.body, X), footprint(s.object.shape, Pose2{}));
    CHECK(d >= -1e-9);
    CHECK(d <= 1e-7);
    CHECK(Vec2(std::cos(X.yaw), std::sin(X.yaw)).dot(g.normals[i]) == Approx(-1.0).margin(1e-9));
  }
}

}  // namespace

TEST_CASE("body grasps of the pusher: on every side of the box, flush on its faces", "[map][grasps][body]") {
  const Scene s = load_scene(kSource / "scenes/test/pusher_doorway.yaml");  // a 0.2 m box, the 0.15 x 0.5 pusher
  const CollisionWorld w(s);
  const BodyGrasps g = body_grasps(w, 16);
  REQUIRE(g.poses.size() == 16);
  check_touching(s, g);
  // Direction 0 (+x) and 4 (+y): the front face (0.075 m ahead of the centre) on the face at 0.1 m.
  CHECK(g.poses[0].x == Approx(0.175).margin(1e-9));
  CHECK(g.poses[0].y == Approx(0.0).margin(1e-9));
  CHECK(std::abs(std::remainder(g.poses[0].yaw - M_PI, 2 * M_PI)) < 1e-9);
  CHECK(g.poses[4].y == Approx(0.175).margin(1e-9));
  CHECK(std::remainder(g.poses[4].yaw + M_PI / 2, 2 * M_PI) == Approx(0.0).margin(1e-9));
  // Direction 2 (45 degrees) meets the box's corner; every grasp stays within the pusher's reach.
  for (const Pose2& X : g.poses) CHECK(X.position().norm() <= std::hypot(0.1, 0.1) + 0.075 + 1e-6);
  CHECK_THROWS_AS(body_grasps(w, 0), InputError);
}

TEST_CASE("body grasps of the two-finger hand: a bar's end between the fingers, its long side on the fingertips",
          "[map][grasps][body]") {
  const Scene s = load_scene(kSource / "scenes/test/hand_corner.yaml");  // a 0.6 x 0.1 bar
  const CollisionWorld w(s);
  const BodyGrasps g = body_grasps(w, 8);
  REQUIRE(g.poses.size() == 8);
  check_touching(s, g);
  // The end face (x = 0.3): the bar (0.1 thick) enters between the fingers (0.14 apart), the palm's
  // front face (at the centre) on the end: the centre at the end face, the fingers round the bar.
  CHECK(g.poses[0].x == Approx(0.3).margin(1e-9));
  const Footprint hand = footprint(*s.agent.body, g.poses[0]);
  double reach = 1.0;  // the fingertips' x: 0.16 m into the bar from its end
  for (const auto& poly : hand.polygons)
    for (const Vec2& v : poly) reach = std::min(reach, v.x());
  CHECK(reach == Approx(0.3 - 0.16).margin(1e-9));
  // The long side (y = 0.05): too wide to enter, the fingertips (0.16 m ahead) touch it.
  CHECK(g.poses[2].y == Approx(0.05 + 0.16).margin(1e-9));
}

TEST_CASE("feasibility with the grasps' yaws: the pusher's body in Bullet, the ESDF only where exact, against "
          "footprint counts", "[map][feasibility][body]") {
  const Scene s = load_scene(kSource / "scenes/test/pusher_doorway.yaml");
  const CollisionWorld w(s);
  const BodyGrasps g = body_grasps(w, 16);
  std::vector<Vec2> anchors;
  std::vector<double> yaws;
  for (const Pose2& X : g.poses) anchors.push_back(X.position()), yaws.push_back(X.yaw);
  const Esdf esdf(s, 0.01);
  const FeasibilityOptions options;
  const FeasibilityChecker with(w, anchors, yaws, options, &esdf), without(w, anchors, yaws, options, nullptr);
  const std::vector<Vec2> offsets = without.offsets();
  const Rect bounds = s.agent_center_bounds();
  std::vector<Footprint> walls;
  for (const Obstacle& o : s.obstacles) walls.push_back(footprint(o.shape, o.pose));
  CheckStats stats;
  int cells = 0, partial = 0, none = 0, all = 0;
  for (double x = -1.3; x <= 1.3; x += 0.1)
    for (double y = -0.8; y <= 0.8; y += 0.1) {
      const Vec2 q(x, y);
      for (int k = 0; k < 16; ++k) {
        // The count from the footprints alone: samples inside the bounds whose body keeps the clearance.
        int expect = 0;
        bool tie = false;
        for (const Vec2& o : offsets) {
          const Vec2 p = q + anchors[static_cast<std::size_t>(k)] + o;
          if (!bounds.contains(p)) continue;
          double d = std::numeric_limits<double>::infinity();
          for (const Footprint& f : walls)
            d = std::min(d, separation(footprint(*s.agent.body, Pose2{p.x(), p.y(), yaws[k]}), f));
          tie = tie || std::abs(d - options.clearance_m) < 1e-7;
          expect += d >= options.clearance_m;
        }
        if (tie) continue;
        ++cells;
        const int n = with.free_samples(q, k, &stats);
        CHECK(n == expect);
        CHECK(without.free_samples(q, k) == expect);
        none += expect == 0;
        all += expect == with.samples();
        partial += expect > 0 && expect < with.samples();
      }
    }
  // Measured: 7344 cells (grasp x object position), 460 partial, 2504 none, 4380 all; the ESDF decided
  // 4282 of them, Bullet 21336 samples.
  CHECK(cells > 7000);
  CHECK(partial >= 300);  // near the walls and the bounds
  CHECK(none >= 2000);
  CHECK(all >= 4000);
  CHECK(stats.esdf_decided > 3000);  // the ESDF decided many (exactly), Bullet the rest
  CHECK(stats.bullet_calls > 0);
  // A grasp's yaw matters: with the agent in the doorway (0, 0), direction 0's grasp (yaw pi: the
  // pusher's 0.5 m side across the 0.3 m doorway) collides at every sample, direction 4's (yaw -pi/2:
  // that side along the passage) is free at every sample.
  CHECK(with.free_samples(-anchors[0], 0) == 0);
  CHECK(with.free_samples(-anchors[4], 4) == with.samples());
}
