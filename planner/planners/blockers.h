#pragma once
/// \file Planning with blockers (issue 15): the target among further movables (Scene::movables).
///
/// A forward search over easier subproblems, after Levit et al. (ICRA 2024): plan the moved object
/// with the other movables removed; the movables that this plan's swept footprint (the agent disc
/// along every phase, the object along its transfers) touches are its blockers, in order of first
/// contact. Each blocker is moved to a parking place (free cells away from that route and from the
/// other movables, nearest first along the cells where it fits) by the same single-object planner,
/// clearing its own blockers the same way up to a depth; a blocker that cannot be moved yet is
/// retried after the others (a search over orders). Then the moved object is planned again among
/// the movables where they now rest. Every movable is an obstacle to every motion it is not part of
/// (single_object_scene()).
///
/// Before all this, an agent shut in by movables away from the object it must move next (its region
/// among them a small part of its region among the walls; escape.h) first carries them along a way
/// out of short moves, each one use_grasp at the grasp the escape search chose; then the object is
/// planned among the movables where they rest before its blockers are looked for.
#include <string>
#include <vector>

#include "core/plan.h"
#include "core/scene.h"
#include "planners/planner.h"

namespace regrasp {

/// Options of the blocker search. Lengths in metres, times in seconds.
struct BlockerOptions final {
  /// Nesting of clearing (>= 0): 0 plans the target among the movables as they rest (no blocker is
  /// moved); 1 moves the target's blockers; 2 also a blocker's own blockers; and so on.
  int max_depth = 2;
  /// Rounds per moved object (>= 1): after its blockers are parked and it still fails, they are
  /// recomputed against the new arrangement (a parked blocker may block another part of the route).
  int max_rounds = 2;
  int parking_candidates = 3;        ///< parking places tried per blocker, nearest first (>= 1)
  double parking_step_m = 0.05;      ///< grid step of candidate parking centres (> 0)
  /// A parked blocker keeps this from the walls, the other movables and the route's swept footprint.
  double parking_clearance_m = 0.08;
  double parking_spacing_m = 0.3;    ///< candidates of one blocker lie at least this far apart
  double parking_goal_m = 0.08;      ///< side of the square a parked blocker's centre must end in (> 0)
  double contact_margin_m = 0.02;    ///< a movable nearer than this to the swept footprint blocks it
  double route_sample_m = 0.02;      ///< spacing of the samples along a route's waypoints (> 0)
  /// Longest single-object solve except the target's last one, which gets all the time left.
  double subproblem_budget_s = 20.0;
  /// Grid reasoning before any solve (issue 29; escape.h agent_reach): the blockers are cleared
  /// nearest first along the agent's grid region (one it does not reach waits for the others), and
  /// a parking place whose flood shows the agent cut off from the object it is clearing for is not
  /// tried. false: the order of first contact and the places as found (the search before issue 29).
  bool grid_reasoning = true;
  /// Grid cell of that reasoning (m, > 0): coarser than the escape's 1 cm, since it only orders.
  double reach_cell_m = 0.02;
  /// Clearance the agent keeps on that grid (m, >= 0): the optimizer's comfort margin (13 mm), so
  /// that a way the grid sees is one the optimizer's paths take.
  double reach_clearance_m = 0.013;
  /// Parking places examined per blocker for the cut-off check, nearest first (>= parking_candidates).
  int parking_examined = 12;
  /// NLP solves (>= 1) of a short try among the movables as they rest (with grid_reasoning): the
  /// first one of a blocker the agent reaches, before it is planned with the others removed, and
  /// one between two rounds whose relaxed route from the agent's new place still has blockers.
  /// Set on the development set: successful tries took 2-10; failed ones ran the whole subproblem
  /// budget (20 s, ~180 solves on clutter_dev_001).
  int resting_try_nlp_solves = 30;
  /// The NAMO search (planners/namo/namo_search.h) orders the target's blockers and chooses their
  /// places: a skeleton of moves on the grid abstraction (namo/grid_model.h), each refined by a
  /// single-object solve among the movables as they rest; a failed move is avoided and the search
  /// runs again. Where it finds no skeleton or its refinement fails, the rule stack below (the search
  /// of issues 15 and 29 before it) goes on from there: counted in BlockerPlanResult::rule_fallbacks
  /// and traced. false: the rule stack alone.
  bool namo = true;
  /// The NAMO search only where the grid shows that an order is needed: some blocker of the target's
  /// route is out of the agent's hold at the start (boxes in a row, plugs of doorways one behind the
  /// other); where every blocker is within it (most clutter, nested, shut-in) the rule stack alone.
  /// Set on the development set: everywhere, clutter 7/10 (the rule stack 8/10), nested and shutin
  /// 10/10 each in 135 and 128 NLP solves; gated, clutter 8/10, nested and shutin in 195 and 163.
  /// false: the NAMO search wherever the route is blocked.
  bool namo_where_order_matters = true;
  /// New searches after a skeleton move failed (>= 0): its place is avoided, the movable pinned if the
  /// target's relaxed route goes round it. Each skeleton move is a short try (resting_try_nlp_solves).
  /// Set on the development set with the search used everywhere: 6 replans of 300 states each left
  /// clutter at 5/10 (the failed moves of L compounds and the searches ran out the time before the
  /// rule stack took over), 1 of 100 at 7/10; the rule stack alone 8/10.
  int namo_replans = 1;
  /// Parking places the search offers per movable and state, nearest carry first (>= 1). Set on the
  /// development data: with 3 (parking_candidates) corridor_test_014 (six boxes) had no skeleton
  /// within 89 states and corridor_test_016 moved box2 twice; with 6 both solve, each box once.
  int namo_places = 6;
  /// States the search expands and moves() calls it makes, per search (>= 1; each is one grid flood).
  /// Set on the development data: the skeletons found took 2-29 states; a search that found none
  /// with 300 cost 6-13 s of a 60 s run on clutter_dev_001 before the rule stack took over.
  int namo_expansions = 100;
};

/// A plan for a scene with movables and what it did with them.
struct BlockerPlanResult final {
  /// The combined plan (every transfer names its object), status, stats summed over the solves
  /// (total_s: the whole search). Not solved: the plan is empty.
  PlanResult result;
  std::vector<std::string> moved;   ///< movables moved out of the way, in plan order (repeats kept)
  Arrangement final_arrangement;    ///< where every movable rests after the plan
  int solves = 0;                   ///< single-object solves run
  int skeletons = 0;       ///< NAMO skeletons searched (BlockerOptions::namo)
  int skeleton_moves_failed = 0;  ///< skeleton moves whose solve failed (each avoided in the next search)
  /// Times the rule stack went on where the NAMO search found no skeleton or its refinement failed.
  int rule_fallbacks = 0;
  /// Times the NAMO search was not run: every blocker within the agent's hold (namo_where_order_matters).
  int namo_skipped = 0;
};

/// Plans `scene`'s task (the target into Scene::goal) with the single-object planner `method`
/// (make_planner(); `options` as given to it, seed included) moving blockers out of the way as the
/// file comment says. Deterministic for a seed up to the deadline. A scene without movables is one
/// solve. Throws InputError for an unknown method; never throws for an unsolved problem.
[[nodiscard]] BlockerPlanResult plan_with_blockers(const Scene& scene, const std::string& method,
                                                   const PlannerOptions& options, const Termination& termination,
                                                   const BlockerOptions& blockers = {});

/// Indices into Scene::movables of the movables that `plan` of moving `moved` (times from 0, the
/// agent from `at`'s configuration) comes nearer than `margin_m` to, resting where `at` puts them:
/// the agent disc along every phase and, in a transfer, `moved` at agent - grasp, sampled every
/// `sample_m` (m) along the waypoints; in order of first contact, each once. `moved` itself (when a
/// blocker) is never listed. With `skip_start_touch`, a movable the agent touches without
/// penetrating at every sample from the route's start (the one it has just put down and walks away
/// from) is not listed for those samples. Throws std::invalid_argument as single_object_scene() does.
[[nodiscard]] std::vector<int> blockers_of(const Scene& scene, const std::string& moved, const Arrangement& at,
                                           const Plan& plan, double margin_m, double sample_m,
                                           bool skip_start_touch = false);

}  // namespace regrasp
