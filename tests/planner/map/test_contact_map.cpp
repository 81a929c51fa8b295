// The contact model's map (MapOptions::relax_agent_by_cell): a 0.400 m agent in 0.400 m one-cell
// corridors can stand only on the corridors' centre lines, which no cell centre (plus grasp anchor)
// lies on; relaxed by the half cell diagonal, every level has the path, and a corridor narrower than
// the agent is caught by the finer levels even where the coarsest level's relaxation lets it through.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "collision/collision_world.h"
#include "core/scene.h"
#include "map/regrasp_plans.h"

using namespace regrasp;

namespace {

Scene corridors() {
  return load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes/test/contact_corridors.yaml");
}

/// The contact model's map options: 0 m clearance, relaxed or not.
MapOptions contact_options(bool relax) {
  MapOptions o;
  o.feasibility.clearance_m = 0.0;
  o.relax_agent_by_cell = relax;
  return o;
}

GraspOptions grasp_options() {
  GraspOptions g;
  g.cache = false;
  return g;
}

constexpr double kCorridorY = -0.79;  ///< centre line of the east corridor (the scene's lattice)

}  // namespace

TEST_CASE("contact map: the corridors' centre lines miss every cell, relaxed by the half diagonal a path",
          "[map][clearance][contact]") {
  const Scene scene = corridors();
  const CollisionWorld world(scene);
  const RegraspPlans exact = find_regrasp_plans(world, grasp_options(), contact_options(false));
  // The premise: no cell centre puts an anchored agent on the east corridor's centre line.
  const RegraspMap& m = exact.map;
  for (int j = 0; j < m.grid.ny; ++j)
    for (const Vec2& u : m.anchors)
      CHECK(std::abs(m.grid.center(j * m.grid.nx).y() + u.y() - kCorridorY) > 1e-6);
  CHECK_FALSE(exact.found());
  for (const MapLevel& level : exact.levels) CHECK_FALSE(level.path);

  const RegraspPlans relaxed = find_regrasp_plans(world, grasp_options(), contact_options(true));
  REQUIRE(relaxed.found());
  CHECK(relaxed.min_regrasps == 1);  // the corridors' turn needs one regrasp
  // Every level down to min_voxel was built, and has the path.
  CHECK(relaxed.levels.size() == 3);
  for (const MapLevel& level : relaxed.levels) CHECK(level.path);
}

TEST_CASE("contact map: a corridor 3 cm narrower than the agent passes the coarsest level only: no path",
          "[map][clearance][contact]") {
  Scene scene = corridors();
  // The north corridor (x = 1.01) loses 3 cm: its east blocks move west.
  int moved = 0;
  for (Obstacle& o : scene.obstacles)
    if (std::abs(o.pose.x - 1.41) < 1e-9 && o.pose.y > -0.5 && o.pose.y < 0.5) {
      o.pose.x -= 0.03;
      ++moved;
    }
  REQUIRE(moved == 3);
  const CollisionWorld world(scene);
  const RegraspPlans plans = find_regrasp_plans(world, grasp_options(), contact_options(true));
  REQUIRE(!plans.levels.empty());
  CHECK(plans.levels.front().path);  // 0.05 m: relaxed by 35 mm, the 15 mm per side pass
  CHECK(plans.levels.size() >= 2);
  CHECK_FALSE(plans.levels.back().path);
  CHECK_FALSE(plans.found());
  CHECK(plans.min_regrasps == -1);
}
