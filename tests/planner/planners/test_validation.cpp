// PlannerOptions::validate: a plan the check rejects is slowed down first, then a failed step of the
// search, which goes on; the search tree's bookkeeping for it.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "fixture.h"
#include "core/scene.h"
#include "planners/planner.h"
#include "planners/search_tree.h"

using namespace regrasp;
using regrasp::test::Fixture;
using regrasp::test::budget;

namespace {

/// The NLP budget of the searches whose every plan the check refuses: they end by it, not by a wall
/// limit (they ran 10 s and 5 s to their old limits); cage_small's first plan takes a few solves.
constexpr int kRejectedNlps = 60;

/// Seconds from phase k's first waypoint to its last.
double phase_duration(const Plan& plan, std::size_t k) {
  return plan.phases[k].path.back().t - plan.phases[k].path.front().t;
}

Segment segment_of(int phases, Vec2 end) {
  Segment s;
  s.success = true;
  for (int k = 0; k < phases; ++k)
    s.phases.emplace_back(k % 2 ? PhaseKind::kTransfer : PhaseKind::kTransit,
                          k % 2 ? std::optional<Vec2>(Vec2(0.3, 0.0)) : std::nullopt,
                          std::vector<Waypoint>{{0.0, 0.0, 0.0}, {1.0, 1.0, 0.0}});
  s.end = {end, end};
  return s;
}

}  // namespace

TEST_CASE("the search tree names the node whose segment holds a plan phase and discards subtrees", "[planners][validate]") {
  SearchTree tree({{0, 0}, {1, 0}});
  const int a = tree.add(0, segment_of(2, {1, 1}));  // plan phases 0-1
  const int b = tree.add(a, segment_of(2, {2, 2}));  // phases 2-3
  const int c = tree.add(b, segment_of(2, {3, 3}));  // phases 4-5
  const int d = tree.add(a, segment_of(2, {4, 4}));  // a sibling branch of b
  CHECK(tree.node_of_phase(c, 0) == a);
  CHECK(tree.node_of_phase(c, 3) == b);
  CHECK(tree.node_of_phase(c, 5) == c);
  CHECK(tree.node_of_phase(c, 6) == -1);  // beyond: the last segment's
  CHECK(tree.node_of_phase(0, 0) == -1);
  tree.discard(b);
  CHECK(tree[b].discarded);
  CHECK(tree[c].discarded);  // reached from b
  CHECK(tree[c].exhausted);
  CHECK(tree[c].lgp_tried);
  CHECK_FALSE(tree[d].discarded);
  CHECK_FALSE(tree[a].discarded);
  CHECK(tree[a].failures == 1);
  tree.discard(0);  // the root is never discarded
  CHECK_FALSE(tree[0].discarded);
}

TEST_CASE("a rejected plan is slowed down where it failed, and the slower plan is returned", "[planners][validate]") {
  Fixture f("cage_small");
  // Without a check: the plan and its first phase's duration.
  PlannerOptions options;
  const PlanResult free = make_planner("rmp", options)->solve(f.problem(), budget());
  REQUIRE(free.solved());
  const double d0 = phase_duration(free.plan, 0);
  REQUIRE(d0 > 0.0);
  // A check that rejects phase 0 unless it takes twice as long: the first slow-down passes it.
  int calls = 0;
  options.validate = [&](const Scene&, const Plan& plan) -> PlanCheck {
    ++calls;
    if (phase_duration(plan, 0) >= 1.99 * d0) return {};
    return {false, 0, "too fast"};
  };
  const PlanResult r = make_planner("rmp", options)->solve(f.problem(), budget());
  INFO(r.message);
  REQUIRE(r.solved());
  CHECK(calls == 2);
  CHECK(phase_duration(r.plan, 0) == Approx(2.0 * d0));
  REQUIRE(r.plan.phases.size() == free.plan.phases.size());
  for (std::size_t k = 1; k < r.plan.phases.size(); ++k)  // the other phases as they were, only later
    CHECK(phase_duration(r.plan, k) == Approx(phase_duration(free.plan, k)));
  CHECK(r.stats.failures[static_cast<size_t>(FailureCause::kReplayRejected)] == 0);
}

TEST_CASE("a plan still rejected is a failed step: the search goes on to another plan", "[planners][validate]") {
  Fixture f("maze1");
  for (const std::string method : {"rmp", "rnd"}) {
    DYNAMIC_SECTION(method) {
      PlannerOptions options;
      options.max_slow_downs = 0;
      std::vector<Plan> seen;
      // Rejects the first plan in its last phase: the step that made it has failed.
      options.validate = [&](const Scene&, const Plan& plan) -> PlanCheck {
        seen.push_back(plan);
        if (seen.size() > 1) return {};
        return {false, static_cast<int>(plan.phases.size()) - 1, "rejected for the test"};
      };
      const PlanResult r = make_planner(method, options)->solve(f.problem(), budget());
      INFO(r.message);
      REQUIRE(r.solved());
      REQUIRE(seen.size() == 2);
      CHECK(r.plan == seen.back());
      CHECK_FALSE(seen.front() == seen.back());
      CHECK(r.stats.failures[static_cast<size_t>(FailureCause::kReplayRejected)] == 1);
    }
  }
}

