// The RMP variants as the paper defines them (RMPfix: a fixed map; RMPfree: the placement area only,
// no grasp), and the options beyond the paper (PlannerAdditions): each switch changes what the
// planner does. Most cases watch the planner's use_grasp steps (PlannerOptions::on_use_grasp) on
// Maze1 with NLPs of one iteration, so that every use_grasp fails quickly and the failure handling
// is what is seen.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "fixture.h"
#include "core/scene.h"
#include "map/graph_search.h"
#include "map/regrasp_plans.h"
#include "planners/planner.h"
#include "planners/planner_util.h"

using namespace regrasp;
using regrasp::test::Fixture;
using regrasp::test::budget;
using Catch::Matchers::Contains;

namespace {

/// What the watched steps showed (copied: the map and its state live only during the solve).
struct Watched {
  std::vector<UseGraspStep> steps;    ///< `map` and `after` cleared; see the vectors below
  std::vector<MapState> after_state;  ///< per step
  std::vector<Vec2> central;          ///< per step: central_placement of the target's area
  std::vector<Vec2> scored;           ///< per step: placement(area, grasp, grasp) of the target
  PlanResult result;
  double regrasp_weight = -1.0;       ///< the map's RegraspMap::regrasp_weight
  bool eq4 = true;                    ///< before the first step, every weight was Eq. 4 + regrasp_weight
};

/// Runs `method` on `scene` with watched steps. `failing`: one Ipopt iteration per use_grasp NLP
/// (every attempt fails; solve_lgp keeps its own options). Stops after `max_nlp` NLP solves.
Watched watch(const Fixture& f, const std::string& method, bool failing = true, int max_nlp = 40,
              PlannerOptions options = {}) {
  Watched w;
  if (failing) {  // every NLP stops at its first iteration and fails (no seed returned instead)
    options.nlp.max_iterations = 1;
    options.nlp.seed_fallback = false;
  }
  const Rect goal = detail::goal_target(f.scene);
  options.on_use_grasp = [&](const UseGraspStep& s) {
    const RegraspMap& map = *s.map;
    if (w.steps.empty()) {
      w.regrasp_weight = map.regrasp_weight;
      for (size_t e = 0; e < map.edges.size(); ++e) {
        const MapEdge& edge = map.edges[e];
        const double phi = std::min(s.before.phi[static_cast<size_t>(edge.a)], s.before.phi[static_cast<size_t>(edge.b)]);
        const double want = -std::log(phi - map.weight_epsilon) + (edge.regrasp ? map.regrasp_weight : 0.0);
        if (std::isfinite(s.before.weight[e]) && std::abs(s.before.weight[e] - want) > 1e-12) w.eq4 = false;
      }
    }
    w.steps.push_back(s);
    w.steps.back().map = nullptr;
    w.steps.back().after = nullptr;
    w.after_state.push_back(*s.after);
    const MapNode& t = map.nodes[static_cast<size_t>(s.target)];
    const Rect* in_goal = map.areas[static_cast<size_t>(t.area)].goal ? &goal : nullptr;
    w.central.push_back(map.central_placement(t.area, in_goal));
    w.scored.push_back(map.placement(t.area, t.grasp, t.grasp, in_goal));
  };
  // These runs end by a solution, exhaustion or the NLP budget; the wall limit is only the safety net
  // of budget.h (the corridor below takes about 20 s alone and passed 60 s beside two benchmark jobs).
  w.result = make_planner(method, options)->solve(f.problem(), budget(max_nlp));
  return w;
}

int failed_steps(const Watched& w) {
  int n = 0;
  for (const auto& s : w.steps) n += !s.success;
  return n;
}

/// The largest number of use_grasp calls with the same (tree node, map node).
int most_repeats(const Watched& w) {
  std::map<std::pair<int, int>, int> count;
  int most = 0;
  for (const auto& s : w.steps) most = std::max(most, ++count[{s.node, s.target}]);
  return most;
}

}  // namespace

