/// Compound shapes in the collision world, and the world of one movable among the resting others.
#include <catch2/catch.hpp>
#include <random>

#include "collision/collision_world.h"
#include "scene_fixtures.h"

using namespace regrasp;
using test::box_sd;
using test::make_scene;

namespace {

/// An L of two boxes: a 0.6 x 0.1 bar along x and a 0.1 x 0.4 bar up from its right end.
CompoundShape ell() {
  CompoundShape c;
  c.parts.push_back({BoxShape{{0.6, 0.1, 0.1}}, Pose2{0.0, 0.0, 0.0}});
  c.parts.push_back({BoxShape{{0.1, 0.4, 0.1}}, Pose2{0.25, 0.15, 0.0}});
  return c;
}

}  // namespace

TEST_CASE("a compound obstacle: the agent's distance is the nearest part's", "[collision][movables]") {
  const Pose2 X_WL{0.3, -0.2, 0.4};
  const CollisionWorld world(make_scene({{ell(), X_WL}}));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p(u(rng), u(rng));
    const double d0 = box_sd(0.6, 0.1, X_WL, p);
    const double d1 = box_sd(0.1, 0.4, compose(X_WL, Pose2{0.25, 0.15, 0.0}), p);
    if (std::min(d0, d1) < 0.0) continue;  // inside the union the nearest part is not the distance
    const Contact c = world.agent_nearest(p);
    CHECK(c.distance == Approx(std::min(d0, d1) - 0.2).margin(1e-6));
    CHECK(c.obstacle == 0);
    ++checked;
  }
  CHECK(checked > 1000);
}

TEST_CASE("a compound object: agent_object and object_free", "[collision][movables]") {
  const CollisionWorld world(make_scene({{BoxShape{{0.1, 2.0, 0.3}}, Pose2{1.0, 0.0, 0.0}}}, ell(), 0.1));
  // Agent above the L's upright part (its top at y = 0.35): 0.1 m of gap.
  CHECK(world.agent_object(Vec2(0.25, 0.55), Vec2::Zero()).distance == Approx(0.1).margin(1e-9));
  // In the corner of the L, 0.05 above the bar and 0.1 left of the upright: penetrating by 0.05.
  CHECK(world.agent_object(Vec2(0.1, 0.1), Vec2::Zero()).distance == Approx(-0.05).margin(1e-9));
  // The wall's face is at x = 0.95; the upright's right side at x = 0.3 + p_WO.x.
  CHECK(world.object_free(Vec2(0.6, 0.0)));
  CHECK_FALSE(world.object_free(Vec2(0.7, 0.0)));
  CHECK(world.object_nearest(Vec2(0.6, 0.0)).distance == Approx(0.05).margin(1e-9));
}

TEST_CASE("resting_world: every other movable is an obstacle named by Obstacle::movable", "[collision][movables]") {
  Scene s = make_scene({{BoxShape{{0.1, 2.0, 0.3}}, Pose2{1.5, 0.0, 0.0}}}, BoxShape{{0.2, 0.2, 0.1}});
  s.object.start = Vec2(-1.0, 0.0);
  MovableObject crate;
  crate.name = "crate";
  crate.shape = BoxShape{{0.4, 0.4, 0.1}};
  crate.start = Vec2(0.0, 0.0);
  s.movables.push_back(crate);

  const CollisionWorld moving_target = resting_world(s, "object", s.start_arrangement());
  const Contact c = moving_target.agent_nearest(Vec2(0.0, 0.5));
  REQUIRE(c.obstacle == 1);
  CHECK(moving_target.scene().obstacles[1].movable == "crate");
  CHECK(c.distance == Approx(0.3 - 0.2).margin(1e-9));
  CHECK_FALSE(moving_target.object_free(Vec2(0.2, 0.0)));  // the target runs into the crate

  Arrangement at = s.start_arrangement();
  at.p_WO = Vec2(0.0, 1.0);  // the target moved away; the crate moves next
  const CollisionWorld moving_crate = resting_world(s, "crate", at);
  CHECK(moving_crate.scene().object.name == "crate");
  CHECK(moving_crate.object_free(Vec2(0.0, 0.0)));
  CHECK_FALSE(moving_crate.object_free(Vec2(0.0, 0.8)));  // into the resting target
  CHECK(moving_crate.scene().obstacles[1].movable == "object");
}
