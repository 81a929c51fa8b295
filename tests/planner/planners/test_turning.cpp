// Turning what it carries (issue 30, item 3): the yaw disc turns a 1.0 m bar round the corner of a
// 0.5 m corridor (scenes/test/bar_corner_side.yaml), the plan carries the yaws and the physics replay
// validates it; the 2-DoF disc on the same corridor is infeasible.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "fixture.h"
#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "core/carried_pose.h"
#include "core/scene.h"
#include "nlp/turning.h"
#include "planners/final_turn.h"
#include "planners/planner.h"
#include "sim/replay.h"

using namespace regrasp;

namespace {

Scene test_scene(const std::string& name) { return load_scene(test::scene_path("test/" + name)); }

Scene dev_scene(const std::string& name) { return load_scene(test::scene_path("orientation/dev/" + name)); }

/// `method` on `scene` with the physics replay as its validator, within 40 NLP solves.
PlanResult solve(const Scene& scene, const std::string& method = "rmp") {
  const test::Fixture f(scene);
  PlannerOptions options;
  options.validate = sim::plan_validator();
  return make_planner(method, options)->solve(f.problem(), test::budget(40));
}

/// The object's yaw (relative to its start shape) and centre after the last transfer of `plan`.
Pose2 final_object(const Plan& plan) {
  for (auto it = plan.phases.rbegin(); it != plan.phases.rend(); ++it)
    if (it->kind == PhaseKind::kTransfer) {
      const Waypoint& a = it->path.front();
      const Waypoint& b = it->path.back();
      const double th = b.yaw - a.yaw;  // one pick from the start: the object turned by the agent's turn
      const Vec2 g = *it->grasp;
      const Vec2 c = Vec2(b.x, b.y) - Vec2(std::cos(th) * g.x() - std::sin(th) * g.y(), std::sin(th) * g.x() + std::cos(th) * g.y());
      return {c.x(), c.y(), th};
    }
  return {};
}

}  // namespace

TEST_CASE("turning_use_grasp turns the bar round the corner, and the replay validates it", "[planners][yaw]") {
  const Scene scene = test_scene("bar_corner_side");
  const CollisionWorld world(scene);
  const Esdf esdf(scene, 0.02);
  const Problem problem{&scene, &world, &esdf};
  const Config from{scene.agent_start, scene.object.start};
  const Segment seg = turning_use_grasp(problem, from, std::nullopt, {scene.goal}, NlpOptions{}, test::safety_deadline());
  INFO(seg.failure);
  REQUIRE(seg.success);
  CHECK(seg.nlp_solves <= 4);
  // It turned: the bar ends at least 60 degrees from its start yaw, in the goal.
  CHECK(std::abs(seg.end.theta_O) > M_PI / 3);
  CHECK(scene.goal.contains(seg.end.p_WO));
  Plan plan;
  plan.phases = seg.phases;
  plan.with_yaw = true;
  const Pose2 end = final_object(plan);
  CHECK(end.yaw == Approx(seg.end.theta_O).margin(1e-9));
  CHECK((end.position() - seg.end.p_WO).norm() < 1e-6);
  // Every step keeps the joint's rate limit at the planned times.
  const double rate = NlpOptions{}.yaw_rate_fraction * scene.agent.yaw->max_velocity;
  for (const Phase& ph : plan.phases)
    for (size_t i = 1; i < ph.path.size(); ++i)
      CHECK(std::abs(ph.path[i].yaw - ph.path[i - 1].yaw) <= rate * (ph.path[i].t - ph.path[i - 1].t) + 1e-9);
  const sim::Verdict v = sim::replay(scene, plan);
  INFO(sim::describe(v));
  CHECK(v.validated);
  CHECK(v.max_yaw_tracking_error_rad < 0.05);
  // The replay's bar ends where the plan put it (its yaw: the start yaw 0 plus the turn).
  CHECK(angle_between(v.final_object_pose.yaw, end.yaw) < 0.05);
  CHECK((Vec2(v.final_object_pose.x, v.final_object_pose.y) - end.position()).norm() < 0.02);
}