TEST_CASE("method names carry option sets - unknown or misapplied options name the valid ones", "[planners][options]") {
  const MethodSpec plain = parse_method("rmp");
  CHECK(plain.base == "rmp");
  CHECK(plain.sets.empty());
  const MethodSpec spec = parse_method("rmpfix+paper+tried+no-comfort");
  CHECK(spec.base == "rmpfix");
  CHECK(spec.name == "rmpfix+paper+tried+no-comfort");
  const PlannerAdditions a = apply_sets(spec, default_additions("rmpfix"));
  CHECK(a.tried_set);  // sets apply left to right: paper, then tried on
  CHECK_FALSE(a.premap_lgp);
  CHECK_FALSE(a.comfort_margin);
  CHECK_FALSE(a.agent_reach);

  CHECK_THROWS_WITH(parse_method("rmp+bogus"),
                    Contains("unknown option 'bogus'") && Contains("premap, tried, penalty, lower-source") &&
                        Contains("agent-reach"));
  CHECK_THROWS_WITH(parse_method("rmp+no-bogus"), Contains("unknown option 'no-bogus'"));
  CHECK_THROWS_WITH(parse_method("rmp+"), Contains("unknown option ''"));
  CHECK_THROWS_WITH(parse_method("rnd+no-tried"),
                    Contains("option 'tried' does not apply to rnd") && Contains("one of comfort"));
  CHECK_THROWS_WITH(parse_method("rmpfree+agent-reach"), Contains("does not apply to rmpfree"));
  CHECK_THROWS_WITH(parse_method("astar+paper"), Contains("unknown method 'astar'"));
  CHECK_THROWS_WITH(make_planner("rmp+bogus", {}), Contains("unknown option 'bogus'"));
  CHECK(make_planner("rmp+no-premap", {})->name() == "rmp+no-premap");
  CHECK(make_planner("rnd+paper", {})->name() == "rnd+paper");
}

TEST_CASE("each method's additions: RMP all, RMPfix no failure feedback, the paper none", "[planners][options]") {
  const PlannerAdditions rmp = default_additions("rmp");
  CHECK((rmp.premap_lgp && rmp.tried_set && rmp.failure_penalty && rmp.lower_source && rmp.regrasp_edge_cost &&
         rmp.comfort_margin && rmp.agent_reach && rmp.search_replay));
  CHECK_FALSE(rmp.finer_map);  // opt-in
  CHECK((rmp.shortcut && rmp.free_fallback && rmp.seed_fallback && rmp.lgp_gate));
  CHECK(default_additions("rnd").seed_fallback);  // the NLP layer is shared: baselines too
  for (const std::string base : {"rmp", "rnd"}) {  // the addition reaches both NLP option sets
    PlannerOptions o;
    CHECK(resolve_options(base, o).nlp.seed_fallback);
    o.additions = paper_additions();
    const PlannerOptions r = resolve_options(base, o);
    CHECK_FALSE(r.nlp.seed_fallback);
    CHECK_FALSE(r.lgp.nlp.seed_fallback);
  }
  CHECK(default_additions("rmpfix").shortcut);
  CHECK_FALSE(default_additions("rmpfix").free_fallback);  // RMPfix has no failure feedback to go on from
  CHECK_FALSE(default_additions("rmpfree").free_fallback);  // it has no anchors to fall back from
  const PlannerAdditions fix = default_additions("rmpfix");
  CHECK_FALSE(fix.tried_set);
  CHECK_FALSE(fix.failure_penalty);
  CHECK_FALSE(fix.lower_source);
  CHECK((fix.premap_lgp && fix.regrasp_edge_cost && fix.comfort_margin && fix.agent_reach));  // shared with RMP
  const PlannerAdditions free = default_additions("rmpfree");
  CHECK((free.premap_lgp && free.tried_set && free.failure_penalty && free.lower_source && free.regrasp_edge_cost &&
         free.comfort_margin));
  CHECK_FALSE(free.agent_reach);
  const PlannerAdditions rnd = default_additions("rnd");
  CHECK(rnd.comfort_margin);
  CHECK(rnd.search_replay);
  CHECK_FALSE(rnd.premap_lgp);
  const PlannerAdditions paper = paper_additions();
  CHECK_FALSE((paper.premap_lgp || paper.tried_set || paper.failure_penalty || paper.lower_source ||
               paper.regrasp_edge_cost || paper.comfort_margin || paper.agent_reach || paper.search_replay ||
               paper.finer_map || paper.shortcut || paper.free_fallback || paper.seed_fallback || paper.lgp_gate));
  for (const auto& name : addition_names()) CHECK_FALSE(addition_summary(name).empty());
}

