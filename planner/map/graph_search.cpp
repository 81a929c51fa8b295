/// \file Dijkstra, 0-1 BFS and the refinement queries on a regrasp map (see graph_search.h).
#include "map/graph_search.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>

#include "core/error.h"

namespace regrasp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double weight_of(const RegraspMap& map, const MapState& state, int e) {
  if (!state.blocked.empty() && state.blocked[static_cast<size_t>(e)]) return kInf;
  const MapEdge& edge = map.edges[e];
  return -std::log(std::min(state.phi[edge.a], state.phi[edge.b]) - map.weight_epsilon) +
         (edge.regrasp ? map.regrasp_weight : 0.0);
}

void check_node(const RegraspMap& map, int node, const char* what) {
  if (node < 0 || node >= static_cast<int>(map.nodes.size()))
    throw InputError(std::string("map: ") + what + ": node " + std::to_string(node) + " is not in [0, " +
                     std::to_string(map.nodes.size()) + ")");
}

void reweigh_node(const RegraspMap& map, MapState& state, int node) {
  for (int i = map.adjacency_offsets[node]; i < map.adjacency_offsets[node + 1]; ++i)
    state.weight[map.adjacency[i]] = weight_of(map, state, map.adjacency[i]);
}

}  // namespace

MapState make_state(const RegraspMap& map) {
  MapState s;
  s.phi.resize(map.nodes.size());
  for (size_t n = 0; n < map.nodes.size(); ++n) s.phi[n] = map.area_phi(map.nodes[n].area, map.nodes[n].grasp);
  compute_weights(map, s);
  find_paths(map, s);
  return s;
}

void compute_weights(const RegraspMap& map, MapState& state) {
  // -log(min(phi, phi') - eps) is -log(phi_n - eps) of the endpoint n with the smaller phi: one
  // logarithm per node instead of one per edge, the same values bit for bit.
  std::vector<double> node_log(state.phi.size());
  for (size_t n = 0; n < state.phi.size(); ++n) node_log[n] = -std::log(state.phi[n] - map.weight_epsilon);
  state.weight.resize(map.edges.size());
  for (size_t e = 0; e < map.edges.size(); ++e) {
    const MapEdge& edge = map.edges[e];
    if (!state.blocked.empty() && state.blocked[e]) {
      state.weight[e] = kInf;
      continue;
    }
    const int low = state.phi[edge.b] < state.phi[edge.a] ? edge.b : edge.a;  // std::min(phi_a, phi_b)
    state.weight[e] = node_log[low] + (edge.regrasp ? map.regrasp_weight : 0.0);
  }
}

/// Binary min-heap of node ids keyed by (distance, id) with decrease-key: it pops the nodes in the
/// same order as a std::priority_queue of (distance, id) pairs with stale entries skipped.
class NodeHeap final {
 public:
  NodeHeap(const std::vector<double>& key, int nodes) : key_(key), pos_(nodes, -1) {}
  [[nodiscard]] bool empty() const { return heap_.empty(); }
  /// Inserts n, or moves it up after its key fell.
  void push_or_decrease(int n) {
    if (pos_[n] < 0) {
      pos_[n] = static_cast<int>(heap_.size());
      heap_.push_back(n);
    }
    up(pos_[n]);
  }
  int pop() {
    const int top = heap_.front();
    pos_[top] = -2;
    const int last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_.front() = last;
      pos_[last] = 0;
      down(0);
    }
    return top;
  }

 private:
  [[nodiscard]] bool less(int a, int b) const { return key_[a] < key_[b] || (key_[a] == key_[b] && a < b); }
  void place(int i, int n) { heap_[i] = n; pos_[n] = i; }
  void up(int i) {
    const int n = heap_[i];
    while (i > 0 && less(n, heap_[(i - 1) / 2])) { place(i, heap_[(i - 1) / 2]); i = (i - 1) / 2; }
    place(i, n);
  }
  void down(int i) {
    const int n = heap_[i], size = static_cast<int>(heap_.size());
    for (int c = 2 * i + 1; c < size; c = 2 * i + 1) {
      if (c + 1 < size && less(heap_[c + 1], heap_[c])) ++c;
      if (!less(heap_[c], n)) break;
      place(i, heap_[c]);
      i = c;
    }
    place(i, n);
  }
  const std::vector<double>& key_;
  std::vector<int> pos_;  ///< index in heap_, -1 never pushed, -2 popped
  std::vector<int> heap_;
};

void dijkstra(const CsrGraph& graph, std::span<const double> weight, std::span<const int> sources,
              std::vector<double>& distance, std::vector<int>& next) {
  const int N = static_cast<int>(graph.offsets.size()) - 1;
  distance.assign(N, kInf);
  next.assign(N, -1);
  NodeHeap heap(distance, N);
  for (int g : sources) {
    distance[g] = 0.0;
    heap.push_or_decrease(g);
  }
  while (!heap.empty()) {
    const int n = heap.pop();
    const double d = distance[n];
    for (int i = graph.offsets[n]; i < graph.offsets[n + 1]; ++i) {
      const int m = graph.nodes[i];
      const double dm = d + weight[graph.edges[i]];
      if (dm < distance[m]) {
        distance[m] = dm;
        next[m] = n;
        heap.push_or_decrease(m);
      }
    }
  }
}

