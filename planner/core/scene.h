#pragma once
/// \file The scene: one disc agent, one movable object, static obstacles, a goal rectangle.
/// File format: DESIGN.md section 2 (YAML). Loading validates everything and throws InputError.
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"

namespace regrasp {

/// The 2-DoF disc agent, read from its URDF: two prismatic joints (x, y) and a cylinder collision link.
struct AgentModel final {
  std::filesystem::path urdf;  ///< resolved path of the URDF file
  std::string name;            ///< robot name in the URDF
  double radius = 0.0;         ///< collision cylinder radius (m)
  double height = 0.0;         ///< collision cylinder length (m)
  double mass = 1.0;           ///< total mass of the moving links (kg)
  Rect joint_limits;           ///< joint limits of x and y (m), bound the agent centre
  double max_velocity = 1.0;   ///< the smaller of the two joint velocity limits (m/s)
  double max_effort = 100.0;   ///< the smaller of the two joint effort limits (N)
};

/// A static obstacle: a shape at a pose.
struct Obstacle final {
  Shape shape;
  Pose2 pose;
};

/// The movable object. It never rotates (the agent only translates), so its pose is its centre.
struct MovableObject final {
  Shape shape;
  Vec2 start{0.0, 0.0};  ///< centre at the start (m)
  double mass = 0.5;     ///< kg, for the physics replay
};

/// A loaded and validated scene. Immutable value type.
struct Scene final {
  std::string name;              ///< [a-z0-9_-]+
  std::filesystem::path file;    ///< the scene file as given
  Rect bounds;                   ///< the agent disc and the object stay inside
  AgentModel agent;
  Vec2 agent_start{0.0, 0.0};
  MovableObject object;
  Rect goal;                     ///< the object centre must end inside
  std::vector<Obstacle> obstacles;

  /// Rectangle the agent centre must stay in: bounds shrunk by the radius, intersected with the
  /// joint limits (the tighter of the two holds).
  [[nodiscard]] Rect agent_center_bounds() const;
  /// Rectangle the object centre must stay in: bounds shrunk by the object's half extents.
  [[nodiscard]] Rect object_center_bounds() const;
};

/// Loads, validates and returns the scene in `file`. Relative paths inside are relative to the file.
/// Throws InputError naming the file, key path and fix for any problem (malformed YAML, unknown or
/// missing key, wrong type, non-positive size, NaN, missing mesh or URDF, agent or object starting in
/// collision or out of bounds, goal out of bounds).
[[nodiscard]] Scene load_scene(const std::filesystem::path& file);

/// Loads the agent model from a URDF file. Throws InputError (naming the file) on any problem.
[[nodiscard]] AgentModel load_agent_urdf(const std::filesystem::path& urdf);

/// Loads a mesh (STL, OBJ, anything assimp reads) scaled by `scale` to metres. Throws InputError.
[[nodiscard]] MeshShape load_mesh(const std::filesystem::path& file, double scale);

}  // namespace regrasp