TEST_CASE("lgp-gate off: solve_lgp from every selected configuration, as the paper", "[planners][options]") {
  // Maze1 needs regrasps: the map gives the start's area no regrasp-free finish, so with the gate the
  // first expansion goes straight to use_grasp; without it, MBTS runs from the start first.
  Fixture f("maze1");
  PlannerOptions o;
  o.additions = default_additions("rmp");
  o.additions->premap_lgp = false;
  const Watched on = watch(f, "rmp", true, 30, o);
  o.additions->lgp_gate = false;
  const Watched off = watch(f, "rmp", true, 30, o);
  REQUIRE_FALSE(on.result.stats.attempts.empty());
  REQUIRE_FALSE(off.result.stats.attempts.empty());
  CHECK(on.result.stats.attempts.front().call == "use_grasp");
  CHECK(off.result.stats.attempts.front().call == "solve_lgp");
  CHECK(off.result.stats.attempts.front().node == 0);
  CHECK(parse_method("rmp+no-lgp-gate").sets.back() == std::make_pair(std::string("lgp-gate"), false));
}

TEST_CASE("comfort off: every planner's NLPs keep at most NlpOptions' own 10 mm", "[planners][options]") {
  for (const std::string base : {"rmp", "rnd"}) {
    PlannerOptions o;
    CHECK(resolve_options(base, o).nlp.margin_m == clearance::kComfortM);
    o.additions = default_additions(base);
    o.additions->comfort_margin = false;
    const PlannerOptions r = resolve_options(base, o);
    CHECK(r.nlp.margin_m == NlpOptions{}.margin_m);
    CHECK(r.lgp.nlp.margin_m == NlpOptions{}.margin_m);
    CHECK(r.nlp.min_margin_m <= r.nlp.margin_m);
    CHECK(resolve_options(base, r).nlp.margin_m == r.nlp.margin_m);  // idempotent
  }
  Fixture f("maze1");
  PlannerOptions o;
  o.additions = default_additions("rmp");
  o.additions->premap_lgp = false;
  const Watched on = watch(f, "rmp", true, 6, o);
  const Watched off = watch(f, "rmp+no-comfort", true, 6, o);
  REQUIRE(!on.steps.empty());
  REQUIRE(!off.steps.empty());
  CHECK(on.steps.front().nlp.margin_m == clearance::kComfortM);
  CHECK(off.steps.front().nlp.margin_m == NlpOptions{}.margin_m);
}

TEST_CASE("RMPfix leaves the map's weights unchanged after a failed use_grasp, and retries", "[planners][variants]") {
  Fixture f("maze1");
  const Watched w = watch(f, "rmpfix+no-premap");
  REQUIRE(failed_steps(w) >= 2);
  for (size_t i = 0; i < w.steps.size(); ++i) {
    CHECK(w.after_state[i].weight == w.steps[i].before.weight);
    CHECK(w.after_state[i].phi == w.steps[i].before.phi);
    CHECK(w.after_state[i].distance == w.steps[i].before.distance);
  }
  // Without the tried set it retries the same connection (the paper's explanation of its slowness),
  // each time with a fresh NLP seed; with it, never.
  CHECK(most_repeats(w) >= 2);
  std::map<std::pair<int, int>, std::set<std::uint64_t>> seeds;
  for (const auto& s : w.steps) CHECK(seeds[{s.node, s.target}].insert(s.nlp.seed).second);
  const Watched tried = watch(f, "rmpfix+no-premap+tried");
  REQUIRE(failed_steps(tried) >= 2);
  CHECK(most_repeats(tried) == 1);
}

