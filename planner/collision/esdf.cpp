/// \file Esdf: conservative rasterization + exact Euclidean distance transform (Felzenszwalb &
/// Huttenlocher 2012, separable 1-D lower envelopes of parabolas).
///
/// Rasterization. Let O be the union of the obstacle footprints, v the voxel, h = v / 2 and Q_c the
/// closed square cell with centre c. Each cell is classified, per convex piece, with the exact
/// footprint signed distance s_piece(c) (and an exact square test in the thin band where needed):
///   meets(c)     : Q_c intersects O              (feature set F_out of the outside transform)
///   contained(c) : Q_c lies inside one piece     (cells not contained form F_in)
/// Cell values D(c):
///   free cell (not meets)              D = EDT(c, F_out)       distance to the nearest F_out centre
///   interior cell (contained)          D = -EDT(c, F_in)
///   boundary cell (meets, !contained)  D = min over pieces of s_piece(c)   (exact analytic value)
///
/// Error bound (proof). Let s be the true signed distance of O.
/// (1) Free cell c: s(c) = |c - y| for some y in O. y lies in some closed cell Q_q, which then meets
///     O, so q is in F_out and |y - q| <= h sqrt2: EDT <= |c - q| <= s(c) + h sqrt2. Conversely the
///     nearest F_out centre q has a point z of O in Q_q: s(c) <= |c - z| <= EDT + h sqrt2.
///     Hence |D - s| <= h sqrt2 = v / sqrt2.
/// (2) Interior cell: the same argument with the closure of the complement of O (every point of the
///     complement lies in a non-contained cell; a non-contained cell meets the complement unless its
///     square is covered by several overlapping pieces of one mesh but by none alone, which can only
///     shrink |D|). Hence |D - s| <= v / sqrt2.
/// (3) Boundary cell: D is the smallest piece signed distance, exact unless c lies inside two
///     overlapping pieces; Q_c meets both O and its complement so |s(c)| <= h sqrt2 and
///     s(c) <= D <= 0 or D = s(c) > 0 there: |D - s| <= v / sqrt2.
/// (4) Bilinear interpolation at p with weights w_k of the four surrounding centres c_k: s is
///     1-Lipschitz, so |sum w_k s(c_k) - s(p)| <= sum w_k |c_k - p| <= sqrt(sum w_k |c_k - p|^2)
///     = v sqrt(tx (1 - tx) + ty (1 - ty)) <= v / sqrt2 (also in the clamped half-cell rim).
/// Together: |distance(p) - s(p)| <= v sqrt2 for every p in the grid. At cell centres the error is at
/// most v / sqrt2, and at most v / 2 outside axis-aligned obstacles (the nearest F_out centre is then
/// at most h nearer than the nearest obstacle point).
/// The transforms run on a work grid that also covers every obstacle (padded by two voxels), so parts
/// of obstacles outside the public grid are accounted for; the public grid is cropped from it.
#include "collision/esdf.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace regrasp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// 1-D squared distance transform of f (length n, stride `stride` in `data`), in units of cells.
/// Felzenszwalb & Huttenlocher: lower envelope of parabolas rooted at (q, f(q)).
void dt1d(double* data, int n, int stride, std::vector<double>& f, std::vector<int>& v,
          std::vector<double>& z) {
  bool trivial = true;  // all zero (every cell a feature): the transform is the identity
  for (int q = 0; q < n; ++q) {
    f[q] = data[static_cast<size_t>(q) * stride];
    trivial = trivial && f[q] == 0.0;
  }
  if (trivial) return;
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] == kInf) continue;
    while (k >= 0) {
      const double s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * (q - v[k]));
      if (s <= z[k]) { --k; continue; }
      break;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -kInf
                  : ((f[q] + double(q) * q) - (f[v[k - 1]] + double(v[k - 1]) * v[k - 1])) /
                        (2.0 * (q - v[k - 1]));
    z[k + 1] = kInf;
  }
  if (k < 0) {  // no finite input: all infinite
    for (int q = 0; q < n; ++q) data[static_cast<size_t>(q) * stride] = kInf;
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double d = q - v[j];
    data[static_cast<size_t>(q) * stride] = d * d + f[v[j]];
  }
}

