// rai `.g` files: the parser's subset, the mapping to a Scene (tests/data/rai/, written after the
// published puzzles' constructs), and errors naming the file, the line and the key.
#include <catch2/catch.hpp>
#include <sstream>
#include <utility>
#include <vector>

#include "core/rai_g.h"
#include "core/scene.h"
#include "input_errors.h"
#include "test_files.h"

using namespace regrasp;
using Catch::Matchers::Contains;

namespace {

/// A world on tests/data/rai/base.g (copied beside it): agent, goal, target, and `extra` frames.
std::string world(const std::string& extra) {
  return "Include 'base.g'\n"                                                                          // 1
         "egoJoint(world){ Q:[0 0 0.1] }\n"                                                            // 2
         "ego(egoJoint) { shape:ssCylinder, Q:[-0.6 -0.6 0], size:[.2 .15 .02], logical:{gripper},\n"  // 3
         "  joint:transXY, contact: 1 }\n"                                                             // 4
         "goal (floor){ shape:ssBox, Q:<t(0.6 0.6 .0)>, size:[0.2 0.2 .1 .005], contact:0 }\n"         // 5
         "obj(floor) { shape:ssBox, Q:[0.5 -0.5 .15], size:[.2 .2 .2 .02], logical={ object },\n"      // 6
         "  joint:rigid, contact: 1 }\n" +                                                             // 7
         extra;                                                                                        // 8...
}

/// A temp folder holding tests/data/rai/base.g and `text` as t.g; returns the path of t.g.
std::filesystem::path write_world(const test::TempDir& dir, const std::string& text) {
  dir.write("base.g", test::read_text(test::source("tests/data/rai/base.g")));
  return dir.write("t.g", text);
}

/// load_scene's error for the world `text` (fails if it loads).
std::string error_of(const std::string& text) {
  test::TempDir dir;
  return test::scene_error(write_world(dir, text));
}

Scene load_text(const std::string& text) {
  test::TempDir dir;
  return load_scene(write_world(dir, text));
}

}  // namespace

TEST_CASE("a rai world with blockers becomes a scene with movables", "[rai][scene]") {
  const Scene s = load_scene(test::source("tests/data/rai/blocks.g"));
  CHECK(s.name == "blocks");
  CHECK(s.bounds.lo.x() == Approx(-1.05));
  CHECK(s.bounds.hi.y() == Approx(1.05));
  CHECK(s.agent.radius == Approx(0.15));
  CHECK(s.agent_start.x() == Approx(-0.6));
  CHECK(s.agent_start.y() == Approx(-0.7));
  CHECK(s.agent.joint_limits.lo.x() == Approx(-1.2));  // egoJoint at -0.2 plus limits [-1, 1]
  CHECK(s.agent.joint_limits.hi.y() == Approx(0.8));
  CHECK(s.object.name == "obj");
  CHECK(s.object.start.x() == Approx(0.3));
  CHECK(s.object.start.y() == Approx(-0.5));
  REQUIRE(std::holds_alternative<BoxShape>(s.object.shape));
  CHECK(std::get<BoxShape>(s.object.shape).size.x() == Approx(0.2));  // ssBox: the full size, rounding dropped
  CHECK(s.goal.lo.x() == Approx(0.5));
  CHECK(s.goal.hi.x() == Approx(0.7));
  CHECK(s.goal.lo.y() == Approx(0.45));  // size 0.2 x 0.3
  CHECK(s.goal.hi.y() == Approx(0.75));
  REQUIRE(s.movables.size() == 2);
  CHECK(s.movables[0].name == "obj1");
  CHECK(s.movables[0].start.x() == Approx(-0.5));
  CHECK(s.movables[1].name == "obj2");  // type:ssBox and a Q text, under a joint frame
  CHECK(s.movables[1].start.y() == Approx(0.4));
  CHECK(std::get<BoxShape>(s.movables[1].shape).size.y() == Approx(0.4));
  // 4 outer walls, wall1 (joint:rigid but no object role: static), post (turned 90 degrees), pillar.
  REQUIRE(s.obstacles.size() == 7);
  CHECK(s.obstacles[4].name == "wall1");
  CHECK(s.obstacles[5].name == "post");
  CHECK(s.obstacles[5].pose.yaw == Approx(M_PI / 2));
  CHECK(s.obstacles[5].pose.x == Approx(-0.6));
  CHECK(s.obstacles[6].name == "pillar");
  REQUIRE(std::holds_alternative<CylinderShape>(s.obstacles[6].shape));
  CHECK(std::get<CylinderShape>(s.obstacles[6].shape).radius == Approx(0.05));
  CHECK(std::get<CylinderShape>(s.obstacles[6].shape).height == Approx(0.4));
  for (const auto& o : s.obstacles) CHECK(o.movable.empty());
}