TEST_CASE("RMP updates the weights of the failed state, and with lower-source of its source", "[planners][variants]") {
  Fixture f("maze1");
  for (const bool lower : {true, false}) {
    DYNAMIC_SECTION("lower-source " << lower) {
      const Watched w = watch(f, lower ? "rmp+no-premap" : "rmp+no-premap+no-lower-source");
      REQUIRE(failed_steps(w) >= 2);
      int sources = 0;
      for (size_t i = 0; i < w.steps.size(); ++i) {
        const UseGraspStep& s = w.steps[i];
        REQUIRE_FALSE(s.success);
        const auto t = static_cast<size_t>(s.target);
        CHECK(w.after_state[i].phi[t] < s.before.phi[t]);
        CHECK(w.after_state[i].weight != s.before.weight);
        if (s.source >= 0 && s.source != s.target) {
          ++sources;
          const auto src = static_cast<size_t>(s.source);
          if (lower) CHECK(w.after_state[i].phi[src] < s.before.phi[src]);
          else CHECK(w.after_state[i].phi[src] == s.before.phi[src]);
        }
      }
      CHECK(sources >= 1);
    }
  }
}

TEST_CASE("tried: RMP attempts each (configuration, map state) once - off, it retries", "[planners][options]") {
  // Maze1 with 8 grasps, every use_grasp failing: with the tried set the start is exhausted after
  // 39 attempts (seed 1); without it the weight updates lead back to an attempted state (at the 14th).
  // free-fallback off: it would start the attempts afresh with free grasps once the start is exhausted.
  Fixture f("maze1");
  PlannerOptions o;
  o.grasps.count = 8;
  const Watched once = watch(f, "rmp+no-premap+no-free-fallback", true, 300, o);
  const Watched retry = watch(f, "rmp+no-premap+no-tried", true, 300, o);
  REQUIRE(failed_steps(once) >= 10);
  CHECK(most_repeats(once) == 1);
  CHECK(once.result.status == PlanStatus::kExhausted);
  CHECK(most_repeats(retry) >= 2);
  CHECK(retry.result.status == PlanStatus::kTimeout);  // the NLP budget: nothing is ever exhausted
}

TEST_CASE("RMPfree: no grasp pose constraint, a placement that reads no grasp score", "[planners][variants]") {
  // Maze3 with NLPs of few iterations: some attempts succeed, so that areas of several shapes are
  // attempted, some where the grasp-scored placement lies elsewhere (a check that can fail).
  Fixture f("maze3");
  int steps = 0, differs = 0;
  for (const int iterations : {15, 8, 6}) {
    PlannerOptions o;
    o.nlp.max_iterations = iterations;
    const Watched w = watch(f, "rmpfree+no-premap", false, 300, o);
    for (size_t i = 0; i < w.steps.size(); ++i) {
      ++steps;
      CHECK_FALSE(w.steps[i].anchor_p_OA.has_value());
      CHECK((w.steps[i].placement - w.central[i]).norm() == 0.0);
      differs += (w.scored[i] - w.central[i]).norm() > 0.0;
    }
  }
  CHECK(steps >= 10);
  INFO("no attempted area where placement() and central_placement() differ: the check tells nothing");
  CHECK(differs > 0);
  const Watched rmp = watch(Fixture("maze1"), "rmp+no-premap", true, 10);
  REQUIRE(!rmp.steps.empty());
  for (const auto& s : rmp.steps) CHECK(s.anchor_p_OA.has_value());
}