void find_paths(const RegraspMap& map, MapState& state) {
  dijkstra({map.adjacency_offsets, map.adjacency, map.adjacency_nodes}, state.weight, map.goal_nodes, state.distance,
           state.next);
}

void set_phi(const RegraspMap& map, MapState& state, int node, double phi, const UpdateRule& rule) {
  check_node(map, node, "set_phi");
  if (!(rule.min_phi > map.weight_epsilon))
    throw InputError("map: update rule min_phi must exceed the weight epsilon");
  state.phi[node] = std::clamp(phi, rule.min_phi, 1.0);
  reweigh_node(map, state, node);
  find_paths(map, state);
}

double updated_phi(double phi, bool succeeded, const UpdateRule& rule) {
  return succeeded ? phi + rule.success_gain * (1.0 - phi) : phi * rule.failure_factor;
}

void update(const RegraspMap& map, MapState& state, int node, bool succeeded, const UpdateRule& rule) {
  check_node(map, node, "update");
  set_phi(map, state, node, updated_phi(state.phi[node], succeeded, rule), rule);
}

void block_edges(const RegraspMap& map, MapState& state, const std::vector<std::pair<int, int>>& pairs) {
  state.blocked.resize(map.edges.size(), 0);
  bool changed = false;
  for (const auto& [a, b] : pairs) {
    check_node(map, a, "block_edges");
    check_node(map, b, "block_edges");
    for (int i = map.adjacency_offsets[a]; i < map.adjacency_offsets[a + 1]; ++i) {
      const int e = map.adjacency[i];
      const MapEdge& edge = map.edges[e];
      if (!((edge.a == a && edge.b == b) || (edge.a == b && edge.b == a)) || state.blocked[static_cast<size_t>(e)])
        continue;
      state.blocked[static_cast<size_t>(e)] = 1;
      state.weight[e] = kInf;
      changed = true;
    }
  }
  if (changed) find_paths(map, state);
}

int best_start_node(const RegraspMap& map, const MapState& state) {
  int best = -1;
  for (int n : map.start_nodes)
    if (state.distance[n] < kInf && (best < 0 || state.distance[n] < state.distance[best])) best = n;
  return best;
}

std::vector<int> path_to_goal(const RegraspMap& map, const MapState& state, int node) {
  check_node(map, node, "path_to_goal");
  std::vector<int> path;
  if (!(state.distance[node] < kInf)) return path;
  for (int n = node; n >= 0; n = state.next[n]) path.push_back(n);
  return path;
}

int count_regrasps(const RegraspMap& map, const std::vector<int>& path) {
  int r = 0;
  for (size_t i = 1; i < path.size(); ++i) r += map.nodes[path[i]].area == map.nodes[path[i - 1]].area ? 1 : 0;
  return r;
}

std::vector<char> regrasp_free_to_goal(const RegraspMap& map) {
  std::vector<char> ok(map.nodes.size(), 0);
  std::vector<int> stack(map.goal_nodes.begin(), map.goal_nodes.end());
  for (int g : stack) ok[static_cast<size_t>(g)] = 1;
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    for (int e = map.adjacency_offsets[static_cast<size_t>(n)]; e < map.adjacency_offsets[static_cast<size_t>(n) + 1]; ++e) {
      const MapEdge& edge = map.edges[static_cast<size_t>(map.adjacency[static_cast<size_t>(e)])];
      if (edge.regrasp) continue;
      const int m = edge.a == n ? edge.b : edge.a;
      if (!ok[static_cast<size_t>(m)]) {
        ok[static_cast<size_t>(m)] = 1;
        stack.push_back(m);
      }
    }
  }
  return ok;
}

int min_regrasps(const RegraspMap& map) {
  // 0-1 BFS (transport 0, regrasp 1). A regrasp joins every pair of nodes of an area, so an area's
  // regrasp edges are relaxed once, from the first of its nodes to leave the queue: nodes leave in
  // nondecreasing distance, so no later one of the area could give its other nodes a smaller one.
  const int N = static_cast<int>(map.nodes.size());
  std::vector<int> dist(N, std::numeric_limits<int>::max());
  std::vector<char> regrasped(map.areas.size(), 0);
  std::deque<int> queue;
  for (int s : map.start_nodes) {
    dist[s] = 0;
    queue.push_back(s);
  }
  while (!queue.empty()) {
    const int n = queue.front();
    queue.pop_front();
    for (int i = map.transport_begin(n); i < map.adjacency_offsets[n + 1]; ++i) {
      const int m = map.adjacency_nodes[i];
      if (dist[n] < dist[m]) {
        dist[m] = dist[n];
        queue.push_front(m);
      }
    }
    const MapArea& area = map.areas[map.nodes[n].area];
    if (regrasped[map.nodes[n].area]) continue;
    regrasped[map.nodes[n].area] = 1;
    for (int m = area.first_node, end = m + std::popcount(area.signature); m < end; ++m) {
      if (dist[n] + 1 < dist[m]) {
        dist[m] = dist[n] + 1;
        queue.push_back(m);
      }
    }
  }
  int best = -1;
  for (int g : map.goal_nodes)
    if (dist[g] != std::numeric_limits<int>::max() && (best < 0 || dist[g] < best)) best = dist[g];
  return best;
}

