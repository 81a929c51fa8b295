#pragma once
/// \file Which movable goes where, in which order (issue 29 item 2): an A* search over sequences of
/// moves (one movable carried to one parking place) on an abstraction of the scene, after Stilman's
/// navigation among movable obstacles: the free space the agent reaches and the movables it can
/// carry from there, the target's route (its relaxed plan with every movable removed: the regrasp
/// map's heuristic for the target's own way) as what must be cleared.
///
/// What it does: best first by f = g + h, g the moves so far, h the movables still on the route (each
/// must move at least once: h never overestimates, so the first skeleton found has the fewest moves
/// the abstraction allows, and no movable moves twice unless every shorter order fails in it). Ties:
/// deeper first, then less carrying, then the order of creation. Children are made lazily, one
/// movable at a time (partial expansion): a movable off the route is carried only when every
/// cheaper order has failed, and its places are listed only then. A state is expanded once (states
/// equal up to 1 cm per movable and the agent's 25 cm cell are one).
///
/// Guarantees: deterministic (no randomness, no clock); bounded by max_expansions and
/// max_generations (model calls), not by wall time; complete over orders and the model's places up
/// to those bounds and max_moves: if a sequence of at most max_moves moves reaches a goal state of
/// the model, and the bounds are not reached first, one with the fewest moves is returned.
/// tests/planner/planners/namo checks this against a brute force over small instances.
#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace regrasp::namo {

/// A state of the abstraction: where each movable rests (Scene::movables order) and the agent (m).
struct State final {
  std::vector<Vec2> p_WM;
  Vec2 p_WA{0.0, 0.0};
};

/// One move of a skeleton: movable `movable` carried to `to` (its centre, m), the agent ending at
/// `p_WA` (beside it, at the grasp the model chose); `cost_m` how far it is carried on the grid.
struct Move final {
  int movable = -1;
  Vec2 to{0.0, 0.0};
  Vec2 p_WA{0.0, 0.0};
  double cost_m = 0.0;
};

/// What a state is, as the model sees it (computed once per expanded state).
struct Facts final {
  std::vector<int> blocking;  ///< movables on the target's route, ascending
  bool target_reached = false;  ///< the agent's region reaches the target
  std::vector<int> movers;    ///< movables the agent can take hold of, ascending
};

/// The abstraction the search runs on. Contract: every Move that moves() returns puts its movable
/// off the route (it is not in the child's `blocking`); `blocking` depends on each movable's own
/// place only. A goal state: nothing blocking and the target reached.
class Model {
 public:
  virtual ~Model() = default;
  [[nodiscard]] virtual Facts facts(const State& s) = 0;
  /// The places `movable` can be carried to from `s`, cheapest first.
  [[nodiscard]] virtual std::vector<Move> moves(const State& s, int movable) = 0;
};

struct SearchOptions final {
  /// States expanded (facts() calls) before the search gives up (>= 1).
  int max_expansions = 400;
  /// moves() calls before the search gives up (>= 1).
  int max_generations = 400;
  int max_moves = 16;  ///< longest skeleton (>= 1)
};

/// A skeleton of moves, or why there is none.
struct Skeleton final {
  bool found = false;
  std::vector<Move> moves;  ///< in order (empty and found: the start state is a goal)
  int expansions = 0;
  int generations = 0;
  /// Not found: "no order" (the abstraction has none within max_moves) or "budget" (a bound hit).
  std::string why;
};

/// Runs the search from `start`. Deterministic.
[[nodiscard]] Skeleton search(Model& model, const State& start, const SearchOptions& options = {});

}  // namespace regrasp::namo
