#pragma once
/// \file The Bullet dynamics world of one replay (double precision, btMultiBodyDynamicsWorld): floor,
/// static obstacles, every movable (the target object and Scene::movables) as a dynamic rigid body and
/// the agent as a multibody built from its URDF chain, its two prismatic joints (and its yaw joint, if
/// it has one) driven by velocity-and-position motors. Built fresh per replay so that a replay is
/// deterministic to the bit.
/// Bodies are numbered 0 (the target) and k (Scene::movables[k - 1]).
#include <cstdint>
#include <memory>

#include "core/geometry.h"
#include "core/scene.h"
#include "urdf_agent.h"

class btCollisionObject;

namespace regrasp::sim {

/// Physical parameters. Bullet multiplies the friction coefficients of the two bodies in contact.
struct PhysicsParams final {
  double gravity_mps2 = 9.81;
  double floor_friction = 1.0;     ///< floor x object = 0.5 with the default object friction
  double object_friction = 0.5;    ///< object x obstacle = 0.25, object x agent = 0.25
  double obstacle_friction = 0.5;
  double agent_friction = 0.5;
  double object_linear_damping = 0.05;   ///< Bullet damping fractions per second, in [0, 1]
  double object_angular_damping = 0.05;
  double collision_margin_m = 0.001;  ///< inside boxes and cylinders; hulls are inflated by it
  /// Joint motor: per step the motor asks for velocity v_target + position_gain * error / dt, limited
  /// by the URDF effort (impulse effort * dt). position_gain in (0, 1].
  double position_gain = 0.3;
  int solver_iterations = 50;
  /// Strict replay (issue 33): a held body keeps its floor contact and friction, so the agent drags it
  /// and its motors' effort must overcome the friction (the default leaves the floor out while held:
  /// its normal impulses fight the grasp constraint). `regrasp plan|replay|bench --strict-replay`.
  bool strict_hold = false;
};

/// Contacts of the last step, from Bullet's contact manifolds (points with distance <= 1 mm). The depth
/// of a contact is its penetration (-distance) or, if deeper, for a body the plan drives (the agent, or
/// the object while grasped), the penetration of that body moved to where the plan wants it (by the
/// agent's tracking lag) into the other body, in the exact geometry: the penetration the plan demands
/// where the physics stops the body (e.g. a plan through a wall). On a flat face that is the physical
/// depth plus the lag along the normal; round a corner, a body that lags behind its target along the
/// path may touch a wall that the target clears, and then only the physical depth counts.
struct ContactSummary final {
  double static_penetration_m = 0.0;  ///< deepest contact of agent or object with a static obstacle (m)
  int static_obstacle = -1;           ///< index of that obstacle in Scene::obstacles, -1 if none
  bool static_by_agent = false;       ///< true if that deepest contact is the agent's (else the object's)
  double agent_object_penetration_m = 0.0;  ///< agent into a movable it does not hold (m)
  int pushed_body = -1;                     ///< that movable's body number, -1 if none
  bool agent_touches_obstacle = false;      ///< any agent-obstacle contact point
};

class PhysicsWorld final {
 public:
  /// Builds the world: the movables at their starts, agent at Scene::agent_start. `dt` is the fixed
  /// step (s). Throws InputError for shapes Bullet cannot represent (e.g. a mesh part with < 4 points).
  PhysicsWorld(const Scene& scene, const AgentChain& chain, const PhysicsParams& params, double dt);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Motor targets for the agent centre: position p_WA (m) and velocity (m/s).
  void set_agent_target(const Vec2& p_WA, const Vec2& v_WA);
  /// Motor targets for the agent's yaw joint: angle (rad) and rate (rad/s); nothing without one.
  void set_agent_yaw_target(double yaw, double rate);
  /// Advances by one fixed step dt.
  void step();

  [[nodiscard]] Vec2 agent_position() const;  ///< p_WA (m), the cylinder centre
  [[nodiscard]] Vec2 agent_velocity() const;  ///< m/s
  [[nodiscard]] double agent_yaw() const;     ///< the yaw joint's angle (rad), 0 without one
  [[nodiscard]] Pose2 object_pose() const;    ///< centre p_WO (m) and yaw (rad) of the target (body 0)
  [[nodiscard]] std::size_t body_count() const;  ///< 1 + Scene::movables.size()
  [[nodiscard]] Pose2 body_pose(std::size_t k) const;  ///< centre (m) and yaw (rad) of body k
  [[nodiscard]] Vec3 object_velocity() const;  ///< linear velocity (m/s)
  [[nodiscard]] double object_angular_speed() const;  ///< rad/s

  /// Fixes body k (default: the target) to the agent link at their current relative pose (a
  /// btMultiBodyFixedConstraint). The held body then leaves the agent, and unless
  /// PhysicsParams::strict_hold the floor, out of its contacts.
  void attach(std::size_t k = 0);
  void detach();
  [[nodiscard]] bool attached() const;
  [[nodiscard]] int held_body() const;  ///< the body attached, -1 if none

  /// Scans the contact manifolds of the last step; `target_WA` is the planned agent centre (m).
  [[nodiscard]] ContactSummary contacts(const Vec2& target_WA) const;
  /// 64-bit hash of the bit patterns of every body's position, orientation and velocities.
  [[nodiscard]] std::uint64_t state_hash() const;

 private:
  /// Depth (m, >= 0) of `driven` moved by `lag` (m, in the plane) into `other` at its pose; 0 if apart.
  [[nodiscard]] double planned_depth(const btCollisionObject& driven, const btCollisionObject& other,
                                     const Vec2& lag) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace regrasp::sim
