// Physics replay: hand-written plans in a hand-built scene (no YAML), checked against the verdict.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "planner/core/test_files.h"
#include "core/error.h"
#include "sim/replay.h"
#include "sim/urdf_agent.h"
#include "sim_fixtures.h"

using namespace regrasp;
using namespace regrasp::test;

namespace {

const sim::Failure* find_failure(const sim::Verdict& v, const std::string& check) {
  for (const auto& f : v.failures)
    if (f.check == check) return &f;
  return nullptr;
}

}  // namespace

TEST_CASE("the agent chain is read from the URDF", "[sim]") {
  const sim::AgentChain c = sim::read_agent_chain(kUrdf);
  CHECK(c.name == "disc_agent");
  REQUIRE(c.links.size() == 2);
  CHECK(c.x_link == 0);
  CHECK(c.y_link == 1);
  CHECK(c.collider_link == 1);
  CHECK(c.radius == Approx(0.15));
  CHECK(c.length == Approx(0.2));
  CHECK(c.links[0].effort == Approx(100.0));
  CHECK(c.links[1].velocity == Approx(2.0));
  CHECK(c.links[1].mass == Approx(1.0));
  CHECK(c.collider_at_zero().z() == Approx(0.1));  // cylinder bottom on the floor
}

TEST_CASE("a URDF that is not a 2-DoF prismatic disc is refused with the joint named", "[sim]") {
  const auto file = regrasp::test::named_temp_dir("sim_bad_agent") / "bad_agent.urdf";
  {
    std::ofstream out(file);
    out << R"(<robot name="bad"><link name="world"/>
      <link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
      <collision><geometry><cylinder radius="0.1" length="0.2"/></geometry></collision></link>
      <joint name="spin" type="revolute"><parent link="world"/><child link="a"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>)";
  }
  REQUIRE_THROWS_AS(sim::read_agent_chain(file), InputError);
  REQUIRE_THROWS_WITH(sim::read_agent_chain(file), Catch::Contains("joint 'spin'") && Catch::Contains("prismatic"));
  REQUIRE_THROWS_WITH(sim::read_agent_chain("/nonexistent/agent.urdf"), Catch::Contains("URDF file not found"));
  std::filesystem::remove(file);
}

TEST_CASE("a hand-written valid plan validates", "[sim]") {
  const sim::Verdict v = sim::replay(make_scene(), make_plan());
  INFO(sim::describe(v));
  CHECK(v.validated);
  CHECK(v.goal_reached);
  CHECK(v.object_at_rest);
  CHECK(v.grasps_touched);
  CHECK(v.failures.empty());
  CHECK(v.failure_phase == -1);
  CHECK(v.max_penetration_m <= 0.005);
  CHECK(v.max_object_drift_m <= 0.005);
  CHECK(v.max_tracking_error_m <= 0.02);
  CHECK(v.max_grasp_distance_m <= 0.005);
  // The object was carried 1 m: it ends near the goal centre, upright.
  CHECK(v.final_object_pose.x == Approx(1.0).margin(0.02));
  CHECK(v.final_object_pose.y == Approx(0.0).margin(0.01));
  CHECK(std::abs(v.final_object_pose.yaw) < 0.02);
  CHECK(v.simulated_time_s >= 7.1);
  const nlohmann::json j = sim::to_json(v);
  CHECK(j.at("validated") == true);
  CHECK(j.at("failure_phase").is_null());
  CHECK(j.at("max_tracking_error_m").get<double>() == Approx(v.max_tracking_error_m));
}

TEST_CASE("the same plan moved through a wall fails with penetration at the crossing phase", "[sim]") {
  const sim::Verdict v = sim::replay(make_scene(1.0), make_plan(1.0));
  INFO(sim::describe(v));
  CHECK_FALSE(v.validated);
  REQUIRE_FALSE(v.failures.empty());
  CHECK(v.failure_phase == 0);  // the first transit crosses the wall at x = -0.6
  CHECK(v.failure_time_s > 0.0);
  CHECK(v.failure_time_s < 2.5);
  CHECK(v.max_penetration_m > 0.0);
  const sim::Failure* pen = find_failure(v, "penetration");
  REQUIRE(pen != nullptr);
  CHECK(pen->phase == 0);
  CHECK_THAT(pen->reason, Catch::Contains("agent penetrates obstacles[0]"));
}

