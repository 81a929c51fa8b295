/// \file Algorithm 2: scores, segmentation and graph of the regrasp map (see regrasp_map.h).
#include "map/regrasp_map.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "collision/parallel.h"
#include "core/error.h"
#include "core/clock.h"
#include "map/graph_search.h"
#include "map/hash.h"

namespace regrasp {
namespace {

/// The grid's cells, rows handed out to `threads` workers: cell(i, j, w) for each cell of each row
/// until `deadline`, which is checked before every cell (a cell's checks take microseconds to
/// milliseconds; a row of a scene with thousands of obstacles took seconds). Throws
/// TimeLimitReached naming `stage` and the voxel once the deadline has passed (the cells left are
/// not visited).
template <class Cell>
void each_cell(const MapGrid& grid, int threads, Clock::time_point deadline, const char* stage, const Cell& cell) {
  std::atomic<bool> late{false};
  parallel_items(grid.ny, threads, [&](int j, int w) {
    for (int i = 0; i < grid.nx; ++i) {
      if (late.load(std::memory_order_relaxed)) return;
      if (Clock::now() >= deadline) {
        late.store(true, std::memory_order_relaxed);
        return;
      }
      cell(i, j, w);
    }
  });
  if (late)
    throw TimeLimitReached(std::string("map: the time limit ran out while ") + stage + " of the level with voxel " +
                           std::to_string(grid.voxel) + " m; raise --time-limit or pass a larger --voxel");
}

/// Fills counts and the object-free flags of all cells, rows handed out to `threads` workers.
/// Every cell is computed independently, so the result does not depend on the thread count.
void compute_scores(const FeasibilityChecker& checker, const MapGrid& grid, int threads, Clock::time_point deadline,
                    std::vector<std::uint8_t>& counts, std::vector<char>& free, CheckStats& stats) {
  const int K = checker.grasps();
  counts.assign(static_cast<size_t>(grid.cells()) * K, 0);
  free.assign(grid.cells(), 0);
  std::vector<CheckStats> worker_stats(threads);
  each_cell(grid, threads, deadline, "scoring the cells", [&](int i, int j, int w) {
    const int cell = j * grid.nx + i;
    const Vec2 p = grid.center(cell);
    if (!checker.object_free(p, &worker_stats[w])) return;
    free[cell] = 1;
    checker.scores(p, &counts[static_cast<size_t>(cell) * K], &worker_stats[w]);
  });
  for (const auto& s : worker_stats) stats.add(s);
}

/// links[c] bit 0: the object can move from cell c to its right neighbour, bit 1: to the one above.
/// Only between cells that both have a grasp (the only links the graph uses).
void compute_links(const FeasibilityChecker& checker, const MapGrid& grid, int threads, Clock::time_point deadline,
                   const std::vector<std::uint64_t>& sig, std::vector<std::uint8_t>& links,
                   CheckStats& stats) {
  links.assign(grid.cells(), 0);
  std::vector<CheckStats> worker_stats(threads);
  each_cell(grid, threads, deadline, "linking the cells", [&](int i, int j, int w) {
    const int c = j * grid.nx + i;
    if (!sig[c]) return;
    const Vec2 p = grid.center(c);
    if (i + 1 < grid.nx && sig[c + 1] && checker.object_path_free(p, grid.center(c + 1), &worker_stats[w]))
      links[c] |= 1;
    if (j + 1 < grid.ny && sig[c + grid.nx] && checker.object_path_free(p, grid.center(c + grid.nx), &worker_stats[w]))
      links[c] |= 2;
  });
  for (const auto& s : worker_stats) stats.add(s);
}

/// Step 2: signatures e(q) (bit k iff counts >= alpha * B) and the cell classes: kCellBlocked,
/// kCellNoGrasp, or kUnlabelled for cells with a signature (labelled by segment_areas()).
constexpr int kUnlabelled = -3;

std::vector<std::uint64_t> signatures(const std::vector<char>& free, double alpha, RegraspMap& map) {
  const int K = map.grasps();
  const int min_count = static_cast<int>(std::ceil(alpha * map.samples - 1e-9));
  std::vector<std::uint64_t> sig(free.size(), 0);
  map.cell_area.assign(free.size(), kCellBlocked);
  for (size_t c = 0; c < free.size(); ++c) {
    if (!free[c]) continue;
    ++map.stats.free_cells;
    const std::uint8_t* counts = &map.counts[c * K];
    for (int k = 0; k < K; ++k)
      if (counts[k] >= min_count) sig[c] |= 1ull << k;
    map.cell_area[c] = sig[c] ? kUnlabelled : kCellNoGrasp;
  }
  return sig;
}

/// The linked 4-neighbours of cell c (-1 where there is none).
std::array<int, 4> linked_neighbours(const MapGrid& g, const std::vector<std::uint8_t>& links, int c) {
  const int i = c % g.nx, j = c / g.nx;
  return {i > 0 && (links[c - 1] & 1) ? c - 1 : -1, (links[c] & 1) ? c + 1 : -1,
          j > 0 && (links[c - g.nx] & 2) ? c - g.nx : -1, (links[c] & 2) ? c + g.nx : -1};
}

/// Cells, mean phi per grasp of the signature, centroid and goal flag of an area with `cells`.
void describe_area(const RegraspMap& map, const Rect& goal, MapArea& area) {
  const MapGrid& g = map.grid;
  std::sort(area.cells.begin(), area.cells.end());
  area.phi.assign(map.grasps(), 0.0);
  for (int c : area.cells) {
    area.centroid += g.center(c);
    area.goal = area.goal || goal.contains(g.center(c));
    for (int k = 0; k < map.grasps(); ++k)
      if ((area.signature >> k) & 1u) area.phi[k] += map.phi(c, k);
  }
  const double n = static_cast<double>(area.cells.size());
  area.centroid /= n;
  for (double& p : area.phi) p /= n;
}

/// Step 3: areas = 4-connected components (over links) of cells with equal non-empty signatures,
/// numbered in the order of their lowest cell.
void segment_areas(const std::vector<std::uint64_t>& sig, const Rect& goal, RegraspMap& map) {
  const MapGrid& g = map.grid;
  std::vector<int> stack;
  for (int c0 = 0; c0 < g.cells(); ++c0) {
    if (map.cell_area[c0] != kUnlabelled) continue;
    const int id = static_cast<int>(map.areas.size());
    MapArea area;
    area.signature = sig[c0];
    map.cell_area[c0] = id;
    stack.assign(1, c0);
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      area.cells.push_back(c);
      for (int n : linked_neighbours(g, map.links, c)) {
        if (n >= 0 && map.cell_area[n] == kUnlabelled && sig[n] == area.signature) {
          map.cell_area[n] = id;
          stack.push_back(n);
        }
      }
    }
    describe_area(map, goal, area);
    map.areas.push_back(std::move(area));
  }
}

/// Pairs (a < b) of different areas that share a linked cell side, sorted, without repeats.
std::vector<std::pair<int, int>> adjacent_areas(const RegraspMap& map) {
  const MapGrid& g = map.grid;
  std::vector<std::pair<int, int>> adjacent;
  auto add = [&](int a, int c) {
    if (map.cell_area[c] != a) adjacent.emplace_back(std::min(a, map.cell_area[c]), std::max(a, map.cell_area[c]));
  };
  for (int c = 0; c < g.cells(); ++c) {
    const int a = map.cell_area[c];
    if (a < 0) continue;
    if (map.links[c] & 1) add(a, c + 1);
    if (map.links[c] & 2) add(a, c + g.nx);
  }
  std::sort(adjacent.begin(), adjacent.end());
  adjacent.erase(std::unique(adjacent.begin(), adjacent.end()), adjacent.end());
  return adjacent;
}

/// Step 4: nodes (area, grasp), regrasp edges inside each area, transport edges between adjacent
/// areas for their common grasps, area neighbours.
void build_graph(RegraspMap& map) {
  const int K = map.grasps();
  size_t regrasp_edges = 0, nodes = 0;
  for (const MapArea& area : map.areas) nodes += std::popcount(area.signature);
  map.nodes.reserve(nodes);
  for (int a = 0; a < static_cast<int>(map.areas.size()); ++a) {
    map.areas[a].first_node = static_cast<int>(map.nodes.size());
    const int count = std::popcount(map.areas[a].signature);
    regrasp_edges += static_cast<size_t>(count) * (count - 1) / 2;
    for (int k = 0; k < K; ++k)
      if ((map.areas[a].signature >> k) & 1u) map.nodes.push_back({a, k});
  }
  const std::vector<std::pair<int, int>> adjacent = adjacent_areas(map);
  size_t transport_edges = 0;
  for (const auto& [a, b] : adjacent)
    transport_edges += std::popcount(map.areas[a].signature & map.areas[b].signature);
  map.edges.reserve(regrasp_edges + transport_edges);
  for (const MapArea& area : map.areas) {
    const int count = std::popcount(area.signature);
    for (int x = 0; x < count; ++x)
      for (int y = x + 1; y < count; ++y) map.edges.push_back({area.first_node + x, area.first_node + y, true});
  }
  for (const auto& [a, b] : adjacent) {
    map.areas[a].neighbours.push_back(b);
    map.areas[b].neighbours.push_back(a);
    const std::uint64_t common = map.areas[a].signature & map.areas[b].signature;
    for (int k = 0; k < K; ++k)
      if ((common >> k) & 1u) map.edges.push_back({map.node_of(a, k), map.node_of(b, k), false});
  }
  for (auto& area : map.areas) std::sort(area.neighbours.begin(), area.neighbours.end());
}

/// The CSR adjacency (edge ids per node) of map.edges.
void build_adjacency(RegraspMap& map) {
  build_csr(static_cast<int>(map.nodes.size()), map.edges, map.adjacency_offsets, map.adjacency, map.adjacency_nodes);
}

/// Step 5: the start area and nodes, and the goal nodes.
void find_start_and_goal(const Scene& scene, RegraspMap& map) {
  map.start_area = map.area_near(scene.object.start);
  if (map.start_area >= 0)
    for (int k = 0; k < map.grasps(); ++k)
      if (const int n = map.node_of(map.start_area, k); n >= 0) map.start_nodes.push_back(n);
  for (int n = 0; n < static_cast<int>(map.nodes.size()); ++n)
    if (map.areas[map.nodes[n].area].goal) map.goal_nodes.push_back(n);
}

}  // namespace