std::vector<RegraspLeg> regrasp_legs(const RegraspMap& map, const std::vector<int>& path, const Rect& goal) {
  std::vector<RegraspLeg> legs;
  for (size_t i = 0; i < path.size(); ++i) {
    const MapNode& n = map.nodes[path[i]];
    if (legs.empty() || (i > 0 && map.nodes[path[i - 1]].area == n.area)) {
      legs.emplace_back();
      legs.back().grasp = n.grasp;
    }
    legs.back().areas.push_back(n.area);
    legs.back().nodes.push_back(path[i]);
  }
  for (size_t l = 0; l < legs.size(); ++l) {
    const int area = legs[l].areas.back();
    legs[l].place = l + 1 < legs.size() ? map.placement(area, legs[l].grasp, legs[l + 1].grasp)
                                        : map.placement(area, legs[l].grasp, legs[l].grasp, &goal);
  }
  return legs;
}

std::vector<Vec2> leg_route(const RegraspMap& map, const RegraspLeg& leg, const Vec2& from) {
  const MapGrid& g = map.grid;
  std::vector<char> allowed(map.areas.size(), 0);
  for (int a : leg.areas) allowed[a] = 1;
  auto inside = [&](int c) { return c >= 0 && map.cell_area[c] >= 0 && allowed[map.cell_area[c]]; };
  int source = g.cell_at(from);
  if (!inside(source)) {
    double best = std::numeric_limits<double>::infinity();
    for (int c : map.areas[leg.areas.front()].cells)
      if (const double d = (g.center(c) - from).squaredNorm(); d < best) { best = d; source = c; }
  }
  const int target = g.cell_at(leg.place);
  std::vector<Vec2> route{from};
  if (target < 0) {  // the place is off the grid: a straight line
    route.push_back(leg.place);
    return route;
  }
  std::vector<int> parent(g.cells(), -2);
  std::deque<int> queue{source};
  parent[source] = -1;
  while (!queue.empty() && parent[target] == -2) {
    const int c = queue.front();
    queue.pop_front();
    const int i = c % g.nx, j = c / g.nx;
    const int nb[4] = {i > 0 && (map.links[c - 1] & 1) ? c - 1 : -1, (map.links[c] & 1) ? c + 1 : -1,
                       j > 0 && (map.links[c - g.nx] & 2) ? c - g.nx : -1, (map.links[c] & 2) ? c + g.nx : -1};
    for (int n : nb) {
      if (n >= 0 && parent[n] == -2 && inside(n)) {
        parent[n] = c;
        queue.push_back(n);
      }
    }
  }
  if (parent[target] == -2) {
    route.push_back(leg.place);
    return route;
  }
  std::vector<int> cells;
  for (int c = target; c >= 0; c = parent[c]) cells.push_back(c);
  for (auto it = cells.rbegin(); it != cells.rend(); ++it) route.push_back(g.center(*it));
  return route;
}

int next_node(const RegraspMap& map, const MapState& state, int node) {
  const std::vector<int> path = path_to_goal(map, state, node);
  if (path.empty()) return -1;
  auto regrasp = [&](size_t i) { return map.nodes[path[i]].area == map.nodes[path[i + 1]].area; };
  size_t i = 0;
  if (path.size() > 1 && regrasp(0)) i = 1;
  while (i + 1 < path.size() && !regrasp(i)) ++i;
  return path[i];
}

std::vector<int> one_regrasp_candidates(const RegraspMap& map, const MapState& state, int node) {
  check_node(map, node, "one_regrasp_candidates");
  std::vector<char> seen(map.nodes.size(), 0);
  std::vector<int> out, stack;
  for (int k = 0; k < map.grasps(); ++k) {
    const int s = map.node_of(map.nodes[node].area, k);
    if (s < 0) continue;
    stack.assign(1, s);
    seen[s] = 1;
    while (!stack.empty()) {  // transport component of grasp k
      const int n = stack.back();
      stack.pop_back();
      if (state.distance[n] < kInf) out.push_back(n);
      for (int i = map.adjacency_offsets[n]; i < map.adjacency_offsets[n + 1]; ++i) {
        const MapEdge& e = map.edges[map.adjacency[i]];
        const int m = e.a == n ? e.b : e.a;
        if (!e.regrasp && !seen[m]) { seen[m] = 1; stack.push_back(m); }
      }
    }
  }
  std::sort(out.begin(), out.end(), [&](int a, int b) {
    return state.distance[a] < state.distance[b] || (state.distance[a] == state.distance[b] && a < b);
  });
  return out;
}

}  // namespace regrasp