TEST_CASE("the planners turn the bar with the yaw disc, and the 2-DoF disc reports it infeasible", "[planners][yaw]") {
  {
    // RMP where its unturned search ends; RND and RNDh at every configuration they expand.
    const std::string method = GENERATE(as<std::string>{}, "rmp", "rnd", "rndh");
    INFO(method);
    const Scene scene = test_scene("bar_corner_side");
    const PlanResult r = solve(scene, method);
    INFO(r.message);
    REQUIRE(r.solved());
    CHECK(std::any_of(r.stats.attempts.begin(), r.stats.attempts.end(),
                      [](const RefinementAttempt& a) { return a.call == "turning" && a.cause == FailureCause::kNone; }));
    CHECK(std::abs(final_object(r.plan).yaw) > M_PI / 3);
  }
  {
    const Scene scene = test_scene("bar_corner_side_2dof");
    const PlanResult r = solve(scene);
    CHECK(r.status == PlanStatus::kInfeasible);
    CHECK_FALSE(r.message.empty());
    CHECK(std::none_of(r.stats.attempts.begin(), r.stats.attempts.end(),
                       [](const RefinementAttempt& a) { return a.call == "turning"; }));
  }
}

TEST_CASE("a goal yaw the start misses: every method turns the bar to it with the yaw disc, none with the 2-DoF disc", "[planners][yaw]") {
  const std::string method = GENERATE(as<std::string>{}, "rmp", "rnd", "rndh");
  INFO(method);
  const Scene scene = test_scene("turned_bar_goal_turned_yaw");
  const PlanResult r = solve(scene, method);
  INFO(r.message);
  REQUIRE(r.solved());
  REQUIRE(scene.goal_yaw);
  // The bar starts at 0.6 rad: it ends within the goal's tolerance of 0, turned by the agent.
  const double final_yaw = scene.object.yaw + final_object(r.plan).yaw;
  CHECK(scene.goal_yaw->met_by(final_yaw));
  CHECK(std::abs(final_object(r.plan).yaw) > 0.4);
  Plan plan = r.plan;
  plan.with_yaw = true;
  const sim::Verdict v = sim::replay(scene, plan);
  INFO(sim::describe(v));
  CHECK(v.validated);
  REQUIRE(v.final_yaw_error_rad);
  CHECK(*v.final_yaw_error_rad <= scene.goal_yaw->tolerance);
  // The 2-DoF disc: infeasible before any map or NLP (goal_yaw_unreachable).
  const Scene flat = test_scene("turned_bar_goal_turned");
  const PlanResult f = solve(flat, method);
  CHECK(f.status == PlanStatus::kInfeasible);
  CHECK(f.stats.nlp_solves == 0);
}

TEST_CASE("a box turned through a doorway is carried from an end: every free grasp is tried", "[planners][yaw]") {
  // sofa_dev_002 (orientation dev set): the box's long side lies across a doorway narrower than the box;
  // only a grasp at one of its ends carries it through turned. With the 4 freest grasps (all on its long
  // sides) RMP reported it infeasible before any NLP.
  const Scene scene = dev_scene("sofa_dev_002");
  const PlanResult r = solve(scene);
  INFO(r.message);
  REQUIRE(r.solved());
  CHECK(std::any_of(r.stats.attempts.begin(), r.stats.attempts.end(),
                    [](const RefinementAttempt& a) { return a.call == "turning" && a.cause == FailureCause::kNone; }));
  CHECK(scene.goal.contains(final_object(r.plan).position()));
}