TEST_CASE("a movable of a frame and its children is a compound about the frame origin", "[rai][scene]") {
  const Scene s = load_scene(test::source("tests/data/rai/lock.g"));
  CHECK(s.object.start.x() == Approx(-0.6));  // Q of 7 numbers with qw = -1
  CHECK(s.object.start.y() == Approx(0.6));
  CHECK(s.goal.center().x() == Approx(0.7));
  CHECK(s.obstacles.size() == 4);
  REQUIRE(s.movables.size() == 1);
  const MovableObject& l = s.movables[0];
  CHECK(l.name == "objL");
  CHECK(l.start.x() == Approx(-0.2));
  CHECK(l.start.y() == Approx(-0.4));
  const auto* c = std::get_if<CompoundShape>(&l.shape);
  REQUIRE(c);
  REQUIRE(c->parts.size() == 3);
  CHECK(c->parts[0].pose.position().norm() == Approx(0.0).margin(1e-12));
  CHECK(c->parts[1].pose.x == Approx(0.4));
  CHECK(c->parts[1].pose.y == Approx(0.3));
  CHECK(c->parts[2].pose.y == Approx(0.1));  // pose as a text of 7 numbers
  CHECK(std::get<BoxShape>(c->parts[1].shape).size.x() == Approx(0.6));
  CHECK(circumradius(l.shape) == Approx(std::hypot(0.7, 0.4)));
}

TEST_CASE("the rai agent is a 2-DoF disc URDF built in memory", "[rai][scene][urdf]") {
  const auto file = test::source("tests/data/rai/blocks.g");
  const Scene s = load_scene(file);
  CHECK(s.agent.urdf == file);
  CHECK(s.agent.name == "ego");
  CHECK(s.agent.height == Approx(0.2));
  CHECK(s.agent.mass == Approx(1.5));
  CHECK(s.agent.max_velocity == Approx(2.0));
  CHECK(s.agent.max_effort == Approx(100.0));
  REQUIRE_THAT(s.agent.urdf_text, Contains("<cylinder radius=\"0.14999999999999999\""));
  const AgentModel again = load_agent_urdf_text(s.agent.urdf_text, "again");  // what the replay reads
  CHECK(again.radius == s.agent.radius);
  CHECK(again.joint_limits.lo == s.agent.joint_limits.lo);
  CHECK(again.joint_limits.hi == s.agent.joint_limits.hi);
  // No limits on the joint: the bounds limit the agent.
  const Scene t = load_text(world(""));
  CHECK(t.agent.joint_limits.lo.x() == Approx(-1.05));
  CHECK(t.movables.empty());
}

