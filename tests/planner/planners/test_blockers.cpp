// Planning with blockers (issue 15 item 3): movables in the target's way are parked by the same
// single-object planner, the combined plan validates in the physics replay with every movable a body.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>

#include "blocker_checks.h"
#include "fixture.h"
#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "core/error.h"
#include "core/scene.h"
#include "planners/blockers.h"
#include "planners/planner.h"
#include "sim/replay.h"

using namespace regrasp;

namespace {

Scene test_scene(const std::string& name) {
  return load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes" / "test" / (name + ".yaml"));
}

BlockerPlanResult with_blockers(const Scene& scene, std::uint64_t seed = 1, bool premap = true) {
  PlannerOptions options;
  options.seed = seed;
  if (!premap) options.root_lgp_nlp_solves = 0;  // the map first
  // No wall budget decides: each single-object solve ends by its own search (its 20 s default budget
  // cut a parking solve short at load 15 on 2 cores, and two runs of one seed then differed).
  BlockerOptions blockers;
  blockers.subproblem_budget_s = test::kSafetyNetS;
  return plan_with_blockers(scene, "rmp", options, test::budget(), blockers);
}

/// The blocker planner (rmp, seed 1) stopped by an NLP-solve budget, not by the clock (600 s).
BlockerPlanResult within_nlp_budget(const Scene& scene, int nlp_solves) {
  Termination t = Termination::after(600.0);
  t.max_nlp_solves = nlp_solves;
  return plan_with_blockers(scene, "rmp", PlannerOptions{}, t);
}

/// The transfers' objects in plan order, repeats of consecutive transfers of one object merged.
std::vector<std::string> carried(const Plan& plan) {
  std::vector<std::string> out;
  for (const auto& ph : plan.phases)
    if (ph.kind == PhaseKind::kTransfer && (out.empty() || out.back() != ph.object)) out.push_back(ph.object);
  return out;
}

Vec2 final_target(const Scene& scene, const Plan& plan) {
  for (auto it = plan.phases.rbegin(); it != plan.phases.rend(); ++it)
    if (it->kind == PhaseKind::kTransfer && it->object == scene.object.name)
      return Vec2(it->path.back().x, it->path.back().y) - *it->grasp;
  return scene.object.start;
}

}  // namespace

TEST_CASE("one blocker in a corridor: fixed it blocks, the blocker planner parks it first", "[blockers]") {
  const Scene scene = test_scene("blocked_corridor");
  {  // the movable fixed where it starts: no way through
    const Scene fixed = movables_as_obstacles(scene);
    const CollisionWorld world(fixed);
    const Esdf esdf(fixed, 0.02);
    PlannerOptions options;
    const PlanResult r = make_planner("rmp", options)->solve({&fixed, &world, &esdf}, test::budget());
    CHECK_FALSE(r.solved());
  }
  const BlockerPlanResult b = with_blockers(scene);
  INFO(b.result.message);
  REQUIRE(b.result.solved());
  CHECK(b.moved == std::vector<std::string>{"block"});
  const std::vector<std::string> order = carried(b.result.plan);
  REQUIRE(order.size() >= 2);
  CHECK(order.front() == "block");
  CHECK(order.back() == "target");
  CHECK(scene.goal.contains(final_target(scene, b.result.plan)));
  CHECK(scene.goal.contains(b.final_arrangement.p_WO));
  // The parked blocker is off the corridor (|x| <= 0.5 m, |y| <= 0.3 m).
  const Vec2 parked = b.final_arrangement.p_WM.at(0);
  CHECK((std::abs(parked.x()) > 0.55 || std::abs(parked.y()) > 0.35));
  CHECK(b.result.plan.phases.front().path.front().x == Approx(scene.agent_start.x()));
  const sim::Verdict v = sim::replay(scene, b.result.plan);
  INFO(sim::describe(v));
  CHECK(v.validated);
}

