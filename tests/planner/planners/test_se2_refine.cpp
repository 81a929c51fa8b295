// The SE(2) map drives RMP's refinement (planners/se2_refine.h): on scenes/test/bar_corner.yaml (a
// 1.0 m bar held at its end round the corner of a 0.5 m L corridor) neither the unturned search nor
// the one-grasp turn finds a plan; Algorithm 3 over the SE(2) map does, with a regrasp, and the
// physics replay validates it. The 2-DoF disc never runs it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "fixture.h"
#include "core/scene.h"
#include "planners/planner.h"
#include "sim/replay.h"

using namespace regrasp;

namespace {

Scene test_scene(const std::string& name) { return load_scene(test::scene_path("test/" + name)); }

int count(const PlanResult& r, const std::string& call, bool solved) {
  return static_cast<int>(std::count_if(r.stats.attempts.begin(), r.stats.attempts.end(), [&](const RefinementAttempt& a) {
    return a.call == call && (a.cause == FailureCause::kNone) == solved;
  }));
}

}  // namespace

TEST_CASE("RMP follows the SE(2) map round the corner where the one-grasp turn fails and the replay validates it",
          "[planners][yaw][se2]") {
  const Scene scene = test_scene("bar_corner");
  REQUIRE(scene.agent.yaw);
  const test::Fixture f(scene);
  PlannerOptions options;
  options.validate = sim::plan_validator();
  const PlanResult r = make_planner("rmp", options)->solve(f.problem(), test::budget(40));
  INFO(r.message);
  REQUIRE(r.solved());
  // Today's path came first and failed: the turn from the start found no plan.
  CHECK(count(r, "turning", false) == 1);
  CHECK(count(r, "turning", true) == 0);
  // The SE(2) map's pick/places made the plan: at least one regrasp (the bar is re-gripped at its
  // side to turn it), every one of them counted.
  CHECK(count(r, "se2_pair", true) >= 2);
  CHECK(r.plan.regrasps() >= 1);
  CHECK(r.stats.nlp_solves <= 40);
  // The replay, run again here: validated, the bar ends in the goal turned by about 90 degrees.
  const sim::Verdict v = sim::replay(scene, r.plan);
  INFO(sim::describe(v));
  REQUIRE(v.validated);
  CHECK(scene.goal.contains(Vec2(v.final_object_pose.x, v.final_object_pose.y)));
  CHECK(std::abs(std::abs(angle_between(v.final_object_pose.yaw, scene.object.yaw)) - M_PI / 2) < 0.35);
}

TEST_CASE("the 2-DoF disc never runs the SE(2) refinement", "[planners][se2]") {
  const Scene scene = test_scene("bar_corner_2dof");
  REQUIRE_FALSE(scene.agent.yaw);
  const test::Fixture f(scene);
  const PlanResult r = make_planner("rmp", PlannerOptions{})->solve(f.problem(), test::budget(40));
  CHECK(r.status == PlanStatus::kInfeasible);
  CHECK(std::none_of(r.stats.attempts.begin(), r.stats.attempts.end(),
                     [](const RefinementAttempt& a) { return a.call == "se2_pair"; }));
}
