/// \file Regrasp walks (see regrasp_walks.h).
#include "planners/regrasp_walks.h"

#include <algorithm>
#include <deque>

#include "planners/planner_util.h"

namespace regrasp::detail {
namespace {

constexpr int kMaxChecks = 12;      ///< walk checks per placement() call
constexpr int kMaxRefuted = 256;    ///< areas refute() visits at most

}  // namespace

double walk_window(const Scene& scene) {
  return 2.0 * (circumradius(scene.object.shape) + 2.0 * scene.agent.radius + 0.25);
}

bool walks_nearby(const Problem& problem, const Config& at, const Vec2& p_OA, const NlpOptions& nlp,
                  Deadline deadline) {
  const Vec2 half = Vec2::Constant(0.5 * walk_window(*problem.scene));
  return transit_seed_exists(problem, at, p_OA, nlp, Rect{at.p_WO - half, at.p_WO + half}, deadline);
}

RegraspWalks::RegraspWalks(const Problem& problem, const RegraspMap& map, const NlpOptions& nlp)
    : problem_(problem), map_(map), nlp_(nlp), window_(walk_window(*problem.scene)) {}

bool RegraspWalks::walk(const Config& at, int k, bool global, Deadline deadline) const {
  const Vec2 g = anchored_grasp(problem_, at.p_WO, map_.anchors[static_cast<size_t>(k)], nlp_);
  return walks_nearby(problem_, at, g, nlp_, deadline) ||
         (global && transit_seed_exists(problem_, at, g, nlp_, problem_.scene->agent_center_bounds(), deadline));
}

bool RegraspWalks::pickable(const Vec2& p_WO, int k) const {
  const Vec2 g = anchored_grasp(problem_, p_WO, map_.anchors[static_cast<size_t>(k)], nlp_);
  return problem_.scene->agent_center_bounds().contains(p_WO + g) && problem_.world->agent_free(p_WO + g, nlp_.min_margin_m);
}

bool RegraspWalks::walkable(const Vec2& p, int u, int v, bool global, Deadline deadline) {
  return u == v ||
         walk(Config{p + anchored_grasp(problem_, p, map_.anchors[static_cast<size_t>(u)], nlp_), p}, v, global,
              deadline);
}

bool RegraspWalks::accessible(int node, const Config& config, int k, Deadline deadline) {
  const auto [it, fresh] = access_.try_emplace({node, k}, true);
  if (!fresh) return it->second;
  const Vec2 half = Vec2::Constant(0.5 * window_);
  if (((config.p_WA - config.p_WO).array().abs() < half.array()).all()) {
    it->second = walk(config, k, true, deadline);
    return it->second;
  }
  auto [flood, first] = flood_.try_emplace(node);
  if (first) {
    std::vector<Vec2> grasps;
    for (const Vec2& anchor : map_.anchors) grasps.push_back(anchored_grasp(problem_, config.p_WO, anchor, nlp_));
    flood->second = reachable_grasps(problem_, config, grasps, nlp_, problem_.scene->agent_center_bounds(),
                                     nlp_.grid_m, 1 << 22, deadline);
  }
  it->second = flood->second[static_cast<size_t>(k)];
  return it->second;
}

std::optional<Vec2> RegraspWalks::placement(int area, int u, int v, const Rect* goal, bool global, Deadline deadline) {
  auto& refuted = refuted_[{u, v}];
  // Cells within two voxels of a refuted placement count as refuted; within this call, checks are
  // spread a quarter window apart. Only the map's own placement may be checked globally.
  const double near = 2.0 * map_.grid.voxel, spread = 0.25 * window_;
  auto close_to = [](const std::vector<Vec2>& pts, const Vec2& q, double d) {
    return std::any_of(pts.begin(), pts.end(), [&](const Vec2& r) { return (r - q).norm() < d; });
  };
  std::vector<Vec2> tried;
  auto check = [&](const Vec2& q, bool whole_scene) {
    tried.push_back(q);
    if (walkable(q, u, v, whole_scene, deadline)) return true;
    refuted.push_back(q);
    return false;
  };
  const Vec2 p = map_.placement(area, u, v, goal);
  if (!close_to(refuted, p, near) && check(p, global)) return p;
  std::vector<std::pair<double, int>> cells;
  for (int c : map_.areas[static_cast<size_t>(area)].cells)
    cells.emplace_back(-std::min(map_.phi(c, u), map_.phi(c, v)), c);
  std::stable_sort(cells.begin(), cells.end());
  for (const auto& cell : cells) {
    if (static_cast<int>(tried.size()) >= kMaxChecks || Clock::now() >= deadline) break;
    const Vec2 q = map_.grid.center(cell.second);
    if (close_to(refuted, q, near) || close_to(tried, q, spread)) continue;
    if (check(q, false)) return q;
  }
  return std::nullopt;
}

int RegraspWalks::refute(MapState& state, int area, int u, int v, Deadline deadline) {
  std::vector<std::pair<int, int>> edges;
  std::vector<char> seen(map_.areas.size(), 0);
  std::deque<int> queue{area};
  seen[static_cast<size_t>(area)] = 1;
  bool first = true;
  while (!queue.empty() && static_cast<int>(edges.size()) < kMaxRefuted) {
    const int a = queue.front();
    queue.pop_front();
    // The area the refinement asked about is refuted already; its neighbours are checked.
    if (!first && placement(a, u, v, nullptr, false, deadline)) continue;
    first = false;
    edges.emplace_back(map_.node_of(a, u), map_.node_of(a, v));
    for (int b : map_.areas[static_cast<size_t>(a)].neighbours)
      if (!seen[static_cast<size_t>(b)] && map_.node_of(b, u) >= 0 && map_.node_of(b, v) >= 0) {
        seen[static_cast<size_t>(b)] = 1;
        queue.push_back(b);
      }
  }
  block_edges(map_, state, edges);
  return static_cast<int>(edges.size());
}

}  // namespace regrasp::detail
