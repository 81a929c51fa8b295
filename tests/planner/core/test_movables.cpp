// Scenes with several movables (issue 15): the YAML `movables:` list and compound shapes, their bad
// input, the single-object scenes with resting movables, and the transfer's `object` in PLAN.json.
#include <array>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/plan.h"
#include "core/scene.h"
#include "input_errors.h"
#include "test_files.h"

using namespace regrasp;
using Catch::Matchers::Contains;

namespace {

/// The base scene of input_errors.h (lines 1-11) with two movables.
std::string base_scene() {
  return test::base_scene_yaml() +
         "movables:\n"                                                                 // line 12
         "  - {name: bar, shape: {box: [0.4, 0.1, 0.2]}, start: [0.5, 0.3]}\n"         // line 13
         "  - {name: ell, shape: {compound: [{box: [0.3, 0.1, 0.1], pose: [0, 0]},\n"  // line 14
         "                                   {cylinder: [0.05, 0.1], pose: [0.1, 0.1]}]},\n"
         "     start: [-0.5, 0.5], mass: 0.2}\n";  // line 16
}

std::string with(const std::string& from, const std::string& to, std::string text = base_scene()) {
  return test::replaced(std::move(text), from, to);
}

std::string error_of(const std::string& text) {
  test::TempDir dir;
  return test::scene_error(dir.write("scene.yaml", text));
}

Scene load_text(const std::string& text) {
  test::TempDir dir;
  return load_scene(dir.write("scene.yaml", text));
}

}  // namespace

TEST_CASE("movables and compound shapes load from YAML", "[scene][movables]") {
  const Scene s = load_text(base_scene());
  CHECK(s.object.name == "object");  // the target's default name
  REQUIRE(s.movables.size() == 2);
  CHECK(s.movables[0].name == "bar");
  CHECK(s.movables[0].start == Vec2(0.5, 0.3));
  CHECK(s.movables[0].mass == 0.5);
  const auto* ell = std::get_if<CompoundShape>(&s.movables[1].shape);
  REQUIRE(ell);
  REQUIRE(ell->parts.size() == 2);
  CHECK(std::holds_alternative<CylinderShape>(ell->parts[1].shape));
  CHECK(ell->parts[1].pose.x == 0.1);
  CHECK(s.movables[1].mass == 0.2);
  CHECK(s.find_movable("ell") == &s.movables[1]);
  CHECK(s.find_movable("object") == &s.object);
  CHECK(s.find_movable("nope") == nullptr);
  const Arrangement a = s.start_arrangement();
  CHECK(a.p_WO == s.object.start);
  CHECK(a.p_WM.size() == 2);
  // The test scene: an L-shaped, named target.
  const Scene t = load_scene(test::source("scenes/test/movables.yaml"));
  CHECK(t.object.name == "ell");
  CHECK(std::holds_alternative<CompoundShape>(t.object.shape));
  CHECK(t.movables.size() == 2);
}

TEST_CASE("compound footprints, sizes and descriptions", "[geometry][movables]") {
  CompoundShape ell;
  ell.parts.push_back({BoxShape{Vec3(0.3, 0.1, 0.1)}, Pose2{0.0, 0.0, 0.0}});
  ell.parts.push_back({BoxShape{Vec3(0.1, 0.3, 0.2)}, Pose2{0.1, 0.1, 0.0}});
  const Shape s = ell;
  const Footprint f = footprint(s, Pose2{1.0, 0.0, M_PI / 2});
  REQUIRE(f.polygons.size() == 2);
  CHECK(f.polygons[1][0].x() == Approx(1.0 - 0.1 + 0.15));  // part 2 at (1 - 0.1, 0.1) turned a quarter
  CHECK(height(s) == Approx(0.2));
  CHECK(circumradius(s) == Approx(std::hypot(0.15, 0.25)));
  CHECK(inradius(s) == Approx(0.05));
  CHECK(describe(s) == "compound of 2 parts (2 box, 0 cylinder), 0.30 x 0.30 m, h 0.20 m");
  const Pose2 X = compose(Pose2{1.0, 2.0, M_PI / 2}, Pose2{1.0, 0.0, 0.5});
  CHECK(X.x == Approx(1.0));
  CHECK(X.y == Approx(3.0));
  CHECK(X.yaw == Approx(M_PI / 2 + 0.5));
}

