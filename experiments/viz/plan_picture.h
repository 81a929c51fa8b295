#pragma once
/// \file Picture of a plan over its scene (like the paper's Fig. 1b): the object's path coloured by
/// grasp, the object at every pick and place (turned as a yaw agent turned it), the agent's transit
/// paths dashed.
#include <filesystem>

#include "core/carried_pose.h"
#include "core/plan.h"
#include "core/scene.h"

namespace regrasp::viz {

/// core/carried_pose.h, here for the pictures' callers.
using ::regrasp::carried_pose;

/// Writes the picture (.png or .svg). Throws InputError if the file cannot be written.
void write_plan_picture(const Scene& scene, const Plan& plan, const std::filesystem::path& path,
                        int width_px = 900);

}  // namespace regrasp::viz
