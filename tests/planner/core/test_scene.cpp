// Loading valid scenes: the test scenes, the public puzzles, and the derived centre bounds.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include "core/scene.h"
#include "test_files.h"

using namespace regrasp;
using Catch::Matchers::Contains;

TEST_CASE("basic test scene loads with every field", "[scene]") {
  const Scene s = load_scene(test::source("scenes/test/basic.yaml"));
  CHECK(s.name == "basic");
  CHECK(s.bounds.lo == Vec2(-1.0, -1.0));
  CHECK(s.bounds.hi == Vec2(1.0, 1.0));
  CHECK(s.agent.radius == Approx(0.15));
  CHECK(s.agent_start == Vec2(-0.6, -0.6));
  const auto* cyl = std::get_if<CylinderShape>(&s.object.shape);
  REQUIRE(cyl);
  CHECK(cyl->radius == Approx(0.1));
  CHECK(cyl->height == Approx(0.1));
  CHECK(s.object.start == Vec2(0.0, -0.5));
  CHECK(s.object.mass == Approx(0.3));
  CHECK(s.goal.lo.x() == Approx(0.4));
  CHECK(s.goal.hi.y() == Approx(0.7));
  REQUIRE(s.obstacles.size() == 3);
  const auto* wall = std::get_if<BoxShape>(&s.obstacles[0].shape);
  REQUIRE(wall);
  CHECK(wall->size.x() == Approx(1.2));
  CHECK(s.obstacles[0].pose.x == Approx(-0.4));
  CHECK(s.obstacles[0].pose.yaw == 0.0);
  CHECK(std::holds_alternative<CylinderShape>(s.obstacles[2].shape));
}

TEST_CASE("mesh test scene loads STL (mm, scaled) and OBJ (two parts) obstacles", "[scene][mesh]") {
  const Scene s = load_scene(test::source("scenes/test/mesh_obstacle.yaml"));
  REQUIRE(s.obstacles.size() == 4);
  const auto* rock = std::get_if<MeshShape>(&s.obstacles[0].shape);
  REQUIRE(rock);
  CHECK(rock->scale == Approx(0.001));
  CHECK(rock->file.filename() == "rock.stl");
  CHECK(s.obstacles[0].pose.yaw == Approx(0.5));
  CHECK(height(s.obstacles[0].shape) == Approx(0.2));
  const auto* ell = std::get_if<MeshShape>(&s.obstacles[1].shape);
  REQUIRE(ell);
  CHECK(ell->parts.size() == 2);
  CHECK(ell->scale == 1.0);
  CHECK(s.object.mass == Approx(0.5));  // default
}

TEST_CASE("centre bounds: bounds shrunk by the radius and half extents, cut by joint limits", "[scene]") {
  Scene s = load_scene(test::source("scenes/test/basic.yaml"));
  Rect a = s.agent_center_bounds();
  CHECK(a.lo.x() == Approx(-0.85));
  CHECK(a.hi.y() == Approx(0.85));
  s.agent.joint_limits = {{-0.5, -2.0}, {2.0, 0.3}};
  a = s.agent_center_bounds();
  CHECK(a.lo.x() == Approx(-0.5));
  CHECK(a.hi.x() == Approx(0.85));
  CHECK(a.lo.y() == Approx(-0.85));
  CHECK(a.hi.y() == Approx(0.3));
  Rect o = s.object_center_bounds();  // cylinder r 0.1
  CHECK(o.lo.x() == Approx(-0.9));
  CHECK(o.hi.y() == Approx(0.9));
  s.object.shape = BoxShape{Vec3(0.9, 0.1, 0.1)};
  o = s.object_center_bounds();
  CHECK(o.lo.x() == Approx(-0.55));
  CHECK(o.hi.x() == Approx(0.55));
  CHECK(o.lo.y() == Approx(-0.95));
  CHECK(o.hi.y() == Approx(0.95));
}

TEST_CASE("named scenes in scenes/ load when present", "[scene]") {
  for (const char* name : {"cage_small", "cage", "tunnel", "maze1", "maze2", "maze3"}) {
    const auto path = test::source(std::string("scenes/") + name + ".yaml");
    if (!std::filesystem::exists(path)) continue;
    INFO("scene " << path);
    const Scene s = load_scene(path);
    CHECK(s.name == name);
  }
}

TEST_CASE("absolute robot paths are used as they are", "[scene]") {
  test::TempDir dir;
  const auto file = dir.write("abs.yaml", "name: abs\nbounds: [-1, -1, 1, 1]\nrobot: " +
                                              test::source("robots/disc_agent_r20.urdf").string() +
                                              "\nagent_start: [-0.5, -0.5]\n"
                                              "object: {shape: {box: [0.2, 0.2, 0.2]}, start: [0.3, 0.3]}\n"
                                              "goal: {center: [0.5, -0.5], size: [0.2, 0.2]}\n");
  const Scene s = load_scene(file);
  CHECK(s.agent.radius == Approx(0.2));
  CHECK(s.obstacles.empty());
  CHECK(s.file == file);
}
