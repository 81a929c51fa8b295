// The NAMO search on the grid abstraction of a scene (planners/namo/grid_model.h), and wired into the
// blocker search (BlockerOptions::namo): orders and places without any NLP solve, then refined.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "blocker_checks.h"
#include "fixture.h"
#include "core/scene.h"
#include "planners/blockers.h"
#include "planners/namo/grid_model.h"
#include "planners/namo/namo_search.h"
#include "sim/replay.h"

using namespace regrasp;

namespace {

Scene test_scene(const std::string& name) {
  return load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes" / "test" / (name + ".yaml"));
}

/// boxes_in_row's target carried straight through the corridor (agent on its left, 0.25 m off), then
/// up into the goal: the route the relaxed solve finds, by hand.
Plan corridor_route() {
  const Vec2 g(-0.26, 0.0);
  std::vector<Waypoint> walk{{0.0, -1.9, -1.0}, {1.0, -2.16, 0.8}};
  std::vector<Waypoint> carry{{1.0, -2.16, 0.8}, {2.0, -2.16, 0.0}, {5.0, 1.44, 0.0}, {6.0, 1.44, 0.5}};
  Plan p;
  p.phases.emplace_back(PhaseKind::kTransit, std::nullopt, walk);
  p.phases.emplace_back(PhaseKind::kTransfer, g, carry, "target");
  return p;
}

namo::SearchOptions budget(int expansions) {
  namo::SearchOptions o;
  o.max_expansions = expansions;
  o.max_generations = expansions;
  return o;
}

}  // namespace

TEST_CASE("grid model: boxes in a row are cleared nearest first, each once", "[namo][grid]") {
  const Scene scene = test_scene("boxes_in_row");
  const Arrangement at = scene.start_arrangement();
  namo::GridModel model(scene, at, corridor_route(), {}, namo::GridModelOptions{});
  const namo::State start = namo::GridModel::state_of(at, scene.agent_start);
  const namo::Facts f = model.facts(start);
  CHECK(f.blocking == std::vector<int>{0, 1, 2});
  CHECK(f.movers == std::vector<int>{0});  // box2 and box3 stand behind box1
  CHECK(f.target_reached);
  const namo::Skeleton sk = namo::search(model, start, budget(200));
  INFO(sk.why << " after " << sk.expansions << " states");
  REQUIRE(sk.found);
  REQUIRE(sk.moves.size() == 3);
  for (int k = 0; k < 3; ++k) CHECK(sk.moves[static_cast<size_t>(k)].movable == k);
  for (const namo::Move& m : sk.moves) {
    CHECK(scene.movable_center_bounds(scene.movables[static_cast<size_t>(m.movable)]).contains(m.to));
    CHECK(std::abs(m.to.y()) > 0.3);  // off the corridor's line, beside a mouth
  }
}

TEST_CASE("grid model: an avoided place is not offered again", "[namo][grid]") {
  const Scene scene = test_scene("boxes_in_row");
  const Arrangement at = scene.start_arrangement();
  namo::GridModel model(scene, at, corridor_route(), {}, namo::GridModelOptions{});
  const namo::State start = namo::GridModel::state_of(at, scene.agent_start);
  (void)model.facts(start);
  const std::vector<namo::Move> first = model.moves(start, 0);
  REQUIRE(first.size() >= 2);
  for (size_t k = 1; k < first.size(); ++k) CHECK(first[k - 1].cost_m <= first[k].cost_m);
  model.avoid(0, first.front().to);
  const std::vector<namo::Move> again = model.moves(start, 0);
  REQUIRE_FALSE(again.empty());
  for (const namo::Move& m : again) CHECK((m.to - first.front().to).norm() >= 0.15);
}

TEST_CASE("grid model: a plug with no place to go has no skeleton", "[namo][grid]") {
  const Scene scene = test_scene("trapped_plug");
  const Arrangement at = scene.start_arrangement();
  // The route straight from the target to the goal centre, as the relaxed solve would take it.
  const Vec2 g(-(scene.agent.radius + 0.15), 0.0);
  const Vec2 a0 = scene.object.start + g, a1 = scene.goal.center() + g;
  Plan route;
  route.phases.emplace_back(PhaseKind::kTransfer, g,
                            std::vector<Waypoint>{{0.0, a0.x(), a0.y()}, {1.0, a0.x(), a1.y()}, {6.0, a1.x(), a1.y()}},
                            "target");
  namo::GridModel model(scene, at, route, {}, namo::GridModelOptions{});
  const namo::Skeleton sk = namo::search(model, namo::GridModel::state_of(at, scene.agent_start), budget(200));
  CHECK_FALSE(sk.found);
}

namespace {

Scene dev_scene(const std::string& name) {
  return load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes" / "movables" / "dev" / (name + ".yaml"));
}

/// The blocker planner (rmp, seed 1) with or without the NAMO search, stopped by an NLP-solve budget.
BlockerPlanResult plan_within(const Scene& scene, int nlp_solves, bool namo) {
  Termination t = test::budget(nlp_solves);
  BlockerOptions b;
  b.namo = namo;
  b.subproblem_budget_s = test::kSafetyNetS;  // no wall budget decides
  return plan_with_blockers(scene, "rmp", PlannerOptions{}, t, b);
}

}  // namespace

TEST_CASE("NAMO skeleton: four boxes in a corridor each moved once (the rule stack moves box1 twice)",
          "[namo][blockers]") {
  // corridor_dev_006 (the project's generated dev set): the rule stack parks box1, finds box2's way
  // out blocked by where it put it and moves box1 again (46 NLP solves); the skeleton clears the
  // boxes nearest first, each once, in 29.
  const Scene scene = dev_scene("corridor_dev_006");
  const BlockerPlanResult b = plan_within(scene, 200, true);
  INFO(b.result.message);
  REQUIRE(b.result.solved());
  CHECK(b.moved == std::vector<std::string>{"box1", "box2", "box3", "box4"});
  CHECK(b.rule_fallbacks == 0);
  CHECK(b.skeletons >= 1);
  test::check_at_goal_and_validated(scene, b);
}

TEST_CASE("NAMO skeleton: six plugged doorways within 44 NLP solves (the rule stack needs 50)", "[namo][blockers]") {
  const Scene scene = dev_scene("doorways_dev_010");
  const BlockerPlanResult with = plan_within(scene, 44, true);
  INFO(with.result.message);
  REQUIRE(with.result.solved());
  CHECK(with.moved.size() == 6);
  CHECK(with.rule_fallbacks == 0);
  const sim::Verdict v = sim::replay(scene, with.result.plan);
  INFO(sim::describe(v));
  CHECK(v.validated);
  // The rule stack alone needs more (50 here: 62 with its 20 s subproblem budget).
  CHECK_FALSE(plan_within(scene, 44, false).result.solved());
}
