#pragma once
/// \file Several targets (Scene::goals; DESIGN.md 2b `goals:`, a rai `.lgp` terminal with several
/// terms): each target planned in turn among the others as movables (plan_with_blockers()), in an
/// order the search chooses.
///
/// An order is tried target after target from where the previous plan left everything: a target
/// already in its goal is skipped; the others are planned by plan_with_blockers() with the remaining
/// movables as blockers it may move, the targets already in their goals first fixed there (if that
/// fails, movable too). A target that a later plan moved out of
/// its goal (as a blocker) is planned again at the end of the order (re-placed, at most
/// GoalsOptions::max_replacements times in all). When a target fails, the next order puts it first
/// (it may need the room the others would take): the given order first, then each failed target
/// moved to the front, at most GoalsOptions::max_orders orders, each a fresh start. Movables in no
/// goal may end anywhere. One target: plan_with_blockers() itself.
#include <string>
#include <vector>

#include "core/scene.h"
#include "planners/blockers.h"
#include "planners/planner.h"

namespace regrasp {

/// Options of the multi-target loop.
struct GoalsOptions final {
  int max_orders = 6;        ///< orders tried (>= 1)
  int max_replacements = 4;  ///< re-placements of displaced targets per order (>= 0)
};

/// A plan for every goal, or why not.
struct GoalsPlanResult final {
  /// The combined plan (every transfer names its object), status, stats summed over the solves;
  /// not solved: empty plan, the status of the last failure.
  PlanResult result;
  std::vector<std::string> order;    ///< targets in the order planned (re-placements repeated)
  std::vector<std::string> moved;    ///< movables moved as blockers, in plan order (repeats kept)
  Arrangement final_arrangement;     ///< where every movable rests after the plan
  int orders_tried = 0;
  int solves = 0;                    ///< single-object solves run (plan_with_blockers' solves summed)
};

/// Plans every goal of `scene` (Scene::targets()) as the file comment says, with `method` and
/// `options` as plan_with_blockers() takes them. Deterministic for a seed up to the deadline.
/// Throws InputError for an unknown method; never throws for an unsolved problem.
[[nodiscard]] GoalsPlanResult plan_goals(const Scene& scene, const std::string& method, const PlannerOptions& options,
                                         const Termination& termination, const BlockerOptions& blockers = {},
                                         const GoalsOptions& goals = {});

/// What `regrasp plan` and Python `plan()` run on a loaded scene: with movables besides the target
/// and `fixed_movables` false, plan_goals() (the blocker search, every goal); otherwise the method
/// alone on movables_as_obstacles(scene), its movables fixed where they start (`order` and `moved`
/// then empty). Throws InputError for an unknown method.
[[nodiscard]] GoalsPlanResult plan_scene(const Scene& scene, const std::string& method, const PlannerOptions& options,
                                         const Termination& termination, const BlockerOptions& blockers = {},
                                         bool fixed_movables = false);

/// The targets of `scene` whose movable's centre, where `at` puts it, is outside its goal.
[[nodiscard]] std::vector<std::string> unmet_goals(const Scene& scene, const Arrangement& at);

}  // namespace regrasp