TEST_CASE("releasing the object early fails on the goal", "[sim]") {
  const sim::Verdict v = sim::replay(make_scene(), make_plan(0.0, 0.5));
  INFO(sim::describe(v));
  CHECK_FALSE(v.validated);
  CHECK_FALSE(v.goal_reached);
  CHECK(v.object_at_rest);
  CHECK(v.grasps_touched);
  REQUIRE(v.failures.size() == 1);
  CHECK(v.failures[0].check == "goal");
  CHECK(v.failure_phase == 2);
  CHECK(v.final_object_pose.x == Approx(0.5).margin(0.02));
}

TEST_CASE("grasping where the agent does not touch the object fails", "[sim]") {
  const sim::Verdict v = sim::replay(make_scene(), make_plan(0.0, 1.0, 0.05));  // 5 cm short of the object
  INFO(sim::describe(v));
  CHECK_FALSE(v.validated);
  CHECK_FALSE(v.grasps_touched);
  CHECK_FALSE(v.goal_reached);
  CHECK(v.max_grasp_distance_m == Approx(0.05).margin(0.003));
  REQUIRE(v.failures.front().check == "touch");
  CHECK(v.failure_phase == 1);
  CHECK(v.failure_time_s == Approx(2.55));
  // Never grasped, the object is pushed by the "transfer" instead.
  const sim::Failure* drift = find_failure(v, "drift");
  REQUIRE(drift != nullptr);
  CHECK(drift->phase == 1);
}

TEST_CASE("a transit that pushes the object fails on drift", "[sim]") {
  Plan plan;
  // The agent drives 3 cm into the object's start position and back out.
  const Vec2 deep{-(kHalf + kRadius) + 0.03, 0.0};
  plan.phases.push_back(transit(0.0, {-1.0, 0.0}, deep, 2.5));
  plan.phases.push_back(transit(2.55, deep, {-1.0, 0.0}, 2.0));
  const sim::Verdict v = sim::replay(make_scene(), plan);
  INFO(sim::describe(v));
  CHECK_FALSE(v.validated);
  CHECK(v.max_object_drift_m > 0.02);
  const sim::Failure* drift = find_failure(v, "drift");
  REQUIRE(drift != nullptr);
  CHECK(drift->phase == 0);
  CHECK(drift->time_s < 2.5);
}

TEST_CASE("replays are deterministic to the bit", "[sim]") {
  const Scene scene = make_scene();
  const Plan plan = make_plan();
  const sim::Verdict a = sim::replay(scene, plan);
  const sim::Verdict b = sim::replay(scene, plan);
  CHECK(a.state_hash == b.state_hash);
  CHECK(a.final_object_pose.x == b.final_object_pose.x);
  CHECK(a.steps == b.steps);
  // A different plan gives a different final state.
  const sim::Verdict c = sim::replay(scene, make_plan(0.0, 0.99));
  CHECK(c.state_hash != a.state_hash);
}

TEST_CASE("an empty plan replays: validated when the object starts in the goal, a goal failure if not", "[sim]") {
  // The planners' answer when the object starts in the goal (nothing to do); the replay refused it as
  // "plan: phases: empty" and `regrasp plan` exited 2.
  Scene scene = make_scene();
  scene.goal = {{-0.15, -0.15}, {0.15, 0.15}};  // around the object's start
  const sim::Verdict v = sim::replay(scene, Plan{});
  INFO(sim::describe(v));
  CHECK(v.validated);
  CHECK(v.goal_reached);
  CHECK(v.simulated_time_s > 0.0);  // the world settled before the final checks
  const sim::Verdict away = sim::replay(make_scene(), Plan{});
  CHECK_FALSE(away.validated);
  REQUIRE_FALSE(away.failures.empty());
  CHECK(away.failures.front().check == "goal");
  CHECK(away.failure_phase == -1);
}

TEST_CASE("ill-formed plans are refused with the field named", "[sim]") {
  const Scene scene = make_scene();
  Plan no_grasp = make_plan();
  no_grasp.phases[1].grasp.reset();
  REQUIRE_THROWS_WITH(sim::replay(scene, no_grasp), Catch::Contains("phases[1].grasp"));
  Plan backwards = make_plan();
  backwards.phases[2].path[3].t = 0.1;
  REQUIRE_THROWS_WITH(sim::replay(scene, backwards), Catch::Contains("phases[2].path[3].t"));
  Scene other = scene;
  other.agent.radius = 0.2;
  REQUIRE_THROWS_WITH(sim::replay(other, make_plan()), Catch::Contains("differs from the scene's agent radius"));
}

