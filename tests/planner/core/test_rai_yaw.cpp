// rai `.g` agents that turn (joint:transXYPhi, issue 30): a yaw disc with the file's limits and start
// yaw, objects turned by their Q, poseEq goals that fix the yaw (scenes/test/turn_door.g, the sofa
// pattern), and the errors of what cannot be mapped.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "core/scene.h"
#include "input_errors.h"
#include "test_files.h"

using namespace regrasp;
using Catch::Matchers::Contains;

namespace {

/// scenes/test/turn_door.g with its .lgp, `from` replaced by `to`, in a temp folder; returns the .g.
std::filesystem::path door(const test::TempDir& dir, const std::string& from = "", const std::string& to = "") {
  std::string g = test::read_text(test::source("scenes/test/turn_door.g"));
  if (!from.empty()) g = test::replaced(g, from, to);
  dir.write("door.lgp", test::read_text(test::source("scenes/test/turn_door.lgp")));
  return dir.write("door.g", g);
}

/// The load error of turn_door.g with `from` replaced by `to`.
std::string door_error(const std::string& from, const std::string& to) {
  test::TempDir dir;
  return test::scene_error(door(dir, from, to));
}

}  // namespace

TEST_CASE("a transXYPhi disc is a yaw agent with the file's limits, and poseEq fixes the goal's yaw", "[rai][yaw]") {
  const Scene s = load_scene(test::source("scenes/test/turn_door.g"));
  REQUIRE(s.agent.yaw);
  CHECK(s.agent.yaw->name == "yaw");
  CHECK_FALSE(s.agent.yaw->continuous);
  CHECK(s.agent.yaw->lower == Approx(-4.0));  // limits [-1 -1 -4 1 1 4], started at yaw 0
  CHECK(s.agent.yaw->upper == Approx(4.0));
  CHECK(s.agent.radius == Approx(0.1));
  CHECK(s.agent.joint_limits.lo.x() == Approx(-1.0));
  CHECK(s.agent.joint_limits.hi.y() == Approx(1.0));
  CHECK(s.agent_start.x() == Approx(-0.5));
  CHECK_THAT(s.agent.urdf_text, Contains("<joint name=\"yaw\" type=\"revolute\">"));
  // (poseEq goal obj): the goal frame's centre +- 1 cm, and its yaw (d(90 0 0 1)) within 0.05 rad.
  REQUIRE(s.goal_yaw);
  CHECK(s.goal_yaw->yaw == Approx(M_PI / 2));
  CHECK(s.goal_yaw->tolerance == Approx(0.05));
  CHECK(s.goal.center().x() == Approx(0.0).margin(1e-12));
  CHECK(s.goal.center().y() == Approx(0.5));
  CHECK(s.object.yaw == 0.0);
  CHECK(std::holds_alternative<BoxShape>(s.object.shape));
  // The box starts across the doorway, so the goal asks for a turn.
  REQUIRE(goal_yaw_unreachable(s));
  CHECK_THAT(*goal_yaw_unreachable(s), Contains("needs a turn of 1.5708 rad"));
}