TEST_CASE("the .g parser reads the published files' syntax", "[rai]") {
  const auto items = rai::parse_g(
      "# comment\n"
      "a { x:1, y=-.5 z:[1, 2 3] w:[] f, g:'t(1 2 3)' h:<t(0 0 1) d(90 0 0 1)> i:\"q\" k:{ one two } }\n"
      "b (a) { s:word  c: 1 friction:10 color:[1 1 1]], n:6.12323e-17 }\n",
      "mem.g");
  REQUIRE(items.size() == 2);
  const auto& a = items[0].value.items;
  REQUIRE(a.size() == 9);
  CHECK(a[0].value.number == 1.0);
  CHECK(a[1].value.number == -0.5);  // '=' for ':'
  CHECK(a[2].value.numbers == std::vector<double>{1, 2, 3});
  CHECK(a[3].value.numbers.empty());
  CHECK(a[4].value.kind == rai::Value::Kind::kFlag);
  CHECK(a[5].value.text == "t(1 2 3)");
  CHECK(a[6].value.text == "t(0 0 1) d(90 0 0 1)");
  CHECK(a[7].value.text == "q");
  REQUIRE(a[8].value.items.size() == 2);
  CHECK(a[8].value.items[1].key == "two");
  CHECK(items[1].parent == "a");
  CHECK(items[1].line == 3);
  const auto& b = items[1].value.items;
  REQUIRE(b.size() == 5);  // `]]` closes the colour once
  CHECK(b[0].value.text == "word");
  CHECK(b[3].value.numbers.size() == 3);
  CHECK(b[4].value.number == Approx(6.12323e-17));
}

/// Each case: frames added to world() (from line 8) and a part of the error they give.
void check_errors(const std::vector<std::pair<std::string, std::string>>& cases) {
  for (const auto& [frames, expected] : cases) {
    INFO(frames);
    CHECK_THAT(error_of(world(frames)), Contains(expected));
  }
}

TEST_CASE("unsupported .g constructs name the file, the line and the key", "[rai][errors]") {
  check_errors({
      {"arm (world) { joint:hingeZ, shape:ssBox, size:[.1 .1 .1 0], contact:1 }\n",
       "t.g:8: arm.joint: found the word 'hingeZ', an unsupported joint"},
      {"ball (world) { shape:sphere, size:[.1], contact:1 }\n",
       "t.g:8: ball.shape: found the word 'sphere', an unsupported shape; use ssBox, box"},
      {"cam (world) { shape:camera, contact:1 }\n",
       "cam.shape: found the word 'camera', an unsupported shape for a frame with contact"},
      {"w (world) {\n shape:ssBox, size:[.1 .1 .1 0], mesh:'w.stl' }\n", "t.g:9: w.mesh: unsupported key 'mesh'"},
      {"w (world) { shape:ssBox, Q:<E(0 0 1)>, size:[.1 .1 .1 0], contact:1 }\n",
       "t.g:8: w.Q: unsupported transformation 'E'"},
      {"w (world) { shape:ssBox, Q:<t(0 0.5 0) d(90 1 0 0)>, size:[.1 .1 .1 0], contact:1 }\n",
       "t.g:8: w.Q: the frame is tilted"},
      {"w (world) { shape:ssBox, size:[.1 .1 .1 0], logical:{ goal } }\n", "t.g:8: w.logical: unsupported role 'goal'"},
      {"w (world) { shape:ssBox, size:[.1 .1 .1], contact:1 }\n",
       "t.g:8: w.size: found a list of 3 numbers, expected 4 numbers; write size:[sx sy sz r]"},
      {"Quit\n", "t.g:8: Quit: found no value at the top level"},
      {"sub (obj) { joint:rigid, shape:ssBox, size:[.1 .1 .1 0], contact:1, logical:{ object } }\n",
       "t.g:8: sub.joint: a joint inside the movable 'obj'"},
      {"arm (ego) { shape:ssBox, Q:[0.2 0 0], size:[.1 .1 .1 0], contact:1 }\n",
       "t.g:8: arm.shape: a colliding shape attached to the agent"},
  });
}

TEST_CASE("malformed .g files name the line", "[rai][errors]") {
  check_errors({
      {"w (world) { shape:ssBox\n", "the file ends inside a { } block"},
      {"w (world) { size:[.1 x] }\n", "t.g:8: size: found 'x' in a list"},
      {"w (world) { Q:\"t(0 0 0) }\n", "t.g:8: Q: the file ends inside a text"},
      {"w (world) { c:1e999 }\n", "t.g:8: c: found '1e999', not a finite number"},
      {"}\n", "t.g:8: found '}' without an opening '{'"},
      {"w (nowhere) { shape:ssBox, size:[.1 .1 .1 0], contact:1 }\n",
       "t.g:8: w: the parent frame 'nowhere' is not defined"},
      {"a (b) { }\nb (a) { }\n", "the frame is its own ancestor"},
  });
  CHECK_THAT(error_of("Include 'nope.g'\n"), Contains("t.g:1: Include: file 'nope.g' not found"));
  CHECK_THAT(error_of("Include 't.g'\n"), Contains("Includes nest deeper than 16 files"));
}