TEST_CASE("frames are written as PNG files, the strobe picture as SVG", "[sim]") {
  const auto dir = regrasp::test::named_temp_dir("sim_frames");
  sim::ReplayOptions opt;
  opt.frames_dir = dir;
  opt.frame_interval_s = 1.0;
  opt.frame_width_px = 200;
  opt.strobe_file = dir / "strobe.svg";
  const sim::Verdict v = sim::replay(make_scene(), make_plan(), opt);
  CHECK(std::filesystem::file_size(dir / "strobe.svg") > 1000);
  CHECK(v.frames_written == static_cast<int>(std::ceil(v.simulated_time_s / 1.0 - 1e-9)));
  CHECK(std::filesystem::file_size(dir / "frame_00000.png") > 100);
  CHECK(std::filesystem::exists(dir / ("frame_0000" + std::to_string(v.frames_written - 1) + ".png")));
  std::filesystem::remove_all(dir);
}

TEST_CASE("cylinder objects and mesh obstacles behave like their boxes", "[sim]") {
  SECTION("a cylinder object of the box's half width is carried to the goal") {
    Scene scene = make_scene();
    scene.object.shape = CylinderShape{kHalf, 0.1};
    const sim::Verdict v = sim::replay(scene, make_plan());
    INFO(sim::describe(v));
    CHECK(v.validated);
    CHECK(v.final_object_pose.x == Approx(1.0).margin(0.02));
  }
  SECTION("a wall given as a mesh (one convex part) stops the agent like the box wall") {
    Scene scene = make_scene(1.0);
    MeshShape wall;
    wall.file = "wall.stl";
    wall.parts.emplace_back();
    for (const double x : {-0.05, 0.05})
      for (const double y : {-0.3, 0.3})
        for (const double z : {0.0, 0.4}) wall.parts.back().push_back({x, y, z});
    scene.obstacles[0].shape = wall;
    const sim::Verdict v = sim::replay(scene, make_plan(1.0));
    INFO(sim::describe(v));
    CHECK_FALSE(v.validated);
    const sim::Failure* pen = find_failure(v, "penetration");
    REQUIRE(pen != nullptr);
    CHECK(pen->phase == 0);
    // The agent stops at the wall face x = -0.65: its centre at -0.8 (1 mm hull margin).
    CHECK(v.final_agent_position.x() == Approx(-0.8).margin(0.003));
  }
}

TEST_CASE("leaving the scene bounds fails even without walls there", "[sim]") {
  Plan plan;
  // The agent centre may go down to x = -2 + 0.15; this transit goes 5 cm further.
  plan.phases.push_back(transit(0.0, {-1.0, 0.0}, {-1.9, 0.0}, 2.0));
  const sim::Verdict v = sim::replay(make_scene(), plan);
  INFO(sim::describe(v));
  CHECK_FALSE(v.validated);
  CHECK(v.max_bounds_violation_m == Approx(0.05).margin(0.003));
  const sim::Failure* out = find_failure(v, "bounds");
  REQUIRE(out != nullptr);
  CHECK_THAT(out->reason, Catch::Contains("agent centre"));
  CHECK(v.max_penetration_m == 0.0);
}

TEST_CASE("a plan shifted to t = 1e14 s replays in as many steps as the unshifted one", "[sim][limits]") {
  // In double precision 1e14 + 1/240 == 1e14: a loop adding dt to t never advanced.
  const Scene scene = make_scene();
  Plan shifted = make_plan();
  for (auto& ph : shifted.phases)
    for (auto& w : ph.path) w.t += 1e14;
  const sim::Verdict a = sim::replay(scene, make_plan());
  const sim::Verdict b = sim::replay(scene, shifted);
  INFO(sim::describe(b));
  CHECK(b.steps > 0);
  CHECK(std::abs(b.steps - a.steps) <= a.steps / 50);
  CHECK(b.validated == a.validated);
}

TEST_CASE("a plan longer than the replay's limit is refused before stepping", "[sim][limits]") {
  Plan plan = make_plan();
  plan.phases.back().path.push_back(plan.phases.back().path.back());
  plan.phases.back().path.back().t = 1e4;
  REQUIRE_THROWS_WITH(sim::replay(make_scene(), plan),
                      Catch::Contains("plan: phases: the plan lasts") && Catch::Contains("more than the 3600"));
}

