/// \file Algorithm 1: multi-resolution regrasp maps (see regrasp_plans.h).
#include "map/regrasp_plans.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <optional>
#include <string>
#include <thread>

#include "core/clock.h"
#include "core/error.h"
#include "map/grasp_cache.h"

namespace regrasp {
namespace {

MapLevel level_of(const RegraspMap& map, double voxel, int regrasps) {
  MapLevel level;
  level.voxel = voxel;
  level.cells = map.grid.cells();
  level.free_cells = map.stats.free_cells;
  level.areas = static_cast<int>(map.areas.size());
  level.nodes = static_cast<int>(map.nodes.size());
  level.edges = static_cast<int>(map.edges.size());
  level.path = regrasps >= 0;
  level.min_regrasps = regrasps;
  level.stats = map.stats;
  return level;
}

}  // namespace

double map_esdf_voxel(const Scene& scene, const MapOptions& options) {
  double v = options.esdf_voxel;
  if (!(v > 0.0) || !std::isfinite(v) || !(options.esdf_max_cells > 0.0)) return v;  // check_map_options says why
  const Vec2 size = scene.bounds.size();
  auto cells = [&](double voxel) { return (std::ceil(size.x() / voxel) + 4) * (std::ceil(size.y() / voxel) + 4); };
  if (cells(v) > options.esdf_max_cells)  // start near the answer, then step up
    v = std::max(v, std::sqrt(size.x() * size.y() / options.esdf_max_cells));
  while (cells(v) > options.esdf_max_cells && std::isfinite(v)) v *= 1.01;
  return v;
}

void check_map_options(const Scene& scene, const MapOptions& options) {
  if (!(options.voxel > 0.0) || !std::isfinite(options.voxel))
    throw InputError("map: voxel = " + std::to_string(options.voxel) + " must be a positive length (m); pass --voxel 0.05");
  if (!(options.min_voxel > 0.0) || !std::isfinite(options.min_voxel))
    throw InputError("map: min voxel = " + std::to_string(options.min_voxel) +
                     " must be a positive length (m); pass --min-voxel 0.0125");
  check_score_options(options);
  (void)make_grid(scene, options.voxel);
  if (!(options.finer_max_free_cells >= 0.0))
    throw InputError("map: finer_max_free_cells = " + std::to_string(options.finer_max_free_cells) +
                     " must be >= 0 (free cells of a finer level; 1e5 is the default)");
  if (!(options.esdf_max_cells > 0.0))
    throw InputError("map: ESDF max cells = " + std::to_string(options.esdf_max_cells) + " must be > 0");
  if (options.use_esdf) (void)check_esdf_size(scene, map_esdf_voxel(scene, options));
}

RegraspPlans find_regrasp_plans(const CollisionWorld& world, const Esdf* esdf, const GraspSet& grasps,
                                const MapOptions& options) {
  check_map_options(world.scene(), options);
  const auto start_time = std::chrono::steady_clock::now();
  RegraspPlans out;
  out.grasps = grasps;
  std::optional<RegraspMap> kept;  // the level the result is made of
  int kept_regrasps = -1;
  double kept_level_s = 0.0;
  for (double v = options.voxel;; v *= 0.5) {
    const auto t0 = std::chrono::steady_clock::now();
    if (t0 >= options.deadline) {
      if (kept_regrasps >= 0) break;  // a finer level was only a chance of fewer regrasps: keep the path
      throw TimeLimitReached("map: the time limit ran out before the level with voxel " + std::to_string(v) +
                             " m; raise --time-limit or pass a larger --min-voxel");
    }
    std::optional<RegraspMap> built;
    try {
      built = build_regrasp_map(world, esdf, grasps.anchors, grasps.yaws, v, options);
    } catch (const TimeLimitReached&) {
      if (kept_regrasps >= 0) break;  // the time ran out inside a finer level: keep the path
      throw;
    }
    RegraspMap& map = *built;
    const auto t1 = std::chrono::steady_clock::now();
    // The fewest regrasps first: >= 0 iff a start node reaches a goal node, so the weighted search
    // (make_state, the best path) runs on the final level only.
    const int regrasps = min_regrasps(map);
    out.levels.push_back(level_of(map, v, regrasps));
    out.timings.scores_s += map.stats.scores_s;
    out.timings.segment_s += map.stats.segment_s;
    out.timings.graph_s += map.stats.graph_s;
    out.timings.search_s += seconds_since(t1);
    const double finer_cells = 4.0 * map.stats.free_cells;  // about: the next level's free cells
    const bool better = !kept || (regrasps >= 0 && (kept_regrasps < 0 || regrasps < kept_regrasps));
    if (better) {
      kept = std::move(map);
      kept_regrasps = regrasps;
      kept_level_s = seconds_since(t0);
    }
    if (0.5 * v < options.min_voxel * (1.0 - 1e-9)) break;  // gamma reached
    if (kept_regrasps < 0) continue;                        // no path yet: Algorithm 1 goes on
    // A path: stop (Algorithm 1), unless finer_while_fewer asks for a finer level that may need
    // fewer regrasps: not below 0, not after a level that brought none fewer, not beyond the free cells.
    if (!options.finer_while_fewer || !better || kept_regrasps == 0 || finer_cells > options.finer_max_free_cells) break;
  }
  const auto t2 = std::chrono::steady_clock::now();
  out.state = make_state(*kept);
  const int start = best_start_node(*kept, out.state);
  out.path = start >= 0 ? path_to_goal(*kept, out.state, start) : std::vector<int>{};
  out.map = std::move(*kept);
  out.min_regrasps = kept_regrasps;
  out.timings.search_s += seconds_since(t2);
  out.timings.final_level_s = kept_level_s + seconds_since(t2);
  out.timings.total_s = seconds_since(start_time);
  return out;
}

MapInputs map_inputs(const CollisionWorld& world, const GraspOptions& grasp_options, const MapOptions& options) {
  // Sizes first, before any expensive work: the first map level and the ESDF grid.
  check_map_options(world.scene(), options);
  const auto t0 = std::chrono::steady_clock::now();
  MapInputs in;
  auto build_esdf = [&](int threads) {
    const auto t1 = std::chrono::steady_clock::now();
    if (options.use_esdf) in.esdf.emplace(world.scene(), map_esdf_voxel(world.scene(), options), threads);
    in.esdf_s = seconds_since(t1);
  };
  // An agent that is not one disc: its grasp poses (body_grasps, no Ipopt, not cached: cheap).
  std::optional<GraspSet> grasps =
      world.agent_round() ? read_cached_grasps(world, grasp_options) : body_grasp_set(world, grasp_options.count);
  in.grasps_s = seconds_since(t0);
  if (grasps) {
    build_esdf(options.threads);
  } else {
    // The ESDF does not depend on the anchors: one thread builds it while this one runs the grasp
    // NLPs (Ipopt stays on the calling thread: it is not thread-safe).
    std::exception_ptr esdf_error;
    std::thread esdf_thread([&] {
      try {
        build_esdf(1);
      } catch (...) {
        esdf_error = std::current_exception();
      }
    });
    try {
      grasps = generate_grasps(world, grasp_options);
    } catch (...) {
      esdf_thread.join();
      throw;
    }
    in.grasps_s = seconds_since(t0);
    esdf_thread.join();
    if (esdf_error) std::rethrow_exception(esdf_error);
    (void)store_cached_grasps(world, grasp_options, *grasps);
  }
  in.grasps = std::move(*grasps);
  return in;
}

RegraspPlans find_regrasp_plans(const CollisionWorld& world, const GraspOptions& grasp_options,
                                const MapOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const MapInputs in = map_inputs(world, grasp_options, options);
  RegraspPlans out = find_regrasp_plans(world, in.esdf ? &*in.esdf : nullptr, in.grasps, options);
  out.timings.grasps_s = in.grasps_s;
  out.timings.esdf_s = in.esdf_s;
  out.timings.total_s = seconds_since(t0);
  return out;
}

}  // namespace regrasp