TEST_CASE("two blockers in a corridor are both parked and the plan validates", "[blockers]") {
  const Scene scene = test_scene("blocked_corridor_two");
  const BlockerPlanResult b = with_blockers(scene);
  INFO(b.result.message);
  REQUIRE(b.result.solved());
  CHECK(std::count(b.moved.begin(), b.moved.end(), "block") >= 1);
  CHECK(std::count(b.moved.begin(), b.moved.end(), "block2") >= 1);
  CHECK(carried(b.result.plan).back() == "target");
  CHECK(scene.goal.contains(final_target(scene, b.result.plan)));
  const sim::Verdict v = sim::replay(scene, b.result.plan);
  INFO(sim::describe(v));
  CHECK(v.validated);
}

TEST_CASE("a blocker is parked where it can go, not behind the target in a pocket", "[blockers]") {
  // The straight-line nearest free places lie in the pocket past the target, which the blocker
  // cannot pass; ranked by straight-line distance all three candidates were there (exhausted).
  const Scene scene = test_scene("blocked_pocket");
  const BlockerPlanResult b = with_blockers(scene);
  INFO(b.result.message);
  REQUIRE(b.result.solved());
  CHECK(b.moved == std::vector<std::string>{"block"});
  const Vec2 parked = b.final_arrangement.p_WM.at(0);
  CHECK_FALSE((parked.x() > 0.0 && parked.x() < 0.4 && parked.y() < -0.1));  // not in the pocket
  test::check_at_goal_and_validated(scene, b);
}

TEST_CASE("the blocker planner is deterministic for a seed", "[blockers][determinism]") {
  const Scene scene = test_scene("blocked_corridor_two");
  // Without premap's 0.5 s solve_lgp from the start: under ASan at load 10 that wall budget ended two
  // runs of one seed at different Ipopt iterates (waypoints 1e-6 apart).
  const BlockerPlanResult a = with_blockers(scene, 3, false), b = with_blockers(scene, 3, false);
  REQUIRE(a.result.solved());
  REQUIRE(b.result.solved());
  CHECK(a.moved == b.moved);
  REQUIRE(a.result.plan.phases.size() == b.result.plan.phases.size());
  for (size_t i = 0; i < a.result.plan.phases.size(); ++i) {
    const auto &p = a.result.plan.phases[i].path, &q = b.result.plan.phases[i].path;
    REQUIRE(p.size() == q.size());
    for (size_t k = 0; k < p.size(); ++k) {
      CHECK(p[k].t == q[k].t);
      CHECK(p[k].x == q[k].x);
      CHECK(p[k].y == q[k].y);
    }
  }
}

TEST_CASE("blockers_of lists the movables a route touches, in order of first contact", "[blockers]") {
  const Scene scene = test_scene("blocked_corridor_two");
  // Carry the target with the agent on its left straight through the corridor along y = 0.
  const Vec2 grasp(-0.2, 0.0);
  Plan plan;
  plan.phases.emplace_back(PhaseKind::kTransit, std::nullopt,
                           std::vector<Waypoint>{{0.0, -1.6, 0.0}, {1.0, -1.4, 0.0}});
  plan.phases.emplace_back(PhaseKind::kTransfer, grasp, std::vector<Waypoint>{{1.1, -1.4, 0.0}, {3.0, 1.2, 0.0}},
                           "target");
  CHECK(blockers_of(scene, "target", scene.start_arrangement(), plan, 0.02, 0.02) == std::vector<int>{0, 1});
  // Backwards: block2 first.
  Plan back;
  back.phases.emplace_back(PhaseKind::kTransit, std::nullopt, std::vector<Waypoint>{{0.0, 1.2, 0.0}, {1.0, -1.4, 0.0}});
  CHECK(blockers_of(scene, "target", scene.start_arrangement(), back, 0.02, 0.02) == std::vector<int>{1, 0});
  // A route that stays left of the corridor touches nothing.
  Plan left;
  left.phases.emplace_back(PhaseKind::kTransit, std::nullopt, std::vector<Waypoint>{{0.0, -1.6, 0.0}, {1.0, -1.6, 0.6}});
  CHECK(blockers_of(scene, "target", scene.start_arrangement(), left, 0.02, 0.02).empty());
}

