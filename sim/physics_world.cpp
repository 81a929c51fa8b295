// The Bullet world of one replay. Collision groups keep the agent off the floor (it hovers on its
// prismatic joints, its cylinder bottom at z = 0) while the movables rest on it with friction.
#include "physics_world.h"

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"

namespace regrasp::sim {
namespace {

static_assert(sizeof(btScalar) == sizeof(double), "link against bullet-float64 (BT_USE_DOUBLE_PRECISION)");

enum Role : int { kFloor = 0, kObstacle = 1, kObject = 2, kAgent = 3, kGhost = 4 };
// Collision filter groups and masks.
constexpr int kFloorGroup = 1 << 6, kObstacleGroup = 1 << 7, kObjectGroup = 1 << 8, kAgentGroup = 1 << 9;
constexpr int kFloorMask = kObjectGroup;
constexpr int kObstacleMask = kObjectGroup | kAgentGroup;
// Movables (the target and the others) share the object group, so they collide with each other.
constexpr int kObjectMask = kFloorGroup | kObstacleGroup | kAgentGroup | kObjectGroup;
// A grasped body: off the floor and the agent (they would fight the constraint), on the rest.
constexpr int kHeldMask = kObstacleGroup | kObjectGroup;
constexpr int kAgentMask = kObstacleGroup | kObjectGroup;
constexpr double kGraspMaxForce = 1000.0;  // N, the fixed grasp constraint's force bound

btVector3 bt(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

struct PhysicsWorld::Impl {
  PhysicsParams params;
  AgentChain chain;
  double dt = 1.0 / 240.0;
  Vec2 p_zero{0, 0};  // agent centre with both joints at 0

  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> statics;  // floor, then the obstacles
  /// The movables: bodies[0] the target object, bodies[k] Scene::movables[k - 1] (user index 2 = k).
  std::vector<std::unique_ptr<btRigidBody>> bodies;
  int held = -1;  ///< the body the grasp holds, -1 if none
  std::unique_ptr<btMultiBody> agent;
  std::unique_ptr<btMultiBodyLinkCollider> collider;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> ghosts;  // see build_agent
  std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;  // x, y (, yaw)
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::unique_ptr<btMultiBodyFixedConstraint> grasp;

  ~Impl() {
    if (!world) return;
    if (grasp) world->removeMultiBodyConstraint(grasp.get());
    for (auto& m : motors) world->removeMultiBodyConstraint(m.get());
    for (auto& l : limits) world->removeMultiBodyConstraint(l.get());
    if (collider) world->removeCollisionObject(collider.get());
    for (auto& g : ghosts) world->removeCollisionObject(g.get());
    if (agent) world->removeMultiBody(agent.get());
    for (auto& b : bodies) world->removeRigidBody(b.get());
    for (auto& s : statics) world->removeRigidBody(s.get());
    world.reset();
  }

  template <class T, class... Args>
  T* own_shape(Args&&... args) {
    auto s = std::make_unique<T>(std::forward<Args>(args)...);
    T* raw = s.get();
    shapes.push_back(std::move(s));
    return raw;
  }

  /// A compound holding `shape` with its floor-level bottom at z = z_base of the compound frame.
  btCompoundShape* make_compound(const Shape& shape, double z_base, const std::string& where) {
    auto* compound = own_shape<btCompoundShape>();
    const double h = height(shape);
    btTransform centre = btTransform::getIdentity();
    centre.setOrigin(btVector3(0, 0, z_base + 0.5 * h));
    if (const auto* box = std::get_if<BoxShape>(&shape)) {
      auto* b = own_shape<btBoxShape>(bt(0.5 * box->size));
      b->setMargin(params.collision_margin_m);
      compound->addChildShape(centre, b);
    } else if (const auto* cyl = std::get_if<CylinderShape>(&shape)) {
      auto* c = own_shape<btCylinderShapeZ>(btVector3(cyl->radius, cyl->radius, 0.5 * cyl->height));
      c->setMargin(params.collision_margin_m);
      compound->addChildShape(centre, c);
    } else if (const auto* parts = std::get_if<CompoundShape>(&shape)) {
      for (const auto& part : parts->parts) {  // each part rests on the floor: bottom at z_base
        const Shape s = part_shape(part);
        btTransform X(btQuaternion(btVector3(0, 0, 1), part.pose.yaw),
                      btVector3(part.pose.x, part.pose.y, z_base + 0.5 * height(s)));
        btConvexInternalShape* child = nullptr;
        if (const auto* b = std::get_if<BoxShape>(&s)) child = own_shape<btBoxShape>(bt(0.5 * b->size));
        else child = own_shape<btCylinderShapeZ>(btVector3(std::get<CylinderShape>(s).radius,
                                                           std::get<CylinderShape>(s).radius, 0.5 * height(s)));
        child->setMargin(params.collision_margin_m);
        compound->addChildShape(X, child);
      }
    } else {
      const auto& mesh = std::get<MeshShape>(shape);
      for (std::size_t p = 0; p < mesh.parts.size(); ++p) {
        if (mesh.parts[p].size() < 4)
          throw InputError(where + ": mesh part " + std::to_string(p) + " of " + mesh.file.string() +
                           " has fewer than 4 vertices; Bullet needs a solid convex hull");
        auto* hull = own_shape<btConvexHullShape>();
        for (const Vec3& v : mesh.parts[p]) hull->addPoint(btVector3(v.x(), v.y(), v.z() + z_base), false);
        hull->recalcLocalAabb();
        hull->setMargin(params.collision_margin_m);
        compound->addChildShape(btTransform::getIdentity(), hull);
      }
    }
    return compound;
  }

  btRigidBody* add_static(btCollisionShape* shape, const btTransform& pose, int role, int index, double mu,
                          int group, int mask) {
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape);
    info.m_startWorldTransform = pose;
    info.m_friction = mu;
    info.m_restitution = 0.0;
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(role);
    body->setUserIndex2(index);
    world->addRigidBody(body.get(), group, mask);
    statics.push_back(std::move(body));
    return statics.back().get();
  }

  /// Re-adds body k with a new collision mask (re-adding also drops its stale contact pairs).
  void set_body_mask(int k, int mask) {
    btRigidBody* b = bodies[static_cast<std::size_t>(k)].get();
    world->removeRigidBody(b);
    world->addRigidBody(b, kObjectGroup, mask);
  }

  /// Adds a movable as a dynamic body resting on the floor with its centre at `start`.
  void add_body(const MovableObject& m, const std::string& where) {
    const double h = height(m.shape);
    auto* shape = make_compound(m.shape, -0.5 * h, where);
    btVector3 inertia(0, 0, 0);
    shape->calculateLocalInertia(m.mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(m.mass, nullptr, shape, inertia);
    info.m_startWorldTransform.setIdentity();
    info.m_startWorldTransform.setOrigin(btVector3(m.start.x(), m.start.y(), 0.5 * h));
    info.m_friction = params.object_friction;
    info.m_restitution = 0.0;
    info.m_linearDamping = params.object_linear_damping;
    info.m_angularDamping = params.object_angular_damping;
    auto body = std::make_unique<btRigidBody>(info);
    body->setActivationState(DISABLE_DEACTIVATION);
    body->setUserIndex(kObject);
    body->setUserIndex2(static_cast<int>(bodies.size()));
    world->addRigidBody(body.get(), kObjectGroup, kObjectMask);
    bodies.push_back(std::move(body));
  }

  void build_agent(const Vec2& start) {
    const int n = static_cast<int>(chain.links.size());
    agent = std::make_unique<btMultiBody>(n, 0.0, btVector3(0, 0, 0), /*fixedBase=*/true, /*canSleep=*/false);
    agent->setBaseWorldTransform(btTransform::getIdentity());
    Vec3 parent_com{0, 0, 0};
    for (int i = 0; i < n; ++i) {
      const ChainLink& l = chain.links[static_cast<std::size_t>(i)];
      const btVector3 e = bt(l.p_PJ - parent_com);  // parent COM -> this pivot, parent frame
      if (l.prismatic) {
        agent->setupPrismatic(i, l.mass, bt(l.inertia), i - 1, btQuaternion::getIdentity(), bt(l.axis), e,
                              bt(l.p_LC), true);
      } else if (l.revolute) {
        agent->setupRevolute(i, l.mass, bt(l.inertia), i - 1, btQuaternion::getIdentity(), bt(l.axis), e,
                             bt(l.p_LC), true);
      } else {
        agent->setupFixed(i, l.mass, bt(l.inertia), i - 1, btQuaternion::getIdentity(), e, bt(l.p_LC));
      }
      parent_com = l.p_LC;
    }
    agent->finalizeMultiDof();
    agent->setLinearDamping(0.0);
    agent->setAngularDamping(0.0);
    agent->setHasSelfCollision(false);
    agent->setUseGyroTerm(false);
    world->addMultiBody(agent.get());

    // The agent centre: the collider link's origin (the yaw axis; the disc's cylinder is centred on it).
    p_zero = chain.link_origin_at_zero(chain.collider_link).head<2>();
    const int c = chain.collider_link;
    auto* compound = own_shape<btCompoundShape>();
    for (const AgentChain::Part& part : chain.parts) {  // the disc's cylinder, or a box / several shapes
      btConvexInternalShape* child = nullptr;
      if (const auto* b = std::get_if<BoxShape>(&part.shape)) {
        child = own_shape<btBoxShape>(bt(0.5 * b->size));
      } else {
        const auto& cyl = std::get<CylinderShape>(part.shape);
        child = own_shape<btCylinderShapeZ>(btVector3(cyl.radius, cyl.radius, 0.5 * cyl.height));
      }
      child->setMargin(params.collision_margin_m);
      btTransform offset = btTransform::getIdentity();
      if (part.yaw != 0.0) offset.setRotation(btQuaternion(btVector3(0, 0, 1), part.yaw));
      offset.setOrigin(bt(part.p_LP - chain.links[static_cast<std::size_t>(c)].p_LC));
      compound->addChildShape(offset, child);
    }
    collider = std::make_unique<btMultiBodyLinkCollider>(agent.get(), c);
    collider->setCollisionShape(compound);
    collider->setFriction(params.agent_friction);
    collider->setRestitution(0.0);
    collider->setUserIndex(kAgent);
    world->addCollisionObject(collider.get(), kAgentGroup, kAgentMask);
    agent->getLink(c).m_collider = collider.get();
    // Bullet solves a joint motor only on a link that has a collider (its island comes from it): give
    // every other link a tiny collider that collides with nothing (group and mask 0).
    auto* dot = own_shape<btSphereShape>(1e-3);
    for (int i = 0; i < n; ++i) {
      if (i == c) continue;
      auto ghost = std::make_unique<btMultiBodyLinkCollider>(agent.get(), i);
      ghost->setCollisionShape(dot);
      ghost->setUserIndex(kGhost);
      world->addCollisionObject(ghost.get(), 0, 0);
      agent->getLink(i).m_collider = ghost.get();
      ghosts.push_back(std::move(ghost));
    }

    agent->setJointPos(chain.x_link, start.x() - p_zero.x());
    agent->setJointPos(chain.y_link, start.y() - p_zero.y());
    btAlignedObjectArray<btQuaternion> scratch_q;
    btAlignedObjectArray<btVector3> scratch_m;
    agent->forwardKinematics(scratch_q, scratch_m);
    agent->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);

    std::vector<int> driven{chain.x_link, chain.y_link};
    if (chain.yaw_link >= 0) driven.push_back(chain.yaw_link);  // held at its start 0 unless the plan turns it
    for (const int j : driven) {
      const ChainLink& l = chain.links[static_cast<std::size_t>(j)];
      auto motor = std::make_unique<btMultiBodyJointMotor>(agent.get(), j, 0.0, l.effort * dt);
      motor->setPositionTarget(agent->getJointPos(j), params.position_gain);
      motor->setVelocityTarget(0.0, 1.0);
      world->addMultiBodyConstraint(motor.get());
      motors.push_back(std::move(motor));
      if (l.continuous) continue;
      auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(agent.get(), j, l.lower, l.upper);
      world->addMultiBodyConstraint(limit.get());
      limits.push_back(std::move(limit));
    }
  }
};

PhysicsWorld::PhysicsWorld(const Scene& scene, const AgentChain& chain, const PhysicsParams& params, double dt)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.params = params;
  m.chain = chain;
  m.dt = dt;
  m.config = std::make_unique<btDefaultCollisionConfiguration>();
  m.dispatcher = std::make_unique<btCollisionDispatcher>(m.config.get());
  m.broadphase = std::make_unique<btDbvtBroadphase>();
  m.solver = std::make_unique<btMultiBodyConstraintSolver>();
  m.world = std::make_unique<btMultiBodyDynamicsWorld>(m.dispatcher.get(), m.broadphase.get(), m.solver.get(),
                                                       m.config.get());
  m.world->setGravity(btVector3(0, 0, -params.gravity_mps2));
  m.world->getSolverInfo().m_numIterations = params.solver_iterations;

