#pragma once
/// \file A goal yaw that needs a turn, for an agent with a yaw joint, where the one turning pick/place
/// from the start (decided_by_turning) found none: the planner's search towards the goal's position,
/// then a turning pick/place that meets the goal's yaw (issue 30). Internal to the planners.
#include <cstddef>

#include "planners/planner_util.h"

namespace regrasp::detail {

/// The configuration after the first `phases` phases of `plan` from `start`: the agent at the last
/// waypoint (its yaw too), the target where its last transfer left it (core/carried_pose.h; transfers
/// of other movables do not move it).
[[nodiscard]] Config config_after(const Scene& scene, const Plan& plan, std::size_t phases, Config start);

/// `planner` on the scene without its goal yaw (so it plans towards the goal's position as for any
/// scene, turning only where its own search does), then turning_use_grasp into goal_target() meeting
/// the goal's yaw: from the plan's end, else from before each of its last transfers (re-solved
/// turning), the last first. The plan to there plus the turn is complete()d, so PlannerOptions::validate judges it
/// on the real scene. `before` holds the counts of the failed turn from the start; they are kept.
/// Unsolved: the relaxed search's status and reason, or exhausted naming the yaw reached (never
/// infeasible: none of this proves that no turn exists). Every turning call is counted and traced
/// ("turning").
[[nodiscard]] PlanResult solve_then_turn(Planner& planner, const Problem& problem, const Termination& termination,
                                         const NlpOptions& nlp, const PlannerOptions& options, PlanResult before,
                                         Clock::time_point t0);

}  // namespace regrasp::detail
