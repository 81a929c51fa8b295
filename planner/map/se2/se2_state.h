#pragma once
/// \file The refinement's view of an SE(2) regrasp map (the paper's Algorithm 3 over se2_map.h): node
/// scores that attempted refinements lower or raise (graph_search.h's UpdateRule and updated_phi(), as
/// the 2-D map's update()), the edge weights they imply, refuted edges, and Dijkstra's goal distances.
/// The map stays immutable; everything a refinement changes lives here (as MapState for the 2-D map).
#include <utility>
#include <vector>

#include "map/graph_search.h"
#include "map/se2/se2_map.h"

namespace regrasp {

/// Mutable search state of an Se2Map.
struct Se2State final {
  std::vector<double> phi;       ///< per node: its score, starts at Se2Map::phi, in [UpdateRule::min_phi, 1]
  /// Per edge: Se2Edge::weight (Eq. 4 of the map's cells, plus the regrasp or turn weight) plus the
  /// larger penalty of its two ends, a node's penalty being max(0, log((phi_map - eps) / (phi - eps)))
  /// (0 until a failure lowers it; one failure at the default rule adds ~log 2 = 0.69, as the 2-D
  /// map's -log(phi - eps) rises by it where phi >> eps). Infinite once blocked.
  std::vector<double> weight;
  std::vector<char> blocked;     ///< per edge: refuted by the refinement (se2_block_edges)
  std::vector<double> distance;  ///< per node: weighted distance to the nearest goal node (inf: none)
  std::vector<int> next;         ///< per node: next node towards the goal (-1: goal or none)
};

/// The state of a fresh map: the map's phi and weights, so distance and next equal Se2Map's own.
[[nodiscard]] Se2State make_se2_state(const Se2Map& map);

/// update(M, u, a, succ) for each of `nodes` (each once, ids of `map`): phi to updated_phi() clamped
/// to [rule.min_phi, 1], the weights of their edges recomputed, then one Dijkstra. Throws InputError
/// for a node id out of range.
void se2_update(const Se2Map& map, Se2State& state, const std::vector<int>& nodes, bool succeeded,
                const UpdateRule& rule = {});

/// Removes every edge between the nodes of each pair from later paths (weight infinite: e.g. a
/// regrasp whose next grasp the agent cannot walk to), then one Dijkstra. Pairs without an edge are
/// ignored.
void se2_block_edges(const Se2Map& map, Se2State& state, const std::vector<std::pair<int, int>>& pairs);

/// Node path from `node` to a goal node along state.next (empty if the goal is unreachable).
[[nodiscard]] std::vector<int> se2_path_from(const Se2State& state, int node);

/// The lightest edge between adjacent nodes a and b under the state's weights (-1: none or all blocked).
[[nodiscard]] int se2_edge_between(const Se2Map& map, const Se2State& state, int a, int b);

}  // namespace regrasp
