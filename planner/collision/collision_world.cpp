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
/// - Free checks (agent_free, object_free) only compare a distance with a clearance: they first take the
///   exact planar distance of the two pieces' 2-D outlines (point / disc / convex polygon formulas, equal
///   to GJK's to about 1e-12 m) and ask GJK only when that lies within kTie of the clearance, so their
///   answers are GJK's at a fraction of the cost (the regrasp map asks millions of them).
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
#include <map>
#include <span>
#include <stdexcept>
#include <string>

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
  Footprint outline;          ///< the swept piece's footprint (one polygon or one disc), same frame as X
  /// Outline polygon: its edge lines (outward unit normal n, offset n.v), zero-length edges left out.
  std::vector<std::pair<Vec2, double>> lines;
  int obstacle = -1;
};

/// Planar distances from the outlines (outline_verdict) and from GJK agree to about 1e-12 m; free()
/// takes the outlines' answer unless it lies within this (m) of the threshold.
constexpr double kTie = 1e-7;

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
    p.outline = f;
    if (f.polygons.size() == 1 && f.polygons[0].size() >= 3) {
      const auto& poly = f.polygons[0];
      for (size_t i = 0; i < poly.size(); ++i) {
        const Vec2 e = poly[(i + 1) % poly.size()] - poly[i];
        if (!(e.norm() > 0.0)) continue;
        const Vec2 n = Vec2(e.y(), -e.x()).normalized();
        p.lines.emplace_back(n, n.dot(poly[i]));
      }
    }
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
  if (gx > 0.0 && gy > 0.0) return std::hypot(gx, gy);
  return std::max(gx, gy);  // = hypot(gap, 0) when one gap is positive
}

Rect translated(const Rect& r, const Vec2& t) { return {r.lo + t, r.hi + t}; }

/// Everything that decides a piece's distances: radius, rectangle, outline and placement. Two pieces
/// with equal keys answer every query alike (the core shapes are the outline's prisms).
std::vector<double> geometry_key(const Piece& p) {
  std::vector<double> k{p.radius, p.box.lo.x(), p.box.lo.y(), p.box.hi.x(), p.box.hi.y()};
  const btVector3& o = p.X.getOrigin();
  const btMatrix3x3& b = p.X.getBasis();
  k.insert(k.end(), {o.x(), o.y(), o.z(), b[0][0], b[0][1], b[1][0], b[1][1]});
  for (const auto& poly : p.outline.polygons) {
    k.push_back(static_cast<double>(poly.size()));
    for (const Vec2& v : poly) k.insert(k.end(), {v.x(), v.y()});
  }
  k.push_back(-1.0);  // polygons end
  for (const auto& [c, r] : p.outline.discs) k.insert(k.end(), {c.x(), c.y(), r});
  return k;
}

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

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double len2 = d.squaredNorm();
  const double u = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + u * d)).norm();
}

/// Smallest distance from the vertices of q (shifted by tq) to the edges of polygon p (shifted by tp).
double vertex_edge_distance(const std::vector<Vec2>& p, const Vec2& tp, const std::vector<Vec2>& q, const Vec2& tq) {
  double d = kInf;
  for (size_t i = 0; i < p.size(); ++i)
    for (const Vec2& v : q) d = std::min(d, point_segment_distance(v + tq, p[i] + tp, p[(i + 1) % p.size()] + tp));
  return d;
}

/// +1 if a distance d (m) certainly keeps the clearance c, -1 if it certainly does not, 0 within kTie.
int verdict(double d, double c) { return d >= c + kTie ? 1 : (d < c - kTie ? -1 : 0); }

/// Largest signed offset of point q from the edge lines of polygon piece p (shifted by tp): the exact
/// signed distance inside the polygon, a lower bound of the distance outside.
double line_offset(const Piece& p, const Vec2& tp, const Vec2& q) {
  double h = -kInf;
  for (const auto& [n, o] : p.lines) h = std::max(h, n.dot(q - tp) - o);
  return h;
}

/// Disc (centre q, radius r) against polygon piece p shifted by tp, clearance c.
int disc_polygon_verdict(const Vec2& q, double r, const Piece& p, const Vec2& tp, double c) {
  const double h = line_offset(p, tp, q) - r;
  if (h >= c + kTie) return 1;  // the lower bound suffices
  if (h <= -r) return verdict(h, c);  // inside: exact
  const auto& poly = p.outline.polygons[0];
  double d = kInf;
  for (size_t i = 0; i < poly.size(); ++i) d = std::min(d, point_segment_distance(q, poly[i] + tp, poly[(i + 1) % poly.size()] + tp));
  return verdict(d - r, c);
}

/// Largest gap along the edge lines of polygon piece p (shifted by tp) to polygon q (shifted by tq).
double largest_gap(const Piece& p, const Vec2& tp, const Piece& q, const Vec2& tq) {
  double gap = -kInf;
  for (const auto& [n, o] : p.lines) {
    double lo = kInf;
    for (const Vec2& v : q.outline.polygons[0]) lo = std::min(lo, n.dot(v + tq));
    gap = std::max(gap, lo - o - n.dot(tp));
  }
  return gap;
}

