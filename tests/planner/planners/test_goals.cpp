// Several targets (planners/goals.h): each planned among the others, a shared goal filled from its
// far end, the combined plan validated in the physics replay, which checks every goal.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "core/scene.h"
#include "planners/blockers.h"
#include "planners/goals.h"
#include "sim/replay.h"

using namespace regrasp;
using Catch::Matchers::Contains;

namespace {

std::filesystem::path source(const std::string& rel) { return std::filesystem::path(REGRASP_SOURCE_DIR) / rel; }

/// A budget of NLP solves decides (the deadline only guards against a hang).
Termination budget() {
  Termination t = Termination::after(300.0);
  t.max_nlp_solves = 3000;
  return t;
}

/// Where `object` ends in `plan` (its start if never carried).
Vec2 final_place(const Scene& scene, const Plan& plan, const std::string& object) {
  for (auto it = plan.phases.rbegin(); it != plan.phases.rend(); ++it)
    if (it->kind == PhaseKind::kTransfer && it->object == object)
      return Vec2(it->path.back().x, it->path.back().y) - *it->grasp;
  return scene.find_movable(object)->start;
}

}  // namespace

TEST_CASE("two goals in one pocket: the first fills its far end, both validated", "[goals]") {
  for (const char* file : {"scenes/test/two_goals.yaml", "tests/data/rai/pocket.g"}) {
    INFO(file);
    const Scene scene = load_scene(source(file));
    REQUIRE(scene.targets().size() == 2);
    PlannerOptions options;
    const GoalsPlanResult r = plan_goals(scene, "rmp", options, budget());
    INFO(r.result.message);
    REQUIRE(r.result.solved());
    REQUIRE(r.order.size() >= 2);
    CHECK(unmet_goals(scene, r.final_arrangement).empty());
    // The pocket opens to the east: the first target planned ends west of the second.
    CHECK(final_place(scene, r.result.plan, r.order[0]).x() < final_place(scene, r.result.plan, r.order[1]).x() - 0.2);
    const sim::Verdict v = sim::replay(scene, r.result.plan);
    INFO(v.failure_reason);
    CHECK(v.validated);
    CHECK(v.goal_reached);
  }
}

TEST_CASE("the replay checks every goal", "[goals][replay]") {
  const Scene scene = load_scene(source("scenes/test/two_goals.yaml"));
  // A plan for the first target alone (the second stays where it starts).
  Scene first = scene;
  first.goals.clear();
  PlannerOptions options;
  const BlockerPlanResult one = plan_with_blockers(first, "rmp", options, budget());
  REQUIRE(one.result.solved());
  CHECK(sim::replay(first, one.result.plan).validated);
  CHECK(unmet_goals(scene, one.final_arrangement) == std::vector<std::string>{"b"});
  const sim::Verdict v = sim::replay(scene, one.result.plan);
  CHECK_FALSE(v.goal_reached);
  CHECK_FALSE(v.validated);
  CHECK_THAT(v.failure_reason, Contains("'b'"));
}

TEST_CASE("one goal: plan_goals is plan_with_blockers", "[goals]") {
  const Scene scene = load_scene(source("scenes/test/blocked_corridor.yaml"));
  PlannerOptions options;
  const GoalsPlanResult g = plan_goals(scene, "rmp", options, budget());
  const BlockerPlanResult b = plan_with_blockers(scene, "rmp", options, budget());
  REQUIRE(g.result.solved());
  CHECK(g.result.plan == b.result.plan);
  CHECK(g.moved == b.moved);
}
