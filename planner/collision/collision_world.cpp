/// \file CollisionWorld: planar signed distances through Bullet's stateless GJK/EPA (btGjkEpaSolver2).
///
/// Representation (chosen so that Bullet's 3-D answers equal the exact planar ones):
/// - Every body is a vertical prism spanning the same z range [-H, H] (H much larger than any planar
///   distance in the scene). Query bodies sit at z = 0, so the closest points of two prisms, or the
///   nearest face from a point inside one, are horizontal: 3-D distance == planar distance.
/// - Each convex piece is a Bullet *core* shape plus a swept radius that we add ourselves:
///   box -> btBoxShape (margin 0, radius 0); mesh part -> btConvexHullShape of its extruded 2-D hull
///   (margin 0, radius 0); cylinder -> btCapsuleShapeZ whose core is its vertical axis segment and
///   whose radius is the cylinder radius; the agent disc -> a point core (btSphereShape, used without
///   margin) with the agent radius; an agent that is not a disc (AgentModel::body) and a compound -> one
///   piece per part.
/// - Distance = GJK distance between cores (margins disabled) minus both radii. GJK is exact (to
///   ~1e-12 relative) for polytope and segment cores, so disc vs box / hull / cylinder is exact outside
///   and inside as long as the cores are disjoint, i.e. also when the disc penetrates by less than its
///   radius. Only when the cores overlap (the agent centre inside a box, two boxes overlapping) does EPA
///   run, on polytope cores (margins off), where it terminates on an exact face.
/// - Broad phase: per-piece 2-D bounding rectangles, read-only; a query visits pieces in order of
///   their rectangle lower bound and stops when the bound exceeds the best distance or the cutoff.
///   A uniform grid of bins over the pieces' rectangles hands a query with a finite cutoff only the
///   pieces near it (every piece whose rectangle lower bound can be below the cutoff lies in a bin
///   that the query's rectangle grown by the cutoff overlaps), so a query in a scene of hundreds of
///   walls no longer scans them all; the visited pieces, their order and so the answers are those of
///   the full scan.
/// - Free checks (agent_free, object_free) only compare a distance with a clearance: they first take the
///   exact planar distance of the two pieces' 2-D outlines (point / disc / convex polygon formulas, equal
///   to GJK's to about 1e-12 m) and ask GJK only when that lies within kTie of the clearance, so their
///   answers are GJK's at a fraction of the cost (the regrasp map asks millions of them).
/// Thread safety: btGjkEpaSolver2 keeps its GJK/EPA state on the caller's stack and the shapes are only
/// read, so every const query may run concurrently.
#include "collision/collision_world.h"
#include "collision/pieces.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <span>
#include <stdexcept>
#include <string>

namespace regrasp {
using namespace collision_detail;

struct CollisionWorld::Impl {
  Scene scene;
  double H = 10.0;
  std::vector<Piece> obstacles;  ///< world frame
  /// also[k]: the other obstacles with a piece identical to obstacles[k] (a scene listing one box
  /// 4,000 times): it stands for them all, so that no query sorts thousands of equal candidates.
  std::vector<std::vector<int>> also;
  Bins bins;                     ///< broad phase over the obstacles' rectangles
  /// The agent at yaw 0, relative to its centre: for a disc (AgentModel::round()) one point core at the
  /// origin with radius = agent radius; else the pieces of AgentModel::body.
  std::vector<Piece> agent;
  bool agent_round = true;
  std::vector<Piece> object;     ///< object frame (centre at the origin)

  /// The pieces of `shape` (`at_zero` at yaw 0) turned by `yaw` (rad) about its origin: `at_zero` itself
  /// at yaw 0, else built per call (a few microseconds; the NLPs ask one per step and iteration) and
  /// kept while the same thread asks for the same yaw of the same world and body (`which`: 0 the
  /// object, 1 the agent).
  std::span<const Piece> turned(const Shape& shape, std::span<const Piece> at_zero, double yaw, int which) const {
    if (yaw == 0.0) return at_zero;
    struct Cache {
      const Impl* owner = nullptr;
      double yaw = 0.0;
      std::vector<Piece> pieces;
    };
    thread_local Cache caches[2];
    Cache& cache = caches[which];
    if (cache.owner != this || cache.yaw != yaw) {
      cache.pieces = make_pieces(shape, Pose2{0.0, 0.0, yaw}, H, -1);
      cache.owner = this;
      cache.yaw = yaw;
    }
    return cache.pieces;
  }
  /// The object's pieces turned by `yaw` (rad) about its centre relative to Scene::object.shape.
  std::span<const Piece> turned_object(double yaw) const { return turned(scene.object.shape, object, yaw, 0); }
  /// The agent's pieces at yaw `yaw` (rad): the disc's whatever the yaw.
  std::span<const Piece> turned_agent(double yaw) const {
    return agent_round ? std::span<const Piece>(agent) : turned(*scene.agent.body, agent, yaw, 1);
  }

