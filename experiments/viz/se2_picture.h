#pragma once
/// \file The picture of an SE(2) map's path (map/se2/se2_map.h): the object along the path's steps,
/// turned as the agent turns it. Writes .png or .svg; throws InputError if the file cannot be written.
#include <filesystem>

#include "core/scene.h"
#include "map/se2/se2_map.h"

namespace regrasp::viz {

/// The scene, the object's route (its centre over every step), the object outlined at the end of
/// every transport and at every pose of every turn, coloured by how far it is turned from its start
/// yaw (blue: not, yellow: the largest turn along the path), the agent disc outlined at each turn's pivot, black rings where it regrasps, the
/// object filled at the start and at the end. Without a path: the scene and a caption saying so.
void write_se2_path_picture(const Scene& scene, const Se2Map& map, const std::filesystem::path& file,
                            int width_px = 900);

}  // namespace regrasp::viz