  auto* floor = m.own_shape<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0);
  m.add_static(floor, btTransform::getIdentity(), kFloor, -1, params.floor_friction, kFloorGroup, kFloorMask);
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const Obstacle& o = scene.obstacles[i];
    auto* shape = m.make_compound(o.shape, 0.0, "obstacles[" + std::to_string(i) + "]");
    btTransform pose(btQuaternion(btVector3(0, 0, 1), o.pose.yaw), btVector3(o.pose.x, o.pose.y, 0.0));
    m.add_static(shape, pose, kObstacle, static_cast<int>(i), params.obstacle_friction, kObstacleGroup,
                 kObstacleMask);
  }

  m.add_body(scene.object, "object");
  for (std::size_t i = 0; i < scene.movables.size(); ++i)
    m.add_body(scene.movables[i], "movables[" + std::to_string(i) + "]");

  m.build_agent(scene.agent_start);
}

PhysicsWorld::~PhysicsWorld() = default;

void PhysicsWorld::set_agent_target(const Vec2& p_WA, const Vec2& v_WA) {
  Impl& m = *impl_;
  m.motors[0]->setPositionTarget(p_WA.x() - m.p_zero.x(), m.params.position_gain);
  m.motors[0]->setVelocityTarget(v_WA.x(), 1.0);
  m.motors[1]->setPositionTarget(p_WA.y() - m.p_zero.y(), m.params.position_gain);
  m.motors[1]->setVelocityTarget(v_WA.y(), 1.0);
}