namespace {

/// make_scene(0) with a second movable, a box like the object, at `at`.
Scene with_crate(const Vec2& at) {
  Scene s = make_scene();
  MovableObject crate;
  crate.name = "crate";
  crate.shape = BoxShape{{2 * kHalf, 2 * kHalf, 0.1}};
  crate.start = at;
  s.movables.push_back(crate);
  return s;
}

}  // namespace

TEST_CASE("every movable is a dynamic body: pushing one that nobody holds fails", "[sim][movables]") {
  const sim::Verdict v = sim::replay(with_crate({0.6, 0.0}), make_plan());  // on the carried object's way
  CHECK_FALSE(v.validated);
  const sim::Failure* f = find_failure(v, "drift");
  REQUIRE(f);
  CHECK_THAT(f->reason, Catch::Contains("movable 'crate' moved"));
  CHECK(f->phase == 1);
  CHECK(find_failure(v, "penetration") == nullptr);  // it is pushed, not a wall
  CHECK(sim::replay(with_crate({0.6, -1.0}), make_plan()).validated);  // out of the way
}

TEST_CASE("a transfer carries the movable it names", "[sim][movables]") {
  const Scene s = with_crate({0.0, -1.0});
  const Vec2 grasp{-(kHalf + kRadius + kGap), 0.0};
  const Vec2 touch{grasp.x(), -1.0};
  Plan plan;
  plan.phases.push_back(transit(0.0, s.agent_start, touch, 2.5));
  plan.phases.push_back(transfer(2.55, touch, touch + Vec2(1.0, 0.0), 3.0, grasp));
  plan.phases.back().object = "crate";
  plan.phases.push_back(transit(5.6, touch + Vec2(1.0, 0.0), touch + Vec2(0.65, 0.0), 1.5));
  const sim::Verdict v = sim::replay(s, plan);
  REQUIRE(v.failures.size() == 1);  // the crate was carried; only the target is not at the goal
  CHECK(v.failures[0].check == "goal");
  CHECK(v.grasps_touched);
  CHECK(v.max_object_drift_m < 0.005);
  plan.phases[1].object = "nope";
  CHECK_THROWS_WITH(sim::replay(s, plan), Catch::Contains("plan: phases[1].object: the scene has no movable 'nope'"));
}

TEST_CASE("the agent chain of a rai scene comes from the URDF built in memory", "[sim][rai]") {
  const Scene s = load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "tests/data/rai/blocks.g");
  const sim::AgentChain c = sim::read_agent_chain(s.agent);
  CHECK(c.name == "ego");
  CHECK(c.radius == Approx(0.15));
  CHECK(c.length == Approx(0.2));
  CHECK(c.collider_at_zero().z() == Approx(0.1));  // cylinder bottom on the floor
  CHECK(c.links[0].lower == Approx(-1.2));          // the gripper's limits about its joint frame
}

namespace {

/// make_plan() with its transfer squeezed into `seconds`: too fast for the motors below ~1 s.
Plan rushed_plan(double seconds) {
  const Vec2 grasp{-(kHalf + kRadius + kGap), 0.0};
  const Vec2 touch{-(kHalf + kRadius + kGap), 0.0};
  const Vec2 drop = touch + Vec2(1.0, 0.0);
  Plan plan;
  plan.phases.push_back(transit(0.0, {-1.0, 0.0}, touch, 2.5));
  plan.phases.push_back(transfer(2.55, touch, drop, seconds, grasp));
  plan.phases.push_back(transit(2.6 + seconds, drop, drop - Vec2(0.35, 0.0), 1.5));
  return plan;
}

}  // namespace

TEST_CASE("stop_at_first_failure ends the replay with the failing phase, as the full replay names it", "[sim][validate]") {
  const Scene scene = make_scene(1.0);
  const Plan plan = make_plan(1.0);  // crosses the wall in phase 0
  const sim::Verdict full = sim::replay(scene, plan);
  sim::ReplayOptions early;
  early.stop_at_first_failure = true;
  const sim::Verdict v = sim::replay(scene, plan, early);
  INFO(sim::describe(v));
  CHECK_FALSE(v.validated);
  CHECK(v.failure_phase == full.failure_phase);
  CHECK(v.failure_reason == full.failure_reason);
  CHECK(v.steps < full.steps);
  for (const auto& f : v.failures) CHECK(f.phase == 0);
  // A plan that validates replays in full either way, to the same state.
  const sim::Verdict ok = sim::replay(make_scene(), make_plan(), early);
  CHECK(ok.validated);
  CHECK(ok.state_hash == sim::replay(make_scene(), make_plan()).state_hash);
}