int MapGrid::cell_at(const Vec2& p) const {
  const double fx = (p.x() - origin.x()) / voxel, fy = (p.y() - origin.y()) / voxel;
  if (!(fx >= 0.0 && fy >= 0.0)) return -1;
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  if (i >= nx || j >= ny) return -1;
  return j * nx + i;
}

Rect MapGrid::cell_rect(int cell) const {
  const Vec2 lo = origin + voxel * Vec2(cell % nx, cell / nx);
  return {lo, lo + Vec2(voxel, voxel)};
}

MapGrid make_grid(const Scene& scene, double voxel) {
  const std::string f = scene.file.string() + ": ";
  if (!(voxel > 0.0) || !std::isfinite(voxel))
    throw InputError(f + "map voxel = " + std::to_string(voxel) + " must be a positive length (m); pass --voxel 0.05");
  const Rect b = scene.object_center_bounds();
  if (b.empty()) throw InputError(f + "bounds: the object does not fit inside; enlarge bounds");
  MapGrid g;
  g.voxel = voxel;
  const Vec2 size = b.size();
  const double nx = std::max(1.0, std::floor(size.x() / voxel + 1e-9));  // in double: may exceed int
  const double ny = std::max(1.0, std::floor(size.y() / voxel + 1e-9));
  if (nx * ny > kMaxMapCells)
    throw InputError(f + "bounds: the map grid with voxel " + std::to_string(voxel) + " m would have " +
                     std::to_string(nx * ny) + " cells, more than " + std::to_string(kMaxMapCells) +
                     "; pass a larger --voxel (and --min-voxel) or shrink the bounds");
  g.nx = static_cast<int>(nx);
  g.ny = static_cast<int>(ny);
  g.origin = b.center() - 0.5 * voxel * Vec2(g.nx, g.ny);
  return g;
}

