/// Tests of the Bullet collision world against analytic planar distances.
#include <catch2/catch.hpp>

#include <map>
#include <random>
#include <span>
#include <stdexcept>
#include <thread>

#include "collision/collision_world.h"
#include "scene_fixtures.h"

using namespace regrasp;
using test::box_sd;
using test::make_scene;

namespace {

constexpr double kTol = 1e-6;

/// Central finite-difference gradient of f at p.
template <class F>
Vec2 fd_gradient(F f, const Vec2& p, double eps = 1e-6) {
  return {(f(p + Vec2(eps, 0)) - f(p - Vec2(eps, 0))) / (2 * eps),
          (f(p + Vec2(0, eps)) - f(p - Vec2(0, eps))) / (2 * eps)};
}

/// True if p is within `m` of the medial axis of a box (where the distance is not differentiable).
bool near_box_ridge(double sx, double sy, const Pose2& pose, const Vec2& p, double m) {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  const Vec2 d = p - pose.position();
  const double dx = std::abs(c * d.x() + s * d.y()) - 0.5 * sx, dy = std::abs(-s * d.x() + c * d.y()) - 0.5 * sy;
  return dx < m && dy < m && std::abs(dx - dy) < m;
}

/// Checks agent queries against the box's closed form at many points, inside and outside.
void check_disc_vs_box(double sx, double sy, const Pose2& pose, unsigned seed) {
  const double r = 0.2;
  const CollisionWorld world(make_scene({{BoxShape{{sx, sy, 0.4}}, pose}}, BoxShape{{0.1, 0.1, 0.1}}, r));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int inside = 0, deep = 0, outside = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec2 p = pose.position() + Vec2(u(rng), u(rng));
    const double expected = box_sd(sx, sy, pose, p) - r;
    const Contact c = world.agent_nearest(p);
    INFO("p = " << p.transpose() << " yaw " << pose.yaw);
    REQUIRE(c.obstacle == 0);
    REQUIRE(c.distance == Approx(expected).margin(kTol));
    (expected < 0 ? inside : outside)++;
    if (box_sd(sx, sy, pose, p) < 0) ++deep;
    // The witness lies on the box surface, along the normal from the agent centre.
    REQUIRE(std::abs(box_sd(sx, sy, pose, c.point)) < kTol);
    REQUIRE((p - c.normal * (c.distance + r) - c.point).norm() < 1e-5);
    if (!near_box_ridge(sx, sy, pose, p, 1e-4)) {
      const Vec2 g = fd_gradient([&](const Vec2& q) { return box_sd(sx, sy, pose, q); }, p);
      REQUIRE((c.normal - g).norm() < 1e-4);
    }
  }
  CHECK(inside > 100);
  CHECK(deep > 50);  // the agent centre inside the box: the EPA path
  CHECK(outside > 100);
}

}  // namespace

TEST_CASE("disc vs axis-aligned box: exact distance, witness and normal", "[collision]") {
  check_disc_vs_box(0.8, 0.3, Pose2{0.2, -0.1, 0.0}, 1);
}

TEST_CASE("disc vs rotated boxes: exact distance, witness and normal", "[collision]") {
  check_disc_vs_box(0.8, 0.3, Pose2{0.2, -0.1, 0.7}, 2);
  check_disc_vs_box(1.2, 0.1, Pose2{-0.5, 0.4, -1.2}, 3);
  check_disc_vs_box(0.5, 0.5, Pose2{0.0, 0.0, M_PI / 4}, 4);
}

TEST_CASE("disc vs cylinder: exact distance inside and outside, normals", "[collision]") {
  const double r = 0.15, R = 0.05;
  const Vec2 c0(0.3, -0.7);
  const CollisionWorld world(make_scene({{CylinderShape{R, 0.4}, Pose2{c0.x(), c0.y(), 0.9}}}, BoxShape{{0.1, 0.1, 0.1}}, r));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  int inside = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec2 p = c0 + Vec2(u(rng), u(rng));
    const double expected = (p - c0).norm() - R - r;
    const Contact c = world.agent_nearest(p);
    INFO("p = " << p.transpose());
    REQUIRE(c.distance == Approx(expected).margin(kTol));
    REQUIRE(c.normal.isApprox((p - c0).normalized(), 1e-9));
    REQUIRE(((c.point - c0).norm() - R) == Approx(0.0).margin(kTol));
    if (expected < 0) ++inside;
  }
  CHECK(inside > 200);
  // Deep: the agent centre inside the cylinder.
  CHECK(world.agent_nearest(c0 + Vec2(0.03, 0.0)).distance == Approx(0.03 - R - r).margin(kTol));
  CHECK(world.agent_nearest(c0 + Vec2(0.0, -0.01)).normal.isApprox(Vec2(0, -1), 1e-9));
}

