/// \file Building the SE(2) regrasp map: per-bin maps, turn links, search (see se2_map.h).
#include "map/se2/se2_map.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <tuple>

#include "collision/parallel.h"
#include "core/error.h"
#include "map/graph_search.h"
#include "map/hash.h"
#include "map/regrasp_plans.h"
#include "map/se2/turn_sweep.h"

#include "core/clock.h"

namespace regrasp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Vec2 rotate(const Vec2& u, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * u.x() - s * u.y(), s * u.x() + c * u.y()};
}

int max_bins(const Se2MapOptions& o) { return o.max_bins > 0 ? o.max_bins : 2 * o.bins; }

void check_options(const Se2MapOptions& o) {
  if (o.max_bins != 0 && (o.max_bins < o.bins || o.max_bins > 1024))
    throw InputError("se2 map: max yaw bins = " + std::to_string(o.max_bins) + " must be 0 (twice the yaw bins) or in [" +
                     std::to_string(o.bins) + ", 1024], at least the yaw bins; pass --max-yaw-bins " +
                     std::to_string(2 * o.bins));
  if (o.bins < 1 || o.bins > 1024)
    throw InputError("se2 map: yaw bins = " + std::to_string(o.bins) + " must be in [1, 1024]; pass --yaw-bins 16");
  if (o.turn_checks < 1 || o.turn_checks > 64)
    throw InputError("se2 map: turn checks = " + std::to_string(o.turn_checks) +
                     " must be in [1, 64]; pass --turn-checks 4");
  if (!(o.turn_weight >= 0.0) || !std::isfinite(o.turn_weight))
    throw InputError("se2 map: turn weight must be a finite number >= 0; pass --turn-weight 0");
}

/// A candidate turn link of bin b to bin b + 1: local nodes, weight, cells and grasp.
struct TurnCandidate {
  int node_a, node_b;
  double weight;
  int cell_a, cell_b, grasp;
};

/// The turn links from bin b to bin b + 1 (mod B), one per node pair: the lightest free cell pair.
std::vector<Se2Edge> turn_links(const TurnSweep& sweep, const std::vector<RegraspMap>& bins, const GraspSet& grasps,
                                int b, double turn_weight, Clock::time_point deadline) {
  const int B = static_cast<int>(bins.size());
  const RegraspMap& m = bins[b];
  const RegraspMap& n = bins[(b + 1) % B];
  const Scene& scene = sweep.bin_scene(0);
  std::vector<TurnCandidate> cand;
  for (int c = 0; c < m.grid.cells(); ++c) {
    const int area = m.cell_area[c];
    if (area < 0) continue;
    for (std::uint64_t sig = m.areas[area].signature; sig; sig &= sig - 1) {
      const int k = std::countr_zero(sig);
      const Vec2 p_WA = m.grid.center(c) + m.anchors[k];
      const int c2 = n.grid.cell_at(p_WA - n.anchors[k]);
      if (c2 < 0 || n.cell_area[c2] < 0 || !((n.areas[n.cell_area[c2]].signature >> k) & 1u)) continue;
      const double w = -std::log(std::min(m.phi(c, k), n.phi(c2, k)) - m.weight_epsilon) + turn_weight;
      cand.push_back({m.node_of(area, k), n.node_of(n.cell_area[c2], k), w, c, c2, k});
    }
  }
  std::sort(cand.begin(), cand.end(), [](const TurnCandidate& x, const TurnCandidate& y) {
    return std::tie(x.node_a, x.node_b, x.weight, x.cell_a) < std::tie(y.node_a, y.node_b, y.weight, y.cell_a);
  });
  const Rect agent_bounds = scene.agent_center_bounds();
  std::vector<Se2Edge> out;
  for (size_t i = 0; i < cand.size();) {
    if (Clock::now() >= deadline)
      throw TimeLimitReached("se2 map: the time limit ran out while linking the yaw bins; raise --time-limit or "
                             "pass fewer --yaw-bins");
    size_t j = i;
    bool linked = false;
    for (; j < cand.size() && cand[j].node_a == cand[i].node_a && cand[j].node_b == cand[i].node_b; ++j) {
      if (linked) continue;
      const TurnCandidate& t = cand[j];
      const Vec2 p_WA = m.grid.center(t.cell_a) + m.anchors[t.grasp];
      const double grasp_yaw = grasps.yaws.empty() ? 0.0 : grasps.yaws[t.grasp];  // start frame
      const Pose2 X_WA{p_WA.x(), p_WA.y(), m.yaws.empty() ? 0.0 : m.yaws[t.grasp]};
      if (!agent_bounds.contains(p_WA) || !sweep.bin_world(0).agent_free(X_WA, sweep.clearance())) continue;
      if (!sweep.turn_free(p_WA, grasps.anchors[t.grasp], grasp_yaw, b, +1)) continue;
      out.push_back({t.node_a, t.node_b, Se2EdgeKind::turn, t.weight, t.cell_a, t.cell_b});
      linked = true;
    }
    i = j;
  }
  return out;
}

