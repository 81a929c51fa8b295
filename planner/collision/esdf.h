#pragma once
/// \file Euclidean signed distance field of the static obstacles (not the bounds) on a regular grid:
/// an exact Euclidean distance transform (Felzenszwalb-Huttenlocher) of a rasterization at the
/// chosen voxel size; negative inside obstacles.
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
  /// `voxel` > 0 (m). Throws InputError as check_esdf_size does.
  Esdf(const Scene& scene, double voxel);

  /// Signed distance (m) at p, bilinear between cell centres; clamped to the grid outside it.
  [[nodiscard]] double distance(const Vec2& p) const;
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
  double voxel_ = 0.0;
  int nx_ = 0;
  int ny_ = 0;
  Vec2 origin_{0.0, 0.0};
  std::vector<double> values_;
};

}  // namespace regrasp