  Contact body_object(std::span<const Piece> body, const Vec2& p_WA, std::span<const Piece> pieces,
                      const Vec2& p_WO) const {
    Contact best;
    for (const Piece& b : body)
      for (const Piece& o : pieces) {
        const Contact c = pair_distance(b, p_WA, o, p_WO);
        if (c.distance < best.distance) best = c;
      }
    best.obstacle = -1;
    return best;
  }

  /// Visits obstacle pieces whose lower bound (rectangle distance) is below `limit()`, nearest bound
  /// first; `visit(contact, piece)` may lower the limit.
  template <class Limit, class Visit>
  void sweep(std::span<const Piece> body, const Vec2& t, Limit limit, Visit visit) const {
    thread_local std::vector<std::pair<double, std::pair<int, int>>> order;
    thread_local std::vector<int> near;
    order.clear();
    const double limit0 = limit();  // limit() only falls during the sweep
    for (size_t k = 0; k < body.size(); ++k) {
      const Rect bb = translated(body[k].box, t);
      auto consider = [&](int i) {
        const double lb = rect_lower_bound(bb, obstacles[i].box);
        if (lb < limit()) order.push_back({lb, {static_cast<int>(k), i}});
      };
      if (bins.near(bb, limit0, near)) {
        for (int i : near) consider(i);
      } else {
        for (size_t i = 0; i < obstacles.size(); ++i) consider(static_cast<int>(i));
      }
    }
    std::sort(order.begin(), order.end());
    for (const auto& [lb, ki] : order) {
      if (lb >= limit()) break;
      const Piece& o = obstacles[ki.second];
      Contact c = pair_distance(body[ki.first], t, o, Vec2::Zero());
      c.obstacle = o.obstacle;
      if (!visit(c, ki.second)) break;
    }
  }

  Contact nearest(std::span<const Piece> body, const Vec2& t, double cutoff) const {
    Contact best;
    best.distance = cutoff;
    sweep(body, t, [&] { return best.distance; }, [&](const Contact& c, int) {
      if (c.distance < best.distance) best = c;
      return true;
    });
    if (best.obstacle < 0) best = Contact{cutoff, Vec2::Zero(), Vec2::Zero(), -1};
    return best;
  }

  std::vector<Contact> contacts(std::span<const Piece> body, const Vec2& t, double cutoff) const {
    std::vector<Contact> per(scene.obstacles.size());
    sweep(body, t, [&] { return cutoff; }, [&](const Contact& c, int piece) {
      if (c.distance < per[c.obstacle].distance) per[c.obstacle] = c;
      for (const int other : also[static_cast<size_t>(piece)])
        if (c.distance < per[other].distance) {
          per[other] = c;
          per[other].obstacle = other;
        }
      return true;
    });
    std::vector<Contact> out;
    for (const auto& c : per)
      if (c.obstacle >= 0 && c.distance < cutoff) out.push_back(c);
    return out;
  }

  /// Whether body piece b at t keeps the clearance from obstacle piece i (only pieces whose rectangle
  /// bound is below it can fail: the broad phase of sweep()), GJK only where the outlines cannot tell.
  bool keeps(const Piece& b, const Vec2& t, const Rect& bb, int i, double clearance) const {
    const Piece& o = obstacles[i];
    if (rect_lower_bound(bb, o.box) >= clearance) return true;
    const int v = outline_verdict(b, t, o, clearance);
    return v != 0 ? v > 0 : pair_distance(b, t, o, Vec2::Zero()).distance >= clearance;
  }