TEST_CASE("central_placement reads no grasp score - placement does", "[planners][variants]") {
  // The map-level half of RMPfree's placement: scrambling every phi leaves central_placement where it
  // was and moves placement() in some area.
  const Scene scene = load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes/maze1.yaml");
  const CollisionWorld world(scene);
  const RegraspPlans plans = find_regrasp_plans(world, GraspOptions{}, MapOptions{});
  REQUIRE(plans.found());
  RegraspMap scrambled = plans.map;
  for (size_t i = 0; i < scrambled.counts.size(); ++i)
    if (scrambled.counts[i] > 0) scrambled.counts[i] = static_cast<std::uint8_t>(1 + (i * 7919) % scrambled.samples);
  int moved = 0;
  for (int a = 0; a < static_cast<int>(plans.map.areas.size()); ++a) {
    CHECK((plans.map.central_placement(a) - scrambled.central_placement(a)).norm() == 0.0);
    const int k = std::countr_zero(plans.map.areas[static_cast<size_t>(a)].signature);
    moved += (plans.map.placement(a, k, k) - scrambled.placement(a, k, k)).norm() > 0.0;
  }
  CHECK(moved > 0);
}

TEST_CASE("premap: solve_lgp before the map solves Cage-Small without one - off, the map comes first",
          "[planners][options]") {
  Fixture f("cage_small");
  for (const bool premap : {true, false}) {
    DYNAMIC_SECTION("premap " << premap) {
      const PlannerOptions o;  // the root solve_lgp's budget is in NLP solves: a loaded machine plans the same
      const PlanResult r = make_planner(premap ? "rmp" : "rmp+no-premap", o)->solve(f.problem(), budget());
      INFO(r.message);
      REQUIRE(r.solved());
      if (premap) {
        CHECK(r.stats.min_regrasps == -1);  // no map built
        CHECK(r.stats.map_s == 0.0);
      } else {
        CHECK(r.stats.min_regrasps == 0);
        CHECK(r.stats.map_s > 0.0);
      }
    }
  }
}

TEST_CASE("regrasp-cost: regrasp edges weigh Eq. 4 + 1.0 - off, Eq. 4 as printed", "[planners][options]") {
  Fixture f("maze1");
  const Watched on = watch(f, "rmp+no-premap", true, 4);
  const Watched off = watch(f, "rmp+no-premap+no-regrasp-cost", true, 4);
  REQUIRE(!on.steps.empty());
  REQUIRE(!off.steps.empty());
  CHECK(on.regrasp_weight == 1.0);
  CHECK(off.regrasp_weight == 0.0);
  CHECK(on.eq4);
  CHECK(off.eq4);
  CHECK(on.steps.front().before.weight != off.steps.front().before.weight);
}