TEST_CASE("agent_free, agent_contacts and the cutoff agree with brute force", "[collision]") {
  std::vector<Obstacle> obs;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.8, 1.8), yaw(-M_PI, M_PI), sz(0.05, 0.6);
  for (int k = 0; k < 12; ++k) obs.push_back({BoxShape{{sz(rng), sz(rng), 0.4}}, Pose2{u(rng), u(rng), yaw(rng)}});
  for (int k = 0; k < 6; ++k) obs.push_back({CylinderShape{0.5 * sz(rng), 0.4}, Pose2{u(rng), u(rng), 0.0}});
  obs.push_back({test::ngon_prism(8, 0.3, 0.5), Pose2{0.2, 0.3, 0.2}});
  const Scene scene = make_scene(obs);
  const CollisionWorld world(scene);
  CHECK(world.agent_radius() == 0.2);
  CHECK(world.scene().obstacles.size() == obs.size());
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p(u(rng), u(rng));
    std::vector<double> d;
    for (const auto& o : obs) d.push_back(signed_distance(footprint(o.shape, o.pose), p) - 0.2);
    const auto best = std::min_element(d.begin(), d.end());
    const Contact n = world.agent_nearest(p);
    INFO("p = " << p.transpose());
    REQUIRE(n.distance == Approx(*best).margin(kTol));
    REQUIRE(d[n.obstacle] == Approx(*best).margin(kTol));
    for (double cutoff : {0.0, 0.05, 0.3}) {
      const auto cs = world.agent_contacts(p, cutoff);
      std::vector<int> expected_ids, ids;
      for (size_t k = 0; k < d.size(); ++k)
        if (d[k] < cutoff - kTol) expected_ids.push_back(static_cast<int>(k));
      for (const auto& c : cs) {
        ids.push_back(c.obstacle);
        REQUIRE(c.distance == Approx(d[c.obstacle]).margin(kTol));
        REQUIRE(c.distance < cutoff);
      }
      REQUIRE(std::includes(ids.begin(), ids.end(), expected_ids.begin(), expected_ids.end()));
      REQUIRE(std::is_sorted(ids.begin(), ids.end()));
      if (std::abs(*best - cutoff) > kTol) REQUIRE(world.agent_free(p, cutoff) == (*best >= cutoff));
      const Contact capped = world.agent_nearest(p, cutoff);
      if (*best >= cutoff + kTol) {
        REQUIRE(capped.distance == cutoff);
        REQUIRE(capped.obstacle == -1);
        REQUIRE(capped.normal == Vec2::Zero());
      } else if (*best < cutoff - kTol) {
        REQUIRE(capped.distance == Approx(*best).margin(kTol));
      }
    }
  }
  const CollisionWorld empty(make_scene({}));
  CHECK(empty.agent_free(Vec2(0, 0), 1.0));
  CHECK(empty.agent_nearest(Vec2(0, 0)).distance == std::numeric_limits<double>::infinity());
  CHECK(empty.agent_contacts(Vec2(0, 0), 10.0).empty());
}

