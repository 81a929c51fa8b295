/// \file The convex pieces of CollisionWorld and their planar distances (see pieces.h and the file
/// comment of collision_world.cpp for the representation).
#include "collision/pieces.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>

namespace regrasp::collision_detail {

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

}  // namespace regrasp::collision_detail
