/// \file Planar geometry: footprints, exact overlap tests and signed distances (see geometry.h).
#include "core/geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace regrasp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

Vec2 transform(const Pose2& pose, const Vec2& p) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  return {pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y()};
}

/// Convex hull (Andrew's monotone chain), counter-clockwise, collinear points removed. Returns 1 or 2
/// points for degenerate input (a point or a segment).
std::vector<Vec2> convex_hull(std::vector<Vec2> pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return pts;
  std::vector<Vec2> hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {  // lower hull
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross(hull[k - 1] - hull[k - 2], pts[i] - hull[k - 2]) <= 0.0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);  // last point equals the first
  return hull;
}

double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

/// Signed distance from p to one convex CCW polygon (1 or 2 vertices: a point or a segment, never
/// inside). Inside it is minus the distance to the nearest edge line, which is exact for convex sets.
double polygon_sd(const std::vector<Vec2>& poly, const Vec2& p) {
  const size_t n = poly.size();
  if (n == 0) return kInf;
  if (n == 1) return (p - poly[0]).norm();
  double outside = kInf;
  double depth = kInf;  // min over edges of the inward distance to the edge line
  bool inside = n >= 3;
  for (size_t i = 0; i < n; ++i) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[(i + 1) % n];
    outside = std::min(outside, segment_distance(p, a, b));
    if (n >= 3) {
      const Vec2 e = b - a;
      const double h = cross(e, p - a) / e.norm();  // > 0 on the inner (left) side
      if (h <= 0.0) inside = false;
      depth = std::min(depth, h);
    }
  }
  return inside ? -depth : outside;
}

double disc_sd(const Vec2& c, double r, const Vec2& p) { return (p - c).norm() - r; }

/// Strictly inside one piece (polygon i or disc i - polygons.size()) of f, other than `skip`.
bool strictly_inside_other(const Footprint& f, size_t skip, const Vec2& p) {
  const size_t np = f.polygons.size();
  for (size_t i = 0; i < np + f.discs.size(); ++i) {
    if (i == skip) continue;
    const double sd = i < np ? polygon_sd(f.polygons[i], p)
                             : disc_sd(f.discs[i - np].first, f.discs[i - np].second, p);
    if (sd < -1e-12) return true;
  }
  return false;
}

/// Parameters t in (0, 1) where segment a + t (b - a) crosses the boundary of a piece of f.
void segment_cuts(const Footprint& f, const Vec2& a, const Vec2& b, std::vector<double>& ts) {
  const Vec2 d = b - a;
  for (const auto& poly : f.polygons) {
    for (size_t i = 0; i < poly.size(); ++i) {
      const Vec2& c = poly[i];
      const Vec2 e = poly[(i + 1) % poly.size()] - c;
      const double den = cross(d, e);
      if (std::abs(den) < 1e-15) continue;
      const double t = cross(c - a, e) / den;
      const double u = cross(c - a, d) / den;
      if (t > 0.0 && t < 1.0 && u >= 0.0 && u <= 1.0) ts.push_back(t);
    }
  }
  for (const auto& [c, r] : f.discs) {  // |a + t d - c|^2 = r^2
    const Vec2 m = a - c;
    const double A = d.squaredNorm(), B = 2.0 * m.dot(d), C = m.squaredNorm() - r * r;
    const double disc = B * B - 4.0 * A * C;
    if (A <= 0.0 || disc <= 0.0) continue;
    for (double t : {(-B - std::sqrt(disc)) / (2.0 * A), (-B + std::sqrt(disc)) / (2.0 * A)})
      if (t > 0.0 && t < 1.0) ts.push_back(t);
  }
}

/// Angles in [0, 2 pi) where the circle (c, r) crosses the boundary of a piece of f.
void circle_cuts(const Footprint& f, const Vec2& c, double r, std::vector<double>& angles) {
  auto add = [&](const Vec2& q) {
    double a = std::atan2(q.y() - c.y(), q.x() - c.x());
    angles.push_back(a < 0.0 ? a + 2.0 * M_PI : a);
  };
  for (const auto& poly : f.polygons) {
    for (size_t i = 0; i < poly.size(); ++i) {
      const Vec2& a = poly[i];
      const Vec2 d = poly[(i + 1) % poly.size()] - a;
      const Vec2 m = a - c;
      const double A = d.squaredNorm(), B = 2.0 * m.dot(d), C = m.squaredNorm() - r * r;
      const double disc = B * B - 4.0 * A * C;
      if (A <= 0.0 || disc <= 0.0) continue;
      for (double t : {(-B - std::sqrt(disc)) / (2.0 * A), (-B + std::sqrt(disc)) / (2.0 * A)})
        if (t >= 0.0 && t <= 1.0) add(a + t * d);
    }
  }
  for (const auto& [c2, r2] : f.discs) {
    const double dist = (c2 - c).norm();
    if (dist <= 0.0 || dist >= r + r2 || dist <= std::abs(r - r2)) continue;
    const double base = std::atan2(c2.y() - c.y(), c2.x() - c.x());
    const double half = std::acos(std::clamp((r * r + dist * dist - r2 * r2) / (2.0 * r * dist), -1.0, 1.0));
    add(c + r * Vec2(std::cos(base + half), std::sin(base + half)));
    add(c + r * Vec2(std::cos(base - half), std::sin(base - half)));
  }
}

