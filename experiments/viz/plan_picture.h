#pragma once
/// \file Picture of a plan over its scene (like the paper's Fig. 1b): the object's path coloured by
/// grasp, the object at every pick and place (turned as a yaw agent turned it), the agent's transit
/// paths dashed.
#include <filesystem>

#include "core/plan.h"
#include "core/scene.h"

namespace regrasp::viz {

/// The pose of the object a transfer carries, with the agent at waypoint `w` of that transfer `ph`
/// (Phase::grasp set): yaw (rad, relative to the object's MovableObject::shape) = `yaw_at_pick` + the
/// agent's turn since the pick (w.yaw - ph.path.front().yaw), centre = agent - R(yaw) Phase::grasp
/// (the grasp in the object's frame, as nlp::check_phases and the replay read it). An agent without
/// a yaw joint never turns: centre = agent - grasp, yaw = yaw_at_pick.
[[nodiscard]] Pose2 carried_pose(const Phase& ph, double yaw_at_pick, const Waypoint& w);

/// Writes the picture (.png or .svg). Throws InputError if the file cannot be written.
void write_plan_picture(const Scene& scene, const Plan& plan, const std::filesystem::path& path,
                        int width_px = 900);

}  // namespace regrasp::viz