TEST_CASE("a .g world without a role or with a bad one says what is missing", "[rai][errors]") {
  CHECK_THAT(error_of("Include 'base.g'\n"), Contains("t.g: gripper: no frame has logical:{ gripper }"));
  std::string no_goal = world("");
  no_goal.replace(no_goal.find("goal (floor)"), 4, "gaol");
  CHECK_THAT(error_of(no_goal), Contains("t.g: goal: no frame is named 'goal'"));
  std::string two = world(
      "obj1 (floor) { shape:ssBox, Q:[0 0.5 .15], size:[.2 .2 .2 .02], logical:{ object }, "
      "joint:rigid, contact:1 }\n");
  two.replace(two.find("obj(floor)"), 3, "objX");
  CHECK_THAT(error_of(two), Contains("t.g: obj: no movable is named 'obj' (the target) among 2 movables"));
  std::string rotating = world("");  // an agent that turns, without limits: a continuous yaw joint (test_rai_yaw.cpp)
  rotating.replace(rotating.find("transXY"), 7, "transXYPhi");
  test::TempDir dir;
  const Scene turning = load_scene(write_world(dir, rotating));
  REQUIRE(turning.agent.yaw);
  CHECK(turning.agent.yaw->continuous);
  std::string box_agent = rotating;  // a box that turns: the agent's body (a 2-DoF agent stays a disc)
  box_agent.replace(box_agent.find("shape:ssCylinder"), 16, "shape:box");
  std::string flat_box = world("");
  flat_box.replace(flat_box.find("shape:ssCylinder"), 16, "shape:box");
  CHECK_THAT(error_of(flat_box), Contains("t.g:3: ego.shape: the agent must be a colliding cylinder; write "
                                          "shape:ssCylinder, size:[h r c], contact:1 (a box or several shapes need "
                                          "joint:transXYPhi)"));
  test::TempDir boxed;
  CHECK_FALSE(load_scene(write_world(boxed, box_agent)).agent.round());
  CHECK_THAT(error_of(world("goal (floor){ shape:ssBox, size:[0.2 0.2 .1 .005] }\n")),
             Contains("a second frame of this name (the first is at"));
}

TEST_CASE("the scene checks name the frame and key of a .g world", "[rai][errors]") {
  const std::string blocker =
      "obj1 (floor) { shape:ssBox, Q:[%s .15], size:[.4 .2 .2 .02], logical:{ object }, "
      "joint:rigid, contact:1 }\n";
  auto at = [&](const std::string& xy) {
    std::string s = blocker;
    return s.replace(s.find("%s"), 2, xy);
  };
  CHECK_THAT(error_of(world(at("0.5 -0.4"))),
             Contains("t.g:8: obj1.Q (movables[0].start): the movable 'obj1' at (0.5, -0.4) overlaps the object 'obj' "
                      "at (0.5, -0.5); move the Q of frame 'obj1' or the Q of frame 'obj' apart"));
  CHECK_THAT(
      error_of(world(at("0.8 0"))),
      Contains("obj1.Q (movables[0].start): the movable 'obj1' at (0.8, 0) starts in collision with frame "
               "'outwall_back' (box 0.10 x 2.10 x 0.40 m at (1, 0)); move the Q of frame 'obj1' or that obstacle"));
  CHECK_THAT(error_of(world(at("0.2 1.0"))),
             Contains("obj1.Q (movables[0].start): the movable 'obj1' centre (0.2, 1) is outside"));
  CHECK_THAT(error_of(world(at("-0.5 -0.5"))), Contains("overlaps the agent disc (radius 0.15 m) at (-0.6, -0.6)"));
  // Two frames of one name are fine (SeGMan's files repeat camera_gl), two movables of one name not.
  const std::string twice = at("0 0.5") + at("0 -0.5");
  CHECK_THAT(error_of(world(twice)), Contains("t.g:9: obj1 (movables[1].name): 'obj1' is the name of movables[0] too"));
  CHECK_NOTHROW(load_text(world("cam (world) { shape:camera }\ncam (world) { shape:camera }\n")));
}

