/// \file The SE(2) map's search state and update (see se2_state.h).
#include "map/se2/se2_state.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

namespace regrasp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double epsilon(const Se2Map& map) { return map.bins.empty() ? 0.0 : map.bins.front().weight_epsilon; }

double penalty(const Se2Map& map, const Se2State& state, int n) {
  const double eps = epsilon(map);
  return std::max(0.0, std::log((map.phi[n] - eps) / (state.phi[n] - eps)));
}

double weight_of(const Se2Map& map, const Se2State& state, int e) {
  if (state.blocked[e]) return kInf;
  const Se2Edge& edge = map.edges[e];
  return edge.weight + std::max(penalty(map, state, edge.a), penalty(map, state, edge.b));
}

void search(const Se2Map& map, Se2State& state) {
  dijkstra({map.adjacency_offsets, map.adjacency, map.adjacency_nodes}, state.weight, map.goal_nodes, state.distance,
           state.next);
}

}  // namespace

Se2State make_se2_state(const Se2Map& map) {
  Se2State s;
  s.phi = map.phi;
  s.blocked.assign(map.edges.size(), 0);
  s.weight.resize(map.edges.size());
  for (size_t e = 0; e < map.edges.size(); ++e) s.weight[e] = map.edges[e].weight;
  search(map, s);
  return s;
}

void se2_update(const Se2Map& map, Se2State& state, const std::vector<int>& nodes, bool succeeded,
                const UpdateRule& rule) {
  if (!(rule.min_phi > epsilon(map))) throw InputError("se2 map: update rule min_phi must exceed the weight epsilon");
  std::vector<int> done;
  for (const int n : nodes) {
    if (n < 0 || n >= static_cast<int>(map.nodes.size()))
      throw InputError("se2 map: se2_update: node " + std::to_string(n) + " out of range");
    if (std::find(done.begin(), done.end(), n) != done.end()) continue;
    done.push_back(n);
    state.phi[n] = std::clamp(updated_phi(state.phi[n], succeeded, rule), rule.min_phi, 1.0);
  }
  for (const int n : done)
    for (int i = map.adjacency_offsets[n]; i < map.adjacency_offsets[n + 1]; ++i)
      state.weight[map.adjacency[i]] = weight_of(map, state, map.adjacency[i]);
  search(map, state);
}

void se2_block_edges(const Se2Map& map, Se2State& state, const std::vector<std::pair<int, int>>& pairs) {
  bool changed = false;
  for (const auto& [a, b] : pairs) {
    if (a < 0 || a >= static_cast<int>(map.nodes.size())) continue;
    for (int i = map.adjacency_offsets[a]; i < map.adjacency_offsets[a + 1]; ++i) {
      const int e = map.adjacency[i];
      if (map.adjacency_nodes[i] != b || state.blocked[e]) continue;
      state.blocked[e] = 1;
      state.weight[e] = kInf;
      changed = true;
    }
  }
  if (changed) search(map, state);
}

std::vector<int> se2_path_from(const Se2State& state, int node) {
  std::vector<int> path;
  if (node < 0 || !std::isfinite(state.distance[node])) return path;
  for (int n = node; n >= 0; n = state.next[n]) path.push_back(n);
  return path;
}

int se2_edge_between(const Se2Map& map, const Se2State& state, int a, int b) {
  int best = -1;
  for (int i = map.adjacency_offsets[a]; i < map.adjacency_offsets[a + 1]; ++i)
    if (map.adjacency_nodes[i] == b && std::isfinite(state.weight[map.adjacency[i]]) &&
        (best < 0 || state.weight[map.adjacency[i]] < state.weight[best]))
      best = map.adjacency[i];
  return best;
}

}  // namespace regrasp