TEST_CASE("the binned broad phase answers exactly as a scan of every obstacle", "[collision]") {
  // 300 walls and posts of a dense random 12 x 12 m scene (and two far outside it): a query with a
  // finite cutoff visits only the pieces in nearby bins; one with an infinite cutoff scans them all.
  // Distances, obstacle ids and verdicts must be the same to the bit.
  std::vector<Obstacle> obs;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-6.0, 6.0), yaw(-M_PI, M_PI), sz(0.02, 1.5);
  for (int k = 0; k < 240; ++k) obs.push_back({BoxShape{{sz(rng), 0.1 * sz(rng), 0.4}}, Pose2{u(rng), u(rng), yaw(rng)}});
  for (int k = 0; k < 58; ++k) obs.push_back({CylinderShape{0.1 * sz(rng), 0.4}, Pose2{u(rng), u(rng), 0.0}});
  obs.push_back({test::ngon_prism(8, 0.3, 0.5), Pose2{40.0, -3.0, 0.2}});
  obs.push_back({BoxShape{{30.0, 0.2, 0.4}}, Pose2{0.0, 7.5, 0.0}});
  Scene scene = make_scene(obs);
  scene.bounds = {{-8.0, -8.0}, {8.0, 8.0}};
  scene.object.shape = test::ngon_prism(6, 0.15, 0.3);  // a mesh object: several pieces per query
  const CollisionWorld world(scene);
  std::uniform_real_distribution<double> q(-9.0, 9.0);
  int hits = 0;
  for (int i = 0; i < 4000; ++i) {
    const Vec2 p(q(rng), q(rng));
    INFO("p = " << p.transpose());
    const Contact a = world.agent_nearest(p), o = world.object_nearest(p);  // full scans
    const std::vector<Contact> all_a = world.agent_contacts(p, std::numeric_limits<double>::infinity());
    for (double cutoff : {0.0, 0.004, 0.05, 0.4, 3.0}) {
      const Contact ac = world.agent_nearest(p, cutoff), oc = world.object_nearest(p, cutoff);
      REQUIRE(ac.distance == std::min(cutoff, a.distance));
      REQUIRE(oc.distance == std::min(cutoff, o.distance));
      if (a.distance < cutoff) REQUIRE(ac.obstacle == a.obstacle);
      if (o.distance < cutoff) REQUIRE(oc.obstacle == o.obstacle);
      REQUIRE(world.agent_free(p, cutoff) == (a.distance >= cutoff));
      REQUIRE(world.object_free(p, cutoff) == (o.distance >= cutoff));
      std::vector<int> expected, got;
      for (const Contact& c : all_a)
        if (c.distance < cutoff) expected.push_back(c.obstacle);
      for (const Contact& c : world.agent_contacts(p, cutoff)) got.push_back(c.obstacle);
      REQUIRE(got == expected);
      hits += a.distance < cutoff;
    }
  }
  CHECK(hits > 1000);
}

TEST_CASE("mesh obstacle (octagonal prism): hit, miss and distance", "[collision]") {
  const Pose2 pose{0.5, -0.2, 0.3};
  const MeshShape oct = test::ngon_prism(8, 0.3, 0.5);
  const CollisionWorld world(make_scene({{oct, pose}}));
  const Footprint f = footprint(oct, pose);
  const double apothem = 0.3 * std::cos(M_PI / 8);
  CHECK_FALSE(world.agent_free(pose.position() + Vec2(0.0, apothem + 0.19)));
  CHECK(world.agent_free(pose.position() + Vec2(0.0, 0.3 + 0.21)));
  CHECK_FALSE(world.agent_free(pose.position()));
  CHECK(world.agent_nearest(pose.position()).distance == Approx(-apothem - 0.2).margin(kTol));
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-0.7, 0.7);
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p = pose.position() + Vec2(u(rng), u(rng));
    const Contact c = world.agent_nearest(p);
    REQUIRE(c.distance == Approx(signed_distance(f, p) - 0.2).margin(kTol));
    REQUIRE(std::abs(signed_distance(f, c.point)) < kTol);
  }
}