TEST_CASE("the transXYPhi agent's start yaw is the URDF's yaw 0: its limits are shifted by it", "[rai][yaw]") {
  test::TempDir dir;
  const Scene s = load_scene(door(dir, "Q:[-0.5 -0.6 0], logical", "Q:<t(-0.5 -0.6 0) r(0.5 0 0 1)>, logical"));
  REQUIRE(s.agent.yaw);
  CHECK(s.agent.yaw->lower == Approx(-4.5));
  CHECK(s.agent.yaw->upper == Approx(3.5));
  CHECK(s.agent_start.y() == Approx(-0.6));
  // Without limits the bounds limit the centre and the yaw joint is continuous.
  test::TempDir free;
  const Scene c = load_scene(door(free, "limits:[-1 -1 -4 1 1 4], ", ""));
  REQUIRE(c.agent.yaw);
  CHECK(c.agent.yaw->continuous);
  CHECK_THAT(c.agent.urdf_text, Contains("<joint name=\"yaw\" type=\"continuous\">"));
  // The older dialect's order [xlo xhi ylo yhi philo phihi] (logical:{ gripper }, a goal frame, no .lgp).
  test::TempDir old;
  std::string g = test::read_text(test::source("scenes/test/turn_door.g"));
  g = test::replaced(g, "limits:[-1 -1 -4 1 1 4]", "limits:[-0.9 0.8 -0.7 0.6 -1 2]");
  g = test::replaced(g, "logical:{ is_gripper }", "logical:{ gripper }");
  g = test::replaced(g, "logical:{ is_place }", "logical:{ table }");
  g = test::replaced(g, "obj (table) { joint:rigid,", "obj (table) { joint:rigid, logical:{ object },");
  g = test::replaced(g, ", logical:{ is_pose }", "");
  const Scene o = load_scene(old.write("old.g", g));
  REQUIRE(o.agent.yaw);
  CHECK(o.agent.joint_limits.lo.x() == Approx(-0.9));
  CHECK(o.agent.joint_limits.hi.x() == Approx(0.8));
  CHECK(o.agent.joint_limits.lo.y() == Approx(-0.7));
  CHECK(o.agent.joint_limits.hi.y() == Approx(0.6));
  CHECK(o.agent.yaw->lower == Approx(-1.0));
  CHECK(o.agent.yaw->upper == Approx(2.0));
  CHECK_FALSE(o.goal_yaw);  // a goal frame without a .lgp: its footprint's rectangle, as before
}

TEST_CASE("with a transXY agent a poseEq goal asks positions only, as before", "[rai][yaw]") {
  test::TempDir dir;
  const Scene s = load_scene(door(dir, "joint:transXYPhi, limits:[-1 -1 -4 1 1 4]", "joint:transXY, limits:[-1 -1 1 1]"));
  CHECK_FALSE(s.agent.yaw);
  CHECK_FALSE(s.goal_yaw);
  CHECK(s.goal.size().x() == Approx(0.02));
}

TEST_CASE("an object turned by its Q starts turned", "[rai][yaw]") {
  test::TempDir dir;
  const Scene s = load_scene(door(dir, "Q:[0 -0.5 .1] }", "Q:<t(0 -0.5 .1) d(30 0 0 1)> }"));
  CHECK(s.object.yaw == Approx(M_PI / 6));
  const auto* c = std::get_if<CompoundShape>(&s.object.shape);  // turned into world axes, as turned() does
  REQUIRE(c);
  REQUIRE(c->parts.size() == 1);
  CHECK(c->parts[0].pose.yaw == Approx(M_PI / 6));
  // A quaternion [x y z qw qx qy qz] about z turns it too: 180 degrees.
  test::TempDir q;
  const Scene h = load_scene(door(q, "Q:[0 -0.5 .1] }", "Q:[0 -0.5 .1 0 0 0 1] }"));
  CHECK(std::abs(h.object.yaw) == Approx(M_PI));
}

TEST_CASE("transXYPhi files that cannot be mapped name the file, frame, key and fix", "[rai][yaw][errors]") {
  // A tilted object.
  CHECK_THAT(door_error("Q:[0 -0.5 .1] }", "Q:<t(0 -0.5 .1) d(30 1 0 0)> }"),
             Contains("door.g:10: obj.Q: the frame is tilted: its z axis leans 30 deg from the world's"));
  CHECK_THAT(door_error("Q:[0 -0.5 .1] }", "Q:<t(0 -0.5 .1) d(30 1 0 0)> }"), Contains("turn it and its parents about z only"));
  // Limits of the wrong length, an empty yaw range, a start yaw outside them.
  CHECK_THAT(door_error("limits:[-1 -1 -4 1 1 4]", "limits:[-1 -1 1 1]"),
             Contains("door.g:8: agent.limits: found a list of 4 numbers, expected 6 numbers; write limits:[-4 -4 -3.14 4 4 3.14] "
                      "(xlo ylo philo xhi yhi phihi, m and rad"));
  CHECK_THAT(door_error("limits:[-1 -1 -4 1 1 4]", "limits:[-1 -1 2 1 1 1]"),
             Contains("agent.limits: found a list of 6 numbers, an empty range of the agent's yaw (philo 2 >= phihi 1)"));
  CHECK_THAT(door_error("limits:[-1 -1 -4 1 1 4]", "limits:[-1 -1 0.5 1 1 1]"),
             Contains("agent.limits: the agent's start yaw 0 rad (its Q) is outside its yaw limits [0.5, 1]; widen"));
  // A turning agent without a colliding shape.
  CHECK_THAT(door_error("size:[.1 .1 .01], contact:1,", "size:[.1 .1 .01], contact:0,"),
             Contains("door.g:8: agent.contact: the agent has no colliding shape; give it"));
  // A transXYPhi joint on a frame that is not the agent.
  CHECK_THAT(door_error("obj (table) { joint:rigid,", "obj (table) { joint:transXYPhi,"),
             Contains("door.g:10: obj.joint: a transXYPhi joint on a frame that is not the agent"));
}

