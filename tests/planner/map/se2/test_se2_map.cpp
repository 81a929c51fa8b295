// The SE(2) regrasp map (planner/map/se2): the swept check of a turn is conservative against dense
// exact Bullet checks, turn links are symmetric, the bar round a corner needs turns (and the 2-DoF
// disc has no way), and a 2-DoF agent's map is today's 2-D map (same map_fingerprint).
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "collision/collision_world.h"
#include "core/error.h"
#include "core/scene.h"
#include "map/graph_search.h"
#include "map/regrasp_plans.h"
#include "map/se2/se2_map.h"
#include "map/se2/turn_sweep.h"
#include "planner/map/map_fixtures.h"

using namespace regrasp;

namespace {

Scene scene_file(const std::string& path) { return load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / path); }

/// A random object: a box, or an L of two boxes (a compound), sizes 0.1 to 1.0 m.
Shape random_shape(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> len(0.1, 1.0), thin(0.05, 0.2);
  if (rng() % 2 == 0) return BoxShape{{len(rng), thin(rng), 0.1}};
  const double a = len(rng), b = len(rng) * 0.6, t = thin(rng);
  CompoundShape c;
  c.parts.push_back({BoxShape{{a, t, 0.1}}, Pose2{0.0, 0.0, 0.0}});
  c.parts.push_back({BoxShape{{t, b, 0.1}}, Pose2{0.5 * (a - t), 0.5 * (b + t), 0.0}});
  return c;
}

}  // namespace

TEST_CASE("the swept check of a turn is never free where dense exact checks collide", "[se2][sweep]") {
  std::mt19937_64 rng(7);
  const int bins = 8, checks = 4, dense = 64;  // 64 exact checks per bin turned
  const double clearance = 0.004;
  int free_turns = 0, blocked_turns = 0;
  for (int shape_i = 0; shape_i < 6; ++shape_i) {
    // Random boxes (turned) and posts in a 4 x 4 m room, a random object.
    std::vector<Obstacle> obstacles;
    std::uniform_real_distribution<double> at(-1.8, 1.8), size(0.05, 0.6), turn(0.0, M_PI);
    for (int o = 0; o < 8; ++o)
      obstacles.push_back(o % 4 == 3 ? Obstacle{CylinderShape{0.5 * size(rng), 0.3}, Pose2{at(rng), at(rng), 0.0}}
                                     : Obstacle{BoxShape{{size(rng), size(rng), 0.3}}, Pose2{at(rng), at(rng), turn(rng)}});
    const Scene scene = test::map_scene(obstacles, random_shape(rng), {0.0, 0.0}, {{1.0, 1.0}, {1.5, 1.5}});
    const TurnSweep sweep(scene, bins, checks, clearance);
    std::vector<Scene> dense_scenes;
    std::vector<CollisionWorld> dense_worlds;
    dense_worlds.reserve(bins * dense);
    for (int i = 0; i < bins * dense; ++i) {
      Scene s = scene;
      s.object.shape = turned(scene.object.shape, 2.0 * M_PI * i / (bins * dense));
      dense_worlds.emplace_back(s);
      dense_scenes.push_back(std::move(s));
    }
    std::uniform_real_distribution<double> x(-1.5, 1.5), r(0.1, 0.7), a(0.0, 2.0 * M_PI);
    for (int trial = 0; trial < 300; ++trial) {
      const Vec2 p_WA(x(rng), x(rng));
      const double ang = a(rng), len = r(rng);
      const Vec2 u(len * std::cos(ang), len * std::sin(ang));
      const int from = static_cast<int>(rng() % bins);
      const int dir = rng() % 2 ? 1 : -1;
      if (!sweep.turn_free(p_WA, u, from, dir)) {
        ++blocked_turns;
        continue;
      }
      ++free_turns;
      for (int j = 0; j <= dense; ++j) {
        const int i = ((from * dense + dir * j) % (bins * dense) + bins * dense) % (bins * dense);
        const Vec2 p_WO = TurnSweep::object_center(p_WA, u, 2.0 * M_PI * i / (bins * dense));
        INFO("shape " << shape_i << " trial " << trial << " yaw index " << i);
        CHECK(dense_scenes[i].object_center_bounds().contains(p_WO));
        CHECK(dense_worlds[i].object_free(p_WO, clearance));
      }
    }
  }
  // Both answers occur, so the check above is not vacuous.
  CHECK(free_turns > 50);
  CHECK(blocked_turns > 50);
}