TEST_CASE("object box vs box obstacles: separation and penetration", "[collision]") {
  // Object 0.9 x 0.1; obstacle 0.4 x 0.6 axis aligned at the origin.
  const CollisionWorld world(make_scene({{BoxShape{{0.4, 0.6, 0.4}}, Pose2{}}}, BoxShape{{0.9, 0.1, 0.1}}));
  auto aa = [](const Vec2& p) {  // analytic, both axis aligned: half sums 0.65, 0.35
    const double dx = std::abs(p.x()) - 0.65, dy = std::abs(p.y()) - 0.35;
    if (dx > 0 || dy > 0) return std::hypot(std::max(dx, 0.0), std::max(dy, 0.0));
    return std::max(dx, dy);
  };
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int inside = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p(u(rng), u(rng));
    const Contact c = world.object_nearest(p);
    INFO("p_WO = " << p.transpose());
    REQUIRE(c.distance == Approx(aa(p)).margin(kTol));
    REQUIRE(world.object_free(p) == (aa(p) >= 0.0));
    if (aa(p) < 0) ++inside;
    const double dx = std::abs(p.x()) - 0.65, dy = std::abs(p.y()) - 0.35;
    if (!(dx < 1e-3 && dy < 1e-3 && std::abs(dx - dy) < 1e-3)) {
      const Vec2 g = fd_gradient(aa, p);
      REQUIRE((c.normal - g).norm() < 1e-4);
    }
  }
  CHECK(inside > 200);

  // Rotated obstacle: separation equals the smallest vertex-to-polygon distance of the two
  // rectangles; penetration depth agrees with the exact SAT overlap test.
  const Pose2 pose{0.1, 0.2, 0.6};
  const CollisionWorld rotated(make_scene({{BoxShape{{0.4, 0.6, 0.4}}, pose}}, BoxShape{{0.9, 0.1, 0.1}}));
  const Footprint fo = footprint(BoxShape{{0.4, 0.6, 0.4}}, pose);
  for (int i = 0; i < 1000; ++i) {
    const Vec2 p(u(rng), u(rng));
    const Footprint fb = footprint(BoxShape{{0.9, 0.1, 0.1}}, Pose2{p.x(), p.y(), 0.0});
    const double d = rotated.object_nearest(p).distance;
    if (!overlaps(fo, fb, -1e-9)) {
      double expected = std::numeric_limits<double>::infinity();
      for (const Vec2& v : fb.polygons[0]) expected = std::min(expected, signed_distance(fo, v));
      for (const Vec2& v : fo.polygons[0]) expected = std::min(expected, signed_distance(fb, v));
      REQUIRE(d == Approx(expected).margin(kTol));
    } else if (-d > 1e-5) {
      INFO("p_WO = " << p.transpose() << " d = " << d);
      REQUIRE(overlaps(fo, fb, -d - 1e-6));
      REQUIRE_FALSE(overlaps(fo, fb, -d + 1e-6));
    }
  }
}

TEST_CASE("object cylinder vs cylinder and box obstacles", "[collision]") {
  const CollisionWorld world(make_scene({{CylinderShape{0.05, 0.4}, Pose2{0.0, 0.0, 0.0}},
                                         {BoxShape{{0.2, 0.2, 0.4}}, Pose2{1.0, 0.0, 0.0}}},
                                        CylinderShape{0.1, 0.2}));
  CHECK(world.object_nearest(Vec2(0.3, 0.1)).distance == Approx(std::hypot(0.3, 0.1) - 0.15).margin(kTol));
  CHECK(world.object_nearest(Vec2(0.02, 0.05)).distance == Approx(std::hypot(0.02, 0.05) - 0.15).margin(kTol));
  const auto cs = world.object_contacts(Vec2(0.55, 0.0), 0.5);
  REQUIRE(cs.size() == 2);
  CHECK(cs[0].distance == Approx(0.55 - 0.15).margin(kTol));
  CHECK(cs[1].distance == Approx(1.0 - 0.1 - 0.55 - 0.1).margin(kTol));
  CHECK(world.object_nearest(Vec2(0.95, 0.05)).distance == Approx(-0.05 - 0.1).margin(kTol));
}

TEST_CASE("agent_object: disc vs the object box, gradient w.r.t. the agent", "[collision]") {
  const double r = 0.2;
  const CollisionWorld world(make_scene({}, BoxShape{{0.9, 0.1, 0.1}}, r));
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p_WO(u(rng), u(rng));
    const Vec2 p_WA = p_WO + Vec2(u(rng), 0.5 * u(rng));
    const auto sd = [&](const Vec2& q) { return box_sd(0.9, 0.1, Pose2{p_WO.x(), p_WO.y(), 0.0}, q); };
    const Contact c = world.agent_object(p_WA, p_WO);
    REQUIRE(c.obstacle == -1);
    REQUIRE(c.distance == Approx(sd(p_WA) - r).margin(kTol));
    REQUIRE(std::abs(sd(c.point)) < kTol);
    if (!near_box_ridge(0.9, 0.1, Pose2{p_WO.x(), p_WO.y(), 0.0}, p_WA, 1e-4))
      REQUIRE((c.normal - fd_gradient(sd, p_WA)).norm() < 1e-4);
  }
}

