// Queries of the turned object (CollisionWorld's Pose2 overloads): distances against an independent
// box formula, yaw 0 equal to the unturned queries, and the gradient in (x, y, yaw) against central
// finite differences at many random poses.
#include <catch2/catch.hpp>

#include <random>

#include "collision/collision_world.h"
#include "scene_fixtures.h"

namespace regrasp {
namespace {

/// A bar (0.9 x 0.1 m) among a box wall, a turned box and a post.
Scene bar_scene() {
  return test::make_scene({{BoxShape{{0.2, 1.6, 0.3}}, {0.9, 0.0, 0.0}},
                           {BoxShape{{0.5, 0.3, 0.3}}, {-0.8, 0.9, 0.4}},
                           {CylinderShape{0.1, 0.3}, {-0.6, -0.9, 0.0}}},
                          BoxShape{{0.9, 0.1, 0.1}}, 0.15);
}

}  // namespace

TEST_CASE("turned object: distance of a turned bar to a point-like post equals the box formula", "[collision][yaw]") {
  // A post of radius 0.01 m: distance = box signed distance of its centre minus 0.01.
  Scene s = test::make_scene({{CylinderShape{0.01, 0.3}, {0.3, 0.35, 0.0}}}, BoxShape{{0.9, 0.1, 0.1}}, 0.15);
  const CollisionWorld w(s);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Pose2 X{0.3 * u(rng), 0.3 * u(rng), M_PI * u(rng)};
    const double expect = test::box_sd(0.9, 0.1, X, {0.3, 0.35}) - 0.01;
    if (expect < -0.04) continue;  // deep inside: the post's core is inside the box (EPA/SAT path)
    CHECK(w.object_nearest(X).distance == Approx(expect).margin(1e-9));
  }
}

TEST_CASE("turned object: yaw 0 answers the unturned queries bit for bit", "[collision][yaw]") {
  const CollisionWorld w(bar_scene());
  for (const Vec2& p : {Vec2(0.2, 0.1), Vec2(-0.5, 0.6), Vec2(0.4, -0.7)}) {
    const Contact a = w.object_nearest(p), b = w.object_nearest(Pose2{p.x(), p.y(), 0.0});
    CHECK(a.distance == b.distance);
    CHECK(a.normal == b.normal);
    CHECK(w.object_free(p, 0.05) == w.object_free(Pose2{p.x(), p.y(), 0.0}, 0.05));
    CHECK(w.agent_object(Vec2(0.0, 0.5), p).distance == w.agent_object(Vec2(0.0, 0.5), Pose2{p.x(), p.y(), 0.0}).distance);
  }
}

TEST_CASE("turned object: gradient in (x, y, yaw) matches finite differences", "[collision][yaw]") {
  const CollisionWorld w(bar_scene());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  constexpr double h = 1e-6;
  int checked = 0, penetrating = 0;
  for (int i = 0; i < 2000 && checked < 400; ++i) {
    const Pose2 X{1.3 * u(rng), 1.3 * u(rng), M_PI * u(rng)};
    const Contact c = w.object_nearest(X, 0.3);
    if (c.obstacle < 0) continue;
    auto d = [&](double dx, double dy, double dyaw) {
      return w.object_nearest(Pose2{X.x + dx, X.y + dy, X.yaw + dyaw}, 0.5).distance;
    };
    const double gx = (d(h, 0, 0) - d(-h, 0, 0)) / (2 * h), gy = (d(0, h, 0) - d(0, -h, 0)) / (2 * h);
    const double gyaw = (d(0, 0, h) - d(0, 0, -h)) / (2 * h);
    // Skip the non-smooth points (two witnesses at nearly the same distance: a kink of the min).
    if (std::abs(d(h, 0, 0) + d(-h, 0, 0) - 2 * c.distance) > 1e-9 ||
        std::abs(d(0, 0, h) + d(0, 0, -h) - 2 * c.distance) > 1e-9)
      continue;
    ++checked;
    penetrating += c.distance < 0.0;
    CHECK(c.normal.x() == Approx(gx).margin(1e-5));
    CHECK(c.normal.y() == Approx(gy).margin(1e-5));
    CHECK(turn_rate(c, X.position()) == Approx(gyaw).margin(1e-5));
  }
  CHECK(checked >= 300);
  CHECK(penetrating >= 20);
}

TEST_CASE("turned object: agent-object distance and its yaw gradient", "[collision][yaw]") {
  const CollisionWorld w(bar_scene());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  constexpr double h = 1e-6;
  int checked = 0;
  for (int i = 0; i < 500; ++i) {
    const Pose2 X{0.0, 0.0, M_PI * u(rng)};
    const Vec2 a(0.7 * u(rng), 0.7 * u(rng));
    const Contact c = w.agent_object(a, X);
    const double expect = test::box_sd(0.9, 0.1, X, a) - 0.15;
    if (expect < -0.1) continue;
    CHECK(c.distance == Approx(expect).margin(1e-9));
    auto d = [&](double dyaw) { return w.agent_object(a, Pose2{X.x, X.y, X.yaw + dyaw}).distance; };
    if (std::abs(d(h) + d(-h) - 2 * c.distance) > 1e-9) continue;
    ++checked;
    CHECK(-turn_rate(c, X.position()) == Approx((d(h) - d(-h)) / (2 * h)).margin(1e-5));
  }
  CHECK(checked >= 200);
}

TEST_CASE("turned object: a bar across a gap is free only turned", "[collision][yaw]") {
  // Two posts 0.4 m apart: the 0.9 m bar lying across them collides, turned to pass between them not.
  Scene s = test::make_scene({{CylinderShape{0.05, 0.3}, {0.0, 0.25, 0.0}}, {CylinderShape{0.05, 0.3}, {0.0, -0.25, 0.0}}},
                             BoxShape{{0.9, 0.1, 0.1}}, 0.15);
  const CollisionWorld w(s);
  CHECK_FALSE(w.object_free(Pose2{0.0, 0.0, M_PI / 2}, 0.01));
  CHECK(w.object_free(Pose2{0.0, 0.0, 0.0}, 0.01));
  CHECK_FALSE(w.object_free(Vec2(0.0, 0.0), 0.2));
  const std::vector<Contact> cs = w.object_contacts(Pose2{0.0, 0.0, M_PI / 2}, 0.1);
  CHECK(cs.size() == 2);
}

}  // namespace regrasp
