#pragma once
/// \file The reference that labels generated movable problems (movable_families.h) without the
/// planner: its own exact footprint distances (rectangles and discs) and a coarse grid, no regrasp
/// map, no Bullet, no NLP. Conservative: "feasible" is a proof up to the grid (every configuration
/// on the way keeps `clearance_m` at the grid points, so at least clearance_m - step_m / 2 between
/// them); "undecided" proves nothing.
///
/// The search: the target's lane is its carry at one of four axis grasps (agent touching a side,
/// no regrasp) from start to goal with every movable removed, plus the agent's walk to that grasp;
/// the movables nearer than the clearance to the lane are the blockers. Greedily, the blocker the
/// agent reaches first (flood among walls and every movable) is carried at one of its four grasps,
/// along a grid flood of movable and agent, to the nearest grid place off the lane; a blocker
/// nobody reaches yet waits for the others. At the end the agent must reach the target's grasp.
#include <string>

#include "bench/movable_families.h"

namespace regrasp::bench {

struct ReferenceOptions final {
  double step_m = 0.04;       ///< grid spacing (m, > 0)
  double clearance_m = 0.025; ///< kept at every grid configuration (m, > step_m / 2)
};

struct ReferenceResult final {
  bool feasible = false;  ///< proven feasible (else undecided)
  int moved = 0;          ///< blockers the proof moves (each once)
  std::string why;        ///< one line: the moves, or where the proof stopped
};

/// Runs the reference on `p`. Deterministic.
[[nodiscard]] ReferenceResult reference_feasible(const MovableProblem& p, const ReferenceOptions& options = {});

}  // namespace regrasp::bench
