// The contact depths the replay judges: physical penetration, and the penetration the plan demands
// where the physics stops a driven body, in the exact geometry (not the contact's tangent plane).
#include <catch2/catch.hpp>

#include "sim/physics_world.h"
#include "sim/urdf_agent.h"
#include "sim_fixtures.h"

using namespace regrasp;
using namespace regrasp::test;

TEST_CASE("a driven body's depth is where its target is, also round a corner", "[sim][contacts]") {
  // A 0.4 m square post at the origin; the agent starts to its right, the object and goal far away.
  Scene scene = make_scene();
  scene.obstacles = {{BoxShape{{0.4, 0.4, 0.4}}, {0.0, 0.0, 0.0}}};
  scene.agent_start = {0.6, 0.0};
  scene.object.start = {-1.5, 1.5};
  scene.goal = {{-1.6, 1.4}, {-1.4, 1.6}};
  sim::PhysicsWorld world(scene, sim::read_agent_chain(kUrdf), sim::PhysicsParams{}, 1.0 / 240.0);
  // Press the agent against the post's right face (x = 0.2) until it rests there.
  for (int i = 0; i < 720; ++i) {
    world.set_agent_target({0.2 + kRadius - 0.01, 0.0}, Vec2::Zero());
    world.step();
  }
  const Vec2 at = world.agent_position();
  INFO("agent at " << at.x() << ", " << at.y());
  REQUIRE(std::abs(at.x() - (0.2 + kRadius)) < 0.003);
  REQUIRE(std::abs(at.y()) < 0.003);

  SECTION("a target 1 cm inside the face demands 1 cm") {
    const sim::ContactSummary c = world.contacts(at - Vec2(0.01, 0.0));
    CHECK(c.static_obstacle == 0);
    CHECK(c.static_by_agent);
    CHECK(c.static_penetration_m == Approx(0.01).margin(0.002));
  }
  SECTION("a target round the corner, clear of the post, demands nothing beyond the physical depth") {
    // 5 cm of the lag to this target point into the face: the contact's tangent plane would call that
    // 5 cm of penetration, but the agent at the target is 2 mm below the post's corner.
    const Vec2 target{at.x() - 0.05, -0.2 - kRadius - 0.002};
    const sim::ContactSummary c = world.contacts(target);
    CHECK(c.agent_touches_obstacle);
    CHECK(c.static_penetration_m < 0.002);
  }
  SECTION("a target where the agent is gives the physical depth only") {
    CHECK(world.contacts(at).static_penetration_m < 0.002);
  }
}