TEST_CASE("bad movables name the key and the fix", "[scene][movables][errors]") {
  // Each case: a piece of the base scene, what replaces it, and a part of the error.
  const std::vector<std::array<std::string, 3>> cases = {
      {"name: ell", "name: bar",
       "scene.yaml:14: movables[1].name: 'bar' is the name of movables[0] too; give every movable its own name"},
      {"name: bar", "name: object", "movables[0].name: 'object' is the target object's name too"},
      {"name: bar", "name: 'a b'", "movables[0].name: found 'a b', not a name"},
      {"start: [-0.5, 0.5]", "start: [0.5, 0.25]",
       "scene.yaml:16: movables[1].start: the movable 'ell' at (0.5, 0.25) overlaps the movable 'bar' at (0.5, 0.3); "
       "move movables[1].start or movables[0].start apart"},
      {"start: [0.5, 0.3]", "start: [0.1, -0.5]",
       "movables[0].start: the movable 'bar' at (0.1, -0.5) overlaps the object 'object'"},
      {"start: [0.5, 0.3]", "start: [-0.5, -0.6]",
       "movables[0].start: the movable 'bar' at (-0.5, -0.6) overlaps the agent disc"},
      {"start: [0.5, 0.3]", "start: [0.9, 0.3]",
       "scene.yaml:13: movables[0].start: the movable 'bar' centre (0.9, 0.3) is outside [-0.8, 0.8] x [-0.95, 0.95] "
       "(bounds shrunk by its half extents); move movables[0].start inside"},
      {"start: [0.5, 0.3]", "start: [-0.2, 0.05]",
       "movables[0].start: the movable 'bar' at (-0.2, 0.05) starts in collision with obstacles[0] (box 1.20 x 0.10 "
       "x 0.30 m at (-0.4, 0)); move movables[0].start or that obstacle"},
      {"name: bar, ", "", "scene.yaml:13: movables[0].name: missing required key 'name'"},
      {"mass: 0.2", "weight: 0.2", "movables[1].weight: unknown key 'weight'"},
  };
  for (const auto& [from, to, expected] : cases) {
    INFO(from << " -> " << to);
    CHECK_THAT(error_of(with(from, to)), Contains(expected));
  }
  CHECK_THAT(error_of(base_scene().substr(0, base_scene().find("movables:")) + "movables: {a: 1}\n"),
             Contains("movables: found a map with keys {a}, expected a list"));
}

TEST_CASE("bad compound shapes name the part", "[scene][movables][errors]") {
  CHECK_THAT(error_of(with("{compound: [{box: [0.3, 0.1, 0.1], pose: [0, 0]},",
                           "{compound: [{box: [0.3, 0.1, 0.1], "
                           "cylinder: [0.1, 0.1], pose: [0, 0]},")),
             Contains("movables[1].shape.compound[0]: found a map with keys {box, cylinder, pose}, expected exactly "
                      "one of box and cylinder"));
  CHECK_THAT(error_of(with("pose: [0.1, 0.1]", "pose: [0.1]")),
             Contains("movables[1].shape.compound[1].pose: found a list of 1, expected a list of 2 or 3 numbers"));
  CHECK_THAT(error_of(with("cylinder: [0.05, 0.1]", "cylinder: [-0.05, 0.1]")),
             Contains("movables[1].shape.compound[1].cylinder[0]: found '-0.05', a size must be positive"));
  CHECK_THAT(error_of(with("{compound: [{box: [0.4, 0.1, 0.2], pose: [0, 0]}]}", "{compound: []}",
                           with("{box: [0.4, 0.1, 0.2]}", "{compound: [{box: [0.4, 0.1, 0.2], pose: [0, 0]}]}"))),
             Contains("movables[0].shape.compound: found a list of 0, expected a non-empty list of parts"));
  CHECK_THAT(error_of(with("{box: [0.4, 0.1, 0.1]}", "{compound: [{mesh: x, pose: [0, 0]}]}")),
             Contains("object.shape.compound[0].mesh: unknown key 'mesh'"));
}

TEST_CASE("the target may have a name", "[scene][movables]") {
  const Scene s = load_text(with("object:\n", "object:\n  name: target\n"));
  CHECK(s.object.name == "target");
  CHECK_THAT(error_of(with("object:\n", "object:\n  name: 'x y'\n")), Contains("object.name: found 'x y', not a name"));
}

TEST_CASE("single-object scenes: the moved movable is the object, the others rest as obstacles", "[movables]") {
  const Scene s = load_text(base_scene());
  const Scene fixed = movables_as_obstacles(s);
  CHECK(fixed.movables.empty());
  CHECK(fixed.object.name == "object");
  REQUIRE(fixed.obstacles.size() == 4);
  CHECK(fixed.obstacles[1].movable.empty());
  CHECK(fixed.obstacles[2].movable == "bar");
  CHECK(fixed.obstacles[2].pose.position() == Vec2(0.5, 0.3));
  CHECK(fixed.obstacles[3].movable == "ell");
  CHECK(std::holds_alternative<CompoundShape>(fixed.obstacles[3].shape));

  Arrangement at = s.start_arrangement();
  at.p_WO = Vec2(0.5, 0.6);      // the target at the goal
  at.p_WM[1] = Vec2(-0.5, 0.7);  // ell parked
  const Scene move_bar = single_object_scene(s, "bar", at);
  CHECK(move_bar.object.name == "bar");
  CHECK(move_bar.object.start == Vec2(0.5, 0.3));
  REQUIRE(move_bar.obstacles.size() == 4);
  CHECK(move_bar.obstacles[2].movable == "object");
  CHECK(move_bar.obstacles[2].pose.position() == Vec2(0.5, 0.6));
  CHECK(move_bar.obstacles[3].pose.position() == Vec2(-0.5, 0.7));
  CHECK(move_bar.goal.center() == s.goal.center());
  CHECK_THROWS_AS(single_object_scene(s, "nope", at), std::invalid_argument);
  at.p_WM.pop_back();
  CHECK_THROWS_AS(single_object_scene(s, "bar", at), std::invalid_argument);
  const Scene plain = load_scene(test::source("scenes/test/basic.yaml"));
  CHECK(movables_as_obstacles(plain).obstacles.size() == plain.obstacles.size());
}

