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
///   margin) with the agent radius; a compound -> one piece per part.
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
/// Thread safety: btGjkEpaSolver2 keeps its GJK/EPA state on the caller's stack and the shapes are only
/// read, so every const query may run concurrently.
#include "collision/collision_world.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>

#include <algorithm>
#include <cmath>
#include <span>

namespace regrasp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// One convex piece: a Bullet core shape swept by `radius`, placed at `X` (for query bodies: relative to
/// the body's position), with the 2-D bounding rectangle of the swept piece in the same frame.
struct Piece {
  std::unique_ptr<btConvexShape> core;
  double radius = 0.0;
  btTransform X = btTransform::getIdentity();
  Rect box;
  std::vector<Vec2> normals;  ///< outward edge normals of the core's footprint (world orientation)
  int obstacle = -1;
};

btTransform planar_transform(const Pose2& pose) {
  return btTransform(btQuaternion(btVector3(0, 0, 1), pose.yaw), btVector3(pose.x, pose.y, 0.0));
}

Rect bounding_rect(const Footprint& f) {
  Rect r{{kInf, kInf}, {-kInf, -kInf}};
  for (const auto& poly : f.polygons)
    for (const auto& v : poly) { r.lo = r.lo.cwiseMin(v); r.hi = r.hi.cwiseMax(v); }
  for (const auto& [c, rad] : f.discs) {
    r.lo = r.lo.cwiseMin(c - Vec2(rad, rad));
    r.hi = r.hi.cwiseMax(c + Vec2(rad, rad));
  }
  return r;
}

/// Outward unit normals (world frame) of the edges of a convex polygon; none for 0- or 1-vertex ones.
std::vector<Vec2> edge_normals(const std::vector<Vec2>& poly) {
  std::vector<Vec2> out;
  for (size_t i = 0; i < poly.size() && poly.size() >= 2; ++i) {
    const Vec2 e = poly[(i + 1) % poly.size()] - poly[i];
    if (e.norm() > 0.0) out.emplace_back(Vec2(e.y(), -e.x()).normalized());
  }
  return out;
}

/// The pieces of `shape` at `pose` (prisms spanning z in [-H, H]).
std::vector<Piece> make_pieces(const Shape& shape, const Pose2& pose, double H, int obstacle) {
  std::vector<Piece> out;
  auto add = [&](std::unique_ptr<btConvexShape> core, double radius, const btTransform& X,
                 const Footprint& f) {
    Piece p;
    p.core = std::move(core);
    p.radius = radius;
    p.X = X;
    p.box = bounding_rect(f);
    for (const auto& poly : f.polygons)
      for (const Vec2& n : edge_normals(poly)) p.normals.push_back(n);
    p.obstacle = obstacle;
    out.push_back(std::move(p));
  };
  if (const auto* compound = std::get_if<CompoundShape>(&shape)) {
    for (const auto& part : compound->parts)
      for (auto& p : make_pieces(part_shape(part), compose(pose, part.pose), H, obstacle)) out.push_back(std::move(p));
    return out;
  }
  const Footprint fp = footprint(shape, pose);
  if (const auto* box = std::get_if<BoxShape>(&shape)) {
    auto core = std::make_unique<btBoxShape>(btVector3(0.5 * box->size.x(), 0.5 * box->size.y(), H));
    core->setMargin(0.0);  // btBoxShape keeps its full extents when the margin changes
    add(std::move(core), 0.0, planar_transform(pose), fp);
  } else if (const auto* cyl = std::get_if<CylinderShape>(&shape)) {
    // btCapsuleShapeZ(radius, height): its core (support without margin) is the axis segment of
    // length `height`; queries run with margins off and we add the radius ourselves.
    add(std::make_unique<btCapsuleShapeZ>(cyl->radius, 2.0 * H), cyl->radius, planar_transform(pose), fp);
  } else {
    // Footprint polygons are the CCW hulls of each part's projection, already at `pose`: the prisms
    // are built in the world frame with an identity transform.
    for (const auto& poly : fp.polygons) {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const auto& v : poly) {
        hull->addPoint(btVector3(v.x(), v.y(), -H), false);
        hull->addPoint(btVector3(v.x(), v.y(), H), false);
      }
      hull->recalcLocalAabb();
      hull->setMargin(0.0);
      add(std::move(hull), 0.0, btTransform::getIdentity(), Footprint{{poly}, {}});
    }
  }
  return out;
}