TEST_CASE("the blocker planner refuses an unknown method and plans a scene without movables", "[blockers]") {
  const Scene scene = test_scene("blocked_corridor");
  CHECK_THROWS_AS(plan_with_blockers(scene, "nope", PlannerOptions{}, test::budget()), InputError);
  Scene plain = scene;
  plain.movables.clear();
  const BlockerPlanResult b = with_blockers(plain);
  REQUIRE(b.result.solved());
  CHECK(b.moved.empty());
  CHECK(b.solves == 1);
}

TEST_CASE("boxes in a row come out nearest first, each once, within an NLP budget", "[blockers][grid]") {
  // Issue 29: the corridor with boxes one behind the other. Without the grid reasoning the parking
  // subproblems of the far boxes fail one after the other (60 s timeout on this scene, seeds 1-2).
  const Scene scene = test_scene("boxes_in_row");
  const BlockerPlanResult b = within_nlp_budget(scene, 300);
  INFO(b.result.message);
  REQUIRE(b.result.solved());
  CHECK(b.moved == std::vector<std::string>{"box1", "box2", "box3"});
  test::check_at_goal_and_validated(scene, b);
}

TEST_CASE("six boxes in a corridor: each parked once, on the side cleared first", "[blockers][grid]") {
  // Issue 29, dev set corridor_dev_002 (the project's own generated scene): the far boxes' parking
  // places by walls-only distance lay behind the boxes still in the row, so box3 (parked before) was
  // moved again and the search timed out at 60 s. Now the places box4-box6 reach among the resting
  // movables come first.
  const Scene scene = load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes" / "movables" / "dev" /
                                 "corridor_dev_002.yaml");
  const BlockerPlanResult b = within_nlp_budget(scene, 200);
  INFO(b.result.message);
  REQUIRE(b.result.solved());
  CHECK(b.moved == std::vector<std::string>{"box1", "box2", "box3", "box4", "box5", "box6"});
  test::check_at_goal_and_validated(scene, b);
}

TEST_CASE("a plug trapped in its doorway: no plan, a reason", "[blockers][grid]") {
  const Scene scene = test_scene("trapped_plug");
  const BlockerPlanResult b = within_nlp_budget(scene, 150);
  INFO(b.result.message);
  CHECK_FALSE(b.result.solved());
  CHECK(b.result.plan.phases.empty());
  CHECK_FALSE(b.result.message.empty());
}

TEST_CASE("blockers_of skips the movable the agent starts touching and walks away from", "[blockers][grid]") {
  // A route that starts with the agent touching box1 (as after putting it down) and walks off: with
  // skip_start_touch box1 is not a blocker; the same route ending against box1 again lists it.
  const Scene scene = test_scene("boxes_in_row");
  const Arrangement at = scene.start_arrangement();
  const double x0 = -0.55 - 0.17 - 0.15 - 0.005;  // agent touching box1's left face
  Phase away(PhaseKind::kTransit, std::nullopt, {{0.0, x0, 0.0}, {1.0, -1.5, 0.0}});
  Plan leave;
  leave.phases = {away};
  CHECK(blockers_of(scene, "target", at, leave, 0.02, 0.02) == std::vector<int>{0});
  CHECK(blockers_of(scene, "target", at, leave, 0.02, 0.02, true).empty());
  Phase back = away;
  back.path = {{0.0, x0, 0.0}, {1.0, -1.5, 0.0}, {2.0, x0, 0.0}};
  Plan returns;
  returns.phases = {back};
  CHECK(blockers_of(scene, "target", at, returns, 0.02, 0.02, true) == std::vector<int>{0});
}