void PhysicsWorld::set_agent_yaw_target(double yaw, double rate) {
  Impl& m = *impl_;
  if (m.chain.yaw_link < 0) return;
  m.motors[2]->setPositionTarget(yaw, m.params.position_gain);
  m.motors[2]->setVelocityTarget(rate, 1.0);
}

double PhysicsWorld::agent_yaw() const {
  const Impl& m = *impl_;
  return m.chain.yaw_link < 0 ? 0.0 : m.agent->getJointPos(m.chain.yaw_link);
}

void PhysicsWorld::step() { impl_->world->stepSimulation(impl_->dt, 1, impl_->dt); }

Vec2 PhysicsWorld::agent_position() const {
  const Impl& m = *impl_;
  return m.p_zero + Vec2(m.agent->getJointPos(m.chain.x_link), m.agent->getJointPos(m.chain.y_link));
}

Vec2 PhysicsWorld::agent_velocity() const {
  const Impl& m = *impl_;
  return {m.agent->getJointVel(m.chain.x_link), m.agent->getJointVel(m.chain.y_link)};
}

std::size_t PhysicsWorld::body_count() const { return impl_->bodies.size(); }

Pose2 PhysicsWorld::object_pose() const { return body_pose(0); }

Pose2 PhysicsWorld::body_pose(std::size_t k) const {
  const btTransform& t = impl_->bodies.at(k)->getWorldTransform();
  const btQuaternion q = t.getRotation();
  const double yaw = std::atan2(2.0 * (q.w() * q.z() + q.x() * q.y()), 1.0 - 2.0 * (q.y() * q.y() + q.z() * q.z()));
  return {t.getOrigin().x(), t.getOrigin().y(), yaw};
}

