#pragma once
/// \file The scene: one disc agent, the target object, optional further movables (blockers), static
/// obstacles, a goal rectangle. File formats: DESIGN.md section 2 (YAML) and rai's `.g` (core/rai_g.h).
/// Loading validates everything and throws InputError.
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/geometry.h"

namespace regrasp {

/// The third joint of an agent URDF (DESIGN.md 2b): `yaw`, revolute or continuous about z, after the
/// prismatic x and y joints. The planners hold it at its start value 0, except RMP's turning
/// pick/place from the start (nlp/turning.h), tried where the unturned search finds no plan.
struct YawJoint final {
  std::string name;            ///< joint name in the URDF
  bool continuous = false;     ///< a continuous joint (no position limits)
  double lower = -M_PI;        ///< position limits (rad), lower <= 0 <= upper; +-inf if continuous
  double upper = M_PI;
  double max_velocity = 1.0;   ///< rad/s
  double max_effort = 100.0;   ///< N m
};

/// The agent, read from its URDF: two prismatic joints (x, y), optionally a yaw joint after them, and
/// its collision geometry on the last link: a cylinder centred on the joints (a disc), or, below a yaw
/// joint only, a box or several boxes and cylinders (`body`: a rectangular pusher, a two-finger hand).
struct AgentModel final {
  std::filesystem::path urdf;  ///< resolved path of the URDF file (for a rai scene: the `.g` file)
  /// The URDF document when the agent was built in memory (a rai `.g` scene's disc); empty when it
  /// was read from `urdf`. Readers of the URDF (the physics replay) parse this text if it is set.
  std::string urdf_text;
  std::string name;            ///< robot name in the URDF
  /// The disc's radius (m) when `body` is none; else the circumradius of `body` about the yaw axis
  /// (the smallest disc about the agent centre holding every pose of it): what bounds, scene checks
  /// and the conservative pre-filters use for a non-round agent.
  double radius = 0.0;
  double height = 0.0;         ///< collision geometry's extent along z (m)
  /// The collision geometry of an agent that is not one centred disc, in its own frame (origin on the
  /// joint axes, x its forward at yaw 0; a box, or a compound of boxes and cylinders at x, y offsets and
  /// yaws); none for a disc (every 2-DoF agent, and a yaw disc centred on its axis).
  std::optional<Shape> body;
  double mass = 1.0;           ///< total mass of the moving links (kg)
  Rect joint_limits;           ///< joint limits of x and y (m), bound the agent centre
  double max_velocity = 1.0;   ///< the smaller of the two joint velocity limits (m/s)
  double max_effort = 100.0;   ///< the smaller of the two joint effort limits (N)
  /// The yaw joint, none for a 2-DoF agent. A disc with one plans as the 2-DoF disc, its yaw held at
  /// 0; where that finds no plan (or the goal's yaw needs a turn), the planners try turning
  /// pick/places (nlp/turning.h, traced "turning": RMP from the start, RND and RNDh from every
  /// configuration they expand); where RMP's turn from the start fails too, the SE(2) map
  /// (map/se2/se2_map.h) drives its refinement (planners/se2_refine.h, traced "se2_map" / "se2_pair").
  /// PLAN.json waypoints then carry the yaw ([t, x, y, yaw]).
  std::optional<YawJoint> yaw;

  /// True iff the agent is one disc centred on its joints (`body` none): its yaw never matters.
  [[nodiscard]] bool round() const { return !body.has_value(); }
  /// The collision geometry in the agent's frame: `body`, or the CylinderShape {radius, height}.
  [[nodiscard]] Shape shape() const { return body ? *body : Shape{CylinderShape{radius, height}}; }
};

/// Throws InputError naming the agent's URDF, what `what` (e.g. "regrasp plan") cannot do for an agent
/// that is not one disc, and the fix, when `agent` is not round(); nothing for a disc. The planners'
/// NLPs put a disc against the object; a box or several-shape agent is modelled, collision-checked,
/// mapped (map/grasps.h body_grasp_set), drawn and replayed, not yet planned for.
void require_round_agent(const AgentModel& agent, const std::string& what);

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

/// A movable object. Its start yaw is part of its rigid shape, held in a frame aligned with the world,
/// so its pose at the start is its centre; a yaw agent that turns it (nlp/turning.h) turns that shape
/// by the agent's turn since the pick (object yaw relative to `shape`).
struct MovableObject final {
  std::string name = "object";  ///< unique among the scene's movables, [A-Za-z0-9_.-]+
  /// The shape as it lies at the start, in a frame at its centre aligned with the world: the file's
  /// shape turned() by `yaw`. Maps, NLPs, collision and the replay use only this.
  Shape shape;
  Vec2 start{0.0, 0.0};  ///< centre at the start (m)
  /// Start yaw (rad, the file's third start number, 0 without it), already in `shape`: the object's
  /// orientation for goal checks, reports and a planner that turns objects.
  double yaw = 0.0;
  double mass = 0.5;     ///< kg, for the physics replay
};

/// Tolerance of a goal yaw given without `yaw_tolerance` (rad): 0.1 rad = 5.7 degrees. Set by
/// judgement (a tenth of a radian reads as "at that orientation"; the replay's carried objects turn by
/// less than 1e-3 rad), not on a benchmark.
inline constexpr double kDefaultYawToleranceRad = 0.1;

/// The orientation a goal asks of the target (DESIGN.md 2b `goal.yaw`, `goal.yaw_tolerance`): its
/// yaw must end within `tolerance` of `yaw`. Without one any final orientation counts.
struct GoalYaw final {
  double yaw = 0.0;                              ///< rad
  double tolerance = kDefaultYawToleranceRad;    ///< rad, in [0, pi]
  /// True iff an object at yaw `object_yaw` (rad) meets it.
  [[nodiscard]] bool met_by(double object_yaw) const { return angle_between(object_yaw, yaw) <= tolerance; }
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
  std::optional<GoalYaw> goal_yaw;  ///< the target's final orientation; none: any counts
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

/// Why the goal's yaw cannot be reached with the yaw held, or nothing if it can: the target keeps its
/// start yaw, and a goal yaw that it misses by more than the tolerance needs a turn. One line naming
/// the turn the goal needs. A 2-DoF agent's planners report it as infeasible; for an agent with a yaw
/// joint every method turns from the start instead (planners' decided_by_turning) on a scene without
/// movables besides the target; with them the blocker search reports it.
[[nodiscard]] std::optional<std::string> goal_yaw_unreachable(const Scene& scene);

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
/// goal rectangle stays the target's; its goal_yaw only when the target is the one moved (Scene::goals:
/// cleared, one target). Throws std::invalid_argument for an unknown name or an `at` whose size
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