TEST_CASE("a doorway 2 cm wider than the agent between two rows of the seed grid: the shifted grids find it",
          "[planners][yaw]") {
  // sofa_dev_003 (orientation dev set): the box passes the 0.44 m doorway only turned and carried from an
  // end, the 0.40 m agent behind it, so the agent's centre must keep within 1.6 cm of the doorway's centre
  // line (2 cm slack less the seed clearance); the unshifted 5 cm grid's nearest row is 1.9 cm away, and
  // RMP reported "infeasible" before the shifted grids.
  const Scene scene = dev_scene("sofa_dev_003");
  const PlanResult r = solve(scene);
  INFO(r.message);
  REQUIRE(r.solved());
  CHECK(scene.goal.contains(final_object(r.plan).position()));
}

TEST_CASE("an agent that turns: no map path is no proof, so an unsolved search ends exhausted, not infeasible",
          "[planners][yaw]") {
  // bar_corner_side with its goal walled in: neither the map (the bar at its start yaw) nor the turning
  // search finds a way, which proves nothing for an agent that turns.
  Scene scene = test_scene("bar_corner_side");
  scene.obstacles.emplace_back(BoxShape{{0.5, 0.6, 0.3}}, Pose2{-0.05, 1.5, 0.0});
  const PlanResult r = solve(scene);
  INFO(r.message);
  CHECK_FALSE(r.solved());
  CHECK(r.status == PlanStatus::kExhausted);
  CHECK(r.message.find("no proof") != std::string::npos);
}

TEST_CASE("a goal yaw out of one turn's reach: RMP plans to the goal's position, then turns into its yaw",
          "[planners][yaw]") {
  // staircase_goal_yaw: 12 corners, 9 x 8 m; the one turning pick/place from the start finds no seed within
  // its A* budget, so RMP reported it infeasible before planners/final_turn.h.
  const Scene scene = test_scene("staircase_goal_yaw");
  REQUIRE(scene.goal_yaw);
  const PlanResult r = solve(scene);
  INFO(r.message);
  REQUIRE(r.solved());
  const auto turning = std::count_if(r.stats.attempts.begin(), r.stats.attempts.end(),
                                     [](const RefinementAttempt& a) { return a.call == "turning"; });
  CHECK(turning >= 2);  // the one from the start failed, the last one turned into the goal's yaw
  CHECK(r.stats.attempts.front().call == "turning");
  CHECK(r.stats.attempts.front().cause != FailureCause::kNone);
  // Where the plan leaves the stick (config_after) is where the replay leaves it, at the goal's yaw.
  Plan plan = r.plan;
  plan.with_yaw = true;
  const Config end = detail::config_after(scene, plan, plan.phases.size(), {scene.agent_start, scene.object.start});
  CHECK(scene.goal.contains(end.p_WO));
  CHECK(scene.goal_yaw->met_by(scene.object.yaw + end.theta_O));
  const sim::Verdict v = sim::replay(scene, plan);
  INFO(sim::describe(v));
  CHECK(v.validated);
  CHECK((Vec2(v.final_object_pose.x, v.final_object_pose.y) - end.p_WO).norm() < 0.02);
  CHECK(angle_between(v.final_object_pose.yaw, scene.object.yaw + end.theta_O) < 0.05);
}

TEST_CASE("turn and turn back: a goal at the start yaw behind a corridor only a turned box passes", "[planners][yaw]") {
  // turn_and_back (the pattern of 23-lgp-benchmarks' sofa.g): the turning seed tried only goal turns of
  // at least one bin, so a net turn of zero found no seed and RMP ended exhausted.
  const Scene scene = test_scene("turn_and_back");
  REQUIRE(scene.goal_yaw);
  const PlanResult r = solve(scene);
  INFO(r.message);
  REQUIRE(r.solved());
  // It turned by more than 60 degrees on the way and ends at the start yaw within the goal's tolerance.
  double most = 0.0;
  for (const Phase& ph : r.plan.phases)
    for (const Waypoint& w : ph.path) most = std::max(most, std::abs(w.yaw));
  CHECK(most > M_PI / 3);
  const Pose2 end = final_object(r.plan);
  CHECK(scene.goal_yaw->met_by(scene.object.yaw + end.yaw));
  CHECK(scene.goal.contains(end.position()));
}