int RegraspMap::area_at(const Vec2& p_WO) const {
  const int cell = grid.cell_at(p_WO);
  return cell < 0 ? kCellBlocked : cell_area[cell];
}

int RegraspMap::area_near(const Vec2& p) const {
  const MapGrid& g = grid;
  const int start_cell = g.cell_at(p);
  if (start_cell < 0) return -1;
  if (cell_area[start_cell] >= 0) return cell_area[start_cell];
  int area = -1;
  double best = std::numeric_limits<double>::infinity();
  const int i0 = start_cell % g.nx, j0 = start_cell / g.nx;
  for (int dj = -1; dj <= 1; ++dj) {
    for (int di = -1; di <= 1; ++di) {
      const int i = i0 + di, j = j0 + dj;
      if (i < 0 || j < 0 || i >= g.nx || j >= g.ny) continue;
      const int c = j * g.nx + i;
      const double d = (g.center(c) - p).squaredNorm();
      if (cell_area[c] >= 0 && d < best) { best = d; area = cell_area[c]; }
    }
  }
  return area;
}

int RegraspMap::node_of(int area, int k) const {
  const std::uint64_t sig = areas[area].signature;
  if (k < 0 || k >= grasps() || !((sig >> k) & 1u)) return -1;
  const std::uint64_t below = k == 0 ? 0 : (sig & ((~0ull) >> (64 - k)));
  return areas[area].first_node + std::popcount(below);
}

