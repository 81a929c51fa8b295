/// Tests of the ESDF against the analytic signed distance of the obstacles.
#include <catch2/catch.hpp>

#include <random>

#include "collision/esdf.h"
#include "scene_fixtures.h"

using namespace regrasp;
using test::make_scene;

namespace {

/// Analytic signed distance of a set of pairwise disjoint obstacles (then the union's signed
/// distance is the smallest of the obstacles' signed distances).
double analytic(const Scene& s, const Vec2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& o : s.obstacles) d = std::min(d, signed_distance(footprint(o.shape, o.pose), p));
  return d;
}

Scene mixed_scene() {
  return make_scene({{BoxShape{{4.0, 0.1, 0.4}}, Pose2{0.0, 1.95, 0.0}},       // thin wall
                     {BoxShape{{0.9, 0.3, 0.4}}, Pose2{-0.8, 0.4, 0.6}},       // rotated
                     {BoxShape{{0.5, 0.5, 0.4}}, Pose2{0.9, -0.9, M_PI / 4}},  // diamond
                     {CylinderShape{0.05, 0.4}, Pose2{0.3, -0.7, 0.0}},        // thin post
                     {CylinderShape{0.3, 0.4}, Pose2{-1.2, -1.1, 0.0}},
                     {test::ngon_prism(8, 0.3, 0.5), Pose2{1.1, 0.6, 0.2}},
                     {BoxShape{{0.6, 0.2, 0.4}}, Pose2{2.1, 0.0, 0.0}}});      // partly outside
}

}  // namespace

TEST_CASE("ESDF grid layout follows the header", "[esdf]") {
  const Esdf e(mixed_scene(), 0.05);
  CHECK(e.voxel() == 0.05);
  CHECK(e.nx() == 84);
  CHECK(e.ny() == 84);
  CHECK(e.origin().isApprox(Vec2(-2.1, -2.1)));
  CHECK(e.values().size() == 84u * 84u);
  CHECK(e.error_bound() == Approx(0.05 * std::sqrt(2.0)));
  REQUIRE_THROWS_WITH(Esdf(mixed_scene(), 0.0), Catch::Contains("voxel: must be a finite number > 0"));
  REQUIRE_THROWS_AS(Esdf(mixed_scene(), -1.0), InputError);
}

TEST_CASE("ESDF is within error_bound of the analytic distance everywhere in the grid", "[esdf]") {
  const Scene s = mixed_scene();
  for (double voxel : {0.01, 0.03, 0.1, 0.25}) {
    const Esdf e(s, voxel);
    std::mt19937 rng(static_cast<unsigned>(voxel * 1000));
    const Vec2 lo = e.origin(), size(e.nx() * voxel, e.ny() * voxel);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double worst = 0.0;
    int inside = 0;
    for (int i = 0; i < 20000; ++i) {
      const Vec2 p = lo + Vec2(u(rng) * size.x(), u(rng) * size.y());
      const double a = analytic(s, p);
      worst = std::max(worst, std::abs(e.distance(p) - a));
      if (a < 0) ++inside;
    }
    INFO("voxel " << voxel << " worst error " << worst);
    CHECK(worst <= e.error_bound());
    CHECK(inside > 100);
    // At cell centres the error is at most v / sqrt2 (the bound before interpolation).
    double worst_centre = 0.0;
    for (int j = 0; j < e.ny(); ++j)
      for (int i = 0; i < e.nx(); ++i) {
        const Vec2 c = e.origin() + Vec2((i + 0.5) * voxel, (j + 0.5) * voxel);
        worst_centre = std::max(worst_centre, std::abs(e.at(i, j) - analytic(s, c)));
        REQUIRE(e.distance(c) == Approx(e.at(i, j)).margin(1e-12));
      }
    CHECK(worst_centre <= voxel / std::sqrt(2.0) + 1e-12);
  }
}

TEST_CASE("ESDF at cell centres facing axis-aligned boxes is within half a voxel", "[esdf]") {
  // Half a voxel holds where the nearest obstacle point is on a box side (the centre projects onto
  // it): the cells meeting a box are the centres of the box grown by v/2 (L-infinity), so along the
  // side's normal the nearest one is within v/2. Towards a corner it is v/sqrt2 (tested above).
  struct B {
    double sx, sy;
    Pose2 pose;
  };
  const std::vector<B> boxes{{1.03, 0.37, {-0.613, 0.21, 0.0}}, {0.2, 1.3, {0.977, -0.3, 0.0}},
                             {4.0, 0.1, {0.0, -1.95, 0.0}}};
  std::vector<Obstacle> obs;
  for (const auto& b : boxes) obs.push_back({BoxShape{{b.sx, b.sy, 0.4}}, b.pose});
  const Scene s = make_scene(obs);
  for (double voxel : {0.01, 0.04, 0.13}) {
    const Esdf e(s, voxel);
    double worst = 0.0;
    int faces = 0;
    for (int j = 0; j < e.ny(); ++j)
      for (int i = 0; i < e.nx(); ++i) {
        const Vec2 c = e.origin() + Vec2((i + 0.5) * voxel, (j + 0.5) * voxel);
        std::vector<std::pair<double, size_t>> d;
        for (size_t k = 0; k < boxes.size(); ++k) d.emplace_back(test::box_sd(boxes[k].sx, boxes[k].sy, boxes[k].pose, c), k);
        std::sort(d.begin(), d.end());
        const B& b = boxes[d[0].second];
        const Vec2 q = c - b.pose.position();
        const bool facing = std::abs(q.x()) <= 0.5 * b.sx || std::abs(q.y()) <= 0.5 * b.sy;
        if (d[0].first <= 0.0 || !facing || d[1].first < d[0].first + voxel) continue;
        worst = std::max(worst, std::abs(e.at(i, j) - d[0].first));
        ++faces;
      }
    INFO("voxel " << voxel);
    CHECK(faces > 200);
    CHECK(worst <= 0.5 * voxel + 1e-12);
  }
}