Vec3 PhysicsWorld::object_velocity() const {
  const btVector3& v = impl_->bodies[0]->getLinearVelocity();
  return {v.x(), v.y(), v.z()};
}

double PhysicsWorld::object_angular_speed() const { return impl_->bodies[0]->getAngularVelocity().length(); }

void PhysicsWorld::attach(std::size_t k) {
  Impl& m = *impl_;
  if (m.grasp) return;
  btRigidBody* body = m.bodies.at(k).get();
  const int c = m.chain.collider_link;
  const btTransform& T_WL = m.agent->getLink(c).m_cachedWorldTransform;
  const btTransform& T_WO = body->getWorldTransform();
  const btVector3 pivot_in_link = T_WL.inverse() * T_WO.getOrigin();
  const btMatrix3x3 frame_in_link = T_WL.getBasis().transpose() * T_WO.getBasis();
  m.grasp = std::make_unique<btMultiBodyFixedConstraint>(m.agent.get(), c, body, pivot_in_link,
                                                         btVector3(0, 0, 0), frame_in_link,
                                                         btMatrix3x3::getIdentity());
  m.grasp->setMaxAppliedImpulse(kGraspMaxForce * m.dt);
  // The agent carries the object: its floor contact would fight the constraint (the solver's normal
  // impulses grow to the constraint's bound, and friction with them), and agent-object contact is internal.
  m.held = static_cast<int>(k);
  m.set_body_mask(m.held, kHeldMask);
  m.world->addMultiBodyConstraint(m.grasp.get());
}