TEST_CASE("a check that rejects everything leaves the problem unsolved, within the limit", "[planners][validate]") {
  Fixture f("cage_small");
  PlannerOptions options;
  int calls = 0;
  options.validate = [&](const Scene&, const Plan&) -> PlanCheck {
    ++calls;
    return {false, 0, "never"};
  };
  const PlanResult r = make_planner("rmp", options)->solve(f.problem(), budget(kRejectedNlps));
  CHECK_FALSE(r.solved());
  CHECK(r.status != PlanStatus::kError);
  CHECK(calls >= 1 + options.max_slow_downs);
  CHECK(r.stats.failures[static_cast<size_t>(FailureCause::kReplayRejected)] >= 1);
}

TEST_CASE("a check that runs out of time is no rejection: nothing is discarded, a deadline is counted",
          "[planners][validate]") {
  Fixture f("cage_small");
  PlannerOptions options;
  int calls = 0;
  options.validate = [&](const Scene&, const Plan&) -> PlanCheck {
    ++calls;
    return {false, -1, "the time limit came during the replay", true};
  };
  const PlanResult r = make_planner("rmp+no-premap", options)->solve(f.problem(), budget(kRejectedNlps));
  CHECK_FALSE(r.solved());
  CHECK(calls >= 1);
  CHECK(r.stats.failures[static_cast<size_t>(FailureCause::kReplayRejected)] == 0);  // no slow-downs either
  CHECK(r.stats.failures[static_cast<size_t>(FailureCause::kDeadline)] >= 1);
}

TEST_CASE("search-replay off (and the paper's set): the check is never called", "[planners][validate]") {
  Fixture f("cage_small");
  for (const std::string method : {"rmp+no-search-replay", "rnd+paper"}) {
    DYNAMIC_SECTION(method) {
      PlannerOptions options;
      int calls = 0;
      options.validate = [&](const Scene&, const Plan&) -> PlanCheck {
        ++calls;
        return {false, 0, "never"};
      };
      const PlanResult r = make_planner(method, options)->solve(f.problem(), budget());
      INFO(r.message);
      CHECK(r.solved());
      CHECK(calls == 0);
    }
  }
}

TEST_CASE("RMP lowers the map state whose use_grasp made a rejected phase", "[planners][validate]") {
  Fixture f("maze1");  // one regrasp: a use_grasp from the start, then solve_lgp to the goal
  struct Event {
    bool rejection = false;
    int target = -1;
    bool success = false;
    double phi_before = 0.0, phi_after = 0.0;  // of the target
  };
  std::vector<Event> events;
  std::vector<double> phi_now;  // the map's phi after the latest use_grasp
  PlannerOptions options;
  options.max_slow_downs = 0;
  options.on_use_grasp = [&](const UseGraspStep& s) {
    const auto t = static_cast<size_t>(s.target);
    events.push_back({false, s.target, s.success, s.before.phi[t], s.after->phi[t]});
    phi_now = s.after->phi;
  };
  int checks = 0;
  options.validate = [&](const Scene&, const Plan& plan) -> PlanCheck {
    if (++checks > 1) return {};
    events.push_back({true});
    REQUIRE(plan.phases.size() >= 4);  // the use_grasp's two phases come first
    return {false, 0, "the first transit, made by the first use_grasp"};
  };
  const PlanResult r = make_planner("rmp", options)->solve(f.problem(), budget());
  INFO(r.message);
  REQUIRE(r.solved());
  // The successful use_grasp before the rejection, and the first use_grasp after it.
  int rejected_at = -1;
  for (int i = 0; i < static_cast<int>(events.size()); ++i)
    if (events[static_cast<size_t>(i)].rejection) rejected_at = i;
  REQUIRE(rejected_at >= 1);
  const Event& made = events[static_cast<size_t>(rejected_at - 1)];
  REQUIRE(made.success);
  REQUIRE(static_cast<size_t>(rejected_at + 1) < events.size());
  // The next attempt saw that state lowered: the rejection counted as its failure.
  const Event& next = events[static_cast<size_t>(rejected_at + 1)];
  INFO("target " << made.target << " phi after its success " << made.phi_after);
  if (next.target == made.target) CHECK(next.phi_before < made.phi_after);
  CHECK(phi_now[static_cast<size_t>(made.target)] < made.phi_after);
  CHECK(r.stats.failures[static_cast<size_t>(FailureCause::kReplayRejected)] == 1);
}