/// Exact 2-D squared Euclidean distance (in cells) from every cell to the nearest cell whose flag
/// `(flags[i] & mask) != 0` equals `want`, written to g (resized to nx * ny).
void edt2(const std::vector<unsigned char>& flags, unsigned char mask, bool want, int nx, int ny,
          std::vector<double>& g) {
  g.resize(flags.size());
  for (size_t i = 0; i < flags.size(); ++i) g[i] = ((flags[i] & mask) != 0) == want ? 0.0 : kInf;
  const int n = std::max(nx, ny);
  thread_local std::vector<double> f, z, col;
  thread_local std::vector<int> v;
  f.resize(n);
  z.resize(n + 1);
  v.resize(n);
  col.resize(ny);
  for (int i = 0; i < nx; ++i) {  // columns, through a contiguous copy
    for (int j = 0; j < ny; ++j) col[j] = g[static_cast<size_t>(j) * nx + i];
    dt1d(col.data(), ny, 1, f, v, z);
    for (int j = 0; j < ny; ++j) g[static_cast<size_t>(j) * nx + i] = col[j];
  }
  for (int j = 0; j < ny; ++j) dt1d(g.data() + static_cast<size_t>(j) * nx, nx, 1, f, v, z);  // rows
}

Footprint square(const Vec2& c, double h) {
  Footprint f;
  f.polygons.push_back({c + Vec2(-h, -h), c + Vec2(h, -h), c + Vec2(h, h), c + Vec2(-h, h)});
  return f;
}

Rect bounding_rect(const Footprint& f) {
  Rect r{{kInf, kInf}, {-kInf, -kInf}};
  for (const auto& poly : f.polygons)
    for (const auto& p : poly) { r.lo = r.lo.cwiseMin(p); r.hi = r.hi.cwiseMax(p); }
  for (const auto& [c, rad] : f.discs) {
    r.lo = r.lo.cwiseMin(c - Vec2(rad, rad));
    r.hi = r.hi.cwiseMax(c + Vec2(rad, rad));
  }
  return r;
}

}  // namespace

EsdfSize check_esdf_size(const Scene& scene, double voxel) {
  const std::string f = scene.file.string() + ": ";
  if (!(voxel > 0.0) || !std::isfinite(voxel))
    throw InputError(f + "esdf voxel: must be a finite number > 0 (m), got " + std::to_string(voxel) +
                     "; pass --esdf-voxel 0.02");
  // Index arithmetic in double first: the casts to int below happen only once the sizes are known small.
  const double v = voxel;
  const Vec2 origin = scene.bounds.lo - Vec2(2.0 * v, 2.0 * v);
  const double nx = std::ceil(scene.bounds.size().x() / v - 1e-9) + 4;
  const double ny = std::ceil(scene.bounds.size().y() / v - 1e-9) + 4;
  if (nx * ny > kMaxCells)
    throw InputError(f + "bounds: the ESDF grid with voxel " + std::to_string(voxel) + " m would have " +
                     std::to_string(nx * ny) + " cells, more than " + std::to_string(kMaxCells) +
                     "; pass a larger --esdf-voxel or shrink the bounds");
  EsdfSize size;
  size.nx = static_cast<int>(nx);
  size.ny = static_cast<int>(ny);
  double i_lo = 0, j_lo = 0, i_hi = nx, j_hi = ny;  // work grid in public cell indices [lo, hi)
  int furthest = -1;
  for (size_t k = 0; k < scene.obstacles.size(); ++k) {
    const Rect b = bounding_rect(footprint(scene.obstacles[k].shape, scene.obstacles[k].pose));
    const double area = (i_hi - i_lo) * (j_hi - j_lo);
    i_lo = std::min(i_lo, std::floor((b.lo.x() - origin.x()) / v) - 2);
    j_lo = std::min(j_lo, std::floor((b.lo.y() - origin.y()) / v) - 2);
    i_hi = std::max(i_hi, std::ceil((b.hi.x() - origin.x()) / v) + 2);
    j_hi = std::max(j_hi, std::ceil((b.hi.y() - origin.y()) / v) + 2);
    if ((i_hi - i_lo) * (j_hi - j_lo) > area) furthest = static_cast<int>(k);
  }
  const double work = (i_hi - i_lo) * (j_hi - j_lo);
  if (!(work <= kMaxWorkCells))
    throw InputError(f + "obstacles[" + std::to_string(furthest) + "]: reaches so far outside the bounds that the "
                     "ESDF grid with voxel " + std::to_string(voxel) + " m would have " + std::to_string(work) +
                     " cells, more than " + std::to_string(kMaxWorkCells) +
                     "; move the obstacle inside the bounds or pass a larger --esdf-voxel");
  size.i_lo = static_cast<int>(i_lo);
  size.j_lo = static_cast<int>(j_lo);
  size.wx = static_cast<int>(i_hi - i_lo);
  size.wy = static_cast<int>(j_hi - j_lo);
  return size;
}

