/// Tests of planar geometry (core/geometry.h) against closed-form answers.
#include <catch2/catch.hpp>

#include <random>

#include "core/geometry.h"
#include "scene_fixtures.h"

using namespace regrasp;
using regrasp::test::box_sd;

namespace {
double signed_area(const std::vector<Vec2>& poly) {
  double a = 0.0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vec2& p = poly[i];
    const Vec2& q = poly[(i + 1) % poly.size()];
    a += p.x() * q.y() - p.y() * q.x();
  }
  return 0.5 * a;
}
}  // namespace

TEST_CASE("footprint of a rotated box is its CCW rectangle", "[geometry]") {
  const Footprint f = footprint(BoxShape{{0.9, 0.1, 0.3}}, Pose2{0.5, -0.25, 0.4});
  REQUIRE(f.polygons.size() == 1);
  REQUIRE(f.discs.empty());
  REQUIRE(f.polygons[0].size() == 4);
  CHECK(signed_area(f.polygons[0]) == Approx(0.09).epsilon(1e-12));
  for (const Vec2& v : f.polygons[0]) CHECK(std::abs(box_sd(0.9, 0.1, {0.5, -0.25, 0.4}, v)) < 1e-12);
}

TEST_CASE("footprint of a cylinder is a disc, of a mesh the hull of each part", "[geometry]") {
  const Footprint c = footprint(CylinderShape{0.05, 0.4}, Pose2{0.3, -0.7, 1.0});
  REQUIRE(c.discs.size() == 1);
  CHECK(c.discs[0].first.isApprox(Vec2(0.3, -0.7)));
  CHECK(c.discs[0].second == 0.05);

  MeshShape m = test::ngon_prism(8, 0.3, 0.5);
  m.parts[0].emplace_back(0.05, 0.02, 0.25);  // interior point: not a hull vertex
  const Footprint f = footprint(m, Pose2{1.0, 0.0, 0.3});
  REQUIRE(f.polygons.size() == 1);
  CHECK(f.polygons[0].size() == 8);
  CHECK(signed_area(f.polygons[0]) == Approx(2.0 * std::sqrt(2.0) * 0.09).epsilon(1e-9));
  CHECK(height(Shape{m}) == Approx(0.5));
  CHECK(circumradius(Shape{m}) == Approx(0.3));
  CHECK(inradius(Shape{m}) == Approx(0.3 * std::cos(M_PI / 8)).epsilon(1e-12));
}

TEST_CASE("height, circumradius, inradius and describe", "[geometry]") {
  const Shape box = BoxShape{{0.9, 0.1, 0.2}};
  CHECK(height(box) == 0.2);
  CHECK(circumradius(box) == Approx(0.5 * std::hypot(0.9, 0.1)));
  CHECK(inradius(box) == Approx(0.05));
  CHECK(describe(box) == "box 0.90 x 0.10 x 0.20 m");
  const Shape cyl = CylinderShape{0.05, 0.4};
  CHECK(height(cyl) == 0.4);
  CHECK(circumradius(cyl) == 0.05);
  CHECK(inradius(cyl) == 0.05);
  CHECK(describe(cyl).find("cylinder") == 0);
  CHECK(describe(Shape{test::ngon_prism(8, 0.3, 0.5)}).find("mesh octagon.stl") == 0);
}

TEST_CASE("signed distance to a rotated box matches the closed form", "[geometry]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5), yaw(-M_PI, M_PI);
  for (int k = 0; k < 20; ++k) {
    const Pose2 pose{u(rng) * 0.3, u(rng) * 0.3, yaw(rng)};
    const Footprint f = footprint(BoxShape{{0.8, 0.3, 0.1}}, pose);
    for (int i = 0; i < 200; ++i) {
      const Vec2 p(u(rng), u(rng));
      REQUIRE(signed_distance(f, p) == Approx(box_sd(0.8, 0.3, pose, p)).margin(1e-12));
    }
  }
}

TEST_CASE("signed distance inside a union of overlapping pieces is to the union's boundary", "[geometry]") {
  // Two 1.2 x 1 boxes overlapping into a 2 x 1 rectangle centred at the origin.
  Footprint u = footprint(BoxShape{{1.2, 1.0, 1.0}}, Pose2{-0.4, 0.0, 0.0});
  u.polygons.push_back(footprint(BoxShape{{1.2, 1.0, 1.0}}, Pose2{0.4, 0.0, 0.0}).polygons[0]);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-1.3, 1.3), uy(-0.8, 0.8);
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p(ux(rng), uy(rng));
    REQUIRE(signed_distance(u, p) == Approx(box_sd(2.0, 1.0, Pose2{}, p)).margin(1e-12));
  }
  // Two overlapping discs: at the centre of one, the nearest boundary is its own far side.
  Footprint d;
  d.discs = {{Vec2(-0.3, 0.0), 0.5}, {Vec2(0.3, 0.0), 0.5}};
  CHECK(signed_distance(d, Vec2(0.0, 0.0)) == Approx(-0.4));
  CHECK(signed_distance(d, Vec2(0.3, 0.0)) == Approx(-0.5));
  CHECK(signed_distance(d, Vec2(1.0, 0.0)) == Approx(0.2));
}

TEST_CASE("overlaps is exact: touching is not overlapping, tolerance is a depth", "[geometry]") {
  const Footprint a = footprint(BoxShape{{1.0, 1.0, 1.0}}, Pose2{});
  CHECK_FALSE(overlaps(a, footprint(BoxShape{{1.0, 1.0, 1.0}}, Pose2{1.0, 0.0, 0.0})));
  CHECK(overlaps(a, footprint(BoxShape{{1.0, 1.0, 1.0}}, Pose2{0.999, 0.0, 0.0})));
  CHECK_FALSE(overlaps(a, footprint(BoxShape{{1.0, 1.0, 1.0}}, Pose2{0.999, 0.0, 0.0}), 0.002));
  // A box rotated by 45 deg touching at a corner: its corner reaches x = 0.5 + d - sqrt(0.5).
  const double d = std::sqrt(0.5);
  CHECK_FALSE(overlaps(a, footprint(BoxShape{{1.0, 1.0, 1.0}}, Pose2{0.5 + d + 1e-7, 0.3, M_PI / 4})));
  CHECK(overlaps(a, footprint(BoxShape{{1.0, 1.0, 1.0}}, Pose2{0.5 + d - 1e-3, 0.3, M_PI / 4})));
  // Disc against polygon and disc.
  const Footprint c = footprint(CylinderShape{0.2, 1.0}, Pose2{0.7, 0.0, 0.0});
  CHECK_FALSE(overlaps(a, c));
  CHECK(overlaps(a, footprint(CylinderShape{0.2, 1.0}, Pose2{0.69, 0.0, 0.0})));
  CHECK_FALSE(overlaps(a, footprint(CylinderShape{0.2, 1.0}, Pose2{0.5 + 0.2 / std::sqrt(2.0) + 1e-6,
                                                                  0.5 + 0.2 / std::sqrt(2.0), 0.0})));
  CHECK_FALSE(overlaps(c, footprint(CylinderShape{0.3, 1.0}, Pose2{0.7, 0.5, 0.0})));
  CHECK(overlaps(c, footprint(CylinderShape{0.3, 1.0}, Pose2{0.7, 0.499, 0.0})));
}
