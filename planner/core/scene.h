#pragma once
/// \file The scene: one disc agent, the target object, optional further movables (blockers), static
/// obstacles, a goal rectangle. File formats: DESIGN.md section 2 (YAML) and rai's `.g` (core/rai_g.h).
/// Loading validates everything and throws InputError.
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"

namespace regrasp {

/// The 2-DoF disc agent, read from its URDF: two prismatic joints (x, y) and a cylinder collision link.
struct AgentModel final {
  std::filesystem::path urdf;  ///< resolved path of the URDF file (for a rai scene: the `.g` file)
  /// The URDF document when the agent was built in memory (a rai `.g` scene's disc); empty when it
  /// was read from `urdf`. Readers of the URDF (the physics replay) parse this text if it is set.
  std::string urdf_text;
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
  Obstacle() = default;
  Obstacle(const Shape& shape_, const Pose2& pose_, std::string name_ = {}, std::string movable_ = {})
      : shape(shape_), pose(pose_), name(std::move(name_)), movable(std::move(movable_)) {}
  Shape shape;
  Pose2 pose;
  std::string name;     ///< label from the scene file (a rai frame name), may be empty
  /// Name of the movable resting here when the obstacle stands for one (single_object_scene());
  /// empty for a static obstacle.
  std::string movable;
};

/// A movable object. It never rotates (the agent only translates), so its pose is its centre.
struct MovableObject final {
  std::string name = "object";  ///< unique among the scene's movables, [A-Za-z0-9_.-]+
  Shape shape;
  Vec2 start{0.0, 0.0};  ///< centre at the start (m)
  double mass = 0.5;     ///< kg, for the physics replay
};

/// Where a scene's movables are: the target's centre and the centre of each of Scene::movables (m).
struct Arrangement final {
  Vec2 p_WO{0.0, 0.0};     ///< the target object
  std::vector<Vec2> p_WM;  ///< Scene::movables[i], same order and size
};

/// One target of a scene with several (DESIGN.md 2b `goals:`; a rai `.lgp` terminal): the movable
/// called `object` must end with its centre inside `region` (m).
struct Goal final {
  std::string object;
  Rect region;
};

/// A loaded and validated scene. Immutable value type.
struct Scene final {
  std::string name;              ///< [a-z0-9_-]+
  std::filesystem::path file;    ///< the scene file as given
  Rect bounds;                   ///< the agent disc and the object stay inside
  AgentModel agent;
  Vec2 agent_start{0.0, 0.0};
  MovableObject object;          ///< the target object
  /// Further movables (blockers): obstacles to every motion they are not part of, which a planner
  /// may move out of the way. Empty for a single-object scene.
  std::vector<MovableObject> movables;
  Rect goal;                     ///< the target object's centre must end inside
  std::vector<Obstacle> obstacles;
  /// Every target with its goal when there are several: goals[0] is {object.name, goal}, the others
  /// name movables of Scene::movables, each once. Empty: the one target `object` into `goal`.
  /// Movables in no goal may end anywhere.
  std::vector<Goal> goals;

  /// Every goal: `goals`, or {object.name, goal} when it is empty.
  [[nodiscard]] std::vector<Goal> targets() const;

  /// The target or the movable called `wanted`; null if there is none.
  [[nodiscard]] const MovableObject* find_movable(const std::string& wanted) const;
  /// Every movable at its start.
  [[nodiscard]] Arrangement start_arrangement() const;

  /// Rectangle the agent centre must stay in: bounds shrunk by the radius, intersected with the
  /// joint limits (the tighter of the two holds).
  [[nodiscard]] Rect agent_center_bounds() const;
  /// Rectangle the object centre must stay in: bounds shrunk by the object's half extents.
  [[nodiscard]] Rect object_center_bounds() const;
  /// Rectangle the centre of movable `m` must stay in: bounds shrunk by its half extents.
  [[nodiscard]] Rect movable_center_bounds(const MovableObject& m) const;
};

/// Loads, validates and returns the scene in `file`: a rai scene (core/rai_g.h) if its extension is
/// `.g`, else YAML (DESIGN.md section 2). Relative paths inside are relative to the file.
/// Throws InputError naming the file, key path and fix for any problem (malformed YAML, unknown or
/// missing key, wrong type, non-positive size, NaN, missing mesh or URDF, agent, object or a movable
/// starting in collision or out of bounds, two movables with one name, goal out of bounds).
[[nodiscard]] Scene load_scene(const std::filesystem::path& file);

/// The single-object scene of moving the movable `moved` (the target's or a blocker's name) with
/// every other movable resting where `at` puts it: its `object` is that movable at its place in `at`,
/// `movables` is empty, and `obstacles` are the static ones followed by the resting movables, each
/// named by Obstacle::movable (so every movable is an obstacle to the motions it is not part of). The
/// goal stays the target's (Scene::goals: cleared, one target). Throws std::invalid_argument for an unknown name or an `at` whose size
/// differs from Scene::movables.
[[nodiscard]] Scene single_object_scene(const Scene& scene, const std::string& moved, const Arrangement& at);
/// The target moving, every other movable a fixed obstacle where it starts: what the single-object
/// planners solve on a scene with movables when no blocker is moved (`regrasp map`, `plan
/// --fixed-movables`; planners/blockers.h moves them). The scene itself if it has
/// no movables.
[[nodiscard]] Scene movables_as_obstacles(const Scene& scene);

/// Loads the agent model from a URDF file. Throws InputError (naming the file) on any problem.
[[nodiscard]] AgentModel load_agent_urdf(const std::filesystem::path& urdf);
/// Loads the agent model from URDF text built in memory; `source` names it in messages and becomes
/// AgentModel::urdf, the text AgentModel::urdf_text. Throws InputError on any problem.
[[nodiscard]] AgentModel load_agent_urdf_text(const std::string& xml, const std::filesystem::path& source);

/// Loads a mesh (STL, OBJ, anything assimp reads) scaled by `scale` to metres. Throws InputError.
[[nodiscard]] MeshShape load_mesh(const std::filesystem::path& file, double scale);

}  // namespace regrasp
