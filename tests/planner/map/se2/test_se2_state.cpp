// The SE(2) map's search state (planner/map/se2/se2_state.h), Algorithm 3's update over the SE(2)
// map: a fresh state is the map's own search, a failure update moves the best path off the nodes that
// failed, a blocked edge leaves every later path.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "collision/collision_world.h"
#include "core/error.h"
#include "core/scene.h"
#include "map/se2/se2_map.h"
#include "map/se2/se2_state.h"

using namespace regrasp;

namespace {

Scene scene_file(const std::string& path) { return load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / path); }

/// The map's best start node (smallest goal distance under `state`).
int best_start(const Se2Map& map, const Se2State& state) {
  int best = -1;
  for (const int s : map.start_nodes)
    if (std::isfinite(state.distance[s]) && (best < 0 || state.distance[s] < state.distance[best])) best = s;
  return best;
}

bool uses_edge(const Se2Map& map, const Se2State& state, const std::vector<int>& path, int a, int b) {
  for (size_t i = 0; i + 1 < path.size(); ++i)
    if ((path[i] == a && path[i + 1] == b) || (path[i] == b && path[i + 1] == a)) return true;
  (void)map;
  (void)state;
  return false;
}

}  // namespace

TEST_CASE("SE(2) state: fresh it is the map search and a failure moves the next path off the failed nodes",
          "[se2][state]") {
  const Scene scene = scene_file("scenes/test/bar_corner.yaml");
  const CollisionWorld world(scene);
  const Se2Map map = build_se2_map(world, GraspOptions{}, Se2MapOptions{});
  REQUIRE(map.found());
  Se2State state = make_se2_state(map);
  CHECK(state.distance == map.distance);
  CHECK(state.next == map.next);
  const int start = best_start(map, state);
  const std::vector<int> first = se2_path_from(state, start);
  CHECK(first == map.path);

  // The first path's first grasp run failed: its nodes are lowered (as rmp.cpp's update lowers the
  // target of a failed use_grasp), and Dijkstra picks another path.
  std::vector<int> run;
  for (size_t i = 0; i < first.size(); ++i) {
    run.push_back(first[i]);
    if (i + 1 < first.size() && map.nodes[first[i + 1]].grasp != map.nodes[first[i]].grasp) break;
  }
  const double d0 = state.distance[start];
  se2_update(map, state, run, false);
  for (const int n : run) CHECK(state.phi[n] < map.phi[n]);
  const int second_start = best_start(map, state);
  const std::vector<int> second = se2_path_from(state, second_start);
  REQUIRE_FALSE(second.empty());
  CHECK(second != first);
  CHECK(state.distance[start] > d0);
  // Weights only rise on failure: never below the map's own.
  for (size_t e = 0; e < map.edges.size(); ++e) CHECK(state.weight[e] >= map.edges[e].weight);

  // Successes on those nodes undo the penalty (phi back above the map's): the weights return to the map's.
  for (int i = 0; i < 20; ++i) se2_update(map, state, run, true);
  for (size_t e = 0; e < map.edges.size(); ++e) CHECK(state.weight[e] == Approx(map.edges[e].weight).margin(1e-5));

  // A blocked regrasp edge of the path leaves every later path.
  int a = -1, b = -1;
  for (size_t i = 0; i + 1 < first.size(); ++i)
    if (map.edges[map.edge_between(first[i], first[i + 1])].kind == Se2EdgeKind::regrasp) {
      a = first[i];
      b = first[i + 1];
    }
  REQUIRE(a >= 0);
  se2_block_edges(map, state, {{a, b}});
  CHECK(se2_edge_between(map, state, a, b) < 0);
  for (const int s : map.start_nodes) CHECK_FALSE(uses_edge(map, state, se2_path_from(state, s), a, b));
  CHECK_THROWS_AS(se2_update(map, state, {static_cast<int>(map.nodes.size())}, false), InputError);
}

TEST_CASE("se2_steps of the map's path from its start is se2_steps of the map", "[se2][state]") {
  const Scene scene = scene_file("scenes/test/bar_corner.yaml");
  const CollisionWorld world(scene);
  const Se2Map map = build_se2_map(world, GraspOptions{}, Se2MapOptions{});
  const std::vector<Se2Step> a = se2_steps(map, scene);
  const std::vector<Se2Step> b =
      se2_steps(map, scene, map.path, {scene.object.start.x(), scene.object.start.y(), scene.object.yaw});
  REQUIRE(a.size() == b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].kind == b[i].kind);
    CHECK(a[i].object.size() == b[i].object.size());
  }
}