TEST_CASE("a goal yaw no turn can meet: exhausted with an empty plan, never the unturned plan's success",
          "[planners][yaw]") {
  // corridor_goal_yaw: the bar reaches the goal unturned, and no turn fits in the 0.4 m corridor.
  // solve_then_turn returned the unturned search's "solved" with no phases before.
  const Scene scene = test_scene("corridor_goal_yaw");
  for (const std::string method : {"rmp", "rnd"}) {
    INFO(method);
    const PlanResult r = solve(scene, method);
    INFO(r.message);
    CHECK_FALSE(r.solved());
    CHECK(r.status != PlanStatus::kInfeasible);
    CHECK(r.plan.phases.empty());
  }
}

TEST_CASE("a pick of an object resting turned: the first transfer's grasp is in the object's frame", "[planners][yaw]") {
  // The bar rests turned by 0.4 rad from its start shape (where a relaxed plan that turned it ended, as
  // solve_then_turn starts from). Before the fix to_phases wrote the first transfer's grasp in world axes,
  // which carried_pose and the densified check read in the object's frame: every pick failed ("the pick
  // does not touch the resting object") until the NLP budget ran out.
  const Scene scene = test_scene("turned_rest_room");
  const test::Fixture f(scene);
  Config from{scene.agent_start, scene.object.start};
  from.theta_O = 0.4;
  const Segment seg = turning_use_grasp(f.problem(), from, std::nullopt, {scene.goal}, NlpOptions{},
                                        test::safety_deadline(), 4);
  INFO(seg.failure);
  REQUIRE(seg.success);
  CHECK(seg.nlp_solves <= 4);
  const auto transfer = std::find_if(seg.phases.begin(), seg.phases.end(),
                                     [](const Phase& ph) { return ph.kind == PhaseKind::kTransfer; });
  REQUIRE(transfer != seg.phases.end());
  // At the pick the grasp puts the object where it rests, at its resting yaw.
  const Pose2 at_pick = carried_pose(*transfer, from.theta_O, transfer->path.front());
  CHECK((at_pick.position() - from.p_WO).norm() < 1e-3);
  CHECK(at_pick.yaw == Approx(from.theta_O));
  // At the place: where the segment says the object ends, inside the goal's yaw.
  const Pose2 at_place = carried_pose(*transfer, from.theta_O, transfer->path.back());
  CHECK((at_place.position() - seg.end.p_WO).norm() < 1e-3);
  CHECK(at_place.yaw == Approx(seg.end.theta_O).margin(1e-9));
  CHECK(scene.goal_yaw->met_by(scene.object.yaw + seg.end.theta_O));
}

TEST_CASE("two detour gaps off each other's seed grid: the snapped seed grid carries the turned stick through both",
          "[planners][yaw]") {
  // Gap A lies on the columns of the grid shifted by half a cell, gap B on the unshifted ones, each with
  // 1.6 cm of play either side of its centre line after the seed clearance: before the snapped grid no
  // grid of cell centres held a way through both and turning_use_grasp found no seed.
  const Scene scene = test_scene("stick_two_gaps");
  const test::Fixture f(scene);
  const Config from{scene.agent_start, scene.object.start};
  const Segment seg = turning_use_grasp(f.problem(), from, std::nullopt, {scene.goal}, NlpOptions{},
                                        test::safety_deadline(), 4);
  INFO(seg.failure);
  REQUIRE(seg.success);
  CHECK(scene.goal_yaw->met_by(scene.object.yaw + seg.end.theta_O));
  // The whole planner: solved and validated by the physics replay.
  const PlanResult r = solve(scene);
  INFO(r.message);
  REQUIRE(r.solved());
  Plan plan = r.plan;
  plan.with_yaw = true;
  const sim::Verdict v = sim::replay(scene, plan);
  INFO(sim::describe(v));
  CHECK(v.validated);
}