TEST_CASE("with a turning agent only the first .lgp term may be a poseEq (the target's yaw)", "[rai][yaw][errors]") {
  test::TempDir dir;
  std::string g = test::read_text(test::source("scenes/test/turn_door.g"));
  g += "obj2 (table) { joint:rigid, shape:ssBox, size:[.15 .15 .1 .01], contact:1, Q:[0.6 -0.6 .1] }\n"
       "place (table_base) { shape:ssBox, size:[.3 .3 .1 .005], contact:0, Q:[0.6 0.6 0], logical:{ is_place } }\n";
  const auto file = dir.write("two.g", g);
  dir.write("two.lgp", "terminal: \"(on place obj2) (poseEq goal obj)\"\n");
  try {
    (void)load_scene(file);
    FAIL("loaded");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Contains("two.lgp:1: terminal: (poseEq goal obj): with an agent that turns"));
    CHECK_THAT(std::string(e.what()), Contains("put this term first in the terminal"));
  }
  dir.write("two.lgp", "terminal: \"(poseEq goal obj) (on place obj2)\"\n");
  const Scene s = load_scene(file);
  REQUIRE(s.goal_yaw);
  CHECK(s.object.name == "obj");
  CHECK(s.goals.size() == 2);
}

TEST_CASE("a transXYPhi agent of an ssBox, or of shapes moving with it, is the agent's body", "[rai][yaw][body]") {
  test::TempDir dir;
  const Scene box = load_scene(door(dir, "shape:ssCylinder, size:[.1 .1 .01]", "shape:ssBox, size:[.3 .1 .1 .01]"));
  REQUIRE(box.agent.body);
  const auto* one = std::get_if<BoxShape>(&*box.agent.body);  // one box centred on the frame, unturned
  REQUIRE(one);
  CHECK(one->size.x() == Approx(0.3));
  CHECK(box.agent.radius == Approx(0.5 * std::hypot(0.3, 0.1)));
  REQUIRE(box.agent.yaw);
  // A hand: the agent's own box (the palm) and two fingers below it, turned with its Q by 90 degrees.
  test::TempDir hand_dir;
  std::string g = test::read_text(door(hand_dir, "shape:ssCylinder, size:[.1 .1 .01], contact:1,\n  Q:[-0.5 -0.6 0],",
                                       "shape:ssBox, size:[.04 .2 .1 .01], contact:1,\n  Q:<t(-0.5 -0.6 0) d(90 0 0 1)>,"));
  g += "finger_l (agent) { shape:ssBox, size:[.1 .02 .1 .005], contact:1, Q:[.07 .07 0] }\n"
       "finger_r (agent) { shape:ssBox, size:[.1 .02 .1 .005], contact:1, Q:[.07 -.07 0] }\n";
  const Scene hand = load_scene(hand_dir.write("door.g", g));
  const auto* three = hand.agent.body ? std::get_if<CompoundShape>(&*hand.agent.body) : nullptr;
  REQUIRE(three);
  REQUIRE(three->parts.size() == 3);
  // In world axes at the URDF's yaw 0 (the agent's Q): the fingers point along +y.
  CHECK(three->parts[1].pose.x == Approx(-0.07).margin(1e-9));
  CHECK(three->parts[1].pose.y == Approx(0.07).margin(1e-9));
  CHECK(three->parts[1].pose.yaw == Approx(M_PI / 2));
}
