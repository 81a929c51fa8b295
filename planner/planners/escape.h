#pragma once
/// \file The agent's way out when movables shut it in (issue 15; SeGMan's four-blocks, wall-hard,
/// lock). No blocker round such an agent can be carried far enough to be parked, but a few short
/// moves can open a gap. A best-first search over such moves on a grid of agent centres: a move
/// carries one movable in a straight line (one of 8 directions, whole cells) with the agent at a cell
/// of its region next to it, both keeping a clearance from everything else all the way; the search
/// ends when the agent's region reaches a cell next to the wanted object (the one it must pick next).
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/scene.h"
#include "nlp/lgp.h"

namespace regrasp {

/// One move of a way out: movable `movable` carried in a straight line to `to`, the agent holding it
/// at `p_OA` (agent centre minus the movable's centre; about touching). Lengths in metres, world frame.
struct EscapeMove final {
  int movable = -1;      ///< index into Scene::movables
  Vec2 p_OA{0.0, 0.0};
  Vec2 to{0.0, 0.0};     ///< the movable's centre at the end
  /// The move is as long as a move goes (max_shift_m, to one cell of the search's grid): nothing
  /// stopped the movable, the agent or the bounds before.
  bool unstopped = false;
};

/// Options of the search. Lengths in metres.
struct EscapeOptions final {
  /// Grid of agent centres (> 0; coarser in scenes larger than 5 x 5 m: 250000 cells at most); moves
  /// are whole cells.
  double cell_m = 0.01;
  /// The agent keeps this from every obstacle, and a carried movable from every other one, along
  /// the search's moves and in its regions (the optimizer's narrow margin, 4 mm, and 2 mm slack).
  double clearance_m = 0.006;
  /// A carried movable keeps this from the walls and the other movables (m): the optimizer's
  /// comfort margin, which it keeps where it can; a move that needs less is left to the optimizer.
  double object_clearance_m = 0.013;
  /// The agent is out when its region reaches the wanted object keeping this (m): the comfort margin.
  double out_clearance_m = 0.013;
  double max_shift_m = 1.0;    ///< longest move along each axis (> 0; a diagonal one is up to sqrt 2 as long)
  int max_moves = 6;           ///< longest sequence (>= 1)
  int max_expansions = 5000;     ///< states expanded before the search gives up (>= 1)
  /// The agent is shut in when it cannot reach the wanted object and its region (every movable an
  /// obstacle) is smaller than this fraction of its region with the movables removed.
  double shut_in_fraction = 0.25;
};

/// What escape_moves() found: `moves` in order (empty and found = false when none within the limits).
struct EscapePlan final {
  bool shut_in = false;    ///< the agent was shut in (else no search ran and `moves` is empty)
  bool found = false;      ///< `moves` opens the way (the agent's region then reaches `wanted`)
  std::vector<EscapeMove> moves;
  int expansions = 0;      ///< states expanded
};

/// How far the agent at `p_WA` walks (m, 4-connected grid path on the search's grid, every movable
/// an obstacle where `at` puts it, clearance_m kept) to a cell next to each body: element 0 the
/// target, element 1 + i Scene::movables[i]; infinite where its region does not reach that body.
/// The grid reasoning of the blocker search (blockers.h): which blocker the agent can clear next,
/// and whether a parking place cuts it off. Deterministic.
[[nodiscard]] std::vector<double> agent_reach(const Scene& scene, const Arrangement& at, const Vec2& p_WA,
                                              const EscapeOptions& options);
/// agent_reach() and, from the same flood, whether each of `points` lies in the agent's region
/// (its nearest free cell within 3 cm does; 1 or 0 in `in_region`, resized to points.size()).
[[nodiscard]] std::vector<double> agent_reach(const Scene& scene, const Arrangement& at, const Vec2& p_WA,
                                              const EscapeOptions& options, const std::vector<Vec2>& points,
                                              std::vector<std::uint8_t>& in_region);

/// Whether the agent at `p_WA` is shut in away from the movable `wanted` (the target's or a
/// movable's name) among the static obstacles and every movable where `at` puts them, and if so a
/// sequence of at most max_moves moves of the movables not in `fixed` (and not `wanted`) after which
/// its region reaches a cell next to `wanted`: best first by the walls-only distance from the region
/// to `wanted`, then by fewer moves. The test of being shut in relaxes the clearance by half a cell
/// diagonal (a necessary condition for a way): a scene the planners solve today is left alone.
/// Moves within 1 cm of one in `avoid` (same movable, same end; e.g. one whose NLP failed) are not
/// tried. Deterministic; stops at `deadline`. Throws std::invalid_argument for an unknown `wanted`.
[[nodiscard]] EscapePlan escape_moves(const Scene& scene, const Arrangement& at, const Vec2& p_WA,
                                      const std::string& wanted, const std::set<std::string>& fixed,
                                      const EscapeOptions& options, Deadline deadline,
                                      const std::vector<EscapeMove>& avoid = {});

}  // namespace regrasp
