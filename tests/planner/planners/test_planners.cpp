// Contract tests run against every planner (OMPL's PlannerTest idea), plus the scene proofs.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>

#include "fixture.h"
#include "core/scene.h"
#include "planners/planner.h"
#include "walled_goal.h"

using namespace regrasp;
using regrasp::test::budget;
using regrasp::test::Fixture;
using regrasp::test::scene_path;

namespace {

/// Checks that consecutive phases join and that transfers carry a grasp.
void check_plan_shape(const Scene& scene, const Plan& plan) {
  REQUIRE(!plan.phases.empty());
  const auto& first = plan.phases.front().path.front();
  CHECK((Vec2(first.x, first.y) - scene.agent_start).norm() < 1e-6);
  double t = -1.0;
  for (const auto& ph : plan.phases) {
    CHECK(ph.grasp.has_value() == (ph.kind == PhaseKind::kTransfer));
    for (const auto& w : ph.path) {
      CHECK(w.t >= t);
      t = w.t;
    }
  }
  // The object ends in the goal: the last transfer's end minus its grasp.
  for (auto it = plan.phases.rbegin(); it != plan.phases.rend(); ++it) {
    if (it->kind != PhaseKind::kTransfer) continue;
    const Vec2 obj = Vec2(it->path.back().x, it->path.back().y) - *it->grasp;
    CHECK(scene.goal.contains(obj));
    break;
  }
}

/// The plan of `method` (seed 1) for the scene at `relative` (to the project root), asserted solved
/// and well formed.
PlanResult solved_seed1(const std::string& relative, const std::string& method = "rmp") {
  Fixture f(load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / relative));
  PlannerOptions options;
  options.seed = 1;
  PlanResult r = make_planner(method, options)->solve(f.problem(), budget());
  INFO(method << " on " << relative << ": " << r.message);
  REQUIRE(r.status == PlanStatus::kSolved);
  check_plan_shape(f.scene, r.plan);
  return r;
}

}  // namespace

TEST_CASE("every planner solves Cage-Small and returns a well-formed plan", "[planners]") {
  Fixture f(load_scene(scene_path("cage_small")));
  for (const auto& method : planner_methods()) {
    DYNAMIC_SECTION(method) {
      PlannerOptions options;
      options.seed = 1;
      auto planner = make_planner(method, options);
      CHECK(planner->name() == method);
      const PlanResult r = planner->solve(f.problem(), budget());
      INFO(r.message);
      REQUIRE(r.status == PlanStatus::kSolved);
      check_plan_shape(f.scene, r.plan);
      CHECK(r.stats.regrasps == r.plan.regrasps());
      CHECK(r.stats.nlp_solves > 0);
      CHECK(r.stats.total_s >= r.stats.refine_s);
    }
  }
}

TEST_CASE("every planner solves Maze1, which needs a regrasp", "[planners][maze1]") {
  Fixture f(load_scene(scene_path("maze1")));
  for (const auto& method : planner_methods()) {
    DYNAMIC_SECTION(method) {
      PlannerOptions options;
      options.seed = 1;
      const PlanResult r = make_planner(method, options)->solve(f.problem(), budget());
      INFO(r.message);
      REQUIRE(r.status == PlanStatus::kSolved);
      check_plan_shape(f.scene, r.plan);
      CHECK(r.plan.regrasps() >= 1);
    }
  }
}

TEST_CASE("RMP variants finish where goal areas touch the goal only along its edge", "[planners]") {
  // scenes/test/goal_edge.yaml (the case of the public puzzle auto_a11_6 in a scene of our own): the
  // goal areas' only cell centres in the goal lie 1 mm inside its edge, none in the goal the planners
  // aim for. area_place_region() then places in the goal itself. Here the planners finish without that
  // rule too (the place still lands inside the goal); test_planner_util's test is the one that fails
  // without it.
  for (const std::string method : {"rmp", "rmpfree"}) {
    DYNAMIC_SECTION(method) {
      CHECK(solved_seed1("scenes/test/goal_edge.yaml", method).stats.nlp_solves < 50);
    }
  }
}

TEST_CASE("a goal already satisfied gives an empty plan, solved", "[planners]") {
  Scene s = load_scene(scene_path("cage_small"));
  s.goal = {s.object.start - Vec2(0.1, 0.1), s.object.start + Vec2(0.1, 0.1)};
  Fixture f(s);
  for (const auto& method : planner_methods()) {
    const PlanResult r = make_planner(method, {})->solve(f.problem(), budget());
    CHECK(r.status == PlanStatus::kSolved);
    CHECK(r.plan.phases.empty());
  }
}

TEST_CASE("a walled-off goal is a status, within the NLP budget", "[planners]") {
  Fixture f(test::walled_goal_scene());
  // Budgets of work, not of wall time: RMP must prove infeasibility however long the map takes on a
  // loaded machine; RND gets 40 NLP solves (it ran 6 s, to its old wall limit, before). The tight
  // time figures are measured by bench_planners, not asserted here.
  for (const auto& method : {std::string("rmp"), std::string("rnd")}) {
    const PlanResult r = make_planner(method, {})->solve(f.problem(), method == "rmp" ? budget() : budget(40));
    INFO(method << ": " << r.message);
    // RMP: the map proves that no transport path exists; RND can only give up (or run out of time).
    if (method == "rmp") CHECK(r.status == PlanStatus::kInfeasible);
    else CHECK((r.status == PlanStatus::kExhausted || r.status == PlanStatus::kTimeout));
    CHECK(r.plan.phases.empty());
  }
}