  /// Every obstacle piece near `query` (bins, or all of them) while `each` returns true.
  template <class Each>
  bool all_near(const Rect& query, double grow, Each each) const {
    thread_local std::vector<int> near;
    if (bins.near(query, grow, near)) return std::all_of(near.begin(), near.end(), each);
    for (size_t i = 0; i < obstacles.size(); ++i)
      if (!each(static_cast<int>(i))) return false;
    return true;
  }

  /// True iff the body at t keeps the clearance from every obstacle: the answer of asking GJK for every
  /// pair whose rectangle bound is below the clearance, with GJK asked only within kTie.
  bool free(std::span<const Piece> body, const Vec2& t, double clearance) const {
    for (const Piece& b : body) {
      const Rect bb = translated(b.box, t);
      if (!all_near(bb, clearance, [&](int i) { return keeps(b, t, bb, i, clearance); })) return false;
    }
    return true;
  }

  /// free() of the agent at every point, one broad-phase query for all of them: the pieces near the
  /// points' common rectangle include those near each point, and keeps() filters them per point.
  /// A piece whose exact distance from the rectangle's centre c clears (or misses) the clearance by
  /// more than the rectangle's half diagonal R (plus kTie) does so for every point (distances are
  /// 1-Lipschitz), so only the pieces in that band are asked per point.
  void agent_free_many(std::span<const Vec2> points, double clearance, std::span<std::uint8_t> out) const {
    if (points.empty()) return;
    if (!agent_round) {  // the band argument below is the disc's
      for (size_t k = 0; k < points.size(); ++k) out[k] = free(agent, points[k], clearance) ? 1 : 0;
      return;
    }
    const Piece& disc = agent.front();
    Rect all{points[0], points[0]};
    for (const Vec2& p : points) { all.lo = all.lo.cwiseMin(p); all.hi = all.hi.cwiseMax(p); }
    const Vec2 c = all.center();
    const double R = 0.5 * all.size().norm();
    thread_local std::vector<int> band;
    band.clear();
    const bool none_free = !all_near({all.lo + disc.box.lo, all.hi + disc.box.hi}, clearance, [&](int i) {
      const double d = signed_distance(obstacles[i].outline, c) - disc.radius;
      if (d - R >= clearance + kTie) return true;  // kept from every point
      if (d + R < clearance - kTie) return false;  // violated at every point
      band.push_back(i);                           // also a NaN distance
      return true;
    });
    for (size_t k = 0; k < points.size(); ++k) {
      const Rect bb = translated(disc.box, points[k]);
      out[k] = !none_free && std::all_of(band.begin(), band.end(),
                                         [&](int i) { return keeps(disc, points[k], bb, i, clearance); }) ? 1 : 0;
    }
  }
};

CollisionWorld::CollisionWorld(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.scene = scene;
  if (!(scene.agent.radius > 0.0))
    throw InputError(scene.file.string() + ": robot: agent collision radius must be > 0; fix the URDF");
  // Half height of every prism: far larger than any planar distance inside the padded bounds.
  const Vec2 span = scene.bounds.size();
  m.H = 10.0 + 4.0 * (std::abs(span.x()) + std::abs(span.y()));
  std::map<std::vector<double>, size_t> seen;  // geometry_key -> index into m.obstacles
  for (size_t i = 0; i < scene.obstacles.size(); ++i) {
    auto pieces = make_pieces(scene.obstacles[i].shape, scene.obstacles[i].pose, m.H, static_cast<int>(i));
    for (auto& p : pieces) {
      const auto [at, fresh] = seen.emplace(geometry_key(p), m.obstacles.size());
      if (fresh) {
        m.obstacles.push_back(std::move(p));
        m.also.emplace_back();
      } else if (std::vector<int>& also = m.also[at->second];
                 p.obstacle != m.obstacles[at->second].obstacle && (also.empty() || also.back() != p.obstacle)) {
        also.push_back(p.obstacle);
      }
    }
  }
  std::vector<Rect> boxes;
  for (const Piece& p : m.obstacles) boxes.push_back(p.box);
  m.bins.build(boxes);
  m.agent_round = scene.agent.round();
  if (m.agent_round) {
    Piece disc;
    disc.core = std::make_unique<btSphereShape>(scene.agent.radius);  // used without margin: a point
    disc.radius = scene.agent.radius;
    disc.box = {Vec2(-scene.agent.radius, -scene.agent.radius), Vec2(scene.agent.radius, scene.agent.radius)};
    disc.outline.discs.emplace_back(Vec2::Zero(), scene.agent.radius);
    m.agent.push_back(std::move(disc));
  } else {
    m.agent = make_pieces(*scene.agent.body, Pose2{}, m.H, -1);
  }
  m.object = make_pieces(scene.object.shape, Pose2{}, m.H, -1);
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

Contact CollisionWorld::agent_nearest(const Vec2& p_WA, double cutoff) const {
  return impl_->nearest(impl_->agent, p_WA, cutoff);
}
std::vector<Contact> CollisionWorld::agent_contacts(const Vec2& p_WA, double cutoff) const {
  return impl_->contacts(impl_->agent, p_WA, cutoff);
}
bool CollisionWorld::agent_free(const Vec2& p_WA, double clearance) const {
  return impl_->free(impl_->agent, p_WA, clearance);
}
void CollisionWorld::agent_free(std::span<const Vec2> p_WA, double clearance, std::span<std::uint8_t> free) const {
  if (free.size() != p_WA.size())
    throw std::invalid_argument("CollisionWorld::agent_free: " + std::to_string(free.size()) + " answers for " +
                                std::to_string(p_WA.size()) + " points");
  impl_->agent_free_many(p_WA, clearance, free);
}
Contact CollisionWorld::object_nearest(const Vec2& p_WO, double cutoff) const {
  return impl_->nearest(impl_->object, p_WO, cutoff);
}
std::vector<Contact> CollisionWorld::object_contacts(const Vec2& p_WO, double cutoff) const {
  return impl_->contacts(impl_->object, p_WO, cutoff);
}
bool CollisionWorld::object_free(const Vec2& p_WO, double clearance) const {
  return impl_->free(impl_->object, p_WO, clearance);
}

Contact CollisionWorld::agent_object(const Vec2& p_WA, const Vec2& p_WO) const {
  return impl_->body_object(impl_->agent, p_WA, impl_->object, p_WO);
}

Contact CollisionWorld::object_nearest(const Pose2& X_WO, double cutoff) const {
  return impl_->nearest(impl_->turned_object(X_WO.yaw), X_WO.position(), cutoff);
}
std::vector<Contact> CollisionWorld::object_contacts(const Pose2& X_WO, double cutoff) const {
  return impl_->contacts(impl_->turned_object(X_WO.yaw), X_WO.position(), cutoff);
}
bool CollisionWorld::object_free(const Pose2& X_WO, double clearance) const {
  return impl_->free(impl_->turned_object(X_WO.yaw), X_WO.position(), clearance);
}
Contact CollisionWorld::agent_object(const Vec2& p_WA, const Pose2& X_WO) const {
  return impl_->body_object(impl_->agent, p_WA, impl_->turned_object(X_WO.yaw), X_WO.position());
}

Contact CollisionWorld::agent_nearest(const Pose2& X_WA, double cutoff) const {
  return impl_->nearest(impl_->turned_agent(X_WA.yaw), X_WA.position(), cutoff);
}
std::vector<Contact> CollisionWorld::agent_contacts(const Pose2& X_WA, double cutoff) const {
  return impl_->contacts(impl_->turned_agent(X_WA.yaw), X_WA.position(), cutoff);
}
bool CollisionWorld::agent_free(const Pose2& X_WA, double clearance) const {
  return impl_->free(impl_->turned_agent(X_WA.yaw), X_WA.position(), clearance);
}
Contact CollisionWorld::agent_object(const Pose2& X_WA, const Pose2& X_WO) const {
  return impl_->body_object(impl_->turned_agent(X_WA.yaw), X_WA.position(), impl_->turned_object(X_WO.yaw),
                            X_WO.position());
}
bool CollisionWorld::agent_round() const { return impl_->agent_round; }

double turn_rate(const Contact& contact, const Vec2& pivot) {
  const Vec2 r = contact.point - pivot;
  return contact.normal.dot(Vec2(-r.y(), r.x()));
}

const Scene& CollisionWorld::scene() const { return impl_->scene; }

CollisionWorld resting_world(const Scene& scene, const std::string& moved, const Arrangement& at) {
  return CollisionWorld(single_object_scene(scene, moved, at));
}
double CollisionWorld::agent_radius() const { return impl_->scene.agent.radius; }
std::size_t CollisionWorld::pieces() const { return impl_->obstacles.size(); }

}  // namespace regrasp