TEST_CASE("the scene name comes from the file name", "[rai][scene]") {
  test::TempDir dir;
  write_world(dir, "");
  CHECK(load_scene(dir.write("P1 Two.Blocks.g", world(""))).name == "p1_two_blocks");
}

TEST_CASE("a chain of 20,000 nested frames loads (poses are found without recursion)", "[rai][limits]") {
  std::ostringstream chain;
  chain << "c0 (world) { Q:[0 0 0] }\n";
  for (int i = 1; i < 20000; ++i) chain << 'c' << i << " (c" << i - 1 << ") { }\n";
  chain << "post (c19999) { shape:ssCylinder, Q:[0 0.5 0], size:[.2 .05 0], contact:1 }\n";
  const Scene s = load_text(world(chain.str()));
  REQUIRE(s.obstacles.size() == 5);
  CHECK(s.obstacles[4].pose.y == Approx(0.5));
}

TEST_CASE("frames are counted as Includes are read: a file including 30,000 frames 4 times is refused",
          "[rai][limits]") {
  // 128 Includes of such a file were read whole (25 s, 4.4 GB) before the scene refused the frames;
  // the reader stops within the fourth copy now, naming the line of the frame past the limit.
  test::TempDir dir;
  std::ostringstream many;
  for (int i = 0; i < 30000; ++i) many << 'f' << i << " { }\n";
  dir.write("many.g", many.str());
  const auto main = dir.write("main.g", "Include 'many.g'\nInclude 'many.g'\nInclude 'many.g'\nInclude 'many.g'\n");
  REQUIRE_THROWS_WITH(rai::read_g_file(main), Contains("many.g:10001: f10000: more than 100000 frames, counted over "
                                                       "the file and its Includes; merge walls"));
  CHECK(test::scene_error(main).find("more than 100000 frames") != std::string::npos);
  // Three copies (90,000 frames) are read whole.
  CHECK(rai::read_g_file(dir.write("three.g", "Include 'many.g'\nInclude 'many.g'\nInclude 'many.g'\n")).size() ==
        90000);
}

TEST_CASE("poses composed through parent chains keep the 1e4 m coordinate limit", "[rai][limits]") {
  // Each Q is within [-1e4, 1e4]; the chain puts the post at x = 18,000 m (a world moved to (1e6, 1e6)
  // loaded, mapped the same and ended exhausted).
  const std::string e = error_of(world("far (floor) { Q:[9000 0 0] }\n"
                                       "post (far) { shape:ssCylinder, Q:[9000 0.5 0], size:[.2 .05 0], contact:1 }\n"));
  CHECK_THAT(e, Contains("t.g:9: post.Q: its pose composed through its parents lies at (18000, 0.5), outside "
                         "[-1e4, 1e4]; move it or its parents nearer the origin"));
  CHECK_NOTHROW(load_text(world("near (floor) { Q:[4000 0 0] }\n"
                                "post (near) { shape:ssCylinder, Q:[-3999.5 0.5 0], size:[.2 .05 0], contact:1 }\n")));
}

TEST_CASE("a movable of more than 256 colliding shapes is refused, as a YAML compound is", "[rai][limits]") {
  std::ostringstream parts;
  parts << "blk (floor) { shape:ssBox, Q:[-0.5 0.5 .1], size:[.02 .02 .1 .001], logical={ object }, joint:rigid, "
           "contact:1 }\n";
  for (int i = 0; i < 256; ++i)
    parts << "blk" << i << " (blk) { shape:ssBox, Q:[0 " << 0.001 * (i + 1) << " 0], size:[.02 .02 .1 .001], contact:1 }\n";
  const std::string e = error_of(world(parts.str()));
  CHECK_THAT(e, Contains("blk: more than 256 colliding shapes move with the movable; merge them into fewer"));
}
