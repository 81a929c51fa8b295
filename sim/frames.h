#pragma once
/// \file PNG frames of a replay: the scene, the movables and the agent where the physics has them.
#include <filesystem>
#include <vector>

#include "core/geometry.h"
#include "core/scene.h"

namespace regrasp::sim {

/// What one frame shows.
struct FrameState final {
  double sim_time_s = 0.0;
  double plan_time_s = 0.0;
  int phase = 0;
  Vec2 p_WA{0, 0};      ///< simulated agent centre (m)
  double agent_yaw = 0.0;  ///< simulated yaw joint angle (rad), 0 without one
  Vec2 target{0, 0};    ///< planned agent centre (m)
  Pose2 object;         ///< simulated object pose
  bool grasped = false;  ///< the target is held
  std::vector<Pose2> movables;  ///< simulated poses of Scene::movables (drawn grey, green when held)
  int held_movable = -1;        ///< index into Scene::movables of the one held, -1 if none
};

/// Draws `state` over the scene into the PNG `file`, `width_px` wide: the agent a disc of `agent_radius`,
/// or its body (AgentModel::body) turned by the state's yaw. Throws InputError on write failure.
void write_frame(const Scene& scene, double agent_radius, const FrameState& state, const std::filesystem::path& file,
                 int width_px);

/// One picture of a whole replay: the object and agent at every state of `states` (in time order)
/// overlaid, later states more opaque, the agent's simulated path as a line. PNG or SVG by extension.
void write_strobe(const Scene& scene, double agent_radius, const std::vector<FrameState>& states,
                  const std::filesystem::path& file, int width_px);

}  // namespace regrasp::sim
