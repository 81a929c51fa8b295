// Path seeds: grid A* and the narrow-passage search, against an analytic point-robot world.
#include <catch2/catch.hpp>

#include <cmath>

#include "nlp/grid_path.h"

namespace regrasp::nlp {
namespace {

/// A wall x in [-0.1, 0.1] across a 2 x 1 m box with one gap y in [gap_lo, gap_lo + width]: a point
/// is free at clearance c iff it keeps c from the wall (the gap's sides included).
struct SlotWorld {
  double gap_lo = 0.026;
  double width = 0.03;
  [[nodiscard]] double distance(const Vec2& p) const {
    const double dx = std::abs(p.x()) - 0.1;            // > 0 outside the wall's x-range
    if (dx > 0.0) return dx;
    const double inside_gap = std::min(p.y() - gap_lo, gap_lo + width - p.y());
    if (inside_gap >= 0.0) return std::min(inside_gap, 1e9);
    return inside_gap;  // inside the wall (approximately: negative depth)
  }
  [[nodiscard]] FreeFn free_at(double c) const {
    return [this, c](const Vec2& p) { return distance(p) >= c; };
  }
};

const Rect kBox{{-1.0, -0.5}, {1.0, 0.5}};

/// Smallest clearance along the polyline, sampled every 0.5 mm.
double min_distance(const SlotWorld& w, const std::vector<Vec2>& path) {
  double d = 1e9;
  for (size_t i = 1; i < path.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil((path[i] - path[i - 1]).norm() / 5e-4)));
    for (int k = 0; k <= n; ++k) d = std::min(d, w.distance(path[i - 1] + (path[i] - path[i - 1]) * (double(k) / n)));
  }
  return d;
}

}  // namespace

TEST_CASE("grid_path: shortest path round an obstacle, endpoints exact", "[nlp][grid_path]") {
  SlotWorld w;
  w.gap_lo = 0.2;
  w.width = 0.2;
  const auto path = grid_path(kBox, 0.05, {-0.8, -0.3}, {0.8, -0.3}, w.free_at(0.01));
  REQUIRE(path.size() >= 3);
  CHECK((path.front() - Vec2(-0.8, -0.3)).norm() == Approx(0.0));
  CHECK((path.back() - Vec2(0.8, -0.3)).norm() == Approx(0.0));
  CHECK(min_distance(w, {path.begin() + 1, path.end() - 1}) >= 0.0);
  CHECK(path_length(path) < 2.0);  // through the gap, not round the box (it cannot)
}

TEST_CASE("seed_path threads a passage narrower than a grid cell, which grid_path misses", "[nlp][grid_path]") {
  // The free window for the point is y in [0.026 + c, 0.056 - c]: 2 cm wide at c = 5 mm, between the
  // 5 cm grid's cell centres (y = ..., 0.025, 0.075, ...).
  const SlotWorld w;
  const Vec2 a(-0.8, 0.0), b(0.8, 0.0);
  CHECK(grid_path(kBox, 0.05, a, b, w.free_at(0.005)).empty());
  const auto path = seed_path(kBox, 0.05, a, b, [&](double c) { return w.free_at(c); }, 0.02, 0.01, 0.005, 0.05 / 8);
  REQUIRE(!path.empty());
  CHECK(min_distance(w, {path.begin() + 1, path.end() - 1}) >= 0.0);
  CHECK(path_length(path) < 1.7);
}

TEST_CASE("seed_path gives up at once where no passage exists at any resolution", "[nlp][grid_path]") {
  SlotWorld w;
  w.width = 0.008;  // narrower than twice the clearance: closed at c = 5 mm
  int calls = 0;
  const auto path = seed_path(kBox, 0.05, {-0.8, 0.0}, {0.8, 0.0},
                              [&](double c) {
                                return FreeFn([&, c](const Vec2& p) { ++calls; return w.distance(p) >= c; });
                              },
                              0.02, 0.01, 0.005, 0.05 / 8);
  CHECK(path.empty());
  // The relaxed coarse check cannot rule this gap out (the relaxed test passes 3.5 cm into the
  // wall); a closed wall can: then no fine grid is searched.
  SlotWorld closed;
  closed.width = -1.0;
  calls = 0;
  CHECK(seed_path(kBox, 0.05, {-0.8, 0.0}, {0.8, 0.0}, [&](double c) {
          return FreeFn([&, c](const Vec2& p) { ++calls; return closed.distance(p) >= c; });
        }, 0.02, 0.01, 0.005, 0.05 / 8).empty());
  CHECK(calls < 4 * 40 * 20 + 100);  // four coarse searches of the 40 x 20 grid, no fine one
}

TEST_CASE("reachable: a flood stops at a closed wall, passes a gap, and says when it was cut short",
          "[nlp][grid_path]") {
  const Vec2 left{-0.8, 0.0}, right{0.8, 0.0}, also_left{-0.5, 0.3};
  SlotWorld open;
  open.width = 0.2;  // a wide gap
  const Reach through = reachable(kBox, 0.05, left, {right, also_left}, open.free_at(0.0), 100000);
  CHECK(through.complete);
  CHECK(through.reached == std::vector<bool>{true, true});
  SlotWorld closed;
  closed.width = -1.0;
  const Reach walled = reachable(kBox, 0.05, left, {right, also_left}, closed.free_at(0.0), 100000);
  CHECK(walled.complete);  // the whole left half was flooded: the right target is unreachable
  CHECK(walled.reached == std::vector<bool>{false, true});
  const Reach cut = reachable(kBox, 0.05, left, {right}, closed.free_at(0.0), 50);
  CHECK_FALSE(cut.complete);
  CHECK_FALSE(cut.reached.front());
}

}  // namespace regrasp::nlp