TEST_CASE("ESDF sees obstacles thinner than a voxel", "[esdf]") {
  // A 0.02 m post and a 0.01 m wall with a 0.1 m voxel: neither contains a cell centre.
  const Scene s = make_scene({{CylinderShape{0.01, 0.4}, Pose2{0.03, 0.02, 0.0}},
                              {BoxShape{{2.0, 0.01, 0.4}}, Pose2{0.0, 1.0, 0.3}}});
  const Esdf e(s, 0.1);
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 5000; ++i) {
    const Vec2 p(u(rng), u(rng));
    REQUIRE(std::abs(e.distance(p) - analytic(s, p)) <= e.error_bound());
  }
}

TEST_CASE("ESDF gradient is the derivative of the interpolated field", "[esdf]") {
  const Scene s = mixed_scene();
  const Esdf e(s, 0.02);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1.9, 1.9);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p(u(rng), u(rng));
    const double h = 1e-7;
    // Skip points within h of a cell-centre line (the bilinear field has kinks there).
    const Vec2 t = (p - e.origin()) / e.voxel() - Vec2(0.5, 0.5);
    if (std::abs(t.x() - std::round(t.x())) < 1e-4 || std::abs(t.y() - std::round(t.y())) < 1e-4) continue;
    const Vec2 fd((e.distance(p + Vec2(h, 0)) - e.distance(p - Vec2(h, 0))) / (2 * h),
                  (e.distance(p + Vec2(0, h)) - e.distance(p - Vec2(0, h))) / (2 * h));
    REQUIRE((e.gradient(p) - fd).norm() < 1e-5);
    ++checked;
  }
  CHECK(checked > 1500);
  // Away from obstacles the field is a distance: gradient of unit length, pointing away.
  const Vec2 g = e.gradient(Vec2(0.3, -1.2));
  CHECK(g.norm() == Approx(1.0).margin(0.1));
}

TEST_CASE("ESDF of a scene without obstacles is +infinity", "[esdf]") {
  const Esdf e(make_scene({}), 0.1);
  CHECK(e.distance(Vec2(0.0, 0.0)) == std::numeric_limits<double>::infinity());
  CHECK(e.gradient(Vec2(0.0, 0.0)) == Vec2::Zero());
}

TEST_CASE("ESDF grid sizes are checked in double before any cast, naming the key", "[esdf][limits]") {
  Scene far = make_scene({{BoxShape{{0.2, 0.2, 0.4}}, Pose2{0.5, 0.5, 0.0}},
                          {BoxShape{{0.2, 0.2, 0.4}}, Pose2{9000.0, -9000.0, 0.0}}});
  far.file = "far.yaml";
  CHECK_THROWS_WITH(check_esdf_size(far, 0.01),
                    Catch::StartsWith("far.yaml: obstacles[1]: reaches so far outside the bounds"));
  CHECK_THROWS_WITH(Esdf(far, 0.01), Catch::Contains("obstacles[1]"));
  // 1e18 m (rejected by the scene loader; a scene built in code must not reach an int cast either).
  far.obstacles[1].pose = {1e18, 0.0, 0.0};
  CHECK_THROWS_WITH(check_esdf_size(far, 0.01), Catch::Contains("obstacles[1]"));
  far.obstacles.pop_back();
  CHECK_THROWS_WITH(check_esdf_size(far, 1e-9), Catch::StartsWith("far.yaml: bounds: the ESDF grid with voxel"));
  const EsdfSize size = check_esdf_size(far, 0.01);
  const Esdf esdf(far, 0.01);
  CHECK(size.nx == esdf.nx());
  CHECK(size.ny == esdf.ny());
}

TEST_CASE("ESDF values do not depend on the thread count", "[esdf]") {
  const Scene s = mixed_scene();
  for (double voxel : {0.01, 0.037}) {
    const Esdf one(s, voxel, 1);
    for (int threads : {2, 3, 8}) CHECK(Esdf(s, voxel, threads).values() == one.values());
  }
}
