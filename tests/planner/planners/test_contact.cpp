// The contact clearance model on the touching-only pattern of the rai puzzles (issue 29, item 3): a
// 0.400 m agent in 0.400 m one-cell corridors with a regrasp between them
// (scenes/test/contact_corridors.yaml). Under contact the plan is found and the physics replay
// validates it; under the default comfort model the problem is infeasible.
#include <catch2/catch.hpp>

#include "fixture.h"
#include "core/clearance.h"
#include "planners/planner.h"
#include "sim/replay.h"

using namespace regrasp;

namespace {

Scene corridors() { return load_scene(test::scene_path("test/contact_corridors")); }

}  // namespace

TEST_CASE("contact: a 0.40 m agent in 0.40 m corridors is carried through with a regrasp, validated",
          "[planners][clearance][contact]") {
  const test::Fixture f(corridors());
  PlannerOptions options;
  options.validate = sim::plan_validator();
  const PlanResult r = make_planner("rmp+contact", options)->solve(f.problem(), test::budget(60));
  INFO(r.message);
  REQUIRE(r.solved());
  CHECK(r.stats.regrasps >= 1);
  // An independent replay: the plan touches the corridor walls within the replay's tolerance.
  const sim::Verdict v = sim::replay(f.scene, r.plan);
  INFO(v.failure_reason);
  CHECK(v.validated);
  CHECK(v.max_penetration_m <= 0.005);
}

TEST_CASE("contact: the same corridors are infeasible under the comfort model, and said so",
          "[planners][clearance][contact]") {
  const test::Fixture f(corridors());
  const PlanResult r = make_planner("rmp", PlannerOptions{})->solve(f.problem(), test::budget(60));
  INFO(r.message);
  CHECK(r.status == PlanStatus::kInfeasible);
  CHECK(r.plan.phases.empty());
}
