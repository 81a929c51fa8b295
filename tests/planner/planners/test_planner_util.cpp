// The planners' shared pieces: where a place into a map area ends.
#include <catch2/catch.hpp>

#include <filesystem>

#include "collision/collision_world.h"
#include "core/scene.h"
#include "map/regrasp_plans.h"
#include "planners/planner_util.h"

using namespace regrasp;
using regrasp::detail::area_place_region;
using regrasp::detail::goal_target;
using regrasp::detail::rests_in_tree;

namespace {
bool inside(const Rect& inner, const Rect& outer) {
  return !inner.empty() && outer.contains(inner.lo) && outer.contains(inner.hi);
}
}  // namespace

TEST_CASE("a place into a goal area ends in the goal target, even where no cell centre is in it", "[planners]") {
  // goal_edge: a 0.3 x 0.02 m goal whose only cell centres lie 1 mm inside its lower edge, so none
  // lies in goal_target() (the goal shrunk by 5 mm). The map's placement is then outside the target.
  const Scene scene = load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes/test/goal_edge.yaml");
  const CollisionWorld world(scene);
  const RegraspPlans plans = find_regrasp_plans(world, GraspOptions{}, MapOptions{});
  REQUIRE(plans.found());
  const RegraspMap& map = plans.map;
  const Rect target = goal_target(scene);
  int goal_areas = 0;
  for (int a = 0; a < static_cast<int>(map.areas.size()); ++a) {
    if (!map.areas[static_cast<size_t>(a)].goal) continue;
    ++goal_areas;
    for (int c : map.areas[static_cast<size_t>(a)].cells) CHECK(!target.contains(map.grid.center(c)));
    const int k = static_cast<int>(__builtin_ctzll(map.areas[static_cast<size_t>(a)].signature));
    const Vec2 p = map.placement(a, k, k, &target);
    INFO("area " << a << " placement " << p.transpose());
    CHECK(!target.contains(p));
    CHECK(inside(area_place_region(scene, map, a, p), target));
  }
  CHECK(goal_areas > 0);
}

TEST_CASE("a place into a goal area with a cell centre in the goal is clipped to the goal target", "[planners]") {
  const Scene scene = load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes/maze1.yaml");
  const CollisionWorld world(scene);
  const RegraspPlans plans = find_regrasp_plans(world, GraspOptions{}, MapOptions{});
  REQUIRE(plans.found());
  const Rect target = goal_target(scene);
  const int goal_area = plans.map.area_at(scene.goal.center());
  REQUIRE(goal_area >= 0);
  REQUIRE(plans.map.areas[static_cast<size_t>(goal_area)].goal);
  const Vec2 p = plans.map.placement(goal_area, 0, 0, &target);
  const Rect r = area_place_region(scene, plans.map, goal_area, p);
  CHECK(inside(r, target));
  CHECK(r.contains(p));
  // Outside goal areas the region is the voxel square around p.
  const int start_area = plans.map.start_area;
  REQUIRE(!plans.map.areas[static_cast<size_t>(start_area)].goal);
  const Vec2 q = plans.map.grid.center(plans.map.areas[static_cast<size_t>(start_area)].cells.front());
  const Rect s = area_place_region(scene, plans.map, start_area, q);
  CHECK(s.size().x() == Approx(plans.map.grid.voxel));
  CHECK(s.contains(q));
}

TEST_CASE("rests_in_tree: the object within 1 cm in the same area of a live configuration", "[planners]") {
  const Scene scene = load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes/test/basic.yaml");
  const CollisionWorld world(scene);
  const RegraspPlans plans = find_regrasp_plans(world, GraspOptions{}, MapOptions{});
  const RegraspMap& map = plans.map;
  const Vec2 start = scene.object.start;
  REQUIRE(map.area_at(start) >= 0);
  SearchTree tree({scene.agent_start, start});
  Segment moved;
  moved.success = true;
  Vec2 there = start;  // the cell of the start's area farthest from the start
  for (int c : map.areas[static_cast<size_t>(map.area_at(start))].cells)
    if ((map.grid.center(c) - start).norm() > (there - start).norm()) there = map.grid.center(c);
  REQUIRE((there - start).norm() > 0.05);
  moved.end = {there + Vec2(0.3, 0.0), there};
  const int child = tree.add(0, moved);
  auto at = [&](const Vec2& p) { return Config{scene.agent_start, p}; };
  // 8.5 mm from the start towards the centre of its cell: the same cell, so the same area.
  const Vec2 centre = map.grid.center(map.grid.cell_at(start));
  const Vec2 toward = (centre - start).norm() > 1e-9 ? (centre - start).normalized() : Vec2(1.0, 0.0);
  REQUIRE(map.area_at(start + 0.0085 * toward) == map.area_at(start));
  CHECK(rests_in_tree(map, tree, at(start + 0.0085 * toward)));
  CHECK_FALSE(rests_in_tree(map, tree, at(start + 0.011 * toward)));  // beyond 1 cm of both
  CHECK(rests_in_tree(map, tree, at(there)));  // the child's, whatever the agent
  tree.discard(child);  // the replay refused the way there: no longer a place the search has
  CHECK_FALSE(rests_in_tree(map, tree, at(there)));
  CHECK(rests_in_tree(map, tree, at(start)));  // the root is never discarded
}
