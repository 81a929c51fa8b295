/// \file Algorithm 1: multi-resolution regrasp maps (see regrasp_plans.h).
#include "map/regrasp_plans.h"

#include <chrono>
#include <cmath>
#include <optional>
#include <string>

#include "core/error.h"
#include "map/grasp_cache.h"

namespace regrasp {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void check_map_options(const Scene& scene, const MapOptions& options) {
  if (!(options.voxel > 0.0) || !std::isfinite(options.voxel))
    throw InputError("map: voxel = " + std::to_string(options.voxel) + " must be a positive length (m); pass --voxel 0.05");
  if (!(options.min_voxel > 0.0) || !std::isfinite(options.min_voxel))
    throw InputError("map: min voxel = " + std::to_string(options.min_voxel) +
                     " must be a positive length (m); pass --min-voxel 0.0125");
  check_score_options(options);
  (void)make_grid(scene, options.voxel);
  if (options.use_esdf) (void)check_esdf_size(scene, options.esdf_voxel);
}

RegraspPlans find_regrasp_plans(const CollisionWorld& world, const Esdf* esdf, const GraspSet& grasps,
                                const MapOptions& options) {
  check_map_options(world.scene(), options);
  const auto start_time = std::chrono::steady_clock::now();
  RegraspPlans out;
  out.grasps = grasps;
  for (double v = options.voxel;; v *= 0.5) {
    const auto t0 = std::chrono::steady_clock::now();
    if (t0 >= options.deadline)
      throw TimeLimitReached("map: the time limit ran out before the level with voxel " + std::to_string(v) +
                             " m; raise --time-limit or pass a larger --min-voxel");
    RegraspMap map = build_regrasp_map(world, esdf, grasps.anchors, v, options);
    const auto t1 = std::chrono::steady_clock::now();
    MapState state = make_state(map);
    const int start = best_start_node(map, state);
    out.timings.search_s += seconds_since(t1);
    out.timings.scores_s += map.stats.scores_s;
    out.timings.segment_s += map.stats.segment_s;
    out.timings.graph_s += map.stats.graph_s;
    MapLevel level;
    level.voxel = v;
    level.cells = map.grid.cells();
    level.free_cells = map.stats.free_cells;
    level.areas = static_cast<int>(map.areas.size());
    level.nodes = static_cast<int>(map.nodes.size());
    level.edges = static_cast<int>(map.edges.size());
    level.path = start >= 0;
    level.stats = map.stats;
    out.levels.push_back(level);
    out.path = start >= 0 ? path_to_goal(map, state, start) : std::vector<int>{};
    out.map = std::move(map);
    out.state = std::move(state);
    const auto t2 = std::chrono::steady_clock::now();
    out.min_regrasps = min_regrasps(out.map);
    out.timings.search_s += seconds_since(t2);
    out.timings.final_level_s = seconds_since(t0);
    if (out.found() || 0.5 * v < options.min_voxel * (1.0 - 1e-9)) break;
  }
  out.timings.total_s = seconds_since(start_time);
  return out;
}

RegraspPlans find_regrasp_plans(const CollisionWorld& world, const GraspOptions& grasp_options,
                                const MapOptions& options) {
  // Sizes first, before any expensive work: the first map level and the ESDF grid.
  check_map_options(world.scene(), options);
  const auto t0 = std::chrono::steady_clock::now();
  GraspSet grasps = cached_grasps(world, grasp_options);
  const double grasps_s = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  std::optional<Esdf> esdf;
  if (options.use_esdf) esdf.emplace(world.scene(), options.esdf_voxel);
  const double esdf_s = seconds_since(t1);
  RegraspPlans out = find_regrasp_plans(world, esdf ? &*esdf : nullptr, grasps, options);
  out.timings.grasps_s = grasps_s;
  out.timings.esdf_s = esdf_s;
  out.timings.total_s = seconds_since(t0);
  return out;
}

}  // namespace regrasp
