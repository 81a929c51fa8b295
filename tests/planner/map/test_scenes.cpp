// The named scenes, proved with the map (DESIGN.md section 4), and the ESDF pre-filter checked
// against Bullet-only scores on every cell of every named scene.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "core/scene.h"
#include "map/graph_search.h"
#include "map/grasps.h"
#include "map/regrasp_plans.h"

using namespace regrasp;

namespace {

Scene named(const std::string& name) {
  return load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes" / (name + ".yaml"));
}

int map_min_regrasps(const std::string& name) {
  const Scene scene = named(name);
  const CollisionWorld world(scene);
  const RegraspPlans plans = find_regrasp_plans(world, GraspOptions{}, MapOptions{});
  INFO(name << ": voxel " << plans.map.grid.voxel << " m, areas " << plans.map.areas.size() << ", nodes "
            << plans.map.nodes.size() << ", min_regrasps " << plans.min_regrasps);
  CHECK(plans.found());
  if (plans.found()) CHECK(count_regrasps(plans.map, plans.path) >= plans.min_regrasps);
  return plans.min_regrasps;
}

}  // namespace

TEST_CASE("Cage-Small needs no regrasp", "[scenes]") { CHECK(map_min_regrasps("cage_small") == 0); }
TEST_CASE("Tunnel needs exactly one regrasp", "[scenes]") { CHECK(map_min_regrasps("tunnel") == 1); }
TEST_CASE("Cage needs two or more regrasps", "[scenes]") { CHECK(map_min_regrasps("cage") >= 2); }
TEST_CASE("Maze1 needs exactly one regrasp", "[scenes]") { CHECK(map_min_regrasps("maze1") == 1); }
TEST_CASE("Maze2 needs exactly two regrasps", "[scenes]") { CHECK(map_min_regrasps("maze2") == 2); }
TEST_CASE("Maze3 needs exactly three regrasps", "[scenes]") { CHECK(map_min_regrasps("maze3") == 3); }

TEST_CASE("ESDF pre-filter equals Bullet-only on every cell of every named scene", "[scenes][esdf]") {
  for (const char* name : {"cage_small", "cage", "tunnel", "maze1", "maze2", "maze3"}) {
    INFO(name);
    const Scene scene = named(name);
    const CollisionWorld world(scene);
    const GraspSet grasps = generate_grasps(world, GraspOptions{});
    const Esdf esdf(scene, MapOptions{}.esdf_voxel);
    MapOptions o;
    o.threads = 2;
    const RegraspMap fast = build_regrasp_map(world, &esdf, grasps.anchors, 0.05, o);
    const RegraspMap slow = build_regrasp_map(world, nullptr, grasps.anchors, 0.05, o);
    REQUIRE(fast.counts.size() == slow.counts.size());
    long long differ = 0;
    for (size_t i = 0; i < fast.counts.size(); ++i) differ += fast.counts[i] != slow.counts[i];
    CHECK(differ == 0);
    CHECK(fast.cell_area == slow.cell_area);
    CHECK(fast.links == slow.links);
    CHECK(fast.stats.checks.bullet_calls < slow.stats.checks.bullet_calls);
  }
}