TEST_CASE("a transfer too fast for the motors fails on tracking, and slowed down it validates", "[sim][validate]") {
  const Plan fast = rushed_plan(0.25);  // 1 m in 0.25 s: peak 6 m/s, the URDF allows 2 m/s
  const sim::Verdict v = sim::replay(make_scene(), fast);
  INFO(sim::describe(v));
  CHECK_FALSE(v.validated);
  CHECK(v.failure_phase == 1);
  CHECK(v.max_tracking_error_m > 0.02);
  // The validator the planners take says the same, and the slowed plan passes it.
  const PlanValidator check = sim::plan_validator();
  const PlanCheck rejected = check(make_scene(), fast);
  CHECK_FALSE(rejected.accepted);
  CHECK(rejected.phase == 1);
  CHECK(rejected.reason == v.failure_reason);
  const Plan slower = slowed(fast, 1, 8.0);  // 2 s: peak 0.8 m/s
  int seen = 0;  // plan_validator's observer sees the accepted plan only, with the full verdict
  const PlanValidator observed = sim::plan_validator({}, [&](const Plan& p, const sim::Verdict& full) {
    ++seen;
    CHECK(p == slower);
    CHECK(full.validated);
    CHECK(full.state_hash == sim::replay(make_scene(), slower).state_hash);
  });
  CHECK_FALSE(observed(make_scene(), fast).accepted);
  CHECK(observed(make_scene(), slower).accepted);
  CHECK(seen == 1);
  const PlanCheck accepted = check(make_scene(), slower);
  INFO(accepted.reason);
  CHECK(accepted.accepted);
  CHECK(accepted.phase == -1);
  CHECK(sim::replay(make_scene(), slower).validated);
}

TEST_CASE("a replay past its deadline stops with a deadline failure, and the validator says timed out", "[sim][validate]") {
  sim::ReplayOptions late;
  late.deadline = std::chrono::steady_clock::now();  // already past: stops at the first check
  const sim::Verdict v = sim::replay(make_scene(), make_plan(), late);
  CHECK_FALSE(v.validated);
  REQUIRE_FALSE(v.failures.empty());
  CHECK(v.failures.back().check == "deadline");
  const sim::Verdict full = sim::replay(make_scene(), make_plan());
  REQUIRE(full.steps > 512);
  CHECK(v.steps < full.steps);
  const PlanCheck c = sim::plan_validator(late)(make_scene(), make_plan());
  CHECK_FALSE(c.accepted);
  CHECK(c.timed_out);
  CHECK(c.phase == -1);
  // Without a deadline the same plan validates: the check can pass.
  CHECK(full.validated);
  CHECK_FALSE(sim::plan_validator()(make_scene(), make_plan()).timed_out);
}

TEST_CASE("the validator rejects a plan the replay refuses, with the error as its reason", "[sim][validate]") {
  Plan plan = make_plan();
  plan.phases[1].object = "no_such_movable";
  const PlanCheck c = sim::plan_validator()(make_scene(), plan);
  CHECK_FALSE(c.accepted);
  CHECK(c.phase == -1);
  CHECK_THAT(c.reason, Catch::Contains("no movable 'no_such_movable'"));
}

TEST_CASE("strict replay drags the held object on the floor: too heavy for the motors fails tracking", "[sim][strict]") {
  // 40 kg: floor friction 0.5 x 40 kg x 9.81 = 196 N against the motors' 100 N. By default the held
  // object leaves the floor, so the same plan still validates; strictly the agent cannot drag it.
  Scene s = make_scene();
  s.object.mass = 40.0;
  const sim::Verdict loose = sim::replay(s, make_plan());
  INFO(sim::describe(loose));
  CHECK(loose.validated);
  sim::ReplayOptions o;
  o.physics.strict_hold = true;
  const sim::Verdict strict = sim::replay(s, make_plan(), o);
  INFO(sim::describe(strict));
  CHECK_FALSE(strict.validated);
  CHECK(find_failure(strict, "tracking") != nullptr);
  // A light object (the fixture's 0.5 kg: 2.5 N of friction) validates strictly too.
  CHECK(sim::replay(make_scene(), make_plan(), o).validated);
}