TEST_CASE("a turn and its reverse get the same answer, and turn links join both ways", "[se2][sweep]") {
  std::mt19937_64 rng(11);
  const Scene scene = scene_file("scenes/test/bar_corner.yaml");
  const CollisionWorld world(scene);
  const Se2Map map = build_se2_map(world, GraspOptions{}, Se2MapOptions{});
  REQUIRE(map.turn_links > 0);
  const int B = static_cast<int>(map.bins.size());
  const TurnSweep sweep(scene, B, Se2MapOptions{}.turn_checks, MapOptions{}.feasibility.clearance_m);
  std::uniform_real_distribution<double> x(-2.0, 0.9), y(-0.9, 2.0), r(0.1, 0.7), a(0.0, 2.0 * M_PI);
  int agree = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Vec2 p(x(rng), y(rng)), u(r(rng) * std::cos(a(rng)), r(rng) * std::sin(a(rng)));
    const int b = static_cast<int>(rng() % B);
    CHECK(sweep.turn_free(p, u, b, +1) == sweep.turn_free(p, u, (b + 1) % B, -1));
    agree += sweep.turn_free(p, u, b, +1) ? 1 : 0;
  }
  CHECK(agree > 0);
  for (const Se2Edge& e : map.edges) {
    if (e.kind != Se2EdgeKind::turn) continue;
    const Se2Node& na = map.nodes[e.a];
    const Se2Node& nb = map.nodes[e.b];
    CHECK(na.grasp == nb.grasp);
    CHECK((na.bin + 1) % B == nb.bin);
    CHECK(map.edge_between(e.a, e.b) >= 0);
    CHECK(map.edge_between(e.b, e.a) >= 0);
    // The link's pivot, reached from either end's cell, turns back free.
    const RegraspMap& ma = map.bins[na.bin];
    const Vec2 p_WA = ma.grid.center(e.cell_a) + ma.anchors[na.grasp];
    CHECK(sweep.turn_free(p_WA, map.grasps.anchors[na.grasp], nb.bin, -1));
    CHECK(map.bins[nb.bin].grid.cell_at(TurnSweep::object_center(p_WA, map.grasps.anchors[na.grasp],
                                                                 sweep.bin_turn(nb.bin))) == e.cell_b);
  }
}

TEST_CASE("a bar round a corner: the yaw disc's SE(2) map turns it, the 2-DoF disc's map has no way", "[se2][bar]") {
  const Scene yaw = scene_file("scenes/test/bar_corner.yaml");
  REQUIRE(yaw.agent.yaw);
  const CollisionWorld yaw_world(yaw);
  const Se2Map map = build_se2_map(yaw_world, GraspOptions{}, Se2MapOptions{});
  INFO("voxel " << map.voxel() << ", nodes " << map.nodes.size() << ", turn links " << map.turn_links);
  REQUIRE(map.found());
  REQUIRE(map.phi.size() == map.nodes.size());
  for (size_t n = 0; n < map.nodes.size(); ++n) CHECK(map.phi[n] >= MapOptions{}.alpha);
  // 16 bins at 0.05 m, then 32 at 0.025 and 0.0125 m: the path only at the last (se2_map.h max_bins).
  REQUIRE(map.levels.size() == 3);
  CHECK(map.levels[0].bins == 16);
  CHECK(map.levels[1].bins == 32);
  CHECK_FALSE(map.levels[1].path);
  CHECK(map.bins.size() == 32);
  const int turns = map.path_count(Se2EdgeKind::turn);
  CHECK(turns >= 4);  // at least 45 degrees: a 1 m bar needs about 90 round the corner
  CHECK(map.min_regrasps >= 0);
  // The steps follow the path and end in the goal, turned out of bin 0.
  REQUIRE_FALSE(map.steps.empty());
  int turn_steps = 0;
  for (const Se2Step& s : map.steps) turn_steps += s.kind == Se2EdgeKind::turn ? 1 : 0;
  CHECK(turn_steps == turns);
  const Pose2 end = map.steps.back().object.back();
  CHECK(yaw.goal.contains(end.position()));
  CHECK(std::abs(std::remainder(end.yaw, M_PI)) > 0.3);  // not along the lower leg any more
  CHECK(map.steps.front().object.front().position() == yaw.object.start);

  const Scene flat = scene_file("scenes/test/bar_corner_2dof.yaml");
  REQUIRE_FALSE(flat.agent.yaw);
  const CollisionWorld flat_world(flat);
  const RegraspPlans plans = find_regrasp_plans(flat_world, GraspOptions{}, MapOptions{});
  CHECK_FALSE(plans.found());
  CHECK(plans.min_regrasps == -1);
}

TEST_CASE("a 2-DoF agent's SE(2) map is the 2-D map: one bin, no turns, the same fingerprint", "[se2][regression]") {
  for (const char* file : {"scenes/tunnel.yaml", "scenes/cage_small.yaml", "scenes/cage.yaml", "scenes/maze1.yaml",
                           "scenes/test/bar_corner_2dof.yaml", "scenes/test/turned_bar.yaml"}) {
    INFO(file);
    const Scene scene = scene_file(file);
    REQUIRE_FALSE(scene.agent.yaw);
    const CollisionWorld world(scene);
    const RegraspPlans flat = find_regrasp_plans(world, GraspOptions{}, MapOptions{});
    const Se2Map se2 = build_se2_map(world, GraspOptions{}, Se2MapOptions{});
    REQUIRE(se2.bins.size() == 1);
    CHECK(se2.turn_links == 0);
    CHECK(map_fingerprint(se2.bins[0]) == map_fingerprint(flat.map));
    CHECK(se2.found() == flat.found());
    CHECK(se2.min_regrasps == flat.min_regrasps);
    if (flat.found()) CHECK(se2.path_count(Se2EdgeKind::regrasp) == count_regrasps(flat.map, flat.path));
  }
}

