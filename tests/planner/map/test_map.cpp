// Regrasp map on scenes built in code: segmentation and graph invariants, thread determinism,
// the ESDF pre-filter, Dijkstra against Bellman-Ford, min_regrasps, update and next_node.
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <chrono>
#include <filesystem>
#include <cmath>
#include <deque>
#include <functional>
#include <limits>
#include <queue>

#include "collision/collision_world.h"
#include "core/error.h"
#include "collision/esdf.h"
#include "map/graph_search.h"
#include "map/grasps.h"
#include "map/regrasp_map.h"
#include "map/regrasp_plans.h"
#include "map_fixtures.h"

using namespace regrasp;

namespace {

/// A 3 x 2 m room with a wall in the middle that leaves a gap at the top, and a post.
Scene room() {
  return test::map_scene({test::wall(0.0, -0.25, 0.1, 1.5), test::wall(0.8, 0.4, 0.3, 0.3),
                          {CylinderShape{0.08, 0.3}, Pose2{-0.7, -0.3, 0.0}}},
                         BoxShape{{0.5, 0.1, 0.1}}, {-1.0, 0.5}, {{1.0, -0.8}, {1.4, -0.4}},
                         {{-1.5, -1.0}, {1.5, 1.0}});
}

struct Fixture {
  Scene scene = room();
  CollisionWorld world{scene};
  GraspSet grasps = [this] {
    GraspOptions g;
    g.count = 12;
    g.samples = 150;
    return generate_grasps(world, g);
  }();
  Esdf esdf{scene, 0.01};
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

MapOptions options(int threads = 1) {
  MapOptions o;
  o.threads = threads;
  return o;
}

}  // namespace

TEST_CASE("segmentation and graph satisfy their definitions", "[map]") {
  Fixture& f = fixture();
  const RegraspMap map = build_regrasp_map(f.world, &f.esdf, f.grasps.anchors, 0.05, options());
  const MapGrid& g = map.grid;
  const int K = map.grasps();
  REQUIRE(K == 12);
  REQUIRE(map.cell_area.size() == static_cast<size_t>(g.cells()));
  const int need = static_cast<int>(std::ceil(map.alpha * map.samples - 1e-9));
  auto sig = [&](int c) {
    std::uint64_t s = 0;
    for (int k = 0; k < K; ++k) s |= static_cast<std::uint64_t>(map.counts[c * K + k] >= need) << k;
    return s;
  };
  int free_cells = 0;
  for (int c = 0; c < g.cells(); ++c) {
    const Vec2 p = g.center(c);
    const bool obj_free = f.scene.object_center_bounds().contains(p) && f.world.object_free(p);
    CHECK(obj_free == (map.cell_area[c] != kCellBlocked));
    free_cells += obj_free;
    if (!obj_free) continue;
    const int a = map.cell_area[c];
    if (sig(c) == 0) { CHECK(a == kCellNoGrasp); continue; }
    REQUIRE(a >= 0);
    CHECK(map.areas[a].signature == sig(c));
    const int i = c % g.nx, j = c / g.nx;
    // Links: exactly where the object slides freely between the centres (checked at 2 mm steps).
    auto slides = [&](int d) {
      for (int s = 0; s <= 25; ++s)
        if (!f.world.object_free(p + (g.center(d) - p) * (s / 25.0))) return false;
      return true;
    };
    if (i + 1 < g.nx && map.cell_area[c + 1] >= 0) {
      CHECK(bool(map.links[c] & 1) == slides(c + 1));
      if (sig(c + 1) == sig(c) && (map.links[c] & 1)) CHECK(map.cell_area[c + 1] == a);
    }
    if (j + 1 < g.ny && map.cell_area[c + g.nx] >= 0) {
      CHECK(bool(map.links[c] & 2) == slides(c + g.nx));
      if (sig(c + g.nx) == sig(c) && (map.links[c] & 2)) CHECK(map.cell_area[c + g.nx] == a);
    }
  }
  CHECK(free_cells == map.stats.free_cells);
  size_t cells_in_areas = 0, nodes = 0, regrasp_edges = 0;
  for (size_t a = 0; a < map.areas.size(); ++a) {
    for (int c : map.areas[a].cells) CHECK(map.cell_area[c] == static_cast<int>(a));
    cells_in_areas += map.areas[a].cells.size();
    const int s = std::popcount(map.areas[a].signature);
    nodes += s;
    regrasp_edges += s * (s - 1) / 2;
    for (int k = 0; k < K; ++k) {
      if ((map.areas[a].signature >> k) & 1u) {
        CHECK(map.area_phi(a, k) >= map.alpha);
        CHECK(map.area_phi(a, k) <= 1.0);
        CHECK(map.nodes[map.node_of(a, k)].area == static_cast<int>(a));
        CHECK(map.nodes[map.node_of(a, k)].grasp == k);
      } else {
        CHECK(map.node_of(a, k) == -1);
      }
    }
  }
  CHECK(nodes == map.nodes.size());
  size_t counted = 0;
  for (int c = 0; c < g.cells(); ++c) counted += map.cell_area[c] >= 0;
  CHECK(counted == cells_in_areas);
  size_t regrasps = 0;
  for (const MapEdge& e : map.edges) {
    const MapNode &a = map.nodes[e.a], &b = map.nodes[e.b];
    if (e.regrasp) {
      ++regrasps;
      CHECK(a.area == b.area);
      CHECK(a.grasp != b.grasp);
    } else {
      CHECK(a.grasp == b.grasp);
      CHECK(a.area != b.area);
      const auto& nb = map.areas[a.area].neighbours;
      CHECK(std::binary_search(nb.begin(), nb.end(), b.area));
    }
  }
  CHECK(regrasps == regrasp_edges);
  // Transport edges: one per common grasp of every linked pair of different areas.
  size_t transport = 0;
  for (size_t a = 0; a < map.areas.size(); ++a)
    for (int b : map.areas[a].neighbours)
      if (b > static_cast<int>(a)) transport += std::popcount(map.areas[a].signature & map.areas[b].signature);
  CHECK(transport + regrasps == map.edges.size());
  CHECK(map.areas.size() > 3);
  CHECK(map.start_area >= 0);
  CHECK(!map.goal_nodes.empty());
}

TEST_CASE("area_near: a cell's own area, else its nearest neighbour's, as the map places the start", "[map]") {
  Fixture& f = fixture();
  const RegraspMap map = build_regrasp_map(f.world, &f.esdf, f.grasps.anchors, 0.05, options());
  const MapGrid& g = map.grid;
  CHECK(map.start_area == map.area_near(f.scene.object.start));
  int fallbacks = 0;
  for (int c = 0; c < g.cells(); ++c) {
    // A point inside the cell, off its centre: the neighbours are ranked by their centres' distance.
    const Vec2 p = g.center(c) + Vec2(0.2, 0.1) * g.voxel;
    if (map.cell_area[c] >= 0) {
      CHECK(map.area_near(p) == map.cell_area[c]);
      continue;
    }
    int want = -1;
    double best = std::numeric_limits<double>::infinity();
    const int i0 = c % g.nx, j0 = c / g.nx;
    for (int j = std::max(0, j0 - 1); j <= std::min(g.ny - 1, j0 + 1); ++j)
      for (int i = std::max(0, i0 - 1); i <= std::min(g.nx - 1, i0 + 1); ++i) {
        const int n = j * g.nx + i;
        if (const double d = (g.center(n) - p).squaredNorm(); map.cell_area[n] >= 0 && d < best) {
          best = d;
          want = map.cell_area[n];
        }
      }
    CHECK(map.area_near(p) == want);
    fallbacks += want >= 0;
  }
  CHECK(fallbacks > 0);  // the room has cells without grasps beside areas
  CHECK(map.area_near(g.origin - Vec2(1.0, 1.0)) == -1);  // off the grid
}

TEST_CASE("scores do not depend on the thread count", "[map]") {
  Fixture& f = fixture();
  const RegraspMap one = build_regrasp_map(f.world, &f.esdf, f.grasps.anchors, 0.04, options(1));
  for (int t : {2, 3, 7}) {
    const RegraspMap many = build_regrasp_map(f.world, &f.esdf, f.grasps.anchors, 0.04, options(t));
    CHECK(many.counts == one.counts);
    CHECK(many.cell_area == one.cell_area);
    REQUIRE(many.edges.size() == one.edges.size());
    for (size_t e = 0; e < one.edges.size(); ++e) {
      CHECK(many.edges[e].a == one.edges[e].a);
      CHECK(many.edges[e].b == one.edges[e].b);
    }
  }
}

TEST_CASE("the ESDF pre-filter gives the Bullet-only scores", "[map]") {
  Fixture& f = fixture();
  MapOptions o = options(2);
  const RegraspMap fast = build_regrasp_map(f.world, &f.esdf, f.grasps.anchors, 0.03, o);
  const RegraspMap slow = build_regrasp_map(f.world, nullptr, f.grasps.anchors, 0.03, o);
  CHECK(fast.counts == slow.counts);
  CHECK(fast.cell_area == slow.cell_area);
  CHECK(fast.stats.checks.bullet_calls < slow.stats.checks.bullet_calls / 5);
  CHECK(slow.stats.checks.esdf_decided == 0);
}

TEST_CASE("Dijkstra distances equal Bellman-Ford, paths reach the goal", "[map][search]") {
  Fixture& f = fixture();
  const RegraspMap map = build_regrasp_map(f.world, &f.esdf, f.grasps.anchors, 0.05, options());
  MapState state = make_state(map);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> d(map.nodes.size(), inf);
  for (int g : map.goal_nodes) d[g] = 0.0;
  for (size_t it = 0; it < map.nodes.size(); ++it) {
    bool changed = false;
    for (size_t e = 0; e < map.edges.size(); ++e) {
      const MapEdge& edge = map.edges[e];
      const double w = state.weight[e];
      CHECK(w > 0.0);
      if (d[edge.a] + w < d[edge.b] - 1e-12) { d[edge.b] = d[edge.a] + w; changed = true; }
      if (d[edge.b] + w < d[edge.a] - 1e-12) { d[edge.a] = d[edge.b] + w; changed = true; }
    }
    if (!changed) break;
  }
  for (size_t n = 0; n < map.nodes.size(); ++n) {
    if (d[n] == inf) CHECK(state.distance[n] == inf);
    else CHECK(state.distance[n] == Approx(d[n]).margin(1e-9));
  }
  const int start = best_start_node(map, state);
  REQUIRE(start >= 0);
  const std::vector<int> path = path_to_goal(map, state, start);
  REQUIRE(!path.empty());
  CHECK(path.front() == start);
  CHECK(map.areas[map.nodes[path.back()].area].goal);
  CHECK(count_regrasps(map, path) >= min_regrasps(map));
  // The room has a wide gap: no regrasp is needed.
  CHECK(min_regrasps(map) == 0);
  // next_node: the returned node is on the path, and what follows it is a regrasp or nothing.
  const int nx = next_node(map, state, start);
  const auto it = std::find(path.begin(), path.end(), nx);
  REQUIRE(it != path.end());
  if (it + 1 != path.end()) CHECK(map.nodes[*it].area == map.nodes[*(it + 1)].area);
  const std::vector<int> cand = one_regrasp_candidates(map, state, start);
  CHECK(std::find(cand.begin(), cand.end(), nx) != cand.end());
  for (size_t i = 1; i < cand.size(); ++i) CHECK(state.distance[cand[i - 1]] <= state.distance[cand[i]]);
}

TEST_CASE("update lowers or raises phi and recomputes the distances", "[map][search]") {
  Fixture& f = fixture();
  const RegraspMap map = build_regrasp_map(f.world, &f.esdf, f.grasps.anchors, 0.05, options());
  MapState state = make_state(map);
  const int start = best_start_node(map, state);
  REQUIRE(start >= 0);
  const std::vector<int> path = path_to_goal(map, state, start);
  REQUIRE(path.size() >= 3);
  const int node = path[path.size() / 2];
  const double before = state.distance[start], phi0 = state.phi[node];
  update(map, state, node, false);
  CHECK(state.phi[node] == Approx(0.5 * phi0));
  for (int i = map.adjacency_offsets[node]; i < map.adjacency_offsets[node + 1]; ++i) {
    const MapEdge& e = map.edges[map.adjacency[i]];
    CHECK(state.weight[map.adjacency[i]] ==
          Approx(-std::log(std::min(state.phi[e.a], state.phi[e.b]) - map.weight_epsilon) +
                 (e.regrasp ? map.regrasp_weight : 0.0)));
  }
  CHECK(state.distance[start] >= before);
  for (int k = 0; k < 30; ++k) update(map, state, node, false);
  CHECK(state.phi[node] == Approx(UpdateRule{}.min_phi));
  update(map, state, node, true);
  CHECK(state.phi[node] == Approx(UpdateRule{}.min_phi + 0.5 * (1.0 - UpdateRule{}.min_phi)));
  set_phi(map, state, node, phi0);
  CHECK(state.distance[start] == Approx(before));
}

TEST_CASE("block_edges removes edges from every path and keeps them removed", "[map][search]") {
  Fixture& f = fixture();
  const RegraspMap map = build_regrasp_map(f.world, &f.esdf, f.grasps.anchors, 0.05, options());
  MapState state = make_state(map);
  const int start = best_start_node(map, state);
  REQUIRE(start >= 0);
  std::vector<int> path = path_to_goal(map, state, start);
  REQUIRE(path.size() >= 2);
  const double before = state.distance[start];
  const std::pair<int, int> first{path[0], path[1]};
  block_edges(map, state, {first, {start, start}});  // a pair without an edge is ignored
  path = path_to_goal(map, state, start);
  for (size_t i = 1; i < path.size(); ++i)
    CHECK_FALSE((std::minmax(path[i - 1], path[i]) == std::minmax(first.first, first.second)));
  CHECK(state.distance[start] >= before);
  // Later weight updates do not bring a blocked edge back.
  update(map, state, first.second, true);
  update(map, state, first.first, true);
  path = path_to_goal(map, state, start);
  for (size_t i = 1; i < path.size(); ++i)
    CHECK_FALSE((std::minmax(path[i - 1], path[i]) == std::minmax(first.first, first.second)));
  // Blocking every edge of the start node cuts it off from the goal.
  std::vector<std::pair<int, int>> all;
  for (int i = map.adjacency_offsets[start]; i < map.adjacency_offsets[start + 1]; ++i)
    all.emplace_back(map.edges[map.adjacency[i]].a, map.edges[map.adjacency[i]].b);
  block_edges(map, state, all);
  CHECK(std::isinf(state.distance[start]));
}

TEST_CASE("Algorithm 1 halves the voxel until a path exists", "[map]") {
  // A slot 0.24 m wide in a wall: the cylinder (0.2 m across) and the agent fit, but at 0.4 m voxels
  // the cell centres nearest the slot (y = +-0.2) are not in it, so the coarse map has no path.
  Fixture& f = fixture();
  Scene s = test::map_scene({test::wall(0.0, 0.56, 0.1, 0.88), test::wall(0.0, -0.56, 0.1, 0.88)},
                            CylinderShape{0.1, 0.2}, {-0.7, 0.0}, {{0.5, -0.2}, {0.9, 0.2}},
                            {{-1.0, -1.0}, {1.0, 1.0}}, 0.1);
  const CollisionWorld world(s);
  GraspOptions g;
  g.count = 8;
  g.samples = 60;
  MapOptions o = options(2);
  o.voxel = 0.4;
  o.min_voxel = 0.02;
  const RegraspPlans plans = find_regrasp_plans(world, g, o);
  REQUIRE(plans.levels.size() >= 2);
  CHECK(!plans.levels.front().path);
  CHECK(plans.levels.back().path);
  CHECK(plans.found());
  CHECK(plans.map.grid.voxel == Approx(0.4 / std::pow(2.0, plans.levels.size() - 1)));
  CHECK(plans.min_regrasps >= 0);
  (void)f;
}

TEST_CASE("a map level honours the deadline inside its scores and links, for any thread count", "[map][limits]") {
  // The deadline was checked only between levels: a level of a scene listing one box 4,000 times
  // scored its cells for 19 s past a 10 s limit. A deadline already passed now stops the scores
  // before their first cell; one that passes while the cells are scored, before the rest of them.
  Fixture& f = fixture();
  for (const int threads : {1, 2}) {
    MapOptions o = options(threads);
    o.deadline = std::chrono::steady_clock::now();
    REQUIRE_THROWS_AS(build_regrasp_map(f.world, &f.esdf, f.grasps.anchors, 0.05, o), TimeLimitReached);
    REQUIRE_THROWS_WITH(build_regrasp_map(f.world, &f.esdf, f.grasps.anchors, 0.05, o),
                        Catch::Contains("map: the time limit ran out while scoring the cells of the level with voxel 0.05"));
  }
}

TEST_CASE("Algorithm 1 without a path yet stops at the time limit with TimeLimitReached", "[map]") {
  // The goal lies inside a wall: no level has a path. A limit of 1 ms lets the first level start
  // (it takes longer than that) and ends the search before the second: a timeout, not a map that
  // says "no path" (the planner would report the problem infeasible).
  Fixture& f = fixture();
  Scene s = f.scene;
  s.obstacles.push_back(test::wall(s.goal.center().x(), s.goal.center().y(), 0.6, 0.6));
  const CollisionWorld world(s);
  MapOptions o = options(2);
  o.min_voxel = 0.0125;
  o.deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(1);
  CHECK_THROWS_AS(find_regrasp_plans(world, nullptr, f.grasps, o), TimeLimitReached);
  o.deadline = std::chrono::steady_clock::time_point::max();
  o.min_voxel = o.voxel;  // one level: no path, no timeout
  const RegraspPlans plans = find_regrasp_plans(world, nullptr, f.grasps, o);
  CHECK_FALSE(plans.found());
  CHECK(plans.min_regrasps == -1);
}

TEST_CASE("finer map levels are kept while they need fewer regrasps", "[map]") {
  // scenes/test/serpentine_coarse.yaml: the L-shaped object turns in a corridor 0.28 m wide; at
  // 0.05 m the map has a path with 28 regrasps, at 0.025 m with 1.
  const Scene s = load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes/test/serpentine_coarse.yaml");
  const CollisionWorld world(s);
  GraspOptions g;
  g.cache = false;
  MapOptions o = options(2);
  const RegraspPlans first = find_regrasp_plans(world, g, o);  // Algorithm 1: the first level with a path
  REQUIRE(first.levels.size() == 1);
  REQUIRE(first.found());
  o.finer_while_fewer = true;
  const RegraspPlans finer = find_regrasp_plans(world, g, o);
  REQUIRE(finer.found());
  CHECK(finer.levels.front().min_regrasps == first.min_regrasps);
  CHECK(finer.min_regrasps < first.min_regrasps);
  CHECK(finer.map.grid.voxel < first.map.grid.voxel);
  // Each level kept needed fewer regrasps than the one before; the search stopped at the first that
  // did not (or at min_voxel), and the map kept is the level of fewest regrasps, the coarsest of those.
  int kept = 0;
  for (size_t i = 1; i < finer.levels.size(); ++i)
    if (finer.levels[i].min_regrasps >= 0 && finer.levels[i].min_regrasps < finer.levels[kept].min_regrasps)
      kept = static_cast<int>(i);
  CHECK(finer.map.grid.voxel == Approx(finer.levels[static_cast<size_t>(kept)].voxel));
  CHECK(finer.min_regrasps == finer.levels[static_cast<size_t>(kept)].min_regrasps);
  CHECK(finer.path.size() >= 2);
}

TEST_CASE("bad map options are rejected with a message", "[map]") {
  Fixture& f = fixture();
  MapOptions o = options();
  CHECK_THROWS_WITH(build_regrasp_map(f.world, &f.esdf, f.grasps.anchors, 0.0, o), Catch::Contains("voxel"));
  o.alpha = 1.5;
  CHECK_THROWS_WITH(build_regrasp_map(f.world, &f.esdf, f.grasps.anchors, 0.1, o), Catch::Contains("alpha"));
  o.alpha = 0.5;
  o.feasibility.samples = 300;
  CHECK_THROWS_WITH(build_regrasp_map(f.world, &f.esdf, f.grasps.anchors, 0.1, o), Catch::Contains("[1, 255]"));
}

namespace {

/// The textbook versions of the sped-up searches, for bit-for-bit comparisons.
std::vector<double> reference_weights(const RegraspMap& map, const MapState& state) {
  std::vector<double> w(map.edges.size());
  for (size_t e = 0; e < map.edges.size(); ++e) {
    const MapEdge& edge = map.edges[e];
    w[e] = !state.blocked.empty() && state.blocked[e]
               ? std::numeric_limits<double>::infinity()
               : -std::log(std::min(state.phi[edge.a], state.phi[edge.b]) - map.weight_epsilon) +
                     (edge.regrasp ? map.regrasp_weight : 0.0);
  }
  return w;
}

/// Dijkstra with a std::priority_queue of (distance, node) and stale entries skipped.
std::pair<std::vector<double>, std::vector<int>> reference_paths(const RegraspMap& map, const MapState& state) {
  const size_t N = map.nodes.size();
  std::vector<double> dist(N, std::numeric_limits<double>::infinity());
  std::vector<int> next(N, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  for (int g : map.goal_nodes) { dist[g] = 0.0; heap.emplace(0.0, g); }
  while (!heap.empty()) {
    const auto [d, n] = heap.top();
    heap.pop();
    if (d > dist[n]) continue;
    for (int i = map.adjacency_offsets[n]; i < map.adjacency_offsets[n + 1]; ++i) {
      const MapEdge& e = map.edges[map.adjacency[i]];
      const int m = e.a == n ? e.b : e.a;
      if (d + state.weight[map.adjacency[i]] < dist[m]) {
        dist[m] = d + state.weight[map.adjacency[i]];
        next[m] = n;
        heap.emplace(dist[m], m);
      }
    }
  }
  return {dist, next};
}

/// 0-1 BFS over every edge (regrasp 1, transport 0).
int reference_min_regrasps(const RegraspMap& map) {
  std::vector<int> dist(map.nodes.size(), std::numeric_limits<int>::max());
  std::deque<int> queue;
  for (int s : map.start_nodes) { dist[s] = 0; queue.push_back(s); }
  while (!queue.empty()) {
    const int n = queue.front();
    queue.pop_front();
    for (int i = map.adjacency_offsets[n]; i < map.adjacency_offsets[n + 1]; ++i) {
      const MapEdge& e = map.edges[map.adjacency[i]];
      const int m = e.a == n ? e.b : e.a;
      if (dist[n] + (e.regrasp ? 1 : 0) < dist[m]) {
        dist[m] = dist[n] + (e.regrasp ? 1 : 0);
        if (e.regrasp) queue.push_back(m); else queue.push_front(m);
      }
    }
  }
  int best = -1;
  for (int g : map.goal_nodes)
    if (dist[g] != std::numeric_limits<int>::max() && (best < 0 || dist[g] < best)) best = dist[g];
  return best;
}

void check_against_reference(const RegraspMap& map, const MapState& state) {
  const std::vector<double> w = reference_weights(map, state);
  REQUIRE(w.size() == state.weight.size());
  for (size_t e = 0; e < w.size(); ++e) REQUIRE(std::bit_cast<std::uint64_t>(w[e]) == std::bit_cast<std::uint64_t>(state.weight[e]));
  const auto [dist, next] = reference_paths(map, state);
  for (size_t n = 0; n < dist.size(); ++n) REQUIRE(std::bit_cast<std::uint64_t>(dist[n]) == std::bit_cast<std::uint64_t>(state.distance[n]));
  CHECK(next == state.next);
}

}  // namespace

TEST_CASE("the fast searches equal their textbook versions bit for bit", "[map][search]") {
  Fixture& f = fixture();
  for (double voxel : {0.03, 0.05, 0.1}) {
    const RegraspMap map = build_regrasp_map(f.world, &f.esdf, f.grasps.anchors, voxel, options(2));
    INFO("voxel " << voxel << ", " << map.nodes.size() << " nodes");
    CHECK(min_regrasps(map) == reference_min_regrasps(map));
    MapState state = make_state(map);
    check_against_reference(map, state);
    // After the refinement's changes: weight updates and blocked edges.
    const int start = best_start_node(map, state);
    if (start < 0) continue;  // no path at this voxel
    const std::vector<int> path = path_to_goal(map, state, start);
    update(map, state, path[path.size() / 2], false);
    set_phi(map, state, start, 0.9);
    if (path.size() >= 2) block_edges(map, state, {{path[0], path[1]}});
    compute_weights(map, state);
    find_paths(map, state);
    check_against_reference(map, state);
  }
}

TEST_CASE("adjacency: neighbour nodes beside the edge ids, regrasp edges before transport edges", "[map]") {
  Fixture& f = fixture();
  const RegraspMap map = build_regrasp_map(f.world, &f.esdf, f.grasps.anchors, 0.03, options(2));
  REQUIRE(map.adjacency_nodes.size() == map.adjacency.size());
  for (int n = 0; n < static_cast<int>(map.nodes.size()); ++n) {
    REQUIRE(map.transport_begin(n) >= map.adjacency_offsets[n]);
    REQUIRE(map.transport_begin(n) <= map.adjacency_offsets[n + 1]);
    for (int i = map.adjacency_offsets[n]; i < map.adjacency_offsets[n + 1]; ++i) {
      const MapEdge& e = map.edges[map.adjacency[i]];
      CHECK(map.adjacency_nodes[i] == (e.a == n ? e.b : e.a));
      CHECK(e.regrasp == (i < map.transport_begin(n)));
    }
  }
}

TEST_CASE("the ESDF voxel of a map grows to keep the ESDF grid small, the map stays the same", "[map][esdf]") {
  Fixture& f = fixture();
  MapOptions o = options(2);
  CHECK(map_esdf_voxel(f.scene, o) == o.esdf_voxel);  // 3 x 2 m: 154 x 104 cells
  o.esdf_max_cells = 2000.0;
  const double v = map_esdf_voxel(f.scene, o);
  CHECK(v > o.esdf_voxel);
  CHECK(check_esdf_size(f.scene, v).nx * check_esdf_size(f.scene, v).ny <= 2000);
  CHECK(check_esdf_size(f.scene, v / 1.01).nx * check_esdf_size(f.scene, v / 1.01).ny > 2000);
  const Esdf coarse(f.scene, v);
  const RegraspMap a = build_regrasp_map(f.world, &f.esdf, f.grasps.anchors, 0.05, o);
  const RegraspMap b = build_regrasp_map(f.world, &coarse, f.grasps.anchors, 0.05, o);
  CHECK(map_fingerprint(a) == map_fingerprint(b));
  o.esdf_max_cells = 0.0;
  CHECK_THROWS_WITH(check_map_options(f.scene, o), Catch::Contains("ESDF max cells"));
}