TEST_CASE("a zero-regrasp planner fails on Tunnel and Cage: they need regrasps", "[planners]") {
  for (const std::string name : {"tunnel", "cage"}) {
    DYNAMIC_SECTION(name) {
      Fixture f(load_scene(scene_path(name)));
      PlannerOptions options;
      options.rnd_samples = 0;  // the LGP alone from the start, no intermediate placements
      options.lgp.max_depth = 1;
      const PlanResult r = make_planner("rnd", options)->solve(f.problem(), budget());
      INFO(r.message);
      CHECK(r.status != PlanStatus::kSolved);
    }
  }
}

TEST_CASE("same seed, same plan", "[planners]") {
  Fixture f(load_scene(scene_path("cage_small")));
  PlannerOptions options;
  options.seed = 7;
  const PlanResult a = make_planner("rmp", options)->solve(f.problem(), budget());
  const PlanResult b = make_planner("rmp", options)->solve(f.problem(), budget());
  REQUIRE(a.solved());
  REQUIRE(b.solved());
  REQUIRE(a.plan.phases.size() == b.plan.phases.size());
  for (size_t i = 0; i < a.plan.phases.size(); ++i) {
    REQUIRE(a.plan.phases[i].path.size() == b.plan.phases[i].path.size());
    for (size_t k = 0; k < a.plan.phases[i].path.size(); ++k) {
      CHECK(a.plan.phases[i].path[k].x == b.plan.phases[i].path[k].x);
      CHECK(a.plan.phases[i].path[k].y == b.plan.phases[i].path[k].y);
      CHECK(a.plan.phases[i].path[k].t == b.plan.phases[i].path[k].t);
    }
  }
}

TEST_CASE("unknown method names are bad input", "[planners]") {
  CHECK_THROWS_WITH(make_planner("astar", {}), Catch::Contains("unknown method 'astar'"));
}

TEST_CASE("RMP solves a slot with agent detours of 1 cm clearance", "[planners][generality]") {
  // scenes/test/slot_detour.yaml: the stick passes a slot through a thick wall and the agent walks
  // round through 0.38 m gaps (agent 0.36 m): free windows for the agent's centre and the carried
  // stick narrower than a 5 cm seed-grid cell, and than the NLP's 13 mm comfort margin allows.
  const PlanResult r = solved_seed1("scenes/test/slot_detour.yaml");
  CHECK(r.stats.min_regrasps == 1);
  CHECK(r.plan.regrasps() >= 1);
  CHECK(r.plan.regrasps() <= r.stats.min_regrasps + 2);
}

TEST_CASE("RMP does not re-solve a use_grasp that leaves the object where it already rests", "[planners][generality]") {
  // scenes/test/serpentine_loop.yaml (dev problem serpentine_dev_006): the regrasp in place the map
  // asks for ends 1.7 cm from where the agent could walk round; from there the same state is the
  // best one left, so without the check every round re-placed the object 1 mm away as a new
  // configuration: 389 regrasps where the map's fewest are 6.
  const PlanResult r = solved_seed1("scenes/test/serpentine_loop.yaml");
  CHECK(r.stats.min_regrasps == 6);
  CHECK(r.stats.failures[static_cast<size_t>(FailureCause::kNoProgress)] > 0);
  CHECK(r.plan.regrasps() <= r.stats.min_regrasps + 2);
}

TEST_CASE("RMP with agent reach attempts only grasps the agent can walk to", "[planners][generality]") {
  // scenes/test/serpentine_block.yaml: the L-shaped object fills the corridor, so at every rest the
  // agent can reach the grasps on its own side only. Without the check, the map's states on the far
  // side are attempted and fail for want of a transit seed (17 of 20 expansions, seed 1).
  Fixture f(load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes/test/serpentine_block.yaml"));
  PlanStats with, without;
  for (const bool reach : {true, false}) {
    PlannerOptions options;
    options.additions = default_additions("rmp");
    options.additions->agent_reach = reach;
    const PlanResult r = make_planner("rmp", options)->solve(f.problem(), budget());
    INFO("agent_reach " << reach << ": " << r.message);
    REQUIRE(r.status == PlanStatus::kSolved);
    check_plan_shape(f.scene, r.plan);
    (reach ? with : without) = r.stats;
  }
  const auto seeds = [](const PlanStats& s) { return s.failures[static_cast<size_t>(FailureCause::kNoPathSeed)]; };
  CHECK(seeds(with) < seeds(without));
  CHECK(with.nodes_expanded <= without.nodes_expanded);
}

TEST_CASE("RMP stops at a time limit that runs out while its map is built", "[planners]") {
  // A deadline already passed when the map starts, so that the verdict does not depend on how fast the
  // machine builds it (a 20 ms limit ended inside Maze3's ~0.3 s map on an idle machine; how soon a
  // map stage stops after its deadline is bench_map's to measure, test_map checks each stage).
  Fixture f(load_scene(scene_path("maze3")));
  PlannerOptions options;
  options.root_lgp_nlp_solves = 0;  // straight to the map
  Termination passed;
  passed.deadline = std::chrono::steady_clock::now();
  const PlanResult r = make_planner("rmp", options)->solve(f.problem(), passed);
  INFO(r.message);
  CHECK(r.status == PlanStatus::kTimeout);
  CHECK(r.plan.phases.empty());
  CHECK(r.message.find("while building the regrasp map") != std::string::npos);
}

TEST_CASE("RMP solves r2_03 (a narrow-margin re-solve, then a shorter-step one of the same skeleton)", "[planners]") {
  // Its final solve_lgp re-solves a skeleton with shorter steps after a narrow-margin solve: the
  // per-step margins of the first must not leak into the second (they did: an InputError, exit 2).
  (void)solved_seed1("scenes/maze_sets/r2/r2_03.yaml");
}
