#pragma once
/// \file Collision queries against the static scene in Bullet (double precision, margin 0).
///
/// All bodies are vertical prisms resting on the floor, so every query is planar: distances are
/// horizontal distances between footprints. The agent is its URDF's collision geometry: a disc (round:
/// its yaw never matters), or below a yaw joint a box or several shapes (AgentModel::body), which the
/// agent queries taking a Pose2 turn (those taking a point hold it at yaw 0); the object is its shape,
/// and the object queries taking a Pose2 also turn it (issue 30: an agent with a yaw joint turns what
/// it carries). Bounds are not obstacles: callers check Scene::agent_center_bounds().
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/scene.h"

namespace regrasp {

/// Result of a signed-distance query between a moving body and one obstacle (or the object).
struct Contact final {
  /// Signed distance (m): > 0 separated, < 0 penetrating. Capped at the query's cutoff when nothing
  /// is nearer (then `obstacle` = -1 and `normal` = 0).
  double distance = std::numeric_limits<double>::infinity();
  /// Unit normal: the gradient of `distance` with respect to the queried body's position (points from
  /// the obstacle towards the body).
  Vec2 normal{0.0, 0.0};
  /// Witness point on the obstacle's surface (m, world frame).
  Vec2 point{0.0, 0.0};
  /// Index into Scene::obstacles, or -1.
  int obstacle = -1;
};

/// The static scene as a Bullet collision world, with the agent and the object as query shapes.
/// Immutable after construction. All const member functions are safe to call concurrently from
/// several threads (no shared mutable Bullet state).
class CollisionWorld final {
 public:
  explicit CollisionWorld(const Scene& scene);
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Nearest obstacle to the agent disc centred at p_WA, searched within `cutoff` (m).
  [[nodiscard]] Contact agent_nearest(const Vec2& p_WA,
                                      double cutoff = std::numeric_limits<double>::infinity()) const;
  /// Every obstacle closer than `cutoff` (m) to the agent disc at p_WA, in obstacle order.
  [[nodiscard]] std::vector<Contact> agent_contacts(const Vec2& p_WA, double cutoff) const;
  /// True iff the agent disc at p_WA keeps at least `clearance` (m) from every obstacle.
  [[nodiscard]] bool agent_free(const Vec2& p_WA, double clearance = 0.0) const;
  /// agent_free(p_WA[i], clearance) for every i, written to free[i] (1 or 0; sizes must match): the
  /// same answers, with one broad-phase query for all points (cheaper for points close together).
  void agent_free(std::span<const Vec2> p_WA, double clearance, std::span<std::uint8_t> free) const;

  /// The same three queries for the object with its centre at p_WO (carried or resting: the object
  /// only translates, so both are the same query).
  [[nodiscard]] Contact object_nearest(const Vec2& p_WO,
                                       double cutoff = std::numeric_limits<double>::infinity()) const;
  [[nodiscard]] std::vector<Contact> object_contacts(const Vec2& p_WO, double cutoff) const;
  [[nodiscard]] bool object_free(const Vec2& p_WO, double clearance = 0.0) const;

  /// Signed distance between the agent disc at p_WA and the object at p_WO; `normal` is the gradient
  /// with respect to p_WA, `point` the witness on the object, `obstacle` = -1.
  [[nodiscard]] Contact agent_object(const Vec2& p_WA, const Vec2& p_WO) const;

  /// The same queries for the object turned: centre X_WO.position(), turned by X_WO.yaw (rad) about
  /// its centre relative to the shape it starts with (Scene::object.shape, which holds the start yaw).
  /// Exact Bullet distances of the turned pieces, as the unturned queries (a yaw of exactly 0 gives
  /// their answers bit for bit). `normal` is the gradient with respect to the centre; the gradient
  /// with respect to the yaw is turn_rate(contact, centre) (object queries) or
  /// -turn_rate(contact, centre) (agent_object: the object turns, the agent is the queried body).
  [[nodiscard]] Contact object_nearest(const Pose2& X_WO,
                                       double cutoff = std::numeric_limits<double>::infinity()) const;
  [[nodiscard]] std::vector<Contact> object_contacts(const Pose2& X_WO, double cutoff) const;
  [[nodiscard]] bool object_free(const Pose2& X_WO, double clearance = 0.0) const;
  [[nodiscard]] Contact agent_object(const Vec2& p_WA, const Pose2& X_WO) const;

  /// The agent's queries at a pose: centre X_WA.position(), its body turned by X_WA.yaw (rad) about the
  /// centre. Exact Bullet distances of the turned pieces, as the object's; for a disc agent the yaw is
  /// ignored and the answers are those of the point queries; at yaw 0 they are those of the point
  /// queries for any agent. `normal` is the gradient with respect to the centre (agent_object: of the
  /// agent's centre, `point` the witness on the object).
  [[nodiscard]] Contact agent_nearest(const Pose2& X_WA,
                                      double cutoff = std::numeric_limits<double>::infinity()) const;
  [[nodiscard]] std::vector<Contact> agent_contacts(const Pose2& X_WA, double cutoff) const;
  [[nodiscard]] bool agent_free(const Pose2& X_WA, double clearance = 0.0) const;
  [[nodiscard]] Contact agent_object(const Pose2& X_WA, const Pose2& X_WO) const;

  [[nodiscard]] const Scene& scene() const;
  /// Scene::agent.radius: the disc's radius, or for an agent that is not a disc the circumradius of
  /// its body (a disc about its centre holding it at every yaw: a conservative bound, not its shape).
  [[nodiscard]] double agent_radius() const;
  /// True iff the agent is one disc centred on its joints (AgentModel::round()).
  [[nodiscard]] bool agent_round() const;
  /// Convex obstacle pieces the queries visit: one per box or cylinder, one per compound part or mesh
  /// hull, identical pieces once (a piece stands for every obstacle that has it; contacts name them all).
  [[nodiscard]] std::size_t pieces() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// How fast a contact's signed distance changes when the queried body turns about `pivot` (m, world
/// frame) at unit angular speed (m/rad): normal . (z x (point - pivot)). The witness `point` lies on the
/// obstacle, the body's own witness on the same normal line, so either gives this value (the
/// envelope theorem: the distance's derivative is that of the witness pair's separation).
[[nodiscard]] double turn_rate(const Contact& contact, const Vec2& pivot);

/// The collision world of moving the movable `moved` (the target's or a blocker's name) among the
/// scene's static obstacles and every other movable resting where `at` puts it: the world of
/// single_object_scene(scene, moved, at). A contact with a resting movable names it through
/// `world.scene().obstacles[contact.obstacle].movable`. Throws std::invalid_argument as
/// single_object_scene does.
[[nodiscard]] CollisionWorld resting_world(const Scene& scene, const std::string& moved, const Arrangement& at);

}  // namespace regrasp