Esdf::Esdf(const Scene& scene, double voxel) : voxel_(voxel) {
  const EsdfSize size = check_esdf_size(scene, voxel);
  const double v = voxel, h = 0.5 * voxel, hs2 = h * std::sqrt(2.0);
  origin_ = scene.bounds.lo - Vec2(2.0 * v, 2.0 * v);
  nx_ = size.nx;
  ny_ = size.ny;

  // Convex pieces as one-piece footprints, and the work grid covering the public grid and them.
  std::vector<Footprint> pieces;
  for (const auto& o : scene.obstacles) {
    const Footprint f = footprint(o.shape, o.pose);
    for (const auto& poly : f.polygons) pieces.push_back(Footprint{{poly}, {}});
    for (const auto& d : f.discs) pieces.push_back(Footprint{{}, {d}});
  }
  std::vector<Rect> boxes;
  for (const auto& p : pieces) boxes.push_back(bounding_rect(p));
  const int i_lo = size.i_lo, j_lo = size.j_lo, wx = size.wx, wy = size.wy;
  const Vec2 w_origin = origin_ + Vec2(i_lo * v, j_lo * v);
  const size_t wn = static_cast<size_t>(wx) * wy;
  // Scratch buffers are reused per thread: fresh multi-megabyte allocations cost more in page faults
  // than the whole transform.
  constexpr unsigned char kMeets = 1, kContained = 2;
  thread_local std::vector<unsigned char> flags;
  thread_local std::vector<double> sd_min, d_out, d_in;
  flags.assign(wn, 0);
  sd_min.assign(wn, kInf);
  for (size_t k = 0; k < pieces.size(); ++k) {
    const Footprint& p = pieces[k];
    // Edge lines of a convex polygon (outward unit normal n, offset o): L(c) = max (n.c - o) is the
    // exact signed distance inside and a lower bound outside, so only the thin band 0 < L <= h sqrt2
    // needs the full distance.
    std::vector<std::pair<Vec2, double>> lines;
    if (!p.polygons.empty() && p.polygons[0].size() >= 3) {
      const auto& poly = p.polygons[0];
      for (size_t e = 0; e < poly.size(); ++e) {
        const Vec2 d = poly[(e + 1) % poly.size()] - poly[e];
        const Vec2 n = Vec2(d.y(), -d.x()).normalized();
        lines.emplace_back(n, n.dot(poly[e]));
      }
    }
    const int a0 = std::max(0, static_cast<int>(std::floor((boxes[k].lo.x() - h - w_origin.x()) / v)));
    const int b0 = std::max(0, static_cast<int>(std::floor((boxes[k].lo.y() - h - w_origin.y()) / v)));
    const int a1 = std::min(wx - 1, static_cast<int>(std::ceil((boxes[k].hi.x() + h - w_origin.x()) / v)));
    const int b1 = std::min(wy - 1, static_cast<int>(std::ceil((boxes[k].hi.y() + h - w_origin.y()) / v)));
    for (int j = b0; j <= b1; ++j) {
      for (int i = a0; i <= a1; ++i) {
        const Vec2 c = w_origin + Vec2((i + 0.5) * v, (j + 0.5) * v);
        double s;
        if (!p.discs.empty()) {
          s = (c - p.discs[0].first).norm() - p.discs[0].second;
        } else if (!lines.empty()) {
          s = -kInf;
          for (const auto& [n, o] : lines) s = std::max(s, n.dot(c) - o);
          if (s > hs2) continue;
          if (s > 0.0) s = signed_distance(p, c);
        } else {
          s = signed_distance(p, c);
        }
        const size_t idx = static_cast<size_t>(j) * wx + i;
        sd_min[idx] = std::min(sd_min[idx], s);
        if (s > hs2) continue;
        // The square meets the convex piece: surely if the inscribed disc does, else test exactly.
        if (s <= h || overlaps(p, square(c, h), -1e-12)) flags[idx] |= kMeets;
        if (s < -h && !(flags[idx] & kContained)) {
          bool in = s < -hs2;  // the circumscribed disc lies inside
          if (!in) {           // convex piece: the square is inside iff its corners are
            in = true;
            const Footprint q = square(c, h);
            for (const Vec2& corner : q.polygons[0]) in = in && signed_distance(p, corner) <= 0.0;
          }
          if (in) flags[idx] |= kContained;
        }
      }
    }
  }

  edt2(flags, kMeets, true, wx, wy, d_out);       // to the nearest cell meeting O
  edt2(flags, kContained, false, wx, wy, d_in);   // to the nearest cell not inside O

  values_.assign(static_cast<size_t>(nx_) * ny_, 0.0);
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      const size_t w = static_cast<size_t>(j - j_lo) * wx + (i - i_lo);
      double D;
      if (flags[w] & kContained) D = -v * std::sqrt(d_in[w]);
      else if (!(flags[w] & kMeets)) D = v * std::sqrt(d_out[w]);
      else D = sd_min[w];
      values_[static_cast<size_t>(j) * nx_ + i] = D;
    }
  }
}

