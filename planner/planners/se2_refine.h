#pragma once
/// \file The paper's Algorithm 3 over the SE(2) regrasp map (map/se2/se2_map.h, se2_state.h) for an
/// agent with a yaw joint: RMP's strategy where its unturned search and the one-grasp turn
/// (try_turning) found no plan. Internal to the planners.
///
/// select: the configuration of the search (the start and what this search reached) whose best map
/// state (bin of its yaw, area of its centre, a grasp the agent reaches there: reachable_grasps) is
/// closest to the goal. next: that state's shortest path up to its next regrasp or the goal, one
/// "pair" (one grasp's run of transports and turns). Before any NLP: where the path regrasps at
/// once, or the agent cannot reach the next grasp at the map's regrasp pose, that regrasp edge is
/// refuted (se2_block_edges). use_grasp: turning_segment() seeded with the map's object poses (the
/// agent at each turned with the grasp), placed within kSe2PlaceM / kSe2PlaceYawRad of the pair's end
/// (the last in goal_target() and the goal's yaw); a pair whose seed has more than kSe2PieceSteps
/// steps is split at the map's poses into place/re-pick pieces of the same grasp. update: a failed pair lowers every node of its run (se2_update), a solved one raises its
/// end; Dijkstra again, and the next path. Within kSe2RefineNlpSolves NLP solves and the Termination.
#include "planners/planner_util.h"

namespace regrasp::detail {

/// NLP solves of one SE(2)-map refinement, in all. Set on the orientation dev set (README "The SE(2)
/// map drives the refinement").
inline constexpr int kSe2RefineNlpSolves = 12;

/// The most transfer steps (turning_transfer_moves + 1) one piece of a pair gets: a longer pair is
/// split at the map's poses into place/re-pick pieces of the same grasp, of about equal steps. Set on
/// two scenes with the one-grasp turn skipped so that the SE(2) refinement runs: the first pair of
/// 23-lgp-benchmarks puzzles/sofa.g (478 poses, ~720 steps): unsplit (up to kMaxTurnTransferSteps)
/// and 400-step pieces ended at max_cpu_time (12-27 s per solve), 200 solved it in 3 pieces (4 NLP
/// solves, validated), 100 in 5; bar_corner.yaml: 200 gave 3 regrasps and 5 NLP solves, 100 gave 7
/// regrasps and 16 NLP solves (a 56-pose piece ended at max_iter). Not a dev-set constant.
inline constexpr int kSe2PieceSteps = 200;

/// A piece that ends short of the goal is placed within this square's half side (m) of the map's
/// pose, and kSe2PlaceYawRad of its yaw (rad): a resting place of the map (a cell of an area whose
/// signature holds the grasps), with the slack of a fifth of a 0.05 m voxel. As the previous attempt
/// (e3901db), not tuned.
inline constexpr double kSe2PlaceM = 0.02;
inline constexpr double kSe2PlaceYawRad = 0.05;

/// For an agent with a yaw joint only (else no call): builds the SE(2) map (counted in
/// PlanStats::map_s, traced "se2_map") and runs the refinement above from tree node `node` (whose
/// configuration must be the scene's start: the map starts there). Each pick/place is counted in
/// PlanStats::attempts as "se2_pair" and traced; the reached configurations join `tree`, and a plan
/// to the goal is complete()d (replayed): the Completion says whether it was accepted.
Completion try_se2_path(const Problem& problem, SearchTree& tree, int node, const NlpOptions& nlp,
                        const Termination& termination, const PlannerOptions& options, PlanResult& result,
                        Clock::time_point t0, int max_nlp_solves = kSe2RefineNlpSolves);

}  // namespace regrasp::detail