/// One level of Algorithm 1 over all bins at `voxel`: maps, edges, turn links, search.
Se2Map build_level(const TurnSweep& sweep, const Esdf* esdf, const GraspSet& grasps, double voxel,
                   const Se2MapOptions& options, Se2Level& level) {
  const int B = sweep.bins();
  Se2Map out;
  const auto t0 = Clock::now();
  for (int b = 0; b < B; ++b) {
    std::vector<Vec2> anchors = grasps.anchors;
    std::vector<double> yaws = grasps.yaws;  // an agent that is not one disc turns with the object
    if (b > 0) {
      for (Vec2& u : anchors) u = rotate(u, sweep.bin_turn(b));
      for (double& yaw : yaws) yaw += sweep.bin_turn(b);
    }
    out.bins.push_back(build_regrasp_map(sweep.bin_world(b), esdf, anchors, yaws, voxel, options.map));
  }
  level.bins_s = seconds_since(t0);
  const auto t1 = Clock::now();
  // Nodes and the bins' own edges, with their Eq. 4 weights.
  out.node_offset.assign(1, 0);
  for (int b = 0; b < B; ++b) {
    const RegraspMap& m = out.bins[b];
    const int base = out.node_offset.back();
    for (int n = 0; n < static_cast<int>(m.nodes.size()); ++n) {
      out.nodes.push_back({b, m.nodes[n].area, m.nodes[n].grasp, n});
      out.phi.push_back(m.area_phi(m.nodes[n].area, m.nodes[n].grasp));
    }
    const MapState state = make_state(m);
    for (size_t e = 0; e < m.edges.size(); ++e)
      out.edges.push_back({base + m.edges[e].a, base + m.edges[e].b,
                           m.edges[e].regrasp ? Se2EdgeKind::regrasp : Se2EdgeKind::transport, state.weight[e]});
    out.node_offset.push_back(base + static_cast<int>(m.nodes.size()));
  }
  if (B > 1) {
    std::vector<std::vector<Se2Edge>> links(B);
    parallel_items(B, resolve_threads(options.map.threads, B), [&](int b, int) {
      links[b] = turn_links(sweep, out.bins, grasps, b, options.turn_weight, options.map.deadline);
    });
    for (int b = 0; b < B; ++b)
      for (Se2Edge e : links[b]) {
        e.a += out.node_offset[b];
        e.b += out.node_offset[(b + 1) % B];
        out.edges.push_back(e);
        ++out.turn_links;
      }
  }
  level.turns_s = seconds_since(t1);
  build_csr(static_cast<int>(out.nodes.size()), out.edges, out.adjacency_offsets, out.adjacency, out.adjacency_nodes);
  level.voxel = voxel;
  level.nodes = static_cast<int>(out.nodes.size());
  level.edges = static_cast<int>(out.edges.size());
  level.turn_links = out.turn_links;
  return out;
}

/// Goal and start nodes, Dijkstra, the best path and the fewest regrasps.
void search(Se2Map& map) {
  const int B = static_cast<int>(map.bins.size());
  map.start_nodes.clear();
  map.goal_nodes.clear();
  for (int s : map.bins[0].start_nodes) map.start_nodes.push_back(s);
  for (int b = 0; b < B; ++b)
    if (map.goal_bin[b])
      for (int g : map.bins[b].goal_nodes) map.goal_nodes.push_back(map.node_offset[b] + g);
  const CsrGraph graph{map.adjacency_offsets, map.adjacency, map.adjacency_nodes};
  std::vector<double> weight(map.edges.size());
  for (size_t e = 0; e < map.edges.size(); ++e) weight[e] = map.edges[e].weight;
  dijkstra(graph, weight, map.goal_nodes, map.distance, map.next);
  int best = -1;
  for (int s : map.start_nodes)
    if (map.distance[s] < kInf && (best < 0 || map.distance[s] < map.distance[best])) best = s;
  map.path.clear();
  for (int n = best; n >= 0; n = map.next[n]) map.path.push_back(n);
  // The fewest regrasps: the same Dijkstra with weight 1 per regrasp edge, 0 otherwise.
  for (size_t e = 0; e < map.edges.size(); ++e) weight[e] = map.edges[e].kind == Se2EdgeKind::regrasp ? 1.0 : 0.0;
  std::vector<double> regrasps;
  std::vector<int> unused;
  dijkstra(graph, weight, map.goal_nodes, regrasps, unused);
  double fewest = kInf;
  for (int s : map.start_nodes) fewest = std::min(fewest, regrasps[s]);
  map.min_regrasps = fewest < kInf ? static_cast<int>(fewest) : -1;
}

}  // namespace