std::vector<int> RegraspMap::neighbours(int node) const {
  return {adjacency_nodes.begin() + adjacency_offsets[node], adjacency_nodes.begin() + adjacency_offsets[node + 1]};
}

namespace {

/// The cell centre of `a` maximising score(cell), ties to the one nearest the centroid; only cells
/// inside `in_goal` if it is set and holds a cell centre of the area.
template <typename Score>
Vec2 best_cell(const MapGrid& grid, const MapArea& a, const Rect* in_goal, Score score) {
  bool any_in_goal = false;
  if (in_goal)
    for (int c : a.cells) any_in_goal = any_in_goal || in_goal->contains(grid.center(c));
  int best = a.cells.front();
  double best_phi = -1.0, best_d = std::numeric_limits<double>::infinity();
  for (int c : a.cells) {
    const Vec2 p = grid.center(c);
    if (any_in_goal && !in_goal->contains(p)) continue;
    const double ph = score(c);
    const double d = (p - a.centroid).squaredNorm();
    if (ph > best_phi || (ph == best_phi && d < best_d)) { best = c; best_phi = ph; best_d = d; }
  }
  return grid.center(best);
}

}  // namespace

Vec2 RegraspMap::placement(int area, int ka, int kb, const Rect* in_goal) const {
  return best_cell(grid, areas[area], in_goal, [&](int c) { return std::min(phi(c, ka), phi(c, kb)); });
}

Vec2 RegraspMap::central_placement(int area, const Rect* in_goal) const {
  return best_cell(grid, areas[area], in_goal, [](int) { return 0.0; });
}

void check_score_options(const MapOptions& options) {
  if (!(options.alpha > 0.0 && options.alpha <= 1.0))
    throw InputError("map: alpha = " + std::to_string(options.alpha) + " must be in (0, 1]; pass --alpha 0.5");
  if (!(options.weight_epsilon > 0.0 && options.weight_epsilon < options.alpha))
    throw InputError("map: weight epsilon must be in (0, alpha)");
  if (!(options.regrasp_weight >= 0.0) || !std::isfinite(options.regrasp_weight))
    throw InputError("map: regrasp weight = " + std::to_string(options.regrasp_weight) +
                     " must be finite and >= 0; pass --regrasp-weight 0");
  (void)perturbation_offsets(options.feasibility.samples, options.feasibility.epsilon, 0);
}

