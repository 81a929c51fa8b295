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

#include "collision/parallel.h"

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

/// Columns per block of the column pass: the block is gathered row by row (contiguous reads) instead
/// of one strided column at a time.
constexpr int kBlock = 16;

/// Exact 2-D squared Euclidean distance transform (in cells) in place: g (nx * ny, row-major) holds 0
/// at feature cells and +inf elsewhere. Columns in blocks, then rows, each pass on `threads` threads;
/// every line is transformed exactly as alone, so the result does not depend on the thread count.
void edt_in_place(std::vector<double>& g, int nx, int ny, int threads) {
  const int n = std::max(nx, ny);
  struct Scratch {
    std::vector<double> f, z, block;
    std::vector<int> v;
  };
  std::vector<Scratch> scratch(threads);
  for (Scratch& s : scratch) {
    s.f.resize(n);
    s.z.resize(n + 1);
    s.v.resize(n);
    s.block.resize(static_cast<size_t>(ny) * kBlock);
  }
  const int blocks = (nx + kBlock - 1) / kBlock;
  parallel_items(blocks, threads, [&](int b, int w) {
    Scratch& s = scratch[w];
    const int i0 = b * kBlock, width = std::min(kBlock, nx - i0);
    for (int j = 0; j < ny; ++j)
      std::copy_n(&g[static_cast<size_t>(j) * nx + i0], width, &s.block[static_cast<size_t>(j) * kBlock]);
    for (int c = 0; c < width; ++c) dt1d(s.block.data() + c, ny, kBlock, s.f, s.v, s.z);
    for (int j = 0; j < ny; ++j)
      std::copy_n(&s.block[static_cast<size_t>(j) * kBlock], width, &g[static_cast<size_t>(j) * nx + i0]);
  });
  parallel_items(ny, threads, [&](int j, int w) {
    Scratch& s = scratch[w];
    dt1d(g.data() + static_cast<size_t>(j) * nx, nx, 1, s.f, s.v, s.z);
  });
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

namespace {

constexpr unsigned char kMeets = 1, kContained = 2;

/// One convex piece of an obstacle footprint (one polygon or one disc), its bounding rectangle and,
/// for a polygon, its edge lines (outward unit normal n, offset o).
struct RasterPiece {
  Footprint f;
  Rect box;
  std::vector<std::pair<Vec2, double>> lines;
};

std::vector<RasterPiece> raster_pieces(const Scene& scene) {
  std::vector<RasterPiece> pieces;
  for (const auto& o : scene.obstacles) {
    const Footprint f = footprint(o.shape, o.pose);
    for (const auto& poly : f.polygons) pieces.push_back({Footprint{{poly}, {}}, {}, {}});
    for (const auto& d : f.discs) pieces.push_back({Footprint{{}, {d}}, {}, {}});
  }
  for (RasterPiece& p : pieces) {
    p.box = bounding_rect(p.f);
    if (p.f.polygons.empty() || p.f.polygons[0].size() < 3) continue;
    const auto& poly = p.f.polygons[0];
    for (size_t e = 0; e < poly.size(); ++e) {
      const Vec2 d = poly[(e + 1) % poly.size()] - poly[e];
      const Vec2 n = Vec2(d.y(), -d.x()).normalized();
      p.lines.emplace_back(n, n.dot(poly[e]));
    }
  }
  return pieces;
}

/// The work grid (public grid and every obstacle, EsdfSize) and where the public grid lies in it.
struct WorkGrid {
  Vec2 origin{0.0, 0.0};  ///< lower-left corner of work cell (0, 0)
  double v = 0.0;
  int wx = 0, wy = 0;
  int i_lo = 0, j_lo = 0;  ///< public cell (i, j) is work cell (i - i_lo, j - j_lo)
  int nx = 0, ny = 0;      ///< public grid
  [[nodiscard]] size_t work(int i, int j) const { return static_cast<size_t>(j - j_lo) * wx + (i - i_lo); }
};

/// Work cells (inclusive index ranges) holding every contained cell; empty if lo > hi.
struct CellBox {
  int i0 = std::numeric_limits<int>::max(), j0 = std::numeric_limits<int>::max(), i1 = -1, j1 = -1;
  void add(int i, int j) { i0 = std::min(i0, i); j0 = std::min(j0, j); i1 = std::max(i1, i); j1 = std::max(j1, j); }
  void add(const CellBox& b) { if (b.i1 >= 0) { add(b.i0, b.j0); add(b.i1, b.j1); } }
};

/// Exact signed distance of cell centre c to piece p where it can matter (s <= h sqrt2); for a
/// polygon, the edge-line bound (> h sqrt2) where it already rules the cell out.
double piece_distance(const RasterPiece& p, const Vec2& c, double hs2) {
  if (!p.f.discs.empty()) return (c - p.f.discs[0].first).norm() - p.f.discs[0].second;
  if (p.lines.empty()) return signed_distance(p.f, c);
  // L(c) = max (n.c - o) is the exact signed distance inside and a lower bound outside, so only the
  // thin band 0 < L <= h sqrt2 needs the full distance.
  double s = -kInf;
  for (const auto& [n, o] : p.lines) s = std::max(s, n.dot(c) - o);
  return s > 0.0 && s <= hs2 ? signed_distance(p.f, c) : s;
}

/// Rasterizes every piece into work rows [r0, r1): flags (kMeets, kContained), the smallest piece
/// signed distance into `values` (public cells, for the boundary cells), contained cells into `inside`.
void rasterize_rows(const std::vector<RasterPiece>& pieces, const WorkGrid& w, int r0, int r1,
                    std::vector<unsigned char>& flags, std::vector<double>& values, CellBox& inside) {
  const double v = w.v, h = 0.5 * v, hs2 = h * std::sqrt(2.0);
  for (const RasterPiece& p : pieces) {
    const int a0 = std::max(0, static_cast<int>(std::floor((p.box.lo.x() - h - w.origin.x()) / v)));
    const int b0 = std::max(r0, static_cast<int>(std::floor((p.box.lo.y() - h - w.origin.y()) / v)));
    const int a1 = std::min(w.wx - 1, static_cast<int>(std::ceil((p.box.hi.x() + h - w.origin.x()) / v)));
    const int b1 = std::min(r1 - 1, static_cast<int>(std::ceil((p.box.hi.y() + h - w.origin.y()) / v)));
    for (int j = b0; j <= b1; ++j) {
      for (int i = a0; i <= a1; ++i) {
        const Vec2 c = w.origin + Vec2((i + 0.5) * v, (j + 0.5) * v);
        const double s = piece_distance(p, c, hs2);
        if (s > hs2) continue;
        const size_t idx = static_cast<size_t>(j) * w.wx + i;
        const int pi = i + w.i_lo, pj = j + w.j_lo;
        if (pi >= 0 && pj >= 0 && pi < w.nx && pj < w.ny) {
          double& d = values[static_cast<size_t>(pj) * w.nx + pi];
          d = std::min(d, s);
        }
        // The square meets the convex piece: surely if the inscribed disc does, else test exactly.
        if (s <= h || overlaps(p.f, square(c, h), -1e-12)) flags[idx] |= kMeets;
        if (s < -h && !(flags[idx] & kContained)) {
          bool in = s < -hs2;  // the circumscribed disc lies inside
          if (!in) {           // convex piece: the square is inside iff its corners are
            in = true;
            const Footprint q = square(c, h);
            for (const Vec2& corner : q.polygons[0]) in = in && signed_distance(p.f, corner) <= 0.0;
          }
          if (in) {
            flags[idx] |= kContained;
            inside.add(i, j);
          }
        }
      }
    }
  }
}

/// Work rows per item of the row-parallel loops.
constexpr int kRowBand = 32;

/// Rasterization on `threads` threads, in bands of rows (each cell is written by one thread, which
/// visits the pieces in order: the same values as one thread).
CellBox rasterize(const std::vector<RasterPiece>& pieces, const WorkGrid& w, int threads,
                  std::vector<unsigned char>& flags, std::vector<double>& values) {
  std::vector<CellBox> inside(threads);
  const int bands = (w.wy + kRowBand - 1) / kRowBand;
  parallel_items(bands, threads, [&](int b, int t) {
    rasterize_rows(pieces, w, b * kRowBand, std::min(w.wy, (b + 1) * kRowBand), flags, values, inside[t]);
  });
  CellBox all;
  for (const CellBox& b : inside) all.add(b);
  return all;
}

/// Free cells (not meeting O): D = v * EDT to the nearest cell meeting O.
void outside_distances(const WorkGrid& w, const std::vector<unsigned char>& flags, int threads,
                       std::vector<double>& g, std::vector<double>& values) {
  g.resize(flags.size());
  parallel_items(w.wy, threads, [&](int j, int) {
    for (size_t k = static_cast<size_t>(j) * w.wx, end = k + w.wx; k < end; ++k) g[k] = (flags[k] & kMeets) ? 0.0 : kInf;
  });
  edt_in_place(g, w.wx, w.wy, threads);
  parallel_items(w.ny, threads, [&](int j, int) {
    for (int i = 0; i < w.nx; ++i) {
      const size_t k = w.work(i, j);
      if (!(flags[k] & kMeets)) values[static_cast<size_t>(j) * w.nx + i] = w.v * std::sqrt(g[k]);
    }
  });
}

/// Interior cells: D = -v * EDT to the nearest cell not inside O, computed on the box of the
/// contained cells grown by one cell only: every cell outside it is not contained, and the nearest
/// non-contained cell of a contained cell, clamped into that box, is one at most as far.
void inside_distances(const WorkGrid& w, const std::vector<unsigned char>& flags, const CellBox& box,
                      int threads, std::vector<double>& g, std::vector<double>& values) {
  if (box.i1 < 0) return;
  const int i0 = std::max(0, box.i0 - 1), j0 = std::max(0, box.j0 - 1);
  const int sx = std::min(w.wx - 1, box.i1 + 1) - i0 + 1, sy = std::min(w.wy - 1, box.j1 + 1) - j0 + 1;
  g.resize(static_cast<size_t>(sx) * sy);
  parallel_items(sy, threads, [&](int j, int) {
    for (int i = 0; i < sx; ++i)
      g[static_cast<size_t>(j) * sx + i] = (flags[static_cast<size_t>(j + j0) * w.wx + i + i0] & kContained) ? kInf : 0.0;
  });
  edt_in_place(g, sx, sy, threads);
  parallel_items(w.ny, threads, [&](int j, int) {
    for (int i = 0; i < w.nx; ++i) {
      const size_t k = w.work(i, j);
      if (!(flags[k] & kContained)) continue;
      const int si = i - w.i_lo - i0, sj = j - w.j_lo - j0;
      values[static_cast<size_t>(j) * w.nx + i] = -w.v * std::sqrt(g[static_cast<size_t>(sj) * sx + si]);
    }
  });
}

}  // namespace

Esdf::Esdf(const Scene& scene, double voxel, int threads) : voxel_(voxel) {
  const EsdfSize size = check_esdf_size(scene, voxel);
  origin_ = scene.bounds.lo - Vec2(2.0 * voxel, 2.0 * voxel);
  nx_ = size.nx;
  ny_ = size.ny;
  WorkGrid w;
  w.v = voxel;
  w.wx = size.wx;
  w.wy = size.wy;
  w.i_lo = size.i_lo;
  w.j_lo = size.j_lo;
  w.nx = nx_;
  w.ny = ny_;
  w.origin = origin_ + Vec2(w.i_lo * voxel, w.j_lo * voxel);
  threads = resolve_threads(threads, (w.wy + kRowBand - 1) / kRowBand);
  // Scratch buffers are reused per thread: fresh multi-megabyte allocations cost more in page faults
  // than the whole transform.
  thread_local std::vector<unsigned char> flags;
  thread_local std::vector<double> g;
  flags.assign(static_cast<size_t>(w.wx) * w.wy, 0);
  // Boundary cells (meeting O, not inside one piece) keep the smallest piece signed distance.
  values_.assign(static_cast<size_t>(nx_) * ny_, kInf);
  const CellBox inside = rasterize(raster_pieces(scene), w, threads, flags, values_);
  outside_distances(w, flags, threads, g, values_);
  inside_distances(w, flags, inside, threads, g, values_);
}

Vec2 Esdf::gradient(const Vec2& p) const {
  const Cell c = locate(p);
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