/// Whether body piece b at t keeps clearance c from obstacle piece o, from their outlines: discs and
/// convex polygons by the exact planar formulas (polygons: the largest separating-axis gap over both
/// edge-line sets, which is their exact penetration when they overlap and a lower bound otherwise,
/// then the smallest vertex-to-edge distance, their exact distance). 0: ask GJK (within kTie, or an
/// outline these formulas do not cover).
int outline_verdict(const Piece& b, const Vec2& t, const Piece& o, double c) {
  const Footprint& fb = b.outline;
  const Footprint& fo = o.outline;
  const bool disc_b = fb.polygons.empty() && fb.discs.size() == 1, disc_o = fo.polygons.empty() && fo.discs.size() == 1;
  const bool poly_b = fb.discs.empty() && b.lines.size() >= 3, poly_o = fo.discs.empty() && o.lines.size() >= 3;
  if (disc_b && disc_o)
    return verdict((fb.discs[0].first + t - fo.discs[0].first).norm() - fb.discs[0].second - fo.discs[0].second, c);
  if (disc_b && poly_o) return disc_polygon_verdict(fb.discs[0].first + t, fb.discs[0].second, o, Vec2::Zero(), c);
  if (poly_b && disc_o) return disc_polygon_verdict(fo.discs[0].first, fo.discs[0].second, b, t, c);
  if (!poly_b || !poly_o) return 0;
  const double gap = std::max(largest_gap(b, t, o, Vec2::Zero()), largest_gap(o, Vec2::Zero(), b, t));
  if (gap >= c + kTie || gap <= 0.0) return verdict(gap, c);
  const auto& pb = fb.polygons[0];
  const auto& po = fo.polygons[0];
  return verdict(std::min(vertex_edge_distance(pb, t, po, Vec2::Zero()), vertex_edge_distance(po, Vec2::Zero(), pb, t)), c);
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
  /// also[k]: the other obstacles with a piece identical to obstacles[k] (a scene listing one box
  /// 4,000 times): it stands for them all, so that no query sorts thousands of equal candidates.
  std::vector<std::vector<int>> also;
  Bins bins;                     ///< broad phase over the obstacles' rectangles
  Piece agent;                   ///< point core at the origin, radius = agent radius
  std::vector<Piece> object;     ///< object frame (centre at the origin)

  /// The object's pieces turned by `yaw` (rad) about its centre: `object` itself at yaw 0, else built
  /// per call (a few microseconds; the NLPs ask one per step and iteration) and kept while the same
  /// thread asks for the same yaw of the same world.
  std::span<const Piece> turned_object(double yaw) const {
    if (yaw == 0.0) return object;
    struct Cache {
      const Impl* owner = nullptr;
      double yaw = 0.0;
      std::vector<Piece> pieces;
    };
    thread_local Cache cache;
    if (cache.owner != this || cache.yaw != yaw) {
      cache.pieces = make_pieces(scene.object.shape, Pose2{0.0, 0.0, yaw}, H, -1);
      cache.owner = this;
      cache.yaw = yaw;
    }
    return cache.pieces;
  }

  Contact body_object(const Piece& body, const Vec2& p_WA, std::span<const Piece> pieces, const Vec2& p_WO) const {
    Contact best;
    for (const Piece& o : pieces) {
      const Contact c = pair_distance(body, p_WA, o, p_WO);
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
    Rect all{points[0], points[0]};
    for (const Vec2& p : points) { all.lo = all.lo.cwiseMin(p); all.hi = all.hi.cwiseMax(p); }
    const Vec2 c = all.center();
    const double R = 0.5 * all.size().norm();
    thread_local std::vector<int> band;
    band.clear();
    const bool none_free = !all_near({all.lo + agent.box.lo, all.hi + agent.box.hi}, clearance, [&](int i) {
      const double d = signed_distance(obstacles[i].outline, c) - agent.radius;
      if (d - R >= clearance + kTie) return true;  // kept from every point
      if (d + R < clearance - kTie) return false;  // violated at every point
      band.push_back(i);                           // also a NaN distance
      return true;
    });
    for (size_t k = 0; k < points.size(); ++k) {
      const Rect bb = translated(agent.box, points[k]);
      out[k] = !none_free && std::all_of(band.begin(), band.end(),
                                         [&](int i) { return keeps(agent, points[k], bb, i, clearance); }) ? 1 : 0;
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
  m.agent.core = std::make_unique<btSphereShape>(scene.agent.radius);  // used without margin: a point
  m.agent.radius = scene.agent.radius;
  m.agent.box = {Vec2(-scene.agent.radius, -scene.agent.radius), Vec2(scene.agent.radius, scene.agent.radius)};
  m.agent.outline.discs.emplace_back(Vec2::Zero(), scene.agent.radius);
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

double turn_rate(const Contact& contact, const Vec2& pivot) {
  const Vec2 r = contact.point - pivot;
  return contact.normal.dot(Vec2(-r.y(), r.x()));
}

const Scene& CollisionWorld::scene() const { return impl_->scene; }

CollisionWorld resting_world(const Scene& scene, const std::string& moved, const Arrangement& at) {
  return CollisionWorld(single_object_scene(scene, moved, at));
}
double CollisionWorld::agent_radius() const { return impl_->agent.radius; }
std::size_t CollisionWorld::pieces() const { return impl_->obstacles.size(); }

}  // namespace regrasp
