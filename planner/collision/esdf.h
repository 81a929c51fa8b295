#pragma once
/// \file Euclidean signed distance field of the static obstacles (not the bounds) on a regular grid:
/// an exact Euclidean distance transform (Felzenszwalb-Huttenlocher) of a rasterization at the
/// chosen voxel size; negative inside obstacles.
#include <vector>

#include "core/scene.h"

namespace regrasp {

class Esdf final {
 public:
  /// Grid over scene.bounds padded by two voxels, cell centres at origin + (i + 0.5, j + 0.5) * voxel.
  /// `voxel` > 0 (m).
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
