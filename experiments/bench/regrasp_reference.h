#pragma once
/// \file The planner-independent reference of the generality families (issue 33 item 2): an exhaustive
/// search over object positions on a grid and a fixed set of grasps, with the agent's walk round the
/// resting object at every regrasp. It uses neither the regrasp map nor the collision library nor an
/// NLP: its own exact distances between axis-aligned boxes and discs (every body of these families is
/// made of axis-aligned boxes and discs, and the object never turns: a 2-DoF agent).
///
/// What a way found proves (a continuous motion in the planner's clearance model, not only a grid
/// path): the object's origin moves on grid nodes (spacing `step`) along axis-parallel edges; at every
/// point of every edge the object's parts and the agent disc keep `clearance` from every wall and stay
/// inside the bounds (checked exactly on the swept shapes: an axis-parallel sweep of a box is a box, of
/// a disc a capsule, so no half-edge margin is needed). The agent holds one of the fixed grasps
/// (touching the object: the middle and quarter points of every box side, every box corner along its
/// diagonal, 8 points round a disc, those whose disc overlaps the object dropped) while it carries. A regrasp at a node: the agent walks on
/// the same grid from the old grasp to the new one, every node and edge keeping `clearance` from the
/// walls and from the resting object, joined to the grasps (touching) by straight segments checked
/// exactly. The walk is searched within a cell budget (a local flood round the object), so a regrasp
/// that needs a longer walk may be missed. Finding no way proves nothing (the grid, the fixed grasps,
/// the budget are conservative): such a candidate is undecided, never called infeasible.
#include <string>

namespace regrasp::bench {

struct FamilyProblem;  // bench/scene_families.h

/// Options of the reference search. Defaults set on the generality dev set (README, "A reference
/// search for the generality sets"): budgets cut 5x from 20000 cells / stride 3 with the same verdicts
/// and regrasp counts on its first 5 problems per family.
struct RegraspReferenceOptions final {
  /// Grid spacing of object and agent (m), (0, 0.1]. A passage is found when its feasible interval for
  /// the body's reference point is at least `step` wide: the grid families leave the agent >= 2.2 cm
  /// (corridor >= 1.15 x 2r, r >= 0.1 m, less 2 x 4 mm); reference_options() lowers it for the slot
  /// family's detour gaps (1.2 cm at c = 1 cm).
  double step = 0.02;
  /// Clearance every body keeps from the walls, and the walking agent from the resting object (m),
  /// >= 0: 4 mm, the map's and the narrow-passage NLP's margin (planner/core/clearance.h).
  double clearance = 0.004;
  /// Agent grid cells one regrasp flood may visit (>= 1): the walk round the object at a regrasp (6000:
  /// 2.4 m^2 at 2 cm). A flood ends early once every grasp it could join is joined.
  long regrasp_cells = 6000;
  /// A regrasp is tried at the nodes (i, j) with i + j a multiple of this (>= 1): every row and column
  /// of the grid gets one every `regrasp_stride` nodes, so a narrow passage along either axis has them.
  int regrasp_stride = 8;
  /// Search states (node, grasp) popped before the search gives up undecided (>= 1).
  long max_states = 30000000;
};

/// What the reference found.
struct RegraspReferenceResult final {
  bool found = false;
  int regrasps = -1;    ///< regrasps of the way found (the fewest within the search's grid and grasps)
  long states = 0;      ///< (node, grasp) states popped
  long floods = 0;      ///< regrasp floods run
  std::string why;      ///< one line
};

/// Searches `p` (a generality family problem: box, stick, cylinder or L object, box walls, the 2-DoF
/// disc agent) for a way of the object's origin into the goal. Deterministic. Throws InputError if the
/// problem is outside what it models (a turned object or goal yaw).
[[nodiscard]] RegraspReferenceResult regrasp_reference(const FamilyProblem& p, const RegraspReferenceOptions& o = {});

}  // namespace regrasp::bench
