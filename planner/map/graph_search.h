#pragma once
/// \file Searches on a regrasp map: edge weights (Eq. 4), Dijkstra distances to the goal
/// (`find_paths`), path extraction, the fewest regrasps (0-1 BFS), the refinement's `next` and
/// `update`. The map is immutable; everything a query changes lives in MapState.
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "map/regrasp_map.h"

namespace regrasp {

/// Mutable per-query state of a map: node scores, edge weights, and the goal distances.
struct MapState final {
  std::vector<double> phi;       ///< per node: phi(a, u), starts at RegraspMap::area_phi
  std::vector<double> weight;    ///< per edge: -log(min(phi(a, u), phi(a', u')) - eps) > 0
                                 ///< (+ RegraspMap::regrasp_weight on regrasp edges)
  std::vector<double> distance;  ///< per node: weighted distance to the nearest goal node (inf: none)
  std::vector<int> next;         ///< per node: next node on a shortest path to a goal (-1 at a goal or none)
  std::vector<char> blocked;     ///< per edge: refuted by the refinement (block_edge), weight infinite
};

/// How update() changes the phi of a node after an attempted refinement.
struct UpdateRule final {
  double success_gain = 0.5;     ///< success: phi += gain * (1 - phi)
  double failure_factor = 0.5;   ///< failure: phi *= factor, never below min_phi
  double min_phi = 2e-3;         ///< floor (must exceed the map's weight epsilon)
};

/// State with phi from the map, the weights of Eq. 4, and find_paths() already run.
[[nodiscard]] MapState make_state(const RegraspMap& map);
/// Recomputes state.weight from state.phi (all edges).
void compute_weights(const RegraspMap& map, MapState& state);
/// Dijkstra from all goal nodes at once: fills state.distance and state.next from state.weight.
void find_paths(const RegraspMap& map, MapState& state);

/// An undirected graph in compressed rows (as RegraspMap keeps its own): the entries of node n are
/// [offsets[n], offsets[n + 1]); entry i names the edge edges[i] and its other end nodes[i].
struct CsrGraph final {
  std::span<const int> offsets;  ///< size nodes + 1
  std::span<const int> edges;    ///< edge id per entry
  std::span<const int> nodes;    ///< the neighbour per entry
};
/// The compressed rows of an undirected edge list (any Edge with int members a and b, both < nodes):
/// per node its edge ids in ascending order, and the other end of each.
template <class Edge>
void build_csr(int nodes, const std::vector<Edge>& edge_list, std::vector<int>& offsets, std::vector<int>& edges,
               std::vector<int>& others) {
  offsets.assign(static_cast<size_t>(nodes) + 1, 0);
  for (const auto& e : edge_list) { ++offsets[e.a + 1]; ++offsets[e.b + 1]; }
  for (int n = 0; n < nodes; ++n) offsets[n + 1] += offsets[n];
  edges.resize(offsets[nodes]);
  others.resize(offsets[nodes]);
  std::vector<int> fill(offsets.begin(), offsets.end() - 1);
  for (int e = 0; e < static_cast<int>(edge_list.size()); ++e) {
    const Edge& edge = edge_list[e];
    others[fill[edge.a]] = edge.b;
    edges[fill[edge.a]++] = e;
    others[fill[edge.b]] = edge.a;
    edges[fill[edge.b]++] = e;
  }
}
/// Multi-source Dijkstra with edge weights `weight` (>= 0, +inf: no edge): distance[n] the smallest
/// sum of weights from n to a source, next[n] the neighbour on that path (-1 at a source or if none).
/// Ties pop by node id, so the result is deterministic. find_paths() is this on a map's graph.
void dijkstra(const CsrGraph& graph, std::span<const double> weight, std::span<const int> sources,
              std::vector<double>& distance, std::vector<int>& next);
/// The phi after one attempted refinement under `rule` (raised on success, lowered on failure;
/// not yet clamped): what update() sets. The SE(2) map's refinement (map/se2/se2_state.h) uses it too.
[[nodiscard]] double updated_phi(double phi, bool succeeded, const UpdateRule& rule = {});
/// Adjusts the phi of `node` (raise on success, lower on failure), recomputes the weights of its
/// edges and reruns find_paths().
void update(const RegraspMap& map, MapState& state, int node, bool succeeded, const UpdateRule& rule = {});
/// Sets the phi of `node` (clamped to [min_phi, 1]), recomputes its edge weights and find_paths().
void set_phi(const RegraspMap& map, MapState& state, int node, double phi, const UpdateRule& rule = {});

/// Removes the edge between the nodes of each pair from every later path (weight infinite: a
/// refinement found the connection impossible, e.g. a regrasp the agent cannot walk round the object
/// for) and reruns find_paths() once. Pairs that share no edge are ignored.
void block_edges(const RegraspMap& map, MapState& state, const std::vector<std::pair<int, int>>& pairs);

/// Start node with the smallest goal distance, or -1 if no start node reaches a goal.
[[nodiscard]] int best_start_node(const RegraspMap& map, const MapState& state);
/// Node sequence from `node` to a goal node along state.next (empty if the goal is unreachable).
[[nodiscard]] std::vector<int> path_to_goal(const RegraspMap& map, const MapState& state, int node);
/// Number of regrasp edges along a node path.
[[nodiscard]] int count_regrasps(const RegraspMap& map, const std::vector<int>& path);
/// Fewest regrasp edges over all start-to-goal paths (0-1 BFS: regrasp 1, transport 0); -1 if none.
[[nodiscard]] int min_regrasps(const RegraspMap& map);
/// Per node: 1 iff a goal node is reachable from it by transport edges alone (no regrasp): the map
/// believes one pick/place can finish from there.
[[nodiscard]] std::vector<char> regrasp_free_to_goal(const RegraspMap& map);

/// One leg of a regrasp sequence: the object carried with one grasp through `areas`, then placed at
/// `place` (a regrasp placement, or a goal placement for the last leg).
struct RegraspLeg final {
  int grasp = 0;           ///< anchor index k
  std::vector<int> areas;  ///< areas crossed, in order (the last is where it is placed)
  std::vector<int> nodes;  ///< the path's nodes of this leg
  Vec2 place{0.0, 0.0};    ///< object centre at the end of the leg (m), RegraspMap::placement()
};
/// Splits a node path into legs at its regrasp edges. The last leg's place lies inside `goal` if
/// any cell of its area does.
[[nodiscard]] std::vector<RegraspLeg> regrasp_legs(const RegraspMap& map, const std::vector<int>& path,
                                                   const Rect& goal);

/// Object route of a leg (m): `from`, then the cell centres of a shortest 4-connected cell path
/// through the leg's areas (linked cells only, RegraspMap::links) from the cell nearest `from` in the
/// leg's first area to the cell of leg.place. Just {from, leg.place} if the areas do not connect.
[[nodiscard]] std::vector<Vec2> leg_route(const RegraspMap& map, const RegraspLeg& leg, const Vec2& from);

/// The refinement's next(M, (a, u)): following the shortest path from `node`, the node reached
/// within one regrasp: an optional regrasp at the start, then transport edges with one grasp up to
/// the last node before the next regrasp (or the goal). -1 if the goal is unreachable from node.
[[nodiscard]] int next_node(const RegraspMap& map, const MapState& state, int node);
/// Every node reachable from `node` with at most one regrasp (in node's area) followed by transport
/// with that grasp, finite goal distance only, sorted by goal distance (then id). Alternatives to
/// next_node() after a failure.
[[nodiscard]] std::vector<int> one_regrasp_candidates(const RegraspMap& map, const MapState& state, int node);

}  // namespace regrasp
