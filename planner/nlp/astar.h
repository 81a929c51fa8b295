#pragma once
/// \file Best-first (A*) search over nodes named by integer keys: the search of grid_path() and of the
/// turning seed's (cell, yaw) grid (turning.cpp). Internal to regrasp::nlp.
#include <chrono>
#include <functional>
#include <queue>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace regrasp::nlp {

/// The cheapest path of keys from `start` to `goal` (both included), empty if none was found within
/// `max_expansions` expanded nodes or by `deadline` (checked every 512 expansions).
/// `expand(u, relax)` calls relax(v, cost) for every neighbour v of u (cost > 0); `heuristic(v)` is
/// the A* estimate of the cost from v to the goal. Ties are broken by the smaller key. Memory grows
/// with the nodes touched. If `component` is set and the search ends without the goal because no open
/// node is left (not by the budget or the deadline), it receives every key reached from `start`: no
/// goal outside it can be reached. If `expanded` is set, it receives the nodes expanded.
template <class Expand, class Heuristic>
std::vector<long long> astar(long long start, long long goal, Expand&& expand, Heuristic&& heuristic,
                             int max_expansions, std::chrono::steady_clock::time_point deadline,
                             std::unordered_set<long long>* component = nullptr, int* expanded = nullptr) {
  struct Node {
    double cost = 1e300;
    long long parent = -1;
    bool closed = false;
  };
  std::unordered_map<long long, Node> nodes;
  using Item = std::pair<double, long long>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  nodes[start].cost = 0.0;
  open.emplace(heuristic(start), start);
  int expansions = 0;
  bool found = false;
  while (!open.empty()) {
    const long long u = open.top().second;
    open.pop();
    Node& nu = nodes[u];
    if (nu.closed) continue;
    nu.closed = true;
    if (u == goal) { found = true; break; }
    if (++expansions > max_expansions) break;
    if (expansions % 512 == 0 && std::chrono::steady_clock::now() >= deadline) break;
    const double cu = nu.cost;
    expand(u, [&](long long v, double step) {
      const double c = cu + step;
      Node& nv = nodes[v];
      if (c < nv.cost) {
        nv.cost = c;
        nv.parent = u;
        open.emplace(c + heuristic(v), v);
      }
    });
  }
  if (expanded != nullptr) *expanded = expansions;
  if (!found) {
    if (component != nullptr && open.empty()) {
      component->clear();
      for (const auto& [key, node] : nodes)
        if (node.closed) component->insert(key);
    }
    return {};
  }
  std::vector<long long> path;
  for (long long v = goal; v >= 0; v = nodes[v].parent) path.push_back(v);
  return {path.rbegin(), path.rend()};
}

}  // namespace regrasp::nlp
