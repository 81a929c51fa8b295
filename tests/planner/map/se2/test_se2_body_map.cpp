// The SE(2) map of an agent that is not one disc (issue 30 stage 2, item 1): its grasps are
// body_grasps (a fixed relative pose), every bin's scores are those of the agent's footprint turned
// with the object (a brute-force check with core/geometry.h separation, no Bullet, no ESDF), and every
// turn link keeps the agent's body as well as the object clear at dense yaws.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "collision/collision_world.h"
#include "core/scene.h"
#include "map/regrasp_plans.h"
#include "map/se2/se2_map.h"

using namespace regrasp;

namespace {

Scene scene_file(const std::string& path) { return load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / path); }

/// The smallest footprint separation of `f` from the scene's obstacles (m).
double wall_distance(const Scene& s, const Footprint& f) {
  double d = std::numeric_limits<double>::infinity();
  for (const Obstacle& o : s.obstacles) d = std::min(d, separation(f, footprint(o.shape, o.pose)));
  return d;
}

Vec2 rotate(const Vec2& u, double a) {
  return {std::cos(a) * u.x() - std::sin(a) * u.y(), std::sin(a) * u.x() + std::cos(a) * u.y()};
}

Se2MapOptions small_map(double voxel, int bins) {
  Se2MapOptions o;
  o.map.voxel = o.map.min_voxel = voxel;  // one level
  o.bins = o.max_bins = bins;
  o.map.threads = 2;
  return o;
}

GraspOptions grasps(int count) {
  GraspOptions g;
  g.count = count;
  g.cache = false;
  return g;
}

constexpr int kPusherGrasps = 12, kPusherBins = 8;

/// The SE(2) map of scenes/test/pusher_doorway.yaml at one level (voxel 0.1 m, 8 bins, 12 grasps).
struct PusherMap {
  Scene scene = scene_file("scenes/test/pusher_doorway.yaml");
  CollisionWorld world{scene};
  Se2Map map = build_se2_map(world, grasps(kPusherGrasps), small_map(0.1, kPusherBins));
};

}  // namespace

TEST_CASE("SE(2) map of the pusher: body grasps, and every bin's scores are the footprint's turned with the box",
          "[map][se2][body]") {
  const PusherMap pm;
  const Scene& s = pm.scene;
  const Se2Map& m = pm.map;
  const int K = kPusherGrasps, B = kPusherBins;
  const BodyGrasps poses = body_grasps(pm.world, K);
  // The grasps are the body's poses (a disc's NLP anchors have no yaws).
  REQUIRE(m.grasps.yaws.size() == poses.poses.size());
  REQUIRE(m.grasps.size() == K);
  for (int k = 0; k < K; ++k) {
    CHECK(m.grasps.anchors[k].x() == poses.poses[k].x);
    CHECK(m.grasps.yaws[k] == poses.poses[k].yaw);
  }
  REQUIRE(m.bins.size() == static_cast<size_t>(B));
  const FeasibilityOptions fo;
  const std::vector<Vec2> offsets = perturbation_offsets(fo.samples, fo.epsilon, fo.seed);
  const Rect bounds = s.agent_center_bounds();
  long long compared = 0, partial = 0, none = 0, all = 0;
  for (int b = 0; b < B; ++b) {
    const RegraspMap& map = m.bins[b];
    const double turn = 2.0 * M_PI * b / B;
    REQUIRE(map.yaws.size() == static_cast<size_t>(K));
    for (int c = 0; c < map.grid.cells(); ++c) {
      if (map.cell_area[c] == kCellBlocked) continue;
      const Vec2 q = map.grid.center(c);
      for (int k = 0; k < K; ++k) {
        // The grasp pose turned with the object: centre q + R(turn) u_k, yaw yaw_k + turn.
        const Vec2 u = rotate(m.grasps.anchors[k], turn);
        CHECK(map.anchors[k].x() == Approx(u.x()).margin(1e-12));
        CHECK(map.yaws[k] == Approx(m.grasps.yaws[k] + turn).margin(1e-12));
        int expect = 0;
        bool tie = false;
        for (const Vec2& o : offsets) {
          const Vec2 p = q + u + o;
          if (!bounds.contains(p)) continue;
          const double d = wall_distance(s, footprint(*s.agent.body, Pose2{p.x(), p.y(), m.grasps.yaws[k] + turn}));
          tie = tie || std::abs(d - fo.clearance_m) < 1e-7;
          expect += d >= fo.clearance_m;
        }
        if (tie) continue;
        ++compared;
        CHECK(static_cast<int>(map.counts[static_cast<size_t>(c) * K + k]) == expect);
        none += expect == 0;
        all += expect == fo.samples;
        partial += expect > 0 && expect < fo.samples;
      }
    }
  }
  // Every bin, every free object cell, every grasp: the map's counts (ESDF + Bullet) are the footprint's.
  CHECK(compared > 20000);
  CHECK(partial > 200);
  CHECK(none > 2000);
  CHECK(all > 10000);
  // The pusher is wider (0.5 m) than the doorway (0.3 m): through it only with its long side along
  // the passage. A grasp whose yaw puts that side across the doorway never stands in it.
  CHECK(m.found());
  CHECK(m.min_regrasps >= 0);
}

TEST_CASE("SE(2) map of the pusher: every turn link keeps the body and the box clear at dense yaws",
          "[map][se2][body][turn]") {
  const PusherMap pm;
  const Scene& s = pm.scene;
  const Se2Map& m = pm.map;
  const int B = kPusherBins;
  const double clearance = FeasibilityOptions{}.clearance_m;
  int links = 0, near_walls = 0;
  for (const Se2Edge& e : m.edges) {
    if (e.kind != Se2EdgeKind::turn) continue;
    ++links;
    const Se2Node& na = m.nodes[e.a];
    const RegraspMap& a = m.bins[na.bin];
    const int k = na.grasp;
    const Vec2 p_WA = a.grid.center(e.cell_a) + a.anchors[k];
    const double turn0 = 2.0 * M_PI * na.bin / B;
    double closest = std::numeric_limits<double>::infinity();
    for (int i = 0; i <= 64; ++i) {  // dense: 64 yaws per bin, the link's 8 checks widened in between
      const double turn = turn0 + (2.0 * M_PI / B) * i / 64.0;
      const double agent = wall_distance(s, footprint(*s.agent.body, Pose2{p_WA.x(), p_WA.y(), m.grasps.yaws[k] + turn}));
      const Vec2 q = p_WA - rotate(m.grasps.anchors[k], turn);
      const double object = wall_distance(s, footprint(turned(s.object.shape, turn), Pose2{q.x(), q.y(), 0.0}));
      closest = std::min({closest, agent, object});
      CHECK(agent >= clearance - 1e-9);
      CHECK(object >= clearance - 1e-9);
    }
    near_walls += closest < 0.05;
  }
  // Measured: links exist, some of them close to a wall (where the agent's check matters).
  CHECK(links > 50);
  CHECK(near_walls > 0);
}

TEST_CASE("SE(2) map of the two-finger hand: the bar round the corner, held between the fingers",
          "[map][se2][body]") {
  const Scene s = scene_file("scenes/test/hand_corner.yaml");
  const CollisionWorld w(s);
  const Se2Map m = build_se2_map(w, grasps(16), small_map(0.05, 16));
  REQUIRE(m.grasps.yaws.size() == 16);
  CHECK(m.found());
  CHECK(m.path_count(Se2EdgeKind::turn) > 0);  // the 0.6 m bar turns round the 0.45 m corridor's corner
}