/// Distance from p to the boundary of the union of the pieces of f (exact): each piece's boundary is
/// cut where it crosses another piece's boundary, and the sub-segments and sub-arcs that lie strictly
/// inside another piece are dropped.
double union_boundary_distance(const Footprint& f, const Vec2& p) {
  double best = kInf;
  const size_t np = f.polygons.size();
  std::vector<double> cuts;
  for (size_t k = 0; k < np; ++k) {
    const auto& poly = f.polygons[k];
    for (size_t i = 0; i < poly.size(); ++i) {
      const Vec2& a = poly[i];
      const Vec2& b = poly[(i + 1) % poly.size()];
      cuts.assign({0.0, 1.0});
      segment_cuts(f, a, b, cuts);
      std::sort(cuts.begin(), cuts.end());
      for (size_t j = 0; j + 1 < cuts.size(); ++j) {
        const Vec2 s = a + cuts[j] * (b - a), e = a + cuts[j + 1] * (b - a);
        if (!strictly_inside_other(f, k, 0.5 * (s + e))) best = std::min(best, segment_distance(p, s, e));
      }
    }
  }
  for (size_t k = 0; k < f.discs.size(); ++k) {
    const auto& [c, r] = f.discs[k];
    cuts.clear();
    circle_cuts(f, c, r, cuts);
    std::sort(cuts.begin(), cuts.end());
    if (cuts.empty()) cuts.push_back(0.0);
    cuts.push_back(cuts.front() + 2.0 * M_PI);
    const Vec2 q = p - c;
    double ap = std::atan2(q.y(), q.x());
    for (size_t j = 0; j + 1 < cuts.size(); ++j) {
      const double a0 = cuts[j], a1 = cuts[j + 1];
      if (a1 - a0 <= 0.0) continue;
      const double am = 0.5 * (a0 + a1);
      if (strictly_inside_other(f, np + k, c + r * Vec2(std::cos(am), std::sin(am)))) continue;
      // Nearest point of the arc [a0, a1]: the radial projection if p's angle lies in it, else an end.
      double rel = std::fmod(ap - a0, 2.0 * M_PI);
      if (rel < 0.0) rel += 2.0 * M_PI;
      if (rel <= a1 - a0 && q.norm() > 0.0) {
        best = std::min(best, std::abs(q.norm() - r));
      } else {
        best = std::min(best, (p - (c + r * Vec2(std::cos(a0), std::sin(a0)))).norm());
        best = std::min(best, (p - (c + r * Vec2(std::cos(a1), std::sin(a1)))).norm());
      }
      if (q.norm() == 0.0) best = std::min(best, r);
    }
  }
  return best;
}

/// Penetration depth of two convex polygons by separating axes (the smallest overlap of their
/// projections over all edge normals; <= 0 if separated). Exact for convex polygons.
double polygon_overlap(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double depth = kInf;
  auto axes_of = [&](const std::vector<Vec2>& poly) {
    for (size_t i = 0; i < poly.size() && poly.size() >= 2; ++i) {
      const Vec2 e = poly[(i + 1) % poly.size()] - poly[i];
      if (e.squaredNorm() <= 0.0) continue;
      const Vec2 n = Vec2(-e.y(), e.x()).normalized();
      double amin = kInf, amax = -kInf, bmin = kInf, bmax = -kInf;
      for (const auto& v : a) { amin = std::min(amin, n.dot(v)); amax = std::max(amax, n.dot(v)); }
      for (const auto& v : b) { bmin = std::min(bmin, n.dot(v)); bmax = std::max(bmax, n.dot(v)); }
      depth = std::min(depth, std::min(amax - bmin, bmax - amin));
    }
  };
  axes_of(a);
  axes_of(b);
  return depth == kInf ? 0.0 : depth;
}

}  // namespace

