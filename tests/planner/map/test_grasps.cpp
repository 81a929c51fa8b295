// Grasp anchors: every anchor touches the object, the anchors are spread around it, determinism.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "collision/collision_world.h"
#include "core/scene.h"
#include "map/grasps.h"
#include "map_fixtures.h"

using namespace regrasp;

namespace {

/// Length of the curve of agent centres touching the convex hull of a footprint: hull perimeter
/// + 2 pi r (the hull of a concave footprint has a shorter touching curve than the footprint).
double touch_perimeter(const Shape& shape, double r) {
  const Footprint f = footprint(shape, Pose2{});
  double p = 2.0 * M_PI * r;
  for (const auto& [c, rad] : f.discs) p += 2.0 * M_PI * rad;
  std::vector<Vec2> pts;
  for (const auto& poly : f.polygons) pts.insert(pts.end(), poly.begin(), poly.end());
  if (pts.size() < 3) return p;
  std::sort(pts.begin(), pts.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Vec2> hull(2 * pts.size());
  size_t k = 0;
  for (size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  for (size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
    hull[k++] = pts[i];
  }
  hull.resize(k - 1);
  for (size_t i = 0; i < hull.size(); ++i) p += (hull[(i + 1) % hull.size()] - hull[i]).norm();
  return p;
}

void check_anchors(const Shape& object, std::uint64_t seed) {
  const Scene scene = test::map_scene({}, object, {0.0, 0.0}, {{1.0, 1.0}, {1.5, 1.5}});
  const CollisionWorld world(scene);
  GraspOptions opt;
  opt.seed = seed;
  const GraspSet set = generate_grasps(world, opt);
  REQUIRE(set.size() == 24);
  REQUIRE(set.cluster.size() == set.solutions.size());
  CHECK(set.solutions.size() >= 200);  // most of the 300 NLPs converge
  for (const Vec2& a : set.anchors) CHECK(std::abs(world.agent_object(a, Vec2::Zero()).distance) < 1e-6);
  for (const Vec2& s : set.solutions) CHECK(std::abs(world.agent_object(s, Vec2::Zero()).distance) < 1e-6);
  // Sorted by angle.
  for (int k = 1; k < set.size(); ++k) {
    auto angle = [](const Vec2& p) { double a = std::atan2(p.y(), p.x()); return a < 0 ? a + 2 * M_PI : a; };
    CHECK(angle(set.anchors[k - 1]) <= angle(set.anchors[k]));
  }
  // Spread: evenly spaced anchors would be P / K apart along the touching curve; k-means on
  // near-uniform solutions must keep every pair at least P / (8 K) apart.
  const double bound = touch_perimeter(object, world.agent_radius()) / (8.0 * set.size());
  double closest = 1e9;
  for (int a = 0; a < set.size(); ++a)
    for (int b = a + 1; b < set.size(); ++b) closest = std::min(closest, (set.anchors[a] - set.anchors[b]).norm());
  INFO("closest pair " << closest << " m, bound " << bound << " m");
  CHECK(closest >= bound);
  // Coverage: every solution lies within 2 P / K of its anchor.
  const double reach = 2.0 * touch_perimeter(object, world.agent_radius()) / set.size();
  for (size_t i = 0; i < set.solutions.size(); ++i)
    CHECK((set.solutions[i] - set.anchors[set.cluster[i]]).norm() <= reach);
}

}  // namespace

TEST_CASE("grasp anchors of a box touch it and are spread", "[grasps]") {
  check_anchors(BoxShape{{0.9, 0.1, 0.1}}, 1);
  check_anchors(BoxShape{{0.3, 0.3, 0.2}}, 5);
}

TEST_CASE("grasp anchors of a cylinder touch it and are spread", "[grasps]") {
  check_anchors(CylinderShape{0.12, 0.2}, 2);
}

TEST_CASE("grasp anchors of a mesh object touch it and are spread", "[grasps]") {
  const MeshShape ell = load_mesh(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes/meshes/ell.obj", 1.0);
  check_anchors(ell, 3);
}

TEST_CASE("grasp anchors are deterministic for a seed", "[grasps]") {
  const Scene scene = test::map_scene({}, BoxShape{{0.9, 0.1, 0.1}}, {0.0, 0.0}, {{1.0, 1.0}, {1.5, 1.5}});
  const CollisionWorld world(scene);
  GraspOptions opt;
  opt.samples = 120;
  opt.count = 12;
  const GraspSet a = generate_grasps(world, opt), b = generate_grasps(world, opt);
  REQUIRE(a.anchors.size() == b.anchors.size());
  for (size_t k = 0; k < a.anchors.size(); ++k) CHECK(a.anchors[k] == b.anchors[k]);
  opt.seed = 99;
  const GraspSet c = generate_grasps(world, opt);
  bool differs = false;
  for (size_t k = 0; k < a.anchors.size(); ++k) differs = differs || a.anchors[k] != c.anchors[k];
  CHECK(differs);
}

TEST_CASE("grasp options are checked", "[grasps]") {
  const Scene scene = test::map_scene({}, BoxShape{{0.9, 0.1, 0.1}}, {0.0, 0.0}, {{1.0, 1.0}, {1.5, 1.5}});
  const CollisionWorld world(scene);
  GraspOptions opt;
  opt.count = 65;
  CHECK_THROWS_WITH(generate_grasps(world, opt), Catch::Contains("must be in [1, 64]"));
  opt.count = 24;
  opt.samples = 10;
  CHECK_THROWS_WITH(generate_grasps(world, opt), Catch::Contains("must be >= the number of grasps"));
}

TEST_CASE("too few grasps is bad input naming the scene file and the object's shape", "[grasps][errors]") {
  // `map` printed "grasps: only 0 of 300 grasp NLPs converged", naming neither the file nor a key.
  const Scene scene = test::map_scene({}, BoxShape{{0.9, 0.1, 0.1}}, {0.0, 0.0}, {{1.0, 1.0}, {1.5, 1.5}});
  const CollisionWorld world(scene);
  GraspOptions opt;
  opt.samples = 30;
  opt.touch_tolerance = -1.0;  // no solution touches: every solve counts as failed
  CHECK_THROWS_WITH(generate_grasps(world, opt),
                    Catch::StartsWith("map-test.yaml: object.shape: only 0 of 30 grasp NLPs found a grasp of box") &&
                        Catch::Contains("fewer than K = 24"));
}

TEST_CASE("k-means++ separates well-separated clusters", "[grasps]") {
  std::vector<Vec2> pts;
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < 20; ++i) pts.emplace_back(10.0 * c + 0.01 * i, 0.01 * (i % 5));
  std::vector<Vec2> centres;
  const std::vector<int> label = kmeans(pts, 3, 4, 100, centres);
  for (int c = 0; c < 3; ++c)
    for (int i = 1; i < 20; ++i) CHECK(label[20 * c + i] == label[20 * c]);
  CHECK(label[0] != label[20]);
  CHECK(label[20] != label[40]);
  CHECK(label[0] != label[40]);
}
