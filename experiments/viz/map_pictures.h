#pragma once
/// \file Pictures of the regrasp map (like the paper's Fig. 2-4): grasp anchors, ESDF heat map,
/// segmentation into areas, and the regrasp sequence over the scene. Each writes .png or .svg and
/// throws InputError if the file cannot be written.
#include <filesystem>
#include <vector>

#include "collision/esdf.h"
#include "core/scene.h"
#include "map/graph_search.h"
#include "map/grasps.h"
#include "map/regrasp_map.h"
#include "viz/canvas.h"

namespace regrasp::viz {

/// Fig. 2: every grasp NLP solution coloured by its cluster, the anchors as large discs, around the
/// object at the origin.
void write_grasps_picture(const Scene& scene, const GraspSet& grasps, const std::filesystem::path& path,
                          int width_px = 700);
/// Fig. 3b: ESDF heat map (distance to the nearest obstacle, dark = near, yellow = far), obstacles
/// brown, with a colour bar.
void write_esdf_picture(const Scene& scene, const Esdf& esdf, const std::filesystem::path& path,
                        int width_px = 900);
/// Fig. 3c / 4a: cells coloured by area, black where the object fits but has no valid grasp, light
/// grey where the object collides; walls brown; the start object and goal drawn on top.
void write_segmentation_picture(const Scene& scene, const RegraspMap& map, const std::filesystem::path& path,
                                int width_px = 900);
/// Fig. 4b: the regrasp sequence `path` (nodes) over the scene: the areas it crosses tinted in the
/// colour of the grasp carried through them, the rest of the graph faint (area centres joined where
/// a transport edge exists); at the start, at every regrasp placement and at the goal the object
/// with its anchors as small discs (grey: not valid there, coloured: valid) and the grasp(s) used
/// there large with the agent disc outlined.
void write_graph_picture(const Scene& scene, const RegraspMap& map, const std::vector<int>& path,
                         const std::filesystem::path& file, int width_px = 900);

/// Colour of grasp k of K (evenly spaced hues, the same in every map picture).
[[nodiscard]] Color grasp_color(int k, int count);

}  // namespace regrasp::viz
