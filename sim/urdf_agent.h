#pragma once
/// \file The agent's kinematic chain read from its URDF (urdfdom), in the form the Bullet multibody needs.
/// Supported: a serial chain from the root link through prismatic and fixed joints, exactly two prismatic
/// joints (world x, then world y), no rotated joint, inertial or collision frames (the agent only
/// translates), optionally one revolute or continuous joint about z after them (the yaw, DESIGN.md 2b),
/// and one link with the collision elements: a cylinder (axis z, on the yaw axis), the agent disc, or
/// below a yaw joint boxes and cylinders at x, y offsets and yaws about z (AgentModel::body).
#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/scene.h"

namespace regrasp::sim {

/// One link below the root, connected to the previous link (or the root) by `joint`.
struct ChainLink final {
  std::string name;
  std::string joint;       ///< name of the joint to the parent
  bool prismatic = false;  ///< prismatic (axis along x or y of the world)
  bool revolute = false;   ///< revolute or continuous about z (the yaw); neither: fixed
  bool continuous = false; ///< a continuous yaw joint (no position limits)
  Vec3 axis{0, 0, 0};      ///< unit joint axis (world = parent frame; no rotations), prismatic or revolute
  double lower = 0.0;      ///< joint limits (m; rad for the yaw), not for fixed or continuous joints
  double upper = 0.0;
  double effort = 0.0;     ///< N (N m for the yaw)
  double velocity = 0.0;   ///< m/s (rad/s for the yaw)
  Vec3 p_PJ{0, 0, 0};      ///< joint origin in the parent link frame (m)
  double mass = 0.0;       ///< kg, > 0
  Vec3 inertia{0, 0, 0};   ///< principal moments about the centre of mass (kg m^2), > 0
  Vec3 p_LC{0, 0, 0};      ///< centre of mass in the link frame (m)
};

/// The chain; links[0] hangs from the (fixed) root link, which coincides with the world frame.
struct AgentChain final {
  std::string name;               ///< robot name
  std::vector<ChainLink> links;
  int x_link = -1;                ///< index of the prismatic joint along world x
  int y_link = -1;                ///< index of the prismatic joint along world y (after x_link)
  int yaw_link = -1;              ///< index of the yaw joint (after y_link), -1 for a 2-DoF agent
  int collider_link = -1;         ///< index of the link carrying the collision elements
  Vec3 p_LK{0, 0, 0};             ///< centre of the first collision element in that link frame (m)
  double radius = 0.0;            ///< the disc's cylinder radius (m); 0 for an agent that is not one disc
  double length = 0.0;            ///< the first element's length along z (m)
  /// One collision element: a box or a cylinder (`shape`, its centre at p_LP, turned by `yaw` about z).
  struct Part final {
    Shape shape;
    Vec3 p_LP{0, 0, 0};  ///< centre in the collider link frame (m)
    double yaw = 0.0;    ///< rad
  };
  std::vector<Part> parts;        ///< every collision element (the disc: one cylinder at p_LK)

  /// World position of link i's frame with every joint at zero (m).
  [[nodiscard]] Vec3 link_origin_at_zero(int i) const;
  /// World position of the cylinder centre with every joint at zero (m).
  [[nodiscard]] Vec3 collider_at_zero() const;
};

/// Reads the chain from a URDF file. Throws InputError naming the file, the link or joint and the fix.
[[nodiscard]] AgentChain read_agent_chain(const std::filesystem::path& urdf);
/// The chain of a scene's agent: from AgentModel::urdf_text when it was built in memory (a rai scene),
/// else from the file AgentModel::urdf.
[[nodiscard]] AgentChain read_agent_chain(const AgentModel& agent);

}  // namespace regrasp::sim
