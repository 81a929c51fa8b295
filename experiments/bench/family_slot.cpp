/// \file The slot family of the generality sets (scene_families.h).
#include <algorithm>
#include <cmath>
#include <vector>

#include "bench/family_generators.h"
#include "bench/rng.h"
#include "core/error.h"

namespace regrasp::bench::detail {

/// Slot family: M dividing walls across x, each with a slot along x that the stick passes and the
/// agent does not; chambers between them; above each chamber a thin wall with a gap of 2r + 2c (the
/// agent's detour into a corridor over all chambers; the stick, longer than the gap, cannot follow).
void make_slot(const FamilyOptions& o, Rng& rng, FamilyProblem& p) {
  constexpr double kPlay = 0.06;     // slot width - stick width (m)
  constexpr double kWindow = 0.3;    // stick length - wall thickness (m)
  constexpr double kTopWall = 0.1;   // thickness of the chamber top walls (m)
  double r = 0, c = 0, aspect = 0, length = 0, width = 0;
  for (int attempt = 0;; ++attempt) {
    r = draw_radius(o, rng);
    c = o.clearance ? *o.clearance : std::round(rng.uniform(0.01, 0.05) * 1000.0) / 1000.0;
    aspect = o.aspect ? *o.aspect : 2.0 + rng.below(4);
    const double w_max = 2.0 * r - 0.04 - kPlay;  // slot at least 4 cm narrower than the agent
    const double l_min = std::max(0.35, 2.0 * r + 2.0 * c + 0.05), l_max = std::min(1.2, aspect * w_max);
    if (l_min <= l_max) {
      length = std::round(rng.uniform(l_min, l_max) * 1000.0) / 1000.0;
      width = std::round(length / aspect * 1000.0) / 1000.0;
      break;
    }
    if ((o.agent_radius && o.aspect && o.clearance) || attempt > 1000)
      throw InputError("--aspect " + fmt("%g", aspect) + " with --agent-radius " + fmt("%g", r) +
                       ": a stick that passes a slot the agent cannot (width <= " + f3(w_max) + " m) is at most " +
                       f3(l_max) + " m long, but it must be longer than the agent's detour gap 2r + 2c + 0.05 = " +
                       f3(l_min) + " m; raise --aspect or --agent-radius, or lower --clearance");
  }
  const int m = o.walls ? *o.walls : rng.between(1, 4);
  const bool mesh = o.mesh_walls ? *o.mesh_walls : rng.below(3) == 0;
  const double thick = length - kWindow, slot = width + kPlay;
  const double height = std::round((width + 4.0 * r + 0.4 + rng.uniform(0.0, 0.6)) * 100.0) / 100.0;
  const double corridor = std::round((2.0 * r + 0.2 + rng.uniform(0.0, 0.3)) * 100.0) / 100.0;
  std::vector<double> cx0, cx1;  // chamber x ranges
  double x = 0.0;
  for (int j = 0; j <= m; ++j) {
    if (j > 0) x += thick;
    cx0.push_back(x);
    x += std::round((length + 4.0 * r + 0.3 + rng.uniform(0.0, 0.5)) * 100.0) / 100.0;
    cx1.push_back(x);
  }
  const double total = x, top = height + kTopWall + corridor;
  const double ox = -0.5 * total, oy = -0.5 * top;
  const auto box = [&](double x0, double y0, double x1, double y1) {
    return WallBox{ox + 0.5 * (x0 + x1), oy + 0.5 * (y0 + y1), x1 - x0, y1 - y0};
  };
  const double y_margin = std::max(0.5 * width, r) + 0.1;
  for (int j = 1; j <= m; ++j) {  // dividing wall j between chambers j - 1 and j, slot at ys
    const double ys = std::round(rng.uniform(y_margin, height - y_margin) * 1000.0) / 1000.0;
    auto& dst = mesh ? p.mesh_walls : p.walls;
    dst.push_back(box(cx1[j - 1], 0.0, cx0[j], ys - 0.5 * slot));
    dst.push_back(box(cx1[j - 1], ys + 0.5 * slot, cx0[j], height + kTopWall));
  }
  const double gap = 2.0 * r + 2.0 * c;
  for (int j = 0; j <= m; ++j) {  // top wall of chamber j with the agent's gap at gx
    const double gx = std::round(rng.uniform(cx0[j] + 0.05, cx1[j] - gap - 0.05) * 1000.0) / 1000.0;
    p.walls.push_back(box(cx0[j], height, gx, height + kTopWall));
    p.walls.push_back(box(gx + gap, height, cx1[j], height + kTopWall));
  }
  p.agent_radius = r;
  p.shape = "stick";
  p.object_x = length;
  p.object_y = width;
  p.bounds = {ox, oy, -ox, -oy};
  const auto in = [&](double lo, double hi) { return std::round(rng.uniform(lo, hi) * 1000.0) / 1000.0; };
  const double sx = in(cx0[0] + 2.0 * r + 0.5 * length + 0.05, cx1[0] - 0.5 * length - 0.05);
  const double sy = in(0.5 * width + 0.05, height - 0.5 * width - 0.05);
  p.object_start = {ox + sx, oy + sy};
  p.goal_size = 0.3;
  p.goal_center = {ox + in(cx0[m] + 0.5 * length + 0.05, cx1[m] - 0.5 * length - 0.05), oy + in(0.2, height - 0.2)};
  for (int attempt = 0;; ++attempt) {  // the agent somewhere in chamber 0, clear of the stick
    const double ax = in(cx0[0] + r + 0.02, cx1[0] - r - 0.02), ay = in(r + 0.02, height - r - 0.02);
    const double dx = std::max(0.0, std::abs(ax - sx) - 0.5 * length), dy = std::max(0.0, std::abs(ay - sy) - 0.5 * width);
    if (std::hypot(dx, dy) > r + 0.02) {
      p.agent_start = {ox + ax, oy + ay};
      break;
    }
    if (attempt > 10000) throw InputError("slot: no free agent start (internal)");
  }
  p.expected_regrasps = m == 1 ? 1 : -1;
  p.agent_play = c;
  p.params = "agent_radius=" + fmt("%.3f", r) + " shape=stick aspect=" + fmt("%g", aspect) + " object=" + f3(length) +
             "x" + f3(width) + " walls=" + std::to_string(m) + " clearance=" + f3(c) + " gap=" + f3(gap) +
             " slot=" + f3(slot) + " wall_thickness=" + f3(thick) + (mesh ? " mesh_walls=stl_mm" : "");
}

}  // namespace regrasp::bench::detail