TEST_CASE("PLAN.json: a transfer names its object, and old files without it stay valid", "[plan][movables]") {
  PlanFile f;
  f.scene = "m.yaml";
  f.scene_name = "t";
  f.method = "rmp";
  f.plan.phases.push_back({PhaseKind::kTransit, std::nullopt, {{0.0, -0.6, -0.6}}});
  f.plan.phases.push_back({PhaseKind::kTransfer, Vec2(0.2, 0.0), {{1.0, 0.2, -0.5}, {2.0, 0.5, 0.6}}, "bar"});
  f.plan.phases.push_back({PhaseKind::kTransfer, Vec2(0.0, 0.2), {{3.0, 0.5, 0.6}, {4.0, 0.5, 0.7}}});
  f.fixed_movables = {"ell"};
  nlohmann::json j = to_json(f);
  CHECK(j["phases"][1]["object"] == "bar");
  CHECK_FALSE(j["phases"][2].contains("object"));
  CHECK(j["fixed_movables"] == nlohmann::json::array({"ell"}));
  PlanFile g = plan_from_json(j, "p.json");
  CHECK(g.plan.phases[1].object == "bar");
  CHECK(g.plan.phases[2].object.empty());  // as in files written before movables: the target
  CHECK(g.fixed_movables == std::vector<std::string>{"ell"});
  j["phases"][0]["object"] = "bar";
  CHECK_THROWS_WITH(plan_from_json(j, "p.json"),
                    Contains("p.json: phases[0].object: a transit phase carries no object"));
  j["phases"][0].erase("object");
  j["phases"][1]["object"] = 3;
  CHECK_THROWS_WITH(plan_from_json(j, "p.json"), Contains("phases[1].object: found 3, expected the name"));

  const Scene s = load_text(base_scene());
  CHECK_NOTHROW(check_plan_for_scene(g, "p.json", s, "m.yaml"));
  g.plan.phases[1].object = "crate";
  CHECK_THROWS_WITH(check_plan_for_scene(g, "p.json", s, "m.yaml"),
                    Contains("p.json: phases[1].object: the plan carries 'crate' but m.yaml has no movable of that "
                             "name (it has 'object', 'bar', 'ell')"));
}

namespace {
/// A solved plan file for base_scene() (scene name t), without phases.
PlanFile solved_file() {
  PlanFile f;
  f.scene_name = "t";
  f.solved = true;
  f.status = "solved";
  return f;
}
}  // namespace

TEST_CASE("replay refuses fixed_movables names the scene does not have, naming the file, key and fix",
          "[plan][movables]") {
  PlanFile f = solved_file();
  f.plan.phases.push_back({PhaseKind::kTransit, std::nullopt, {{0.0, -0.6, -0.6}}});
  const Scene s = load_text(base_scene());
  f.fixed_movables = {"bar", "ell"};
  CHECK_NOTHROW(check_plan_for_scene(f, "p.json", s, "m.yaml"));
  f.fixed_movables = {"ell", "crate"};
  CHECK_THROWS_WITH(check_plan_for_scene(f, "p.json", s, "m.yaml"),
                    Contains("p.json: fixed_movables[1]: the plan keeps 'crate' fixed but m.yaml has no movable of "
                             "that name besides the target (it has 'object', 'bar', 'ell'); replay it with the scene "
                             "it was planned for (--scene)"));
  f.fixed_movables = {"object"};  // the target is never kept fixed
  CHECK_THROWS_WITH(check_plan_for_scene(f, "p.json", s, "m.yaml"), Contains("fixed_movables[0]: the plan keeps 'object'"));
}

TEST_CASE("a solved plan without phases (the object starts in the goal) is accepted for replay, an unsolved one not",
          "[plan]") {
  PlanFile f = solved_file();
  const Scene s = load_text(base_scene());
  CHECK_NOTHROW(check_plan_for_scene(plan_from_json(to_json(f), "p.json"), "p.json", s, "m.yaml"));
  f.solved = false;
  f.status = "timeout";
  CHECK_THROWS_WITH(check_plan_for_scene(f, "p.json", s, "m.yaml"),
                    Contains("p.json: phases: empty (status 'timeout'); there is no plan to replay"));
}
