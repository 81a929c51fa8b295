// Physics replay with orientation: the yaw joint of an agent (held, or turned by a plan) and the goal yaw.
#include <catch2/catch.hpp>

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/plan.h"
#include "sim/replay.h"
#include "sim/urdf_agent.h"
#include "sim_fixtures.h"

using namespace regrasp;
using namespace regrasp::test;

namespace {

const std::filesystem::path kYawUrdf = std::filesystem::path(REGRASP_SOURCE_DIR) / "robots/disc_agent_yaw.urdf";

const sim::Failure* find_failure(const sim::Verdict& v, const std::string& check) {
  for (const auto& f : v.failures)
    if (f.check == check) return &f;
  return nullptr;
}

/// make_scene() with the yaw agent.
Scene yaw_scene() {
  Scene s = make_scene();
  s.agent = load_agent_urdf(kYawUrdf);
  return s;
}

}  // namespace

TEST_CASE("the yaw agent's chain: x, y, then the revolute yaw carrying the disc", "[sim][yaw]") {
  const sim::AgentChain c = sim::read_agent_chain(kYawUrdf);
  REQUIRE(c.links.size() == 3);
  CHECK(c.x_link == 0);
  CHECK(c.y_link == 1);
  CHECK(c.yaw_link == 2);
  CHECK(c.collider_link == 2);
  CHECK(c.links[2].revolute);
  CHECK(c.links[2].effort == Approx(50.0));
  CHECK(sim::read_agent_chain(kUrdf).yaw_link == -1);
}

TEST_CASE("the yaw agent replays a plan as the 2-DoF disc does, its yaw held at 0", "[sim][yaw]") {
  const sim::Verdict flat = sim::replay(make_scene(), make_plan());
  Plan plan = make_plan();
  const sim::Verdict held = sim::replay(yaw_scene(), plan);
  INFO(sim::describe(held));
  CHECK(held.validated);
  CHECK(held.max_yaw_tracking_error_rad < 1e-3);
  CHECK(flat.max_yaw_tracking_error_rad == 0.0);
  CHECK(held.final_object_pose.x == Approx(flat.final_object_pose.x).margin(0.005));
  CHECK(std::abs(held.final_object_pose.yaw) < 0.01);
  // The same plan written with its yaw: [t, x, y, 0] replays the same.
  plan.with_yaw = true;
  const sim::Verdict written = sim::replay(yaw_scene(), plan);
  CHECK(written.validated);
  CHECK(written.state_hash == held.state_hash);
  CHECK(sim::to_json(held).at("max_yaw_tracking_error_rad").get<double>() == held.max_yaw_tracking_error_rad);
}

TEST_CASE("a plan that turns the yaw joint turns what the agent carries", "[sim][yaw]") {
  // Carry the box to the goal while the joint turns by 0.3 rad: the held box turns with the disc
  // (about the agent centre), so its yaw ends near 0.3 rad, checked against a goal yaw.
  Plan plan = make_plan();
  plan.with_yaw = true;
  Phase& carry = plan.phases[1];
  const double t0 = carry.path.front().t, t1 = carry.path.back().t;
  for (auto& w : carry.path) w.yaw = 0.3 * (w.t - t0) / (t1 - t0);
  for (auto& w : plan.phases[2].path) w.yaw = 0.3;
  Scene s = yaw_scene();
  s.goal = {{-2, -2}, {2, 2}};  // anywhere: the yaw is under test
  s.goal_yaw = GoalYaw{0.3, 0.05};
  const sim::Verdict v = sim::replay(s, plan);
  INFO(sim::describe(v));
  REQUIRE(v.final_yaw_error_rad);
  CHECK(v.final_object_pose.yaw == Approx(0.3).margin(0.02));
  CHECK(*v.final_yaw_error_rad < 0.02);
  CHECK(v.max_yaw_tracking_error_rad < 0.05);
  CHECK(find_failure(v, "goal_yaw") == nullptr);
  CHECK(find_failure(v, "yaw_tracking") == nullptr);
  // The same plan with the goal asking for yaw 0: the goal's yaw fails, with the numbers.
  s.goal_yaw = GoalYaw{0.0, 0.1};
  const sim::Verdict wrong = sim::replay(s, plan);
  CHECK_FALSE(wrong.validated);
  CHECK_FALSE(wrong.goal_reached);
  const sim::Failure* f = find_failure(wrong, "goal_yaw");
  REQUIRE(f != nullptr);
  CHECK_THAT(f->reason, Catch::Contains("from the goal yaw 0.0000 rad > tolerance 0.1000 rad"));
}

TEST_CASE("a turn faster than the yaw motor can follow fails on yaw tracking", "[sim][yaw]") {
  Plan plan = make_plan();
  plan.with_yaw = true;
  for (std::size_t i = 0; i < plan.phases[0].path.size(); ++i) plan.phases[0].path[i].yaw = i % 2 ? 1.0 : -1.0;
  plan.phases[0].path.back().yaw = 0.0;
  const sim::Verdict v = sim::replay(yaw_scene(), plan);
  CHECK_FALSE(v.validated);
  const sim::Failure* f = find_failure(v, "yaw_tracking");
  REQUIRE(f != nullptr);
  CHECK(f->phase == 0);
  CHECK(v.max_yaw_tracking_error_rad > 0.05);
}

TEST_CASE("a turned object keeps its start yaw in the verdict, and an unmet goal yaw fails", "[sim][yaw]") {
  Scene s = make_scene();
  s.object.yaw = 0.4;  // a 0.2 m square box turned by 0.4 rad: its turned shape, as the loader folds it
  s.object.shape = turned(s.object.shape, 0.4);
  s.goal_yaw = GoalYaw{0.4, 0.05};
  // The grasp on the x axis where the disc is kGap from the turned square (bisection on the distance).
  const Footprint square = footprint(s.object.shape, Pose2{});
  double lo = -1.0, hi = 0.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (signed_distance(square, Vec2(mid, 0.0)) > kRadius + kGap ? lo : hi) = mid;
  }
  Plan plan = make_plan();
  const Vec2 grasp{lo, 0.0};
  plan.phases[0] = transit(0.0, {-1.0, 0.0}, grasp, 2.5);
  plan.phases[1] = transfer(2.55, grasp, grasp + Vec2(1.0, 0.0), 3.0, grasp);
  plan.phases[2] = transit(5.6, grasp + Vec2(1.0, 0.0), grasp + Vec2(0.65, 0.0), 1.5);
  const sim::Verdict v = sim::replay(s, plan);
  INFO(sim::describe(v));
  CHECK(v.validated);
  CHECK(v.final_object_pose.yaw == Approx(0.4).margin(0.01));
  REQUIRE(v.final_yaw_error_rad);
  CHECK(sim::to_json(v).at("final_yaw_error_rad").get<double>() == *v.final_yaw_error_rad);
  CHECK(sim::to_json(sim::replay(make_scene(), make_plan())).at("final_yaw_error_rad").is_null());
}
