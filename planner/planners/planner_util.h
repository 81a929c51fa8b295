#pragma once
/// \file Pieces shared by the planners (internal).
#include <chrono>
#include <cstdint>
#include <string>

#include "core/clock.h"
#include "core/geometry.h"
#include "map/regrasp_map.h"
#include "nlp/lgp.h"
#include "nlp/turning.h"
#include "planners/planner.h"
#include "planners/search_tree.h"

namespace regrasp::detail {

using regrasp::Clock;
using regrasp::seconds_since;

/// The goal region handed to the optimizer: the goal shrunk by 1 cm (at most to a quarter of its
/// size) so that the physics replay's small tracking errors still leave the object inside.
[[nodiscard]] Rect goal_target(const Scene& scene);

/// A square placement region of side `side` (m) around p, clipped to the object's centre bounds.
[[nodiscard]] Rect place_region(const Scene& scene, const Vec2& p, double side);

/// Where use_grasp places the object to enter map area `area` at the map's placement p (a cell
/// centre of the area): the voxel square around p. Into a goal area the square is clipped to
/// goal_target(); where p lies outside goal_target() (none of the area's cell centres does, e.g. a goal
/// area that touches the goal only along its edge) the region is goal_target() itself: a place at p
/// would leave the object in the goal area but outside the goal, and the search would repeat it.
[[nodiscard]] Rect area_place_region(const Scene& scene, const RegraspMap& map, int area, const Vec2& p);

/// The options of a second try at a segment that the physics replay refused: the densified check
/// tolerates 1 mm of corner cutting between waypoints instead of NlpOptions::penetration_tol_m
/// (2.5 mm), with up to 3 restarts (0.6 and 0.36 times the step). On a long transfer round many
/// corners a 2.5 mm cut somewhere plus the replay's contact depth passes its 5 mm limit
/// (staircase_dev_015, a 27-corner transfer: 5.1 mm; the careful solve: 1 mm).
[[nodiscard]] NlpOptions careful(NlpOptions options);

/// Prints one trace line to stderr when `on`: "[t s] what: detail".
void trace(bool on, Clock::time_point t0, const std::string& what, const std::string& detail);

/// What became of a plan the search completed.
struct Completion final {
  bool solved = false;  ///< the plan was accepted: `result` holds it
  int discarded = -1;   ///< the tree node discarded because the plan was rejected there, -1 if none
  explicit operator bool() const { return solved; }
};

/// The plan to tree node `node` followed by `last`, through PlannerOptions::validate (its slow-downs
/// first; a rejection counts FailureCause::kReplayRejected and discards the node whose segment holds
/// the rejected phase). Accepted: fills `result` (solved, plan, regrasps).
Completion complete(const Problem& problem, SearchTree& tree, int node, const std::vector<Phase>& last,
                    const PlannerOptions& options, PlanResult& result, Clock::time_point t0);

/// Runs solve_lgp from tree node `node` (once per node) and complete()s a solution.
Completion try_lgp(const Problem& problem, SearchTree& tree, int node, const LgpOptions& lgp,
                   const Termination& termination, const PlannerOptions& options, PlanResult& result,
                   Clock::time_point t0);

/// For an agent with a yaw joint only (else no call): turning_use_grasp (nlp/turning.h) from tree
/// node `node` to goal_target() with a free grasp, once per node, and complete()s a solution. The
/// unturned search holds the yaw at 0 (the 2-D map, solve_lgp), so RMP calls it where that search
/// ended without a plan and RND / RNDh at every configuration they expand: a counted, traced attempt
/// ("turning" in PlanStats::attempts; `regrasp plan` prints their count).
/// `max_nlp_solves`: turning_use_grasp's budget.
Completion try_turning(const Problem& problem, SearchTree& tree, int node, const NlpOptions& nlp,
                       const Termination& termination, const PlannerOptions& options, PlanResult& result,
                       Clock::time_point t0, int max_nlp_solves = kTurnUseGraspNlpSolves);

/// NLP solves of the one turning attempt from the start for a goal yaw that needs a turn
/// (decided_by_turning), fewer than kTurnUseGraspNlpSolves because solve_then_turn follows: on the
/// orientation dev set the start turns that found a plan used 1-5, and failed ones of 10 solves took
/// 32-59 of the 60 s.
inline constexpr int kStartTurnNlpSolves = 6;

/// Adds the configuration reached by `segment` from tree node `parent`, labelled `tag`
/// (TreeNode::tag); if its object rests in the goal, complete()s the plan to it.
Completion add_and_check_goal(const Problem& problem, SearchTree& tree, int parent, const Segment& segment,
                              int tag, const PlannerOptions& options, PlanResult& result, Clock::time_point t0);

/// Object centres closer than this rest alike (m): rests_in_tree().
inline constexpr double kSameRestM = 0.01;

/// True iff a configuration of `tree` that is not discarded has the object of `c` resting in the
/// same map area (area_at) within kSameRestM: a use_grasp that ends there made no progress (RMP's
/// FailureCause::kNoProgress). Where the agent stands does not matter: it ends at a grasp it walked
/// to round an object that barely moved, so in the same free component as before. A discarded
/// configuration does not count: the replay refused the way there, so reaching it again is news.
/// (Without the check the same NLP, re-solved from the configuration it made, looped on
/// serpentine_dev_006, one tree node and one regrasp per round: 389 regrasps.)
[[nodiscard]] bool rests_in_tree(const RegraspMap& map, const SearchTree& tree, const Config& c);

/// For an agent with a yaw joint whose goal yaw needs a turn (goal_yaw_unreachable()): the unturned
/// searches (the 2-D map, solve_lgp, use_grasp) hold the yaw and cannot meet it, so one turning attempt
/// from the start (try_turning) comes first. Returns true and fills `result` if it solved the problem or
/// the termination came first (timeout, with a line naming the turn); false otherwise, `result`
/// keeping that attempt's counts for solve_then_turn (final_turn.h), which the planners call next.
bool decided_by_turning(const Problem& problem, const NlpOptions& nlp, const Termination& termination,
                        const PlannerOptions& options, PlanResult& result, Clock::time_point t0);

/// True iff the result is known before any map or NLP, and then fills it (empty plan): infeasible with
/// goal_yaw_unreachable()'s line if the goal's yaw is out of reach, solved if the object starts in the goal.
bool decided_before_search(const Problem& problem, PlanResult& result);

/// Status and message for a search that stopped without a solution: timeout unless `exhausted`;
/// then infeasible if `no_map_path` (the regrasp map found no start-to-goal path), else exhausted. For
/// an agent that turns (`turning_agent`) no map path proves nothing (the map holds the object at its
/// start yaw): exhausted, saying so.
void finish_unsolved(const Termination& termination, bool exhausted, bool no_map_path, PlanResult& result,
                     bool turning_agent = false);

}  // namespace regrasp::detail
