// Several targets (DESIGN.md 2b): YAML `goals:`, a rai `.g` with a `.lgp` beside it, the
// 23-lgp-benchmarks roles, and their bad input (exit 2 messages naming file, key and fix).
#include <array>
#include <catch2/catch.hpp>
#include <vector>

#include "core/scene.h"
#include "input_errors.h"
#include "test_files.h"

using namespace regrasp;
using Catch::Matchers::Contains;

namespace {

/// The base scene of input_errors.h with a movable `bar` and `goals:` instead of `goal:`.
std::string two_goals() {
  return test::replaced(test::base_scene_yaml(), "goal: {center: [0.5, 0.6], size: [0.2, 0.2]}\n",
                        "goals:\n"
                        "  - {object: bar, center: [0.5, 0.6], size: [0.3, 0.2]}\n"  // line 9
                        "  - {object: object, center: [-0.5, 0.6], size: [0.5, 0.2]}\n") +
         "movables:\n"
         "  - {name: bar, shape: {box: [0.4, 0.1, 0.2]}, start: [0.5, 0.3]}\n";
}

std::string yaml_error(const std::string& text) {
  test::TempDir dir;
  return test::scene_error(dir.write("scene.yaml", text));
}

/// tests/data/rai/pocket.g copied to a temp folder with `lgp` as its .lgp (none if empty) and the
/// replacements `edits` applied to the .g.
std::filesystem::path pocket(const test::TempDir& dir, const std::string& lgp,
                             const std::vector<std::pair<std::string, std::string>>& edits = {}) {
  std::string g = test::read_text(test::source("tests/data/rai/pocket.g"));
  for (const auto& [from, to] : edits) g = test::replaced(g, from, to);
  if (!lgp.empty()) dir.write("pocket.lgp", lgp);
  return dir.write("pocket.g", g);
}

}  // namespace

TEST_CASE("YAML goals: several targets, the first becomes the target", "[scene][goals]") {
  test::TempDir dir;
  const Scene s = load_scene(dir.write("scene.yaml", two_goals()));
  REQUIRE(s.goals.size() == 2);
  CHECK(s.object.name == "bar");  // the first goal's object
  CHECK(s.object.start.x() == Approx(0.5));
  REQUIRE(s.movables.size() == 1);
  CHECK(s.movables[0].name == "object");  // the file's object, in no special role now
  CHECK(s.goal.center().x() == Approx(0.5));
  CHECK(s.goal.size().x() == Approx(0.3));
  CHECK(s.goals[1].object == "object");
  CHECK(s.goals[1].region.center().x() == Approx(-0.5));
  CHECK(s.targets().size() == 2);
  // A scene with goal: has one target, its own.
  const Scene one = load_scene(dir.write("one.yaml", test::base_scene_yaml()));
  CHECK(one.goals.empty());
  REQUIRE(one.targets().size() == 1);
  CHECK(one.targets()[0].object == one.object.name);
  // single_object_scene keeps one target.
  CHECK(single_object_scene(s, "object", s.start_arrangement()).targets().size() == 1);
}

TEST_CASE("bad YAML goals name the key and the fix", "[scene][goals][errors]") {
  const std::vector<std::array<std::string, 3>> cases = {
      {"{object: bar, center", "{object: box, center",
       "scene.yaml:9: goals[0].object: no movable is named 'box'; name one of 'object', 'bar'"},
      {"{object: object, center", "{object: bar, center",
       "goals[1].object: a second goal for 'bar'; give each movable at most one goal"},
      {"center: [-0.5, 0.6], size: [0.5, 0.2]", "center: [-0.9, 0.6], size: [0.5, 0.2]",
       "goals[1]: the goal rectangle [-1.15, -0.65] x [0.5, 0.7] reaches outside bounds"},
      {"size: [0.3, 0.2]}", "size: [0.3, 0.2], yaw: 1}", "goals[0].yaw: unknown key 'yaw'"},
  };
  for (const auto& [from, to, expected] : cases) {
    INFO(from << " -> " << to);
    CHECK_THAT(yaml_error(test::replaced(two_goals(), from, to)), Contains(expected));
  }
  CHECK_THAT(yaml_error(two_goals() + "goal: {center: [0.5, 0.6], size: [0.2, 0.2]}\n"),
             Contains("goals: found both goal and goals; give one target as goal: or several as goals:"));
  const std::string g = two_goals();
  const std::string empty = g.substr(0, g.find("goals:")) + "goals: []\n" + g.substr(g.find("movables:"));
  CHECK_THAT(yaml_error(empty), Contains("goals: found an empty list"));
}