TEST_CASE("concurrent queries from 4 threads equal the serial results", "[collision]") {
  std::vector<Obstacle> obs;
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-1.8, 1.8), yaw(-M_PI, M_PI), sz(0.05, 0.6);
  for (int k = 0; k < 30; ++k) obs.push_back({BoxShape{{sz(rng), sz(rng), 0.4}}, Pose2{u(rng), u(rng), yaw(rng)}});
  for (int k = 0; k < 10; ++k) obs.push_back({CylinderShape{0.3 * sz(rng), 0.4}, Pose2{u(rng), u(rng), 0.0}});
  const CollisionWorld world(make_scene(obs));
  std::vector<Vec2> pts;
  for (int i = 0; i < 3000; ++i) pts.emplace_back(u(rng), u(rng));
  auto run = [&](std::vector<double>& out) {
    out.clear();
    for (const Vec2& p : pts) {
      const Contact a = world.agent_nearest(p);
      const Contact o = world.object_nearest(p, 0.5);
      out.insert(out.end(), {a.distance, a.normal.x(), a.normal.y(), double(a.obstacle), o.distance,
                             double(world.agent_free(p, 0.05)), double(world.object_contacts(p, 0.2).size()),
                             world.agent_object(p, Vec2(0.1, 0.1)).distance});
    }
  };
  std::vector<double> serial;
  run(serial);
  std::vector<std::vector<double>> par(4);
  std::vector<std::thread> threads;
  for (auto& v : par) threads.emplace_back([&run, &v] { run(v); });
  for (auto& t : threads) t.join();
  for (const auto& v : par) REQUIRE(v == serial);
}

TEST_CASE("a scene with a non-positive agent radius is rejected", "[collision]") {
  REQUIRE_THROWS_WITH(CollisionWorld(make_scene({}, BoxShape{{0.1, 0.1, 0.1}}, 0.0)),
                      Catch::Contains("test.yaml: robot: agent collision radius must be > 0"));
}

TEST_CASE("mesh object (octagon) vs a rotated box obstacle", "[collision]") {
  const Pose2 pose{0.0, 0.0, 0.4};
  const MeshShape oct = test::ngon_prism(8, 0.25, 0.2, 0.1);
  const CollisionWorld world(make_scene({{BoxShape{{0.6, 0.2, 0.4}}, pose}}, oct));
  const Footprint fo = footprint(BoxShape{{0.6, 0.2, 0.4}}, pose);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  int hits = 0;
  for (int i = 0; i < 1000; ++i) {
    const Vec2 p(u(rng), u(rng));
    const Footprint fb = footprint(oct, Pose2{p.x(), p.y(), 0.0});
    const double d = world.object_nearest(p).distance;
    INFO("p_WO = " << p.transpose() << " d = " << d);
    REQUIRE(world.object_free(p) == !overlaps(fo, fb, 0.0));
    if (!overlaps(fo, fb, -1e-9)) {
      double expected = std::numeric_limits<double>::infinity();
      for (const Vec2& v : fb.polygons[0]) expected = std::min(expected, signed_distance(fo, v));
      for (const Vec2& v : fo.polygons[0]) expected = std::min(expected, signed_distance(fb, v));
      REQUIRE(d == Approx(expected).margin(kTol));
    } else if (-d > 1e-5) {
      ++hits;
      REQUIRE(overlaps(fo, fb, -d - 1e-6));
      REQUIRE_FALSE(overlaps(fo, fb, -d + 1e-6));
    }
  }
  CHECK(hits > 50);
}

