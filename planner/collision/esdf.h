#pragma once
/// \file Euclidean signed distance field of the static obstacles (not the bounds) on a regular grid:
/// an exact Euclidean distance transform (Felzenszwalb-Huttenlocher) of a rasterization at the
/// chosen voxel size; negative inside obstacles.
#include <algorithm>
#include <cmath>
#include <vector>

#include "core/scene.h"

namespace regrasp {

/// Grid sizes of the ESDF of a scene (see check_esdf_size).
struct EsdfSize final {
  int nx = 0, ny = 0;          ///< public grid: bounds padded by two voxels
  int i_lo = 0, j_lo = 0;      ///< work grid origin in public cell indices (<= 0)
  int wx = 0, wy = 0;          ///< work grid size: the public grid and every obstacle
};
inline constexpr double kMaxCells = 1e8;      ///< public ESDF grid cells at most
inline constexpr double kMaxWorkCells = 4e8;  ///< work grid cells at most

/// The grid sizes of Esdf(scene, voxel), computed without building it. Throws InputError naming the
/// scene file and the key (bounds, obstacles[i]) when the voxel is not positive or the grids are
/// too large. Cheap: call it before any expensive work that will need the ESDF.
[[nodiscard]] EsdfSize check_esdf_size(const Scene& scene, double voxel);

class Esdf final {
 public:
  /// Grid over scene.bounds padded by two voxels, cell centres at origin + (i + 0.5, j + 0.5) * voxel.
  /// `voxel` > 0 (m). Computed on `threads` threads (0: all cores); the same values for any count.
  /// Throws InputError as check_esdf_size does.
  Esdf(const Scene& scene, double voxel, int threads = 0);

  /// Signed distance (m) at p, bilinear between cell centres; clamped to the grid outside it. Inline:
  /// the regrasp map asks millions of them.
  [[nodiscard]] double distance(const Vec2& p) const {
    const Cell c = locate(p);
    const double d00 = at(c.i0, c.j0), d10 = at(c.i0 + 1, c.j0);
    const double d01 = at(c.i0, c.j0 + 1), d11 = at(c.i0 + 1, c.j0 + 1);
    if (!std::isfinite(d00 + d10 + d01 + d11)) {  // no obstacle at all (or nothing free): the nearest
      const int i = c.i0 + (c.tx > 0.5), j = c.j0 + (c.ty > 0.5);
      return at(i, j);
    }
    return (1 - c.ty) * ((1 - c.tx) * d00 + c.tx * d10) + c.ty * ((1 - c.tx) * d01 + c.tx * d11);
  }
  /// Gradient of distance() at p (finite differences of the bilinear field).
  [[nodiscard]] Vec2 gradient(const Vec2& p) const;
  /// Guaranteed bound (m) on |distance(p) - true signed distance| for every p inside the grid.
  [[nodiscard]] double error_bound() const;

  [[nodiscard]] double voxel() const { return voxel_; }
  [[nodiscard]] int nx() const { return nx_; }
  [[nodiscard]] int ny() const { return ny_; }
  [[nodiscard]] Vec2 origin() const { return origin_; }
  /// Cell value (m) at column i, row j; row-major, values()[j * nx + i].
  [[nodiscard]] double at(int i, int j) const { return values_[static_cast<size_t>(j) * nx_ + i]; }
  [[nodiscard]] const std::vector<double>& values() const { return values_; }

 private:
  /// The cell whose centre is the lower-left of the four around p, and p's offsets from it (in [0, 1]).
  struct Cell {
    int i0, j0;
    double tx, ty;
  };
  [[nodiscard]] Cell locate(const Vec2& p) const {
    const double u = (p.x() - origin_.x()) / voxel_ - 0.5, w = (p.y() - origin_.y()) / voxel_ - 0.5;
    const int i0 = std::clamp(static_cast<int>(std::floor(u)), 0, nx_ - 2);
    const int j0 = std::clamp(static_cast<int>(std::floor(w)), 0, ny_ - 2);
    return {i0, j0, std::clamp(u - i0, 0.0, 1.0), std::clamp(w - j0, 0.0, 1.0)};
  }

  double voxel_ = 0.0;
  int nx_ = 0;
  int ny_ = 0;
  Vec2 origin_{0.0, 0.0};
  std::vector<double> values_;
};

}  // namespace regrasp
