// Plan shortening after the search (planners/shortcut.h): the steps of a plan, and shorten() on a
// scene whose first map level regrasps where one grasp carries the object on.
#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>

#include "fixture.h"
#include "planners/shortcut.h"
#include "sim/replay.h"

using namespace regrasp;
using regrasp::detail::plan_steps;
using regrasp::detail::PlanStep;
using regrasp::detail::shortcuts_from;
using regrasp::test::Fixture;
using regrasp::test::budget;

namespace {

Phase phase(PhaseKind kind, std::optional<Vec2> grasp, std::vector<Waypoint> path) {
  return Phase(kind, grasp, std::move(path));
}

Fixture serpentine() {
  // serpentine_coarse: 28 regrasps at the map's 0.05 m level (the L-shaped object's turns in its
  // 0.28 m corridor are missed), 1 at 0.025 m.
  return Fixture(load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes/test/serpentine_coarse.yaml"));
}

PlanResult solve(const Fixture& f, const std::string& method, PlanValidator validate) {
  PlannerOptions o;
  o.seed = 1;
  o.validate = std::move(validate);
  return make_planner(method, o)->solve(f.problem(), budget());
}

}  // namespace

TEST_CASE("plan_steps: each transfer with the transits before it, times from 0", "[planners][shortcut]") {
  Plan plan;
  plan.phases = {phase(PhaseKind::kTransit, std::nullopt, {{1.0, 0.0, 0.0}, {2.0, 1.0, 0.0}}),
                 phase(PhaseKind::kTransfer, Vec2(0.1, 0.0), {{2.0, 1.0, 0.0}, {3.0, 2.0, 0.0}}),
                 phase(PhaseKind::kTransit, std::nullopt, {{3.05, 2.0, 0.0}, {4.0, 2.0, 1.0}}),
                 phase(PhaseKind::kTransfer, Vec2(0.0, 0.1), {{4.0, 2.0, 1.0}, {5.0, 2.0, 2.0}}),
                 phase(PhaseKind::kTransit, std::nullopt, {{5.0, 2.0, 2.0}, {6.0, 3.0, 2.0}})};
  const auto steps = plan_steps(plan);
  REQUIRE(steps.size() == 2);
  CHECK(steps[0].phases.size() == 2);
  CHECK(steps[1].phases.size() == 3);  // the trailing transit joins the last step
  CHECK(steps[0].grasp == Vec2(0.1, 0.0));
  CHECK(steps[0].end.p_WA == Vec2(2.0, 0.0));
  CHECK(steps[0].end.p_WO.isApprox(Vec2(1.9, 0.0)));
  CHECK(steps[1].end.p_WO.isApprox(Vec2(2.0, 1.9)));  // where the object rests, not the agent
  CHECK(steps[1].end.p_WA == Vec2(3.0, 2.0));
  CHECK(steps[0].phases.front().path.front().t == 0.0);
  CHECK(steps[1].phases.front().path.front().t == 0.0);
  CHECK(steps[1].phases.back().path.back().t == Approx(2.95));
  CHECK(plan_steps(Plan{{plan.phases[0]}}).empty());
}

TEST_CASE("shortcuts_from: every later step end the grasp carries the object to, farthest first",
          "[planners][shortcut]") {
  // basic: an open lower half; the agent (r 0.15) left of the cylinder (r 0.1) holds it at
  // p_OA = (-0.25, 0). Step 2 ends on a post, where no object fits.
  const Fixture f("test/basic");
  const Vec2 grasp(-0.25, 0.0);
  auto step = [&](const Vec2& p_WO) {
    PlanStep s;
    s.grasp = grasp;
    s.end = Config{p_WO + grasp, p_WO};
    return s;
  };
  const std::vector<PlanStep> steps{step({-0.1, -0.6}), step({0.1, -0.7}), step({0.5, -0.3}), step({0.3, -0.75})};
  const Config from{Vec2(-0.25, -0.5), Vec2(0.0, -0.5)};
  const auto deadline = test::safety_deadline();
  const auto c = shortcuts_from(f.problem(), steps, 0, from, {}, NlpOptions{}, deadline);
  REQUIRE(c.size() == 2);  // the post's end is left out
  CHECK(c[0].to == 3);     // the farthest first, then the nearer end in case it fails
  CHECK(c[1].to == 1);
  CHECK(c[0].grasp == grasp);
  CHECK(c[1].grasp == grasp);
  CHECK(shortcuts_from(f.problem(), steps, 2, Config{Vec2(0.05, -0.75), Vec2(0.3, -0.75)}, {}, NlpOptions{},
                       deadline).size() == 1);  // from step 2: only step 3's end lies ahead
}

TEST_CASE("shortcut: the plan of a coarse map level shrinks to about the fewest regrasps, and replays",
          "[planners][shortcut]") {
  const Fixture f = serpentine();
  const PlanResult off = solve(f, "rmp+no-shortcut", sim::plan_validator());
  REQUIRE(off.solved());
  CHECK(off.stats.regrasps_before_shortcut == -1);
  CHECK(off.stats.regrasps >= 20);

  const PlanResult on = solve(f, "rmp", sim::plan_validator());
  REQUIRE(on.solved());
  CHECK(on.stats.regrasps_before_shortcut == off.stats.regrasps);  // the same search came first
  CHECK(on.stats.regrasps <= 3);
  CHECK(on.stats.regrasps == on.plan.regrasps());
  CHECK(on.stats.shortcut_s > 0.0);
  const sim::Verdict v = sim::replay(f.scene, on.plan);  // an independent full replay
  CHECK(v.validated);
}

TEST_CASE("shortcut: a shorter plan the replay refuses is not returned", "[planners][shortcut]") {
  const Fixture f = serpentine();
  int calls = 0;
  // Accepts the search's plan, refuses every later one (the shortened plans).
  const PlanResult r = solve(f, "rmp", [&calls](const Scene& scene, const Plan& plan) {
    return ++calls == 1 ? sim::plan_validator()(scene, plan) : PlanCheck{false, 0, "refused by the test"};
  });
  REQUIRE(r.solved());
  CHECK(calls > 1);  // shortened plans were offered
  CHECK(r.stats.regrasps == r.stats.regrasps_before_shortcut);
  CHECK(r.plan.regrasps() == r.stats.regrasps);
  CHECK(r.stats.failures[static_cast<size_t>(FailureCause::kReplayRejected)] >= 1);
}

TEST_CASE("shortcut: a cancel once the search's plan is accepted starts no shortcut", "[planners][shortcut]") {
  const Fixture f = serpentine();
  std::atomic<bool> cancel{false};
  int calls = 0;
  PlannerOptions o;
  o.seed = 1;
  o.validate = [&](const Scene& scene, const Plan& plan) {  // the user cancels while the first plan replays
    ++calls;
    cancel = true;
    return sim::plan_validator()(scene, plan);
  };
  Termination t = budget();
  t.cancel = &cancel;
  const PlanResult r = make_planner("rmp", o)->solve(f.problem(), t);
  REQUIRE(r.solved());  // the accepted plan is kept
  CHECK(calls == 1);    // no shortened plan was offered to the validation
  CHECK(r.stats.regrasps == r.stats.regrasps_before_shortcut);
  CHECK(r.stats.regrasps >= 20);
}