void PhysicsWorld::detach() {
  Impl& m = *impl_;
  if (!m.grasp) return;
  m.world->removeMultiBodyConstraint(m.grasp.get());
  m.grasp.reset();
  m.set_body_mask(m.held, kObjectMask);
  m.held = -1;
}

bool PhysicsWorld::attached() const { return impl_->grasp != nullptr; }

int PhysicsWorld::held_body() const { return impl_->held; }

double PhysicsWorld::planned_depth(const btCollisionObject& driven, const btCollisionObject& other,
                                   const Vec2& lag) const {
  // A copy of the driven body's collision object, moved by the lag, against the other body as it is:
  // Bullet's closest points report only overlaps (distance threshold 0), the deepest is the depth.
  struct Deepest final : btCollisionWorld::ContactResultCallback {
    double depth = 0.0;
    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper*, int, int,
                             const btCollisionObjectWrapper*, int, int) override {
      depth = std::max(depth, -static_cast<double>(cp.getDistance()));
      return 0;
    }
  };
  btCollisionObject moved;
  moved.setCollisionShape(const_cast<btCollisionShape*>(driven.getCollisionShape()));
  btTransform tr = driven.getWorldTransform();
  tr.setOrigin(tr.getOrigin() + btVector3(lag.x(), lag.y(), 0.0));
  moved.setWorldTransform(tr);
  Deepest r;
  impl_->world->contactPairTest(&moved, const_cast<btCollisionObject*>(&other), r);
  return r.depth;
}

