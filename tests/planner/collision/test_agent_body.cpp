// Queries of an agent that is not one disc (AgentModel::body: the pusher's box, the hand's three boxes)
// at poses (x, y, yaw): Bullet's GJK/EPA distances against the footprints' separating-axis and vertex
// formulas (core/geometry.h separation) at many random poses, the free checks against them, yaw 0
// against the point queries, and a disc agent's pose queries against its point queries.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>

#include "collision/collision_world.h"
#include "scene_fixtures.h"

namespace regrasp {
namespace {

const std::filesystem::path kSource = REGRASP_SOURCE_DIR;

/// Walls, a turned box, a post and a compound among which the agent `urdf` moves.
Scene body_scene(const std::string& urdf) {
  CompoundShape l{{CompoundPart{BoxShape{{0.4, 0.1, 0.3}}, Pose2{0.0, 0.0, 0.0}},
                   CompoundPart{BoxShape{{0.1, 0.4, 0.3}}, Pose2{0.15, 0.15, 0.0}}}};
  Scene s = test::make_scene({{BoxShape{{0.2, 1.6, 0.3}}, {0.9, 0.0, 0.0}},
                              {BoxShape{{0.5, 0.3, 0.3}}, {-0.8, 0.9, 0.4}},
                              {CylinderShape{0.1, 0.3}, {-0.6, -0.9, 0.0}},
                              {l, {0.2, -0.9, 0.7}}},
                             BoxShape{{0.6, 0.1, 0.1}});
  s.agent = load_agent_urdf(kSource / ("robots/" + urdf));
  return s;
}

/// Signed distance from the agent at X to the nearest obstacle, from the footprints alone.
double footprint_distance(const Scene& s, const Pose2& X) {
  const Footprint agent = footprint(*s.agent.body, X);
  double best = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : s.obstacles) best = std::min(best, separation(agent, footprint(o.shape, o.pose)));
  return best;
}

}  // namespace

TEST_CASE("a turned box or hand agent: Bullet distances equal the footprint formulas at random poses",
          "[collision][yaw][body]") {
  for (const std::string urdf : {"pusher_yaw.urdf", "hand_yaw.urdf"}) {
    INFO(urdf);
    const Scene s = body_scene(urdf);
    REQUIRE_FALSE(s.agent.round());
    const CollisionWorld w(s);
    CHECK_FALSE(w.agent_round());
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int near = 0, penetrating = 0, apart = 0;
    for (int i = 0; i < 3000; ++i) {
      const Pose2 X{1.4 * u(rng), 1.4 * u(rng), M_PI * u(rng)};
      const double expect = footprint_distance(s, X);
      if (expect < -0.03) continue;  // deep: two pieces overlap by more than a shallow contact
      const Contact c = w.agent_nearest(X);
      CHECK(c.distance == Approx(expect).margin(1e-9));
      penetrating += expect < 0.0;
      near += expect >= 0.0 && expect < 0.1;
      apart += expect >= 0.1;
      for (const double clearance : {0.0, 0.05})
        if (std::abs(expect - clearance) > 1e-7) CHECK(w.agent_free(X, clearance) == (expect >= clearance));
      // Contacts: the nearest is among them, each no nearer than the nearest.
      const auto contacts = w.agent_contacts(X, 0.1);
      if (expect < 0.1) {
        REQUIRE_FALSE(contacts.empty());
        double least = std::numeric_limits<double>::infinity();
        for (const Contact& k : contacts) least = std::min(least, k.distance);
        CHECK(least == Approx(expect).margin(1e-9));
      }
    }
    CHECK(penetrating >= 30);
    CHECK(near >= 100);
    CHECK(apart >= 300);
  }
}

TEST_CASE("a turned box or hand agent against a turned object: Bullet equals the footprint formulas",
          "[collision][yaw][body]") {
  for (const std::string urdf : {"pusher_yaw.urdf", "hand_yaw.urdf"}) {
    INFO(urdf);
    const Scene s = body_scene(urdf);
    const CollisionWorld w(s);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int checked = 0;
    for (int i = 0; i < 1500; ++i) {
      const Pose2 X_WA{0.5 * u(rng), 0.5 * u(rng), M_PI * u(rng)}, X_WO{0.5 * u(rng), 0.5 * u(rng), M_PI * u(rng)};
      const double expect = separation(footprint(*s.agent.body, X_WA), footprint(s.object.shape, X_WO));
      if (expect < -0.03) continue;
      ++checked;
      CHECK(w.agent_object(X_WA, X_WO).distance == Approx(expect).margin(1e-9));
    }
    CHECK(checked >= 500);
  }
}

TEST_CASE("a box agent at yaw 0 answers the point queries and a disc agent's yaw changes nothing",
          "[collision][yaw][body]") {
  const CollisionWorld box(body_scene("pusher_yaw.urdf"));
  Scene disc_scene = body_scene("disc_agent_yaw.urdf");
  REQUIRE(disc_scene.agent.round());
  const CollisionWorld disc(disc_scene);
  std::vector<Vec2> points;
  for (int i = -6; i <= 6; ++i) points.emplace_back(0.2 * i, 0.13 * i - 0.2);
  std::vector<std::uint8_t> many(points.size());
  box.agent_free(points, 0.02, many);
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Vec2& p = points[k];
    const Pose2 X{p.x(), p.y(), 0.0};
    CHECK(box.agent_nearest(p).distance == box.agent_nearest(X).distance);
    CHECK(box.agent_free(p, 0.02) == box.agent_free(X, 0.02));
    CHECK((many[k] == 1) == box.agent_free(p, 0.02));
    CHECK(box.agent_object(p, Vec2(0.3, 0.4)).distance == box.agent_object(X, Pose2{0.3, 0.4, 0.0}).distance);
    for (const double yaw : {0.0, 0.7, -2.4}) {
      const Pose2 T{p.x(), p.y(), yaw};
      CHECK(disc.agent_nearest(T).distance == disc.agent_nearest(p).distance);
      CHECK(disc.agent_free(T, 0.02) == disc.agent_free(p, 0.02));
    }
  }
  // Turning matters for the box: a pose free at yaw 0 (the 0.5 m side along y) hits the wall at x 0.8
  // once turned by pi/2.
  CHECK(box.agent_free(Pose2{0.6, 0.0, 0.0}));
  CHECK_FALSE(box.agent_free(Pose2{0.6, 0.0, M_PI / 2}));
  CHECK(box.agent_radius() == Approx(0.5 * std::hypot(0.15, 0.5)));
}

}  // namespace regrasp