Shape part_shape(const CompoundPart& part) {
  return std::visit([](const auto& s) -> Shape { return s; }, part.shape);
}

Pose2 compose(const Pose2& X_AB, const Pose2& X_BC) {
  const Vec2 p = transform(X_AB, X_BC.position());
  return {p.x(), p.y(), X_AB.yaw + X_BC.yaw};
}

Shape turned(const Shape& shape, double yaw) {
  const double wrapped = std::remainder(yaw, 2.0 * M_PI);
  if (std::abs(wrapped) < 1e-12 || std::holds_alternative<CylinderShape>(shape)) return shape;
  const Pose2 X_WS{0.0, 0.0, wrapped};
  if (const auto* box = std::get_if<BoxShape>(&shape)) return CompoundShape{{CompoundPart{*box, X_WS}}};
  if (const auto* compound = std::get_if<CompoundShape>(&shape)) {
    CompoundShape out = *compound;
    for (auto& part : out.parts) {
      part.pose = compose(X_WS, part.pose);
      part.pose.yaw = std::remainder(part.pose.yaw, 2.0 * M_PI);
    }
    return out;
  }
  MeshShape mesh = std::get<MeshShape>(shape);
  for (auto& part : mesh.parts)
    for (auto& v : part) v.head<2>() = transform(X_WS, v.head<2>());
  return mesh;
}

double angle_between(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * M_PI)); }

Footprint footprint(const Shape& shape, const Pose2& pose) {
  Footprint f;
  if (const auto* box = std::get_if<BoxShape>(&shape)) {
    const double hx = 0.5 * box->size.x(), hy = 0.5 * box->size.y();
    f.polygons.push_back({transform(pose, {-hx, -hy}), transform(pose, {hx, -hy}),
                          transform(pose, {hx, hy}), transform(pose, {-hx, hy})});
  } else if (const auto* cyl = std::get_if<CylinderShape>(&shape)) {
    f.discs.emplace_back(pose.position(), cyl->radius);
  } else if (const auto* compound = std::get_if<CompoundShape>(&shape)) {
    for (const auto& part : compound->parts) {
      Footprint p = footprint(part_shape(part), compose(pose, part.pose));
      for (auto& poly : p.polygons) f.polygons.push_back(std::move(poly));
      for (const auto& disc : p.discs) f.discs.push_back(disc);
    }
  } else {
    for (const auto& part : std::get<MeshShape>(shape).parts) {
      std::vector<Vec2> pts;
      pts.reserve(part.size());
      for (const auto& v : part) pts.push_back(transform(pose, v.head<2>()));
      auto hull = convex_hull(std::move(pts));
      if (!hull.empty()) f.polygons.push_back(std::move(hull));
    }
  }
  return f;
}

double height(const Shape& shape) {
  if (const auto* box = std::get_if<BoxShape>(&shape)) return box->size.z();
  if (const auto* cyl = std::get_if<CylinderShape>(&shape)) return cyl->height;
  if (const auto* compound = std::get_if<CompoundShape>(&shape)) {
    double h = 0.0;
    for (const auto& part : compound->parts) h = std::max(h, height(part_shape(part)));
    return h;
  }
  double lo = kInf, hi = -kInf;
  for (const auto& part : std::get<MeshShape>(shape).parts)
    for (const auto& v : part) { lo = std::min(lo, v.z()); hi = std::max(hi, v.z()); }
  return hi >= lo ? hi - lo : 0.0;
}

double circumradius(const Shape& shape) {
  if (const auto* box = std::get_if<BoxShape>(&shape)) return 0.5 * box->size.head<2>().norm();
  if (const auto* cyl = std::get_if<CylinderShape>(&shape)) return cyl->radius;
  if (std::holds_alternative<CompoundShape>(shape)) {
    const Footprint f = footprint(shape, Pose2{});
    double r = 0.0;
    for (const auto& poly : f.polygons)
      for (const auto& v : poly) r = std::max(r, v.norm());
    for (const auto& [c, rad] : f.discs) r = std::max(r, c.norm() + rad);
    return r;
  }
  double r = 0.0;
  for (const auto& part : std::get<MeshShape>(shape).parts)
    for (const auto& v : part) r = std::max(r, v.head<2>().norm());
  return r;
}

double inradius(const Shape& shape) {
  if (const auto* box = std::get_if<BoxShape>(&shape))
    return 0.5 * std::max(0.0, std::min(box->size.x(), box->size.y()));
  if (const auto* cyl = std::get_if<CylinderShape>(&shape)) return std::max(0.0, cyl->radius);
  return std::max(0.0, -signed_distance(footprint(shape, Pose2{}), Vec2::Zero()));
}