/// Lower bound on the signed distance of two bodies from their bounding rectangles: the rectangles'
/// distance when apart, else minus their overlap depth (a body pair cannot penetrate deeper than its
/// bounding rectangles, since separating the rectangles separates the bodies).
double rect_lower_bound(const Rect& a, const Rect& b) {
  const double gx = std::max(a.lo.x() - b.hi.x(), b.lo.x() - a.hi.x());
  const double gy = std::max(a.lo.y() - b.hi.y(), b.lo.y() - a.hi.y());
  if (gx > 0.0 || gy > 0.0) return std::hypot(std::max(gx, 0.0), std::max(gy, 0.0));
  return std::max(gx, gy);
}

Rect translated(const Rect& r, const Vec2& t) { return {r.lo + t, r.hi + t}; }

Vec2 xy(const btVector3& v) { return {v.x(), v.y()}; }

/// Signed distance between piece a translated by t_a and piece b translated by t_b (planar). The
/// normal is the gradient with respect to t_a; the point is the witness on b's surface.
Contact pair_distance(const Piece& a, const Vec2& t_a, const Piece& b, const Vec2& t_b) {
  btTransform Xa = a.X, Xb = b.X;
  Xa.getOrigin() += btVector3(t_a.x(), t_a.y(), 0.0);
  Xb.getOrigin() += btVector3(t_b.x(), t_b.y(), 0.0);
  const double rr = a.radius + b.radius;
  btVector3 guess = Xa.getOrigin() - Xb.getOrigin();
  if (guess.length2() < 1e-18) guess = btVector3(1, 0, 0);
  btGjkEpaSolver2::sResults res;
  Contact c;
  if (btGjkEpaSolver2::Distance(a.core.get(), Xa, b.core.get(), Xb, guess, res)) {
    const Vec2 delta = xy(res.witnesses[0]) - xy(res.witnesses[1]);  // from b's core to a's core
    const double d = delta.norm();
    c.normal = d > 0.0 ? Vec2(delta / d) : Vec2(1.0, 0.0);
    c.distance = d - rr;
    c.point = xy(res.witnesses[1]) + b.radius * c.normal;
    return c;
  }
  // The cores overlap. EPA is not exact enough here (measured: 1e-3 m errors for box pairs), so the
  // penetration depth is computed by separating axes on Bullet's core support functions: for prisms
  // with convex polygonal (or point / vertical segment) cores the minimum translation is along an
  // edge normal of one of the two footprints, so the minimum over those axes is exact.
  double best_t = kInf;
  Vec2 best_n(1.0, 0.0);
  btVector3 best_point(0, 0, 0);
  auto axis = [&](const Vec2& n, bool of_b) {
    const btVector3 d(n.x(), n.y(), 0.0);
    const btVector3 sa = Xa(a.core->localGetSupportVertexWithoutMarginNonVirtual((-d) * Xa.getBasis()));
    const btVector3 sb = Xb(b.core->localGetSupportVertexWithoutMarginNonVirtual(d * Xb.getBasis()));
    const double t = (sb - sa).dot(d);  // translating a by t n separates the cores
    if (t < best_t) {
      best_t = t;
      best_n = n;
      best_point = of_b ? sa + t * d : sb;  // on b's core surface
    }
  };
  for (const Vec2& n : a.normals) axis(-n, false);
  for (const Vec2& n : b.normals) axis(n, true);
  if (best_t < kInf) {
    c.normal = best_n;
    c.distance = -best_t - rr;
    c.point = xy(best_point) + b.radius * best_n;
    return c;
  }
  // Degenerate (cores touching exactly, or a zero-volume core inside another): report contact.
  const Vec2 delta = xy(Xa.getOrigin() - Xb.getOrigin());
  c.normal = delta.norm() > 0.0 ? Vec2(delta.normalized()) : Vec2(1.0, 0.0);
  c.distance = -rr;
  c.point = xy(Xa.getOrigin());
  return c;
}