namespace {
struct Cell {
  int i0, j0;
  double tx, ty;
};
Cell locate(const Vec2& p, const Vec2& origin, double voxel, int nx, int ny) {
  const double u = (p.x() - origin.x()) / voxel - 0.5, w = (p.y() - origin.y()) / voxel - 0.5;
  const int i0 = std::clamp(static_cast<int>(std::floor(u)), 0, nx - 2);
  const int j0 = std::clamp(static_cast<int>(std::floor(w)), 0, ny - 2);
  return {i0, j0, std::clamp(u - i0, 0.0, 1.0), std::clamp(w - j0, 0.0, 1.0)};
}
}  // namespace

double Esdf::distance(const Vec2& p) const {
  const Cell c = locate(p, origin_, voxel_, nx_, ny_);
  const double d00 = at(c.i0, c.j0), d10 = at(c.i0 + 1, c.j0);
  const double d01 = at(c.i0, c.j0 + 1), d11 = at(c.i0 + 1, c.j0 + 1);
  if (!std::isfinite(d00 + d10 + d01 + d11)) {  // no obstacle at all (or nothing free): the nearest
    const int i = c.i0 + (c.tx > 0.5), j = c.j0 + (c.ty > 0.5);
    return at(i, j);
  }
  return (1 - c.ty) * ((1 - c.tx) * d00 + c.tx * d10) + c.ty * ((1 - c.tx) * d01 + c.tx * d11);
}

Vec2 Esdf::gradient(const Vec2& p) const {
  const Cell c = locate(p, origin_, voxel_, nx_, ny_);
  const double d00 = at(c.i0, c.j0), d10 = at(c.i0 + 1, c.j0);
  const double d01 = at(c.i0, c.j0 + 1), d11 = at(c.i0 + 1, c.j0 + 1);
  if (!std::isfinite(d00 + d10 + d01 + d11)) return Vec2::Zero();
  // Derivative of the bilinear interpolant within the cell (= its central finite difference).
  const double gx = ((1 - c.ty) * (d10 - d00) + c.ty * (d11 - d01)) / voxel_;
  const double gy = ((1 - c.tx) * (d01 - d00) + c.tx * (d11 - d10)) / voxel_;
  return {gx, gy};
}

double Esdf::error_bound() const { return voxel_ * std::sqrt(2.0); }

}  // namespace regrasp