TEST_CASE("finer-map: RMP refines its map while that saves regrasps - off (default), the first level with a path",
          "[planners][options]") {
  // scenes/test/serpentine_coarse.yaml: 28 regrasps at the 0.05 m level, 1 at 0.025 m. A budget of
  // no NLP solve stops the search right after the map (about 0.4 s; it had a 2 s wall limit, which a
  // loaded machine missed: min_regrasps -1); what the search then does is not the question here.
  Fixture f(load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes/test/serpentine_coarse.yaml"));
  auto min_regrasps = [&](const std::string& method) {
    PlannerOptions o;
    o.seed = 1;
    return make_planner(method, o)->solve(f.problem(), budget(0)).stats.min_regrasps;
  };
  const int on = min_regrasps("rmp+no-premap+finer-map"), off = min_regrasps("rmp+no-premap");
  CHECK(on >= 0);
  CHECK(on < off);
}

TEST_CASE("penalty: select_node moves on from a configuration whose attempts failed", "[planners][options]") {
  // Maze3 with NLPs of few iterations: attempts fail where the tree holds several configurations,
  // so the penalty changes which configuration is expanded next (seed 1: at 15 iterations 6 of 12
  // attempts failed, both settings solved, the sequences differed).
  Fixture f("maze3");
  bool differ = false;
  int late_failures = 0;
  for (const int iterations : {15, 10, 8}) {
    PlannerOptions o;
    o.nlp.max_iterations = iterations;
    const Watched on = watch(f, "rmp+no-premap", false, 300, o);
    const Watched off = watch(f, "rmp+no-premap+no-penalty", false, 300, o);
    std::vector<std::pair<int, int>> a, b;
    for (const auto& s : on.steps) {
      a.emplace_back(s.node, s.target);
      late_failures += !s.success && s.node > 0;
    }
    for (const auto& s : off.steps) b.emplace_back(s.node, s.target);
    differ = differ || a != b;
  }
  CHECK(late_failures > 0);
  CHECK(differ);
}


TEST_CASE("free-fallback: once the anchored search runs dry, RMP goes on with free grasps - off, exhausted",
          "[planners][options]") {
  // scenes/test/corridor_free_grasp.yaml (generality maze_dev_025): none of the 24 anchored grasps of
  // the L-shaped object gets it through the corridor, 1.16 agent diameters wide (seed 1: 65
  // nlp_infeasible, exhausted after about 17 s).
  Fixture f(load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes/test/corridor_free_grasp.yaml"));
  const Watched off = watch(f, "rmp+no-shortcut+no-free-fallback", false, 100000);
  CHECK(off.result.status == PlanStatus::kExhausted);
  for (const auto& s : off.steps) CHECK(s.anchor_p_OA.has_value());
  const Watched on = watch(f, "rmp+no-shortcut", false, 100000);
  CHECK(on.result.solved());
  REQUIRE(on.steps.size() > off.steps.size());
  // The same search up to where the anchored one ran dry, free grasps after it.
  for (size_t i = 0; i < off.steps.size(); ++i) CHECK(on.steps[i].anchor_p_OA.has_value());
  CHECK_FALSE(on.steps.back().anchor_p_OA.has_value());
}

TEST_CASE("the contact clearance model: a method option set, touching margins, the default unchanged",
          "[planners][options][clearance]") {
  const MethodSpec spec = parse_method("rmp+no-premap+contact");
  CHECK(clearance_model(spec) == clearance::Model::kContact);
  CHECK(clearance_model(parse_method("rmp+no-premap")) == clearance::Model::kComfort);
  CHECK_FALSE(apply_sets(spec, default_additions("rmp")).premap_lgp);  // contact is no addition
  PlannerOptions comfort;
  const PlannerOptions d = resolve_options("rmp", comfort);
  CHECK(d.nlp.margin_m == clearance::kComfortM);
  CHECK(d.nlp.min_margin_m == clearance::kNarrowM);
  CHECK(d.map.feasibility.clearance_m == clearance::kNarrowM);
  CHECK(d.nlp.seed_min_clearance_m == 1e-3);
  CHECK_FALSE(d.map.relax_agent_by_cell);
  CHECK_FALSE(d.nlp.sided_hinges);
  CHECK_FALSE(d.lgp.nlp.sided_hinges);
  PlannerOptions contact;
  contact.clearance = clearance::Model::kContact;
  const PlannerOptions c = resolve_options("rmp", contact);
  for (const NlpOptions* o : {&c.nlp, &c.lgp.nlp}) {
    CHECK(o->margin_m == -clearance::kContactTolM);
    CHECK(o->min_margin_m == -clearance::kContactTolM);
    CHECK(o->object_clearance_m == -clearance::kContactTolM);
    CHECK(o->seed_min_clearance_m == -clearance::kContactSeedM);
    CHECK(o->sided_hinges);
  }
  CHECK(c.map.feasibility.clearance_m == 0.0);
  CHECK(c.map.relax_agent_by_cell);
  CHECK(resolve_options("rmp", c).nlp.margin_m == c.nlp.margin_m);  // idempotent
  // Under contact, a use_grasp runs with the touching margins.
  Fixture f("maze1");
  PlannerOptions o;
  o.additions = default_additions("rmp");
  o.additions->premap_lgp = false;
  const Watched w = watch(f, "rmp+contact", true, 2, o);
  REQUIRE(!w.steps.empty());
  CHECK(w.steps.front().nlp.margin_m == -clearance::kContactTolM);
}