/// Uniform grid of bins over rectangles (the obstacle pieces'); bin (i, j) lists, in CSR form, the
/// rectangles that overlap it.
class Bins {
 public:
  void build(const std::vector<Rect>& rects) {
    count_ = rects.size();
    if (rects.empty()) return;
    Rect u = rects.front();
    for (const Rect& r : rects) { u.lo = u.lo.cwiseMin(r.lo); u.hi = u.hi.cwiseMax(r.hi); }
    const Vec2 size = u.hi - u.lo;
    if (!size.allFinite()) return;  // never used then: every query scans all pieces
    // About four bins per piece, at most about 10^6 bins; one bin of padding on each side.
    const double target = std::sqrt(std::max(size.x(), 1e-9) * std::max(size.y(), 1e-9) / (4.0 * rects.size()));
    cell_ = std::max({target, std::max(size.x(), size.y()) / 1000.0, 1e-6});
    nx_ = static_cast<int>(std::ceil(size.x() / cell_)) + 3;
    ny_ = static_cast<int>(std::ceil(size.y() / cell_)) + 3;
    origin_ = u.lo - Vec2(cell_, cell_);
    std::vector<std::vector<int>> bins(static_cast<size_t>(nx_) * ny_);
    for (size_t k = 0; k < rects.size(); ++k) {
      int i0, i1, j0, j1;
      if (!range(rects[k], i0, i1, j0, j1)) continue;
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) bins[static_cast<size_t>(j) * nx_ + i].push_back(static_cast<int>(k));
    }
    offsets_.assign(bins.size() + 1, 0);
    for (size_t b = 0; b < bins.size(); ++b) offsets_[b + 1] = offsets_[b] + static_cast<int>(bins[b].size());
    items_.reserve(offsets_.back());
    for (const auto& b : bins) items_.insert(items_.end(), b.begin(), b.end());
  }

  /// Writes to `out` (ascending, no repeats) every rectangle that overlaps `r` grown by `grow` (a
  /// superset). False when the grid does not help (no finite grow, or most of the grid): then the
  /// caller scans every rectangle.
  bool near(const Rect& r, double grow, std::vector<int>& out) const {
    out.clear();
    if (count_ == 0) return true;
    if (nx_ == 0 || !(grow < kInf)) return false;
    const double g = grow + 1e-9 * (1.0 + std::abs(grow));  // rounding of the grown corners
    const Rect q{r.lo - Vec2(g, g), r.hi + Vec2(g, g)};
    if (!q.lo.allFinite() || !q.hi.allFinite()) return false;
    int i0, i1, j0, j1;
    if (!range(q, i0, i1, j0, j1)) return true;  // outside every bin
    if (static_cast<double>(i1 - i0 + 1) * (j1 - j0 + 1) > 0.25 * nx_ * ny_) return false;
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const size_t b = static_cast<size_t>(j) * nx_ + i;
        out.insert(out.end(), items_.begin() + offsets_[b], items_.begin() + offsets_[b + 1]);
      }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return true;
  }

 private:
  /// Bin index ranges of a rectangle (clamped to the grid); false if it overlaps no bin.
  bool range(const Rect& r, int& i0, int& i1, int& j0, int& j1) const {
    const double fi0 = std::floor((r.lo.x() - origin_.x()) / cell_), fi1 = std::floor((r.hi.x() - origin_.x()) / cell_);
    const double fj0 = std::floor((r.lo.y() - origin_.y()) / cell_), fj1 = std::floor((r.hi.y() - origin_.y()) / cell_);
    if (!(fi1 >= 0.0 && fj1 >= 0.0 && fi0 <= nx_ - 1.0 && fj0 <= ny_ - 1.0)) return false;
    i0 = static_cast<int>(std::max(fi0, 0.0));
    j0 = static_cast<int>(std::max(fj0, 0.0));
    i1 = static_cast<int>(std::min(fi1, nx_ - 1.0));
    j1 = static_cast<int>(std::min(fj1, ny_ - 1.0));
    return true;
  }

  size_t count_ = 0;
  Vec2 origin_{0.0, 0.0};
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<int> offsets_, items_;
};

}  // namespace