RegraspMap build_regrasp_map(const CollisionWorld& world, const Esdf* esdf,
                             const std::vector<Vec2>& anchors, double voxel, const MapOptions& options) {
  return build_regrasp_map(world, esdf, anchors, {}, voxel, options);
}

RegraspMap build_regrasp_map(const CollisionWorld& world, const Esdf* esdf, const std::vector<Vec2>& anchors,
                             const std::vector<double>& yaws, double voxel, const MapOptions& options) {
  const Scene& scene = world.scene();
  const int K = static_cast<int>(anchors.size());
  if (K < 1 || K > 64) throw InputError("map: " + std::to_string(K) + " grasps; need 1..64");
  if (!yaws.empty() && yaws.size() != anchors.size())
    throw std::invalid_argument("build_regrasp_map: one yaw per anchor");
  check_score_options(options);

  RegraspMap map;
  map.grid = make_grid(scene, voxel);
  map.anchors = anchors;
  map.yaws = yaws;
  map.samples = options.feasibility.samples;
  map.alpha = options.alpha;
  map.weight_epsilon = options.weight_epsilon;
  map.regrasp_weight = options.regrasp_weight;
  const MapGrid& g = map.grid;

  // 1. Scores phi(q, u_k) for every cell.
  auto t0 = std::chrono::steady_clock::now();
  const FeasibilityChecker checker = yaws.empty() ? FeasibilityChecker(world, map.anchors, options.feasibility, esdf)
                                                  : FeasibilityChecker(world, map.anchors, map.yaws, options.feasibility, esdf);
  const int threads = resolve_threads(options.threads, g.ny);
  std::vector<char> free;
  compute_scores(checker, g, threads, options.deadline, map.counts, free, map.stats.checks);
  map.stats.scores_s = seconds_since(t0);

  // 2.-3. Signatures, links between cells with a grasp, and areas.
  t0 = std::chrono::steady_clock::now();
  const std::vector<std::uint64_t> sig = signatures(free, options.alpha, map);
  compute_links(checker, g, threads, options.deadline, sig, map.links, map.stats.checks);
  segment_areas(sig, scene.goal, map);
  map.stats.segment_s = seconds_since(t0);

  // 4.-5. Graph, start and goal nodes.
  t0 = std::chrono::steady_clock::now();
  build_graph(map);
  build_adjacency(map);
  find_start_and_goal(scene, map);
  map.stats.graph_s = seconds_since(t0);
  return map;
}

std::uint64_t map_fingerprint(const RegraspMap& map) {
  Fnv1a h;
  h.value(map.grid.origin.x());
  h.value(map.grid.origin.y());
  h.value(map.grid.voxel);
  h.value(map.grid.nx);
  h.value(map.grid.ny);
  for (const Vec2& u : map.anchors) { h.value(u.x()); h.value(u.y()); }
  for (double yaw : map.yaws) h.value(yaw);  // none for a disc: its fingerprints stay as they were
  h.bytes(map.counts.data(), map.counts.size());
  h.bytes(map.cell_area.data(), map.cell_area.size() * sizeof(int));
  h.bytes(map.links.data(), map.links.size());
  for (const MapArea& a : map.areas) {
    h.value(a.signature);
    h.value(a.goal);
    h.bytes(a.cells.data(), a.cells.size() * sizeof(int));
  }
  for (const MapNode& n : map.nodes) { h.value(n.area); h.value(n.grasp); }
  for (const MapEdge& e : map.edges) { h.value(e.a); h.value(e.b); h.value(e.regrasp); }
  h.value(map.start_area);
  h.bytes(map.goal_nodes.data(), map.goal_nodes.size() * sizeof(int));
  return h.digest();
}

}  // namespace regrasp
