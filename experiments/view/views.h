#pragma once
/// \file Whole pages' data for the viewer (view_page.h writes them): a scene with its regrasp map, a
/// plan with the map, its physics replay and the search's attempts, a bench folder.
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/plan.h"
#include "core/scene.h"
#include "map/grasps.h"
#include "map/regrasp_map.h"
#include "planners/planner.h"

namespace regrasp::view {

/// What a page shows besides the scene.
struct ViewOptions final {
  bool map = true;     ///< build the regrasp map of the target among the resting movables and show it
                       ///< (not for an agent that is not one disc: AgentModel::round())
  bool replay = true;  ///< replay the plan in Bullet physics and show it beside the plan
  GraspOptions grasps;  ///< the map's anchors (as `regrasp map`: K = 24, seed 1)
  MapOptions map_options;  ///< the map (as `regrasp map`)
  int max_frames = 4000;   ///< replay frames recorded at most (> 0)
};

/// {kind: "scene", title, scene, map?}.
[[nodiscard]] nlohmann::json scene_view(const Scene& loaded, const ViewOptions& options);

/// {kind: "plan", title, scene, map?, plan, replay?, attempts?}: `file` planned in `loaded` (with its
/// movables); `attempts` are the search's refinement calls (PlanFile::attempts; left out if it has
/// none). The map uses the plan's seed; the replay runs only if the plan has phases.
[[nodiscard]] nlohmann::json plan_view(const Scene& loaded, const PlanFile& file, const ViewOptions& options);

/// {kind: "bench", title, bench} of a folder written by `regrasp bench --out DIR` (bench_data()).
[[nodiscard]] nlohmann::json bench_view(const std::filesystem::path& dir);

}  // namespace regrasp::view
