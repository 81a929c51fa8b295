#pragma once
/// \file Algorithm 1 (Find Regrasp Plans): grasp anchors once, then regrasp maps at voxel v0, v0/2,
/// ... until a start-to-goal path exists or the voxel falls below gamma (MapOptions::finer_while_fewer:
/// on while the finer levels need fewer regrasps).
#include <optional>
#include <vector>

#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "map/graph_search.h"
#include "map/grasps.h"
#include "map/regrasp_map.h"

namespace regrasp {

/// One resolution level tried by Algorithm 1.
struct MapLevel final {
  double voxel = 0.0;   ///< m
  int cells = 0;
  int free_cells = 0;
  int areas = 0;
  int nodes = 0;
  int edges = 0;
  bool path = false;    ///< a start node reaches a goal node
  int min_regrasps = -1;  ///< min_regrasps() of the level (-1: no path)
  MapBuildStats stats;
};

/// Wall times (s). scores/segment/graph are summed over all levels; `final_*` is the level kept.
struct MapTimings final {
  double grasps_s = 0.0;
  double esdf_s = 0.0;       ///< built while the grasps are computed (not cached): total_s < the sum
  double scores_s = 0.0;
  double segment_s = 0.0;
  double graph_s = 0.0;
  double search_s = 0.0;     ///< find_paths + min_regrasps
  double final_level_s = 0.0;  ///< scores + segment + graph + search of the final level only
  double total_s = 0.0;      ///< everything, grasps included
};

/// Result of Algorithm 1: the final map, its query state and the best regrasp sequence.
struct RegraspPlans final {
  GraspSet grasps;
  RegraspMap map;                 ///< the level kept: the last one built, or with
                                  ///< MapOptions::finer_while_fewer the one of fewest regrasps;
                                  ///< the first (coarsest) level if none has a path
  MapState state;                 ///< make_state(map)
  int min_regrasps = -1;          ///< min_regrasps(map)
  std::vector<int> path;          ///< best start-to-goal node path (empty if none)
  std::vector<MapLevel> levels;
  MapTimings timings;
  [[nodiscard]] bool found() const { return !path.empty(); }
};

/// The ESDF voxel of a scene's map: options.esdf_voxel, raised (by factors of 1.01) until the ESDF
/// grid has at most options.esdf_max_cells cells.
[[nodiscard]] double map_esdf_voxel(const Scene& scene, const MapOptions& options);

/// Checks the options and the sizes of the first map level and of the ESDF grid (cheap: no grid is
/// built). Throws InputError naming the scene file and key, or the option, when they cannot work.
void check_map_options(const Scene& scene, const MapOptions& options);

/// Algorithm 1 with precomputed anchors and ESDF (esdf may be null: Bullet only). Throws InputError
/// on bad options (voxel <= 0, alpha outside (0, 1], ...), TimeLimitReached past options.deadline.
[[nodiscard]] RegraspPlans find_regrasp_plans(const CollisionWorld& world, const Esdf* esdf,
                                              const GraspSet& grasps, const MapOptions& options);
/// What every map of a scene starts from: the anchors (from the grasp cache, grasp_cache.h, unless
/// grasp_options.cache is off; else computed, while a second thread builds the ESDF) and the ESDF
/// (if options.use_esdf), with their wall times (s). Checks the options first (check_map_options).
struct MapInputs final {
  GraspSet grasps;
  std::optional<Esdf> esdf;
  double grasps_s = 0.0;
  double esdf_s = 0.0;
};
[[nodiscard]] MapInputs map_inputs(const CollisionWorld& world, const GraspOptions& grasp_options,
                                   const MapOptions& options);
/// Algorithm 1 from scratch: the anchors (from the grasp cache, grasp_cache.h, unless
/// grasp_options.cache is off; else computed, while a second thread builds the ESDF) and the ESDF
/// (if options.use_esdf), timing both.
[[nodiscard]] RegraspPlans find_regrasp_plans(const CollisionWorld& world, const GraspOptions& grasp_options,
                                              const MapOptions& options);

}  // namespace regrasp
