// ObjectReachability against analytic answers: Manhattan distances in an empty arena, components
// split by a wall, and a detour around a wall's end.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "collision/collision_world.h"
#include "core/scene.h"
#include "planners/object_reachability.h"

using namespace regrasp;

namespace {

/// 4 x 4 m arena, 0.15 m disc agent, a 0.2 m cube object; the goal is a small square at (1.5, 1.5).
Scene arena() {
  Scene s;
  s.name = "arena";
  s.bounds = {{-2.0, -2.0}, {2.0, 2.0}};
  s.agent = load_agent_urdf(std::filesystem::path(REGRASP_SOURCE_DIR) / "robots/disc_agent.urdf");
  s.agent_start = {-1.5, -1.5};
  s.object.shape = BoxShape{{0.2, 0.2, 0.2}};
  s.object.start = {0.0, 0.0};
  s.goal = {{1.43, 1.43}, {1.57, 1.57}};  // holds the grid points 1.45, 1.5, 1.55 in x and y
  return s;
}

}  // namespace

TEST_CASE("object reachability: empty arena, the grid distance is the Manhattan distance", "[planners][rndh]") {
  const Scene s = arena();
  const CollisionWorld world(s);
  ObjectReachability r(world, 0.05);
  CHECK(std::isinf(r.distance_to_goal({0.0, 0.0})));  // before distances_to
  r.distances_to(s.goal);
  CHECK(r.component({-1.7, -1.7}) == r.component({1.7, 1.7}));
  CHECK(r.component({-1.7, -1.7}) >= 0);
  // Grid points lie on multiples of 0.05 from the object bounds' corner (-1.9, -1.9); the goal holds the
  // grid points with x, y in [1.45, 1.55]; the distance from a grid point is to the nearest of them.
  for (const Vec2& p : {Vec2(0.0, 0.0), Vec2(-1.5, 1.0), Vec2(1.5, -1.9), Vec2(1.5, 1.5)}) {
    const double dx = std::max(0.0, 1.45 - p.x()) + std::max(0.0, p.x() - 1.55);
    const double dy = std::max(0.0, 1.45 - p.y()) + std::max(0.0, p.y() - 1.55);
    INFO("p = " << p.transpose());
    CHECK(r.distance_to_goal(p) == Approx(dx + dy).margin(1e-9));
  }
}

TEST_CASE("object reachability: a wall across the arena splits it, a gap makes a detour", "[planners][rndh]") {
  Scene s = arena();
  SECTION("closed wall: two components, the far side unreachable") {
    s.obstacles.push_back({BoxShape{{0.1, 4.0, 0.3}}, Pose2{0.0, 0.0, 0.0}});
    const CollisionWorld world(s);
    ObjectReachability r(world, 0.05);
    r.distances_to(s.goal);
    CHECK(r.component({-1.0, 0.0}) != r.component({1.0, 0.0}));
    CHECK(std::isinf(r.distance_to_goal({-1.0, 0.0})));
    CHECK(std::isfinite(r.distance_to_goal({1.0, 0.0})));
    CHECK(r.component({0.0, 0.0}) == -2);  // inside the wall
  }
  SECTION("wall with a gap at the bottom: one component, the distance goes around") {
    s.obstacles.push_back({BoxShape{{0.1, 3.2, 0.3}}, Pose2{0.0, 0.4, 0.0}});  // y in [-1.2, 2.0]
    const CollisionWorld world(s);
    ObjectReachability r(world, 0.05);
    r.distances_to(s.goal);
    CHECK(r.component({-1.0, 1.5}) == r.component({1.0, 1.5}));
    // From (-1, 1.5): down below the wall's end (object half size 0.1: y <= -1.3), across, up.
    const double detour = r.distance_to_goal({-1.0, 1.5});
    CHECK(detour >= (1.5 + 1.3) + 2.45 + (1.45 + 1.3) - 1e-9);
    CHECK(detour <= (1.5 + 1.3) + 2.45 + (1.45 + 1.3) + 0.2);
  }
}