bool overlaps(const Footprint& a, const Footprint& b, double tolerance) {
  for (const auto& pa : a.polygons) {
    for (const auto& pb : b.polygons)
      if (pa.size() >= 3 && pb.size() >= 3 && polygon_overlap(pa, pb) > tolerance) return true;
    for (const auto& [c, r] : b.discs)
      if (polygon_sd(pa, c) - r < -tolerance) return true;
  }
  for (const auto& [c, r] : a.discs) {
    for (const auto& pb : b.polygons)
      if (polygon_sd(pb, c) - r < -tolerance) return true;
    for (const auto& [c2, r2] : b.discs)
      if ((c - c2).norm() - r - r2 < -tolerance) return true;
  }
  return false;
}

double separation(const Footprint& a, const Footprint& b) {
  double best = kInf;
  auto polygons = [&](const std::vector<Vec2>& pa, const std::vector<Vec2>& pb) {
    const double depth = polygon_overlap(pa, pb);
    if (depth > 0.0) return best = std::min(best, -depth);
    for (const auto& v : pa) best = std::min(best, polygon_sd(pb, v));  // apart: a vertex of one is nearest
    for (const auto& v : pb) best = std::min(best, polygon_sd(pa, v));
    return best;
  };
  for (const auto& pa : a.polygons) {
    for (const auto& pb : b.polygons) polygons(pa, pb);
    for (const auto& [c, r] : b.discs) best = std::min(best, polygon_sd(pa, c) - r);
  }
  for (const auto& [c, r] : a.discs) {
    for (const auto& pb : b.polygons) best = std::min(best, polygon_sd(pb, c) - r);
    for (const auto& [c2, r2] : b.discs) best = std::min(best, (c - c2).norm() - r - r2);
  }
  return best;
}

double signed_distance(const Footprint& f, const Vec2& p) {
  double outside = kInf;
  int inside_count = 0;
  double depth = 0.0;  // exact when p is inside exactly one piece
  for (const auto& poly : f.polygons) {
    const double sd = polygon_sd(poly, p);
    if (sd < 0.0) { ++inside_count; depth = -sd; }
    outside = std::min(outside, sd);
  }
  for (const auto& [c, r] : f.discs) {
    const double sd = disc_sd(c, r, p);
    if (sd < 0.0) { ++inside_count; depth = -sd; }
    outside = std::min(outside, sd);
  }
  if (inside_count == 0) return outside;
  if (f.polygons.size() + f.discs.size() == 1) return -depth;
  return -union_boundary_distance(f, p);
}

std::string describe(const Shape& shape) {
  char buf[256];
  if (const auto* box = std::get_if<BoxShape>(&shape)) {
    std::snprintf(buf, sizeof buf, "box %.2f x %.2f x %.2f m", box->size.x(), box->size.y(), box->size.z());
  } else if (const auto* cyl = std::get_if<CylinderShape>(&shape)) {
    std::snprintf(buf, sizeof buf, "cylinder r %.3f m, h %.2f m", cyl->radius, cyl->height);
  } else if (const auto* compound = std::get_if<CompoundShape>(&shape)) {
    size_t boxes = 0;
    for (const auto& part : compound->parts) boxes += std::holds_alternative<BoxShape>(part.shape);
    const Footprint f = footprint(shape, Pose2{});
    Vec2 lo = Vec2::Constant(kInf), hi = -lo;
    for (const auto& poly : f.polygons)
      for (const auto& v : poly) { lo = lo.cwiseMin(v); hi = hi.cwiseMax(v); }
    for (const auto& [c, r] : f.discs) { lo = lo.cwiseMin(c - Vec2(r, r)); hi = hi.cwiseMax(c + Vec2(r, r)); }
    std::snprintf(buf, sizeof buf, "compound of %zu part%s (%zu box, %zu cylinder), %.2f x %.2f m, h %.2f m",
                  compound->parts.size(), compound->parts.size() == 1 ? "" : "s", boxes,
                  compound->parts.size() - boxes, hi.x() - lo.x(), hi.y() - lo.y(), height(shape));
  } else {
    const auto& mesh = std::get<MeshShape>(shape);
    size_t nv = 0;
    for (const auto& part : mesh.parts) nv += part.size();
    std::snprintf(buf, sizeof buf, "mesh %s (scale %g, %zu part%s, %zu vertices, h %.2f m)",
                  mesh.file.filename().string().c_str(), mesh.scale, mesh.parts.size(),
                  mesh.parts.size() == 1 ? "" : "s", nv, height(shape));
  }
  return buf;
}

}  // namespace regrasp