ContactSummary PhysicsWorld::contacts(const Vec2& target_WA) const {
  const Impl& m = *impl_;
  ContactSummary s;
  const Vec2 p_WA = agent_position();
  const Vec2 lag = target_WA - p_WA;  // where the plan wants the agent (and a grasped object) to be
  btDispatcher* d = m.world->getDispatcher();
  for (int i = 0; i < d->getNumManifolds(); ++i) {
    const btPersistentManifold* man = d->getManifoldByIndexInternal(i);
    const int ra = man->getBody0()->getUserIndex(), rb = man->getBody1()->getUserIndex();
    const bool agent = ra == kAgent || rb == kAgent;
    const bool obstacle = ra == kObstacle || rb == kObstacle;
    if (ra == kObject && rb == kObject) continue;  // one movable against another: the drift checks see it
    const int body = ra == kObject ? man->getBody0()->getUserIndex2()
                     : rb == kObject ? man->getBody1()->getUserIndex2()
                                     : -1;
    if (!(agent || body >= 0) || !(obstacle || (agent && body >= 0))) continue;
    const bool held = body >= 0 && body == m.held;
    if (agent && held) continue;  // the carried body's contact with its carrier is internal
    // The body driven by the plan: the agent, or a movable while grasped (it moves with the agent).
    const bool driven = agent || held;
    // Which of the manifold's two bodies the plan drives (if either).
    const bool driven_is_a = agent ? ra == kAgent : ra == kObject;
    double planned = -1.0;  // the driven body's depth where the plan wants it; < 0: not computed yet
    for (int k = 0; k < man->getNumContacts(); ++k) {
      const btManifoldPoint& pt = man->getContactPoint(k);
      const double dist = pt.getDistance();
      if (dist > 1e-3) continue;
      if (driven && planned < 0.0)
        planned = driven_is_a ? planned_depth(*man->getBody0(), *man->getBody1(), lag)
                              : planned_depth(*man->getBody1(), *man->getBody0(), lag);
      const double depth = std::max(std::max(0.0, -dist), driven ? planned : 0.0);
      if (obstacle) {
        if (agent) s.agent_touches_obstacle = true;
        if (depth > s.static_penetration_m) {
          s.static_penetration_m = depth;
          s.static_obstacle = ra == kObstacle ? man->getBody0()->getUserIndex2() : man->getBody1()->getUserIndex2();
          s.static_by_agent = agent;
        }
      } else if (depth > s.agent_object_penetration_m) {  // the agent against a free movable
        s.agent_object_penetration_m = depth;
        s.pushed_body = body;
      }
    }
  }
  return s;
}

std::uint64_t PhysicsWorld::state_hash() const {
  const Impl& m = *impl_;
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over 64-bit words
  auto mix = [&h](double v) {
    std::uint64_t bits = std::bit_cast<std::uint64_t>(v);
    for (int b = 0; b < 8; ++b) {
      h ^= (bits >> (8 * b)) & 0xffu;
      h *= 1099511628211ull;
    }
  };
  auto mix_body = [&mix](const btRigidBody& b) {
    const btTransform& t = b.getWorldTransform();
    const btQuaternion q = t.getRotation();
    for (int i = 0; i < 3; ++i) mix(t.getOrigin()[i]);
    mix(q.x()), mix(q.y()), mix(q.z()), mix(q.w());
    for (int i = 0; i < 3; ++i) mix(b.getLinearVelocity()[i]), mix(b.getAngularVelocity()[i]);
  };
  mix_body(*m.bodies[0]);
  for (const int j : {m.chain.x_link, m.chain.y_link}) mix(m.agent->getJointPos(j)), mix(m.agent->getJointVel(j));
  if (m.chain.yaw_link >= 0) mix(m.agent->getJointPos(m.chain.yaw_link)), mix(m.agent->getJointVel(m.chain.yaw_link));
  mix(m.grasp ? 1.0 : 0.0);
  for (std::size_t k = 1; k < m.bodies.size(); ++k) mix_body(*m.bodies[k]);  // single-object hashes unchanged
  return h;
}

}  // namespace regrasp::sim