struct CollisionWorld::Impl {
  Scene scene;
  double H = 10.0;
  std::vector<Piece> obstacles;  ///< world frame
  Bins bins;                     ///< broad phase over the obstacles' rectangles
  Piece agent;                   ///< point core at the origin, radius = agent radius
  std::vector<Piece> object;     ///< object frame (centre at the origin)

  /// Visits obstacle pieces whose lower bound (rectangle distance) is below `limit()`, nearest bound
  /// first; `visit(piece, contact)` may lower the limit.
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
      if (!visit(c)) break;
    }
  }

  Contact nearest(std::span<const Piece> body, const Vec2& t, double cutoff) const {
    Contact best;
    best.distance = cutoff;
    sweep(body, t, [&] { return best.distance; }, [&](const Contact& c) {
      if (c.distance < best.distance) best = c;
      return true;
    });
    if (best.obstacle < 0) best = Contact{cutoff, Vec2::Zero(), Vec2::Zero(), -1};
    return best;
  }

  std::vector<Contact> contacts(std::span<const Piece> body, const Vec2& t, double cutoff) const {
    std::vector<Contact> per(scene.obstacles.size());
    sweep(body, t, [&] { return cutoff; }, [&](const Contact& c) {
      if (c.distance < per[c.obstacle].distance) per[c.obstacle] = c;
      return true;
    });
    std::vector<Contact> out;
    for (const auto& c : per)
      if (c.obstacle >= 0 && c.distance < cutoff) out.push_back(c);
    return out;
  }

  bool free(std::span<const Piece> body, const Vec2& t, double clearance) const {
    bool ok = true;
    sweep(body, t, [&] { return clearance; }, [&](const Contact& c) {
      ok = c.distance >= clearance;
      return ok;
    });
    return ok;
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
  for (size_t i = 0; i < scene.obstacles.size(); ++i) {
    auto pieces = make_pieces(scene.obstacles[i].shape, scene.obstacles[i].pose, m.H, static_cast<int>(i));
    for (auto& p : pieces) m.obstacles.push_back(std::move(p));
  }
  std::vector<Rect> boxes;
  for (const Piece& p : m.obstacles) boxes.push_back(p.box);
  m.bins.build(boxes);
  m.agent.core = std::make_unique<btSphereShape>(scene.agent.radius);  // used without margin: a point
  m.agent.radius = scene.agent.radius;
  m.agent.box = {Vec2(-scene.agent.radius, -scene.agent.radius), Vec2(scene.agent.radius, scene.agent.radius)};
  m.object = make_pieces(scene.object.shape, Pose2{}, m.H, -1);
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

Contact CollisionWorld::agent_nearest(const Vec2& p_WA, double cutoff) const {
  return impl_->nearest({&impl_->agent, 1}, p_WA, cutoff);
}
std::vector<Contact> CollisionWorld::agent_contacts(const Vec2& p_WA, double cutoff) const {
  return impl_->contacts({&impl_->agent, 1}, p_WA, cutoff);
}
bool CollisionWorld::agent_free(const Vec2& p_WA, double clearance) const {
  return impl_->free({&impl_->agent, 1}, p_WA, clearance);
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
  Contact best;
  for (const Piece& o : impl_->object) {
    const Contact c = pair_distance(impl_->agent, p_WA, o, p_WO);
    if (c.distance < best.distance) best = c;
  }
  best.obstacle = -1;
  return best;
}

const Scene& CollisionWorld::scene() const { return impl_->scene; }

CollisionWorld resting_world(const Scene& scene, const std::string& moved, const Arrangement& at) {
  return CollisionWorld(single_object_scene(scene, moved, at));
}
double CollisionWorld::agent_radius() const { return impl_->agent.radius; }

}  // namespace regrasp