std::vector<double> se2_bin_yaws(double start_yaw, int bins) {
  std::vector<double> yaws;
  for (int b = 0; b < bins; ++b) yaws.push_back(start_yaw + 2.0 * M_PI * b / bins);
  return yaws;
}

std::vector<char> se2_goal_bins(const std::optional<GoalYaw>& goal_yaw, const std::vector<double>& bin_yaw) {
  std::vector<char> goal(bin_yaw.size(), goal_yaw ? 0 : 1);
  if (!goal_yaw) return goal;
  int nearest = 0;
  bool any = false;
  for (size_t b = 0; b < bin_yaw.size(); ++b) {
    goal[b] = goal_yaw->met_by(bin_yaw[b]) ? 1 : 0;
    any = any || goal[b];
    if (angle_between(bin_yaw[b], goal_yaw->yaw) < angle_between(bin_yaw[nearest], goal_yaw->yaw))
      nearest = static_cast<int>(b);
  }
  if (!any) goal[nearest] = 1;
  return goal;
}

std::uint64_t se2_map_fingerprint(const Se2Map& m) {
  Fnv1a h;
  for (const RegraspMap& b : m.bins) h.value(map_fingerprint(b));
  for (const Se2Edge& e : m.edges) {
    h.value(e.a);
    h.value(e.b);
    h.value(static_cast<int>(e.kind));
    h.value(e.cell_a);
    h.value(e.cell_b);
  }
  return h.digest();
}

int Se2Map::path_count(Se2EdgeKind kind) const {
  int count = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    const int e = edge_between(path[i - 1], path[i]);
    count += e >= 0 && edges[e].kind == kind ? 1 : 0;
  }
  return count;
}

int Se2Map::edge_between(int a, int b) const {
  int best = -1;
  for (int i = adjacency_offsets[a]; i < adjacency_offsets[a + 1]; ++i)
    if (adjacency_nodes[i] == b && (best < 0 || edges[adjacency[i]].weight < edges[best].weight)) best = adjacency[i];
  return best;
}

Se2Map build_se2_map(const CollisionWorld& world, const Esdf* esdf, const GraspSet& grasps,
                     const Se2MapOptions& options) {
  const auto t0 = Clock::now();
  check_options(options);
  const Scene& scene = world.scene();
  check_map_options(scene, options.map);
  std::optional<Se2Map> kept;
  std::vector<Se2Level> levels;
  std::optional<TurnSweep> sweep;
  int level_bins = scene.agent.yaw ? options.bins : 1;
  for (double v = options.map.voxel;; v *= 0.5) {
    if (Clock::now() >= options.map.deadline)
      throw TimeLimitReached("se2 map: the time limit ran out before the level with voxel " + std::to_string(v) +
                             " m; raise --time-limit or pass a larger --min-voxel");
    if (!sweep || sweep->bins() != level_bins)
      sweep.emplace(scene, level_bins, level_bins > 1 ? options.turn_checks : 1, options.map.feasibility.clearance_m);
    Se2Level level;
    Se2Map map = build_level(*sweep, esdf, grasps, v, options, level);
    map.bin_yaw = se2_bin_yaws(scene.object.yaw, level_bins);
    map.goal_bin = se2_goal_bins(scene.goal_yaw, map.bin_yaw);
    search(map);
    level.path = map.found();
    level.bins = level_bins;
    levels.push_back(level);
    if (!kept || map.found()) kept = std::move(map);
    if (kept->found() || 0.5 * v < options.map.min_voxel * (1.0 - 1e-9)) break;
    if (scene.agent.yaw) level_bins = std::min(2 * level_bins, max_bins(options));
  }
  Se2Map out = std::move(*kept);
  out.grasps = grasps;
  out.start_yaw = scene.object.yaw;
  out.levels = std::move(levels);
  out.steps = se2_steps(out, scene);
  out.total_s = seconds_since(t0);
  return out;
}

Se2Map build_se2_map(const CollisionWorld& world, const GraspOptions& grasp_options, const Se2MapOptions& options) {
  const auto t0 = Clock::now();
  check_options(options);
  const MapInputs in = map_inputs(world, grasp_options, options.map);
  Se2Map out = build_se2_map(world, in.esdf ? &*in.esdf : nullptr, in.grasps, options);
  out.grasps_s = in.grasps_s;
  out.esdf_s = in.esdf_s;
  out.total_s = seconds_since(t0);
  return out;
}

}  // namespace regrasp