TEST_CASE("goal bins: the bins within the goal's yaw tolerance, the nearest under it, all without one", "[se2]") {
  const std::vector<double> yaws = se2_bin_yaws(0.0, 16);
  const std::vector<char> any = se2_goal_bins(std::nullopt, yaws);
  CHECK(std::count(any.begin(), any.end(), 1) == 16);
  const std::vector<char> wide = se2_goal_bins(GoalYaw{M_PI / 2, 0.4}, yaws);
  CHECK(std::vector<char>(wide.begin() + 3, wide.begin() + 6) == std::vector<char>{1, 1, 1});
  CHECK(std::count(wide.begin(), wide.end(), 1) == 3);
  const std::vector<char> narrow = se2_goal_bins(GoalYaw{0.45, 0.01}, yaws);
  CHECK(std::count(narrow.begin(), narrow.end(), 1) == 1);
  CHECK(narrow[1] == 1);  // 0.39 rad is the nearest bin yaw
}

TEST_CASE("bad SE(2) options name the option and the fix", "[se2]") {
  const Scene scene = scene_file("scenes/test/bar_corner.yaml");
  const CollisionWorld world(scene);
  Se2MapOptions o;
  o.bins = 0;
  CHECK_THROWS_WITH(build_se2_map(world, GraspOptions{}, o), Catch::Contains("--yaw-bins"));
  o = {};
  o.turn_checks = 0;
  CHECK_THROWS_WITH(build_se2_map(world, GraspOptions{}, o), Catch::Contains("--turn-checks"));
  o = {};
  o.turn_weight = -1.0;
  CHECK_THROWS_WITH(build_se2_map(world, GraspOptions{}, o), Catch::Contains("--turn-weight"));
}

TEST_CASE("a goal yaw picks the goal bins: the bar ends within its tolerance, or there is no way", "[se2][bar]") {
  Scene scene = scene_file("scenes/test/bar_corner.yaml");
  scene.goal_yaw = GoalYaw{M_PI / 2, 0.2};  // up the upper leg, as the corner turns it
  {
    const CollisionWorld world(scene);
    const Se2Map map = build_se2_map(world, GraspOptions{}, Se2MapOptions{});
    REQUIRE(map.found());
    CHECK(std::count(map.goal_bin.begin(), map.goal_bin.end(), 1) == 3);  // 78.75, 90, 101.25 degrees
    CHECK(scene.goal_yaw->met_by(map.steps.back().object.back().yaw));
    CHECK(map.goal_bin[map.nodes[map.path.back()].bin]);
  }
  // The same footprint turned the other way: the bar would have to turn by -90 degrees (or 270) in
  // corridors narrower than it is long.
  scene.goal_yaw = GoalYaw{-M_PI / 2, 0.2};
  const CollisionWorld world(scene);
  const Se2Map map = build_se2_map(world, GraspOptions{}, Se2MapOptions{});
  CHECK_FALSE(map.found());
  CHECK(map.min_regrasps == -1);
}

TEST_CASE("the SE(2) map is the same for any thread count, and honours its deadline", "[se2]") {
  const Scene scene = scene_file("scenes/test/bar_corner.yaml");
  const CollisionWorld world(scene);
  Se2MapOptions one;
  one.map.threads = 1;
  Se2MapOptions two = one;
  two.map.threads = 2;
  const Se2Map a = build_se2_map(world, GraspOptions{}, one);
  const Se2Map b = build_se2_map(world, GraspOptions{}, two);
  CHECK(se2_map_fingerprint(a) == se2_map_fingerprint(b));
  CHECK(a.path == b.path);
  Se2MapOptions late;
  late.map.deadline = std::chrono::steady_clock::now();  // already over: no level may start
  CHECK_THROWS_AS(build_se2_map(world, GraspOptions{}, late), TimeLimitReached);
}

TEST_CASE("the turn weight keeps paths from turning back and forth", "[se2]") {
  // bar_corner_w070 (a development scene of the weight): at weight 0 the path turns 6 times for 90
  // degrees, with the default 3 times (67.5 degrees fit the 0.7 m leg).
  const Scene scene = scene_file("scenes/test/bar_corner_w070.yaml");
  const CollisionWorld world(scene);
  Se2MapOptions free_turns;
  free_turns.turn_weight = 0.0;
  const Se2Map zero = build_se2_map(world, GraspOptions{}, free_turns);
  const Se2Map weighted = build_se2_map(world, GraspOptions{}, Se2MapOptions{});
  REQUIRE(zero.found());
  REQUIRE(weighted.found());
  CHECK(weighted.path_count(Se2EdgeKind::turn) < zero.path_count(Se2EdgeKind::turn));
  CHECK(weighted.path_count(Se2EdgeKind::regrasp) <= zero.path_count(Se2EdgeKind::regrasp));
}