TEST_CASE("a rai .g in the 23-lgp-benchmarks dialect takes its goals from the .lgp", "[rai][goals]") {
  const Scene s = load_scene(test::source("tests/data/rai/pocket.g"));
  CHECK(s.agent.radius == Approx(0.15));
  // limits [xlo ylo xhi yhi] (lower, then upper) relative to table_base
  CHECK(s.agent.joint_limits.lo.x() == Approx(-1.1));
  CHECK(s.agent.joint_limits.lo.y() == Approx(-1.0));
  CHECK(s.agent.joint_limits.hi.x() == Approx(1.1));
  CHECK(s.bounds.hi.x() == Approx(1.2));  // the colliding is_place is the floor
  // a and b: rigid frames on a place, without a role
  CHECK(s.object.name == "a");
  REQUIRE(s.movables.size() == 1);
  CHECK(s.movables[0].name == "b");
  REQUIRE(s.goals.size() == 2);
  for (const Goal& g : s.goals) {  // (on pocket a) (on pocket b): the pocket's footprint
    CHECK(g.region.lo.x() == Approx(-1.1));
    CHECK(g.region.hi.x() == Approx(-0.3));
    CHECK(g.region.lo.y() == Approx(0.7));
  }
  CHECK(s.obstacles.size() == 5);  // the shelf and four walls; the place and the pose are no walls
}

TEST_CASE("rai .lgp terms: poseEq, order, and the target", "[rai][goals]") {
  test::TempDir dir;
  const Scene s = load_scene(pocket(dir, "terminal: \"(poseEq spot b)\"\n"));
  CHECK(s.object.name == "b");
  REQUIRE(s.goals.size() == 1);
  CHECK(s.goal.center().x() == Approx(0.5));
  CHECK(s.goal.size().x() == Approx(0.02));  // 1 cm each way: rai's poseEq as a square
  CHECK(s.movables.at(0).name == "a");
  // Without the .lgp, the target named obj and the frame named goal as before: this file has neither.
  test::TempDir bare;
  CHECK_THAT(test::scene_error(pocket(bare, "")), Contains("obj: no movable is named 'obj' (the target)"));
}

TEST_CASE("bad rai .lgp terminals and unsupported agents are clear errors", "[rai][goals][errors]") {
  const std::vector<std::array<std::string, 2>> lgp = {
      {"terminal: \"(on pocket a) (above pocket b)\"\n",
       "pocket.lgp:1: terminal: the term (above pocket b) is not supported; use (on PLACE OBJ) or (poseEq POSE OBJ)"},
      {"terminal: \"(on pocket c)\"\n", "pocket.lgp:1: terminal: (on pocket c): 'c' is not a movable of"},
      {"terminal: \"(on shelf2 a)\"\n", "terminal: (on shelf2 a): no frame is named 'shelf2'"},
      {"terminal: \"(on pocket a) (poseEq spot a)\"\n", "a second goal for 'a'; give each object one goal"},
      {"fol: <x.fol>\n", "pocket.lgp: no terminal: key, so no goal for"},
      {"terminal: \"on pocket a\"\n", "terminal: cannot read 'on pocket a'"},
  };
  for (const auto& [text, expected] : lgp) {
    INFO(text);
    test::TempDir dir;
    CHECK_THAT(test::scene_error(pocket(dir, text)), Contains(expected));
  }
  const std::string ok = "terminal: \"(on pocket a)\"\n";
  test::TempDir d1, d2, d3;
  CHECK_THAT(test::scene_error(pocket(d1, ok, {{"joint: transXY,", "joint: transXYPhi,"}})),
             Contains("agent.limits: found a list of 4 numbers, expected 6 numbers; write limits:[-4 -4 -3.14 4 4 3.14] "
                      "(xlo ylo philo xhi yhi phihi"));
  CHECK_THAT(test::scene_error(pocket(d2, ok, {{"_shelf (table_base) {", "mover (table_base) { joint: transXY, "
                                                 "shape: ssCylinder, size: [.1 .1 .01], contact: 0, logical: "
                                                 "{ is_gripper } }\n_shelf (table_base) {"}})),
             Contains("mover.logical: a second gripper (the first is 'agent'); keep one agent"));
  CHECK_THAT(test::scene_error(pocket(d3, ok, {{"limits: [-1.1 -1 1.1 1]", "limits: [-1.1 1.1 -1 1]"}})),
             Contains("agent.limits: found a list of 4 numbers, an empty range of the agent's centre; write "
                      "limits:[xlo ylo xhi yhi]"));
}
