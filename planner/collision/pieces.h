#pragma once
/// \file Internal to planner/collision (not a public header): the convex pieces CollisionWorld is
/// made of, their exact planar distances (Bullet GJK/EPA on the prism cores, see collision_world.cpp's
/// file comment) and outline formulas, and the broad phase's bins. Split out of collision_world.cpp.
#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <LinearMath/btTransform.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "collision/collision_world.h"

namespace regrasp::collision_detail {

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

/// The pieces of `shape` at `pose` (prisms spanning z in [-H, H]); `obstacle` is stored in each.
[[nodiscard]] std::vector<Piece> make_pieces(const Shape& shape, const Pose2& pose, double H, int obstacle);
/// Lower bound of the signed distance of two bodies from their bounding rectangles: the rectangles'
/// distance when apart, else minus their overlap depth.
[[nodiscard]] double rect_lower_bound(const Rect& a, const Rect& b);
[[nodiscard]] inline Rect translated(const Rect& r, const Vec2& t) { return {r.lo + t, r.hi + t}; }
/// Everything that decides a piece's distances; two pieces with equal keys answer every query alike.
[[nodiscard]] std::vector<double> geometry_key(const Piece& p);
/// Signed distance between piece a translated by t_a and piece b translated by t_b (planar). The
/// normal is the gradient with respect to t_a; the point is the witness on b's surface.
[[nodiscard]] Contact pair_distance(const Piece& a, const Vec2& t_a, const Piece& b, const Vec2& t_b);
/// Whether body piece b translated by t keeps clearance c (m) from obstacle piece o, from the exact
/// outline formulas (discs, convex polygons): 1 it does, -1 it does not, 0 ask GJK (within kTie of
/// c, or an outline these formulas do not cover).
[[nodiscard]] int outline_verdict(const Piece& b, const Vec2& t, const Piece& o, double c);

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

}  // namespace regrasp::collision_detail
