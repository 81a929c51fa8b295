#pragma once
/// \file Plan shortening after the search (the `shortcut` addition of the RMP family).
///
/// The first map level with a path is often coarse: its cells miss the grasps that would carry the
/// object on round a corner, so the plan regrasps where one grasp would do (serpentine_dev_005: 28
/// regrasps where 1 suffices). shorten() carries the object farther with each step's grasp where
/// the plan's own object path allows it, re-solves the steps after a shortcut, and keeps the
/// shorter plan only if it passes the validation (the physics replay) too.
#include <vector>

#include "core/plan.h"
#include "nlp/lgp.h"
#include "planners/planner.h"
#include "planners/planner_util.h"

namespace regrasp::detail {

/// One pick/place of a plan: its phases (the transits before one transfer, then the transfer; times
/// from 0), the transfer's grasp p_OA (m) and the configuration at its end.
struct PlanStep final {
  std::vector<Phase> phases;
  Vec2 grasp{0.0, 0.0};
  Config end;
};

/// The steps of `plan` in order; a transit after the last transfer joins the last step. Empty if
/// the plan has no transfer.
[[nodiscard]] std::vector<PlanStep> plan_steps(const Plan& plan);

/// A shortcut to try: carry the object from where a step starts to the end of step `to` with `grasp`
/// (p_OA, m).
struct Shortcut final {
  int to = -1;
  Vec2 grasp{0.0, 0.0};
};

/// The shortcuts from step i of `steps` (object and agent at `from`), in the order shorten() tries
/// them. Per grasp (the step's own first, then `anchors`) that the agent may walk to, every later
/// step end its flood reaches at NlpOptions::min_margin_m on 2.5 cm cells (what a grid seed path
/// would find); all by distance, farthest first (the own grasp first among equals), so that a
/// nearer end is tried when a farther one fails. Before them, if a flood with the test relaxed by a
/// cell's half diagonal (a passage the seed path's finer grids may still thread) reaches farther
/// than any of those, its farthest: a long shot worth one try. Grasps that reach no later end are
/// left out.
[[nodiscard]] std::vector<Shortcut> shortcuts_from(const Problem& problem, const std::vector<PlanStep>& steps, int i,
                                                   const Config& from, const std::vector<Vec2>& anchors,
                                                   const NlpOptions& nlp, Deadline deadline);

/// Shortens the solved `result` (from the scene's start) in rounds, each a forward pass over the
/// steps of the plan the round before left: from step i, shortcuts_from()'s candidates in turn,
/// until two per step ran NLPs (those that fail before any NLP, tenths of a second each, count only
/// towards a cap of eight): use_grasp picks with the candidate's grasp as anchor and places within
/// 2 mm of the end of step j (into the goal for the last), provided the agent may walk on from
/// there to the grasp of step j + 1 (transit_seed_exists). A shortcut (end, grasp) that failed is
/// not tried again, in this round or a later one. A step no shortcut replaced is the plan's own
/// until the first shortcut, re-solved by use_grasp after it (the agent stands elsewhere), again
/// within 2 mm of the plan's rest so that the steps after it start where the plan's did. The new
/// plan replaces result.plan only if it passes PlannerOptions::validate (complete(), slow-downs
/// included). A shortcut refused there is solved once more with careful() options, then banned (at
/// once if a step after it cannot be re-solved), and the pass repeated: at most three passes per
/// round, each reusing the segments of the one before. A round that shortened the plan is followed
/// by another (at most three rounds) while `budget_end` is ahead. Shortcuts start until
/// `budget_end` (careful retries, and those an earlier pass solved, until as long again after it)
/// and may run as long again, never past termination.deadline; re-solves and the validation go on
/// to it. Once termination.cancel reads true, no further shortcut, re-solve or pass starts (one under
/// way finishes). By then `result` holds its own plan or the shortest one validated.
/// Sets result.stats.regrasps_before_shortcut, adds the NLP solves, and the time to shortcut_s.
void shorten(const Problem& problem, const std::vector<Vec2>& anchors, const NlpOptions& nlp,
             const PlannerOptions& options, Deadline budget_end,
             const Termination& termination, PlanResult& result, Clock::time_point t0);

}  // namespace regrasp::detail