TEST_CASE("free checks decided from the outlines answer as GJK does, also at a hair from the clearance",
          "[collision]") {
  // agent_free / object_free take the exact planar outline distance unless it lies within 1e-7 m of
  // the clearance; the distances of agent_nearest / object_nearest are GJK's. Clearances a hair
  // above and below every GJK distance must give the same verdicts; so must the batched agent_free.
  std::vector<Obstacle> obs;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.8, 1.8), yaw(-M_PI, M_PI), sz(0.05, 0.8);
  for (int k = 0; k < 12; ++k) obs.push_back({BoxShape{{sz(rng), 0.3 * sz(rng), 0.4}}, Pose2{u(rng), u(rng), yaw(rng)}});
  for (int k = 0; k < 6; ++k) obs.push_back({CylinderShape{0.2 * sz(rng), 0.4}, Pose2{u(rng), u(rng), 0.0}});
  obs.push_back({test::ngon_prism(5, 0.25, 0.5, 0.3), Pose2{0.4, -0.9, 0.7}});
  for (const Shape& object : {Shape(BoxShape{{0.5, 0.12, 0.1}}), Shape(CylinderShape{0.1, 0.2}),
                              Shape(test::ngon_prism(7, 0.12, 0.2))}) {
    const CollisionWorld world(make_scene(obs, object, 0.15));
    std::uniform_real_distribution<double> q(-2.0, 2.0);
    std::vector<Vec2> points;
    std::vector<double> clearances;
    for (int i = 0; i < 1500; ++i) {
      const Vec2 p(q(rng), q(rng));
      INFO("p = " << p.transpose());
      const double da = world.agent_nearest(p).distance, d_o = world.object_nearest(p).distance;
      for (double delta : {-1e-6, -2e-7, -1e-7, -5e-8, -1e-9, 0.0, 1e-9, 5e-8, 1e-7, 2e-7, 1e-6}) {
        if (da + delta >= 0.0) {
          REQUIRE(world.agent_free(p, da + delta) == (da >= da + delta));
          points.push_back(p);
          clearances.push_back(da + delta);
        }
        if (d_o + delta >= 0.0) REQUIRE(world.object_free(p, d_o + delta) == (d_o >= d_o + delta));
      }
      for (double c : {0.0, 0.004, 0.02}) {
        REQUIRE(world.agent_free(p, c) == (da >= c));
        REQUIRE(world.object_free(p, c) == (d_o >= c));
      }
    }
    // Batched: the same answers as one by one, for clusters of points near each other.
    for (size_t i = 0; i + 16 <= points.size(); i += 16) {
      const std::span<const Vec2> batch(points.data() + i, 16);
      std::vector<std::uint8_t> got(16);
      world.agent_free(batch, clearances[i], got);
      for (size_t k = 0; k < 16; ++k) REQUIRE(got[k] == (world.agent_free(batch[k], clearances[i]) ? 1 : 0));
    }
    std::uniform_real_distribution<double> jitter(-0.05, 0.05);
    for (int i = 0; i < 300; ++i) {
      const Vec2 centre(q(rng), q(rng));
      std::vector<Vec2> near(16);
      for (Vec2& p : near) p = centre + Vec2(jitter(rng), jitter(rng));
      std::vector<std::uint8_t> got(16);
      world.agent_free(near, 0.004, got);
      for (size_t k = 0; k < 16; ++k) REQUIRE(got[k] == (world.agent_free(near[k], 0.004) ? 1 : 0));
    }
    std::vector<std::uint8_t> wrong(3);
    CHECK_THROWS_AS(world.agent_free(std::span<const Vec2>(points.data(), 2), 0.0, wrong), std::invalid_argument);
  }
}

TEST_CASE("an obstacle listed 4,000 times is one piece: the same answers, contacts name every copy",
          "[collision][limits]") {
  // A scene listing one box 4,000 times took 19 s of map scores past a 10 s limit: every query near the
  // box sorted 4,000 equal candidates (and the bins, sized for 4,000 pieces at one place, held them all
  // in thousands of bins). Identical pieces are kept once now.
  const Obstacle wall{BoxShape{{0.1, 0.6, 0.4}}, Pose2{0.3, 0.0, 0.2}}, post{CylinderShape{0.1, 0.4}, Pose2{-0.5, 0.5, 0.0}};
  std::vector<Obstacle> many{wall, post};
  for (int k = 0; k < 4000; ++k) many.push_back(wall);
  many.push_back(post);
  const CollisionWorld once(make_scene({wall, post})), copies(make_scene(many));
  CHECK(once.pieces() == 2);
  CHECK(copies.pieces() == 2);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> q(-1.5, 1.5);
  for (int i = 0; i < 500; ++i) {
    const Vec2 p(q(rng), q(rng));
    INFO("p = " << p.transpose());
    for (double cutoff : {0.0, 0.05, 0.5}) {
      const Contact a = once.agent_nearest(p, cutoff), b = copies.agent_nearest(p, cutoff);
      REQUIRE(a.distance == b.distance);
      REQUIRE(a.obstacle == b.obstacle);  // the first of the copies
      REQUIRE(once.object_free(p, cutoff) == copies.object_free(p, cutoff));
      // copies: obstacles 0 and 2..4001 are the wall, 1 and 4002 the post.
      std::map<int, double> distance;  // of once's contacts, by obstacle
      size_t expected = 0;
      for (const Contact& c : once.agent_contacts(p, cutoff)) {
        distance[c.obstacle] = c.distance;
        expected += c.obstacle == 0 ? 4001 : 2;
      }
      const auto cb = copies.agent_contacts(p, cutoff);
      REQUIRE(cb.size() == expected);
      for (const Contact& c : cb) REQUIRE(c.distance == distance.at(c.obstacle == 1 || c.obstacle == 4002 ? 1 : 0));
    }
  }
}
