#pragma once
/// \file Exact planar distances shared by the independent references (regrasp_reference.h,
/// orientation_reference.h). They are written out here on purpose: the references must not use the
/// planner's geometry, collision world or maps, so that a planner defect cannot hide in both.
#include <algorithm>
#include <cmath>

namespace regrasp::reference {

/// Distance (m) from the point (px, py) to the axis-aligned box of centre (cx, cy) and half sides
/// (hx, hy) >= 0; 0 inside or on it.
[[nodiscard]] inline double point_box_distance(double px, double py, double cx, double cy, double hx, double hy) {
  return std::hypot(std::max(std::abs(px - cx) - hx, 0.0), std::max(std::abs(py - cy) - hy, 0.0));
}

}  // namespace regrasp::reference
