// Physics replay of an agent that is not one disc (AgentModel::body): a rectangular pusher that must
// turn to pass a doorway, carrying a box it turns; the same plan with the yaw held fails on the wall.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "box_agent_plan.h"
#include "core/scene.h"
#include "sim/replay.h"
#include "sim/urdf_agent.h"

using namespace regrasp;
using Catch::Matchers::Contains;

namespace {

const std::filesystem::path kSource = REGRASP_SOURCE_DIR;

}  // namespace

TEST_CASE("the pusher's chain: x, y, yaw, its collider one box", "[sim][yaw][body]") {
  const sim::AgentChain c = sim::read_agent_chain(kSource / "robots/pusher_yaw.urdf");
  CHECK(c.yaw_link == 2);
  CHECK(c.collider_link == 2);
  REQUIRE(c.parts.size() == 1);
  REQUIRE(std::holds_alternative<BoxShape>(c.parts[0].shape));
  CHECK(std::get<BoxShape>(c.parts[0].shape).size.isApprox(Vec3(0.15, 0.5, 0.2)));
  CHECK(c.radius == 0.0);  // not one disc
  const sim::AgentChain hand = sim::read_agent_chain(kSource / "robots/hand_yaw.urdf");
  REQUIRE(hand.parts.size() == 3);
  CHECK(hand.parts[1].p_LP.isApprox(Vec3(0.08, 0.09, 0.0)));
}

TEST_CASE("a turning pusher passes the doorway and pushes the box into the goal, turning it", "[sim][yaw][body]") {
  const Scene s = load_scene(kSource / "scenes/test/pusher_doorway.yaml");
  REQUIRE_FALSE(s.agent.round());
  const sim::Verdict v = sim::replay(s, test::pusher_doorway_plan());
  INFO(sim::describe(v));
  CHECK(v.validated);
  CHECK(v.grasps_touched);
  CHECK(v.max_grasp_distance_m < 0.005);
  CHECK(v.max_penetration_m < 0.005);
  CHECK(v.final_object_pose.x == Approx(0.9).margin(0.01));
  CHECK(v.final_object_pose.y == Approx(0.5).margin(0.01));
  CHECK(v.final_object_pose.yaw == Approx(0.3).margin(0.02));  // the carried box turned with the pusher
  CHECK(v.max_yaw_tracking_error_rad < 0.05);
}

TEST_CASE("the same plan with the pusher's yaw held at 0 runs into the doorway's wall", "[sim][yaw][body]") {
  const Scene s = load_scene(kSource / "scenes/test/pusher_doorway.yaml");
  const sim::Verdict v = sim::replay(s, test::pusher_doorway_plan(false));
  CHECK_FALSE(v.validated);
  const auto f = std::find_if(v.failures.begin(), v.failures.end(),
                              [](const sim::Failure& x) { return x.check == "penetration"; });
  REQUIRE(f != v.failures.end());
  CHECK(f->phase == 0);
  CHECK_THAT(f->reason, Contains("agent"));
  CHECK(v.max_penetration_m > 0.05);
}
