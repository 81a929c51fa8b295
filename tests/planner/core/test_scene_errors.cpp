// Bad scene files: each problem gives one InputError naming the file, the key path (or line) and a fix.
#include <catch2/catch.hpp>

#include <regex>

#include "core/scene.h"
#include "input_errors.h"
#include "test_files.h"

using namespace regrasp;
using Catch::Matchers::Contains;

namespace {

/// A valid scene (agent radius 0.15 m); tests replace one piece of it.
std::string base_scene() { return test::base_scene_yaml(); }

/// The base scene with `from` replaced by `to` (which must occur).
std::string with(const std::string& from, const std::string& to, std::string text = base_scene()) {
  return test::replaced(std::move(text), from, to);
}

/// Loads `text` as scene.yaml in a temp dir and returns the error message (fails if it loads).
std::string error_of(const std::string& text, const test::TempDir& dir) {
  const auto file = dir.write("scene.yaml", text);
  const std::string msg = test::scene_error(file);
  CHECK_THAT(msg, Contains(file.string()));  // names the file itself
  return msg;
}

std::string error_of(const std::string& text) {
  test::TempDir dir;
  return error_of(text, dir);
}

}  // namespace

TEST_CASE("the base scene of these tests is valid", "[scene][errors]") {
  test::TempDir dir;
  CHECK_NOTHROW(load_scene(dir.write("scene.yaml", base_scene())));
}

TEST_CASE("malformed YAML names the line", "[scene][errors]") {
  const auto msg = error_of(with("[-1.0, -1.0, 1.0, 1.0]", "[-1.0, -1.0, 1.0, 1.0"));
  CHECK_THAT(msg, Contains("malformed YAML"));
  CHECK(std::regex_search(msg, std::regex("scene\\.yaml:[0-9]+:[0-9]+: ")));
  CHECK_THAT(msg, Contains("fix the syntax"));
}

TEST_CASE("empty scene file", "[scene][errors]") {
  const auto msg = error_of("# nothing here\n");
  CHECK_THAT(msg, Contains("empty"));
  CHECK_THAT(msg, Contains("bounds"));
}

TEST_CASE("scene file not found", "[scene][errors]") {
  try {
    (void)load_scene("/nonexistent/dir/nope.yaml");
    FAIL("loaded");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(), Contains("/nonexistent/dir/nope.yaml") && Contains("not found"));
  }
}

TEST_CASE("unknown keys are errors with a suggestion", "[scene][errors]") {
  SECTION("top level typo") {
    const auto msg = error_of(with("obstacles:", "obstacle:"));
    CHECK_THAT(msg, Contains("scene.yaml:9: obstacle: unknown key 'obstacle'"));
    CHECK_THAT(msg, Contains("did you mean 'obstacles'"));
  }
  SECTION("nested in object") {
    const auto msg = error_of(with("  start: [0.0, -0.5]\n", "  start: [0.0, -0.5]\n  colour: red\n"));
    CHECK_THAT(msg, Contains("object.colour: unknown key 'colour'"));
    CHECK_THAT(msg, Contains("allowed keys here: shape, start, mass"));
  }
  SECTION("nested in an obstacle") {
    const auto msg = error_of(with("pose: [0.5, -0.3]", "pose: [0.5, -0.3], yaw: 1"));
    CHECK_THAT(msg, Contains("obstacles[1].yaw: unknown key 'yaw'"));
  }
  SECTION("duplicate key") {
    const auto msg = error_of(base_scene() + "name: again\n");
    CHECK_THAT(msg, Contains("name: key appears twice"));
  }
}

TEST_CASE("missing required keys", "[scene][errors]") {
  SECTION("top level") {
    const auto msg = error_of(with("agent_start: [-0.6, -0.6]\n", ""));
    CHECK_THAT(msg, Contains("agent_start: missing required key 'agent_start'"));
    CHECK_THAT(msg, Contains("add it"));
  }
  SECTION("goal size") {
    const auto msg = error_of(with(", size: [0.2, 0.2]}", "}"));
    CHECK_THAT(msg, Contains("goal.size: missing required key 'size'"));
  }
  SECTION("obstacle pose") {
    const auto msg = error_of(with(", pose: [-0.4, 0.0]}", "}"));
    CHECK_THAT(msg, Contains("scene.yaml:10: obstacles[0].pose: missing required key 'pose'"));
  }
}

TEST_CASE("wrong types and lengths", "[scene][errors]") {
  SECTION("bounds is a string") {
    const auto msg = error_of(with("[-1.0, -1.0, 1.0, 1.0]", "big"));
    CHECK_THAT(msg, Contains("scene.yaml:2: bounds: found 'big', expected a list of 4 numbers"));
    CHECK_THAT(msg, Contains("[xmin, ymin, xmax, ymax]"));
  }
  SECTION("pose of the wrong length") {
    const auto msg = error_of(with("pose: [0.5, -0.3]", "pose: [0.5]"));
    CHECK_THAT(msg, Contains("obstacles[1].pose: found a list of 1, expected a list of 2 or 3 numbers"));
  }
  SECTION("a word where a number belongs") {
    const auto msg = error_of(with("box: [0.4, 0.1, 0.1]", "box: [0.4, thin, 0.1]"));
    CHECK_THAT(msg, Contains("object.shape.box[1]: found 'thin', expected a number"));
  }
  SECTION("object is a list") {
    const auto msg = error_of(with("object:\n  shape: {box: [0.4, 0.1, 0.1]}\n  start: [0.0, -0.5]\n",
                                   "object: [1, 2]\n"));
    CHECK_THAT(msg, Contains("object: found a list of 2, expected a map"));
  }
  SECTION("obstacles is a map") {
    const auto msg2 = error_of(base_scene().substr(0, base_scene().find("obstacles:")) + "obstacles: {a: 1}\n");
    CHECK_THAT(msg2, Contains("obstacles: found a map with keys {a}, expected a list"));
  }
  SECTION("empty bounds rectangle") {
    const auto msg = error_of(with("[-1.0, -1.0, 1.0, 1.0]", "[1.0, -1.0, -1.0, 1.0]"));
    CHECK_THAT(msg, Contains("bounds: found xmin 1, ymin -1, xmax -1, ymax 1: empty rectangle"));
  }
}

TEST_CASE("non-positive sizes", "[scene][errors]") {
  SECTION("negative cylinder radius") {
    const auto msg = error_of(with("cylinder: [0.05, 0.3]", "cylinder: [-0.05, 0.3]"));
    CHECK_THAT(msg, Contains("obstacles[1].shape.cylinder[0]: found '-0.05', a size must be positive"));
    CHECK_THAT(msg, Contains("[radius, height], both > 0"));
  }
  SECTION("zero box height") {
    const auto msg = error_of(with("box: [0.4, 0.1, 0.1]", "box: [0.4, 0.1, 0]"));
    CHECK_THAT(msg, Contains("object.shape.box[2]: found '0', a size must be positive"));
  }
  SECTION("zero goal size") {
    const auto msg = error_of(with("size: [0.2, 0.2]", "size: [0.0, 0.2]"));
    CHECK_THAT(msg, Contains("goal.size[0]"));
  }
  SECTION("non-positive object mass") {
    const auto msg = error_of(with("  start: [0.0, -0.5]\n", "  start: [0.0, -0.5]\n  mass: -1\n"));
    CHECK_THAT(msg, Contains("object.mass: found '-1'"));
  }
}

TEST_CASE("NaN and infinite numbers", "[scene][errors]") {
  SECTION("NaN size") {
    const auto msg = error_of(with("box: [1.2, 0.1, 0.3]", "box: [.nan, 0.1, 0.3]"));
    CHECK_THAT(msg, Contains("obstacles[0].shape.box[0]: found '.nan', expected a finite number"));
  }
  SECTION("infinite position") {
    const auto msg = error_of(with("agent_start: [-0.6, -0.6]", "agent_start: [-0.6, -.inf]"));
    CHECK_THAT(msg, Contains("agent_start[1]: found '-.inf', expected a finite number"));
  }
}

TEST_CASE("unknown shape kind", "[scene][errors]") {
  const auto msg = error_of(with("{cylinder: [0.05, 0.3]}", "{cylindre: [0.05, 0.3]}"));
  CHECK_THAT(msg, Contains("obstacles[1].shape.cylindre: unknown shape kind 'cylindre'"));
  CHECK_THAT(msg, Contains("did you mean 'cylinder'"));
  const auto msg2 = error_of(with("{cylinder: [0.05, 0.3]}", "{box: [1, 1, 1], cylinder: [0.05, 0.3]}"));
  CHECK_THAT(msg2, Contains("obstacles[1].shape: found a map with keys {box, cylinder}, expected exactly one"));
}

TEST_CASE("missing mesh file", "[scene][errors][mesh]") {
  const auto msg = error_of(with("{cylinder: [0.05, 0.3]}", "{mesh: {file: meshes/nope.stl, scale: 0.001}}"));
  CHECK_THAT(msg, Contains("obstacles[1].shape.mesh.file: mesh file 'meshes/nope.stl' not found"));
  CHECK_THAT(msg, Contains("relative to the scene file"));
}

TEST_CASE("mesh with no faces", "[scene][errors][mesh]") {
  test::TempDir dir;
  SECTION("STL without facets") {
    const auto mesh = dir.write("empty.stl", "solid empty\nendsolid empty\n");
    const auto msg = error_of(with("{cylinder: [0.05, 0.3]}", "{mesh: {file: empty.stl}}"), dir);
    CHECK_THAT(msg, Contains("obstacles[1].shape.mesh.file: " + mesh.string() + ":"));
    CHECK_THAT(msg, Contains("triangle"));
  }
  SECTION("OBJ with vertices only") {
    const auto mesh = dir.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    const auto msg = error_of(with("{cylinder: [0.05, 0.3]}", "{mesh: {file: points.obj}}"), dir);
    CHECK_THAT(msg, Contains(mesh.string() + ":"));
    CHECK_THAT(msg, Contains("triangle"));
  }
  SECTION("bad mesh scale") {
    dir.write("rock.stl", "solid r\nendsolid r\n");
    const auto msg = error_of(with("{cylinder: [0.05, 0.3]}", "{mesh: {file: rock.stl, scale: 0}}"), dir);
    CHECK_THAT(msg, Contains("obstacles[1].shape.mesh.scale: found '0'"));
    CHECK_THAT(msg, Contains("0.001 for mm"));
  }
}

TEST_CASE("missing or malformed URDF", "[scene][errors][urdf]") {
  test::TempDir dir;
  const std::string robot = "robot: " + test::source("robots/disc_agent.urdf").string();
  SECTION("missing") {
    const auto msg = error_of(with(robot, "robot: robots/missing.urdf"), dir);
    CHECK_THAT(msg, Contains("scene.yaml:3: robot: " + (dir.path() / "robots/missing.urdf").string()));
    CHECK_THAT(msg, Contains("URDF file not found"));
  }
  SECTION("malformed XML") {
    const auto urdf = dir.write("bad.urdf", "<robot name=\"x\"><link name=\"a\">\n");
    const auto msg = error_of(with(robot, "robot: bad.urdf"), dir);
    CHECK_THAT(msg, Contains("robot: " + urdf.string() + ": not a valid URDF"));
  }
  SECTION("robot is not a string") {
    const auto msg = error_of(with(robot, "robot: [a, b]"), dir);
    CHECK_THAT(msg, Contains("robot: found a list of 2, expected a string"));
  }
}

TEST_CASE("object or agent starting in collision", "[scene][errors]") {
  SECTION("object in a wall") {
    const auto msg = error_of(with("start: [0.0, -0.5]", "start: [-0.4, 0.05]"));
    CHECK_THAT(msg, Contains("scene.yaml:7: object.start: the object at (-0.4, 0.05) starts in collision with "
                             "obstacles[0] (box 1.20 x 0.10 x 0.30 m at (-0.4, 0))"));
    CHECK_THAT(msg, Contains("move object.start or that obstacle"));
  }
  SECTION("agent on a post") {
    const auto msg = error_of(with("agent_start: [-0.6, -0.6]", "agent_start: [0.6, -0.4]"));
    CHECK_THAT(msg, Contains("agent_start: the agent disc (radius 0.15 m) at (0.6, -0.4) starts in collision with "
                             "obstacles[1]"));
  }
  SECTION("agent on the object") {
    const auto msg = error_of(with("agent_start: [-0.6, -0.6]", "agent_start: [0.3, -0.6]"));
    CHECK_THAT(msg, Contains("agent_start: the agent disc (radius 0.15 m) at (0.3, -0.6) overlaps the object"));
  }
  SECTION("touching is allowed") {
    test::TempDir dir;
    // Object box x from -0.2 to 0.2; agent radius 0.15 at x = 0.35 touches it.
    CHECK_NOTHROW(load_scene(dir.write("scene.yaml", with("agent_start: [-0.6, -0.6]", "agent_start: [0.35, -0.5]"))));
  }
}

TEST_CASE("starts and goal outside the bounds", "[scene][errors]") {
  SECTION("agent disc sticks out") {
    const auto msg = error_of(with("agent_start: [-0.6, -0.6]", "agent_start: [-0.9, -0.6]"));
    CHECK_THAT(msg, Contains("agent_start: the agent centre (-0.9, -0.6) is outside [-0.85, 0.85] x [-0.85, 0.85]"));
    CHECK_THAT(msg, Contains("move agent_start inside"));
  }
  SECTION("object sticks out") {
    const auto msg = error_of(with("start: [0.0, -0.5]", "start: [0.85, -0.5]"));
    CHECK_THAT(msg, Contains("object.start: the object centre (0.85, -0.5) is outside [-0.8, 0.8] x [-0.95, 0.95]"));
  }
  SECTION("goal sticks out") {
    const auto msg = error_of(with("center: [0.5, 0.6]", "center: [0.95, 0.6]"));
    CHECK_THAT(msg, Contains("scene.yaml:8: goal: the goal rectangle [0.85, 1.05] x [0.5, 0.7] reaches outside bounds"));
  }
  SECTION("agent outside the URDF joint limits") {
    test::TempDir dir;
    std::ifstream in(test::source("robots/disc_agent.urdf"));
    std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    urdf = std::regex_replace(urdf, std::regex("lower=\"-3.0\""), "lower=\"-0.5\"");
    dir.write("narrow.urdf", urdf);
    const std::string robot = "robot: " + test::source("robots/disc_agent.urdf").string();
    const auto msg = error_of(with(robot, "robot: narrow.urdf"), dir);
    CHECK_THAT(msg, Contains("agent_start: the agent centre (-0.6, -0.6) is outside [-0.5, 0.85] x [-0.5, 0.85]"));
    CHECK_THAT(msg, Contains("joint limits"));
  }
}

TEST_CASE("names must match [a-z0-9_-]+", "[scene][errors]") {
  const auto msg = error_of(with("name: t", "name: Tunnel 2"));
  CHECK_THAT(msg, Contains("scene.yaml:1: name: found 'Tunnel 2', which has characters outside [a-z0-9_-]"));
}

TEST_CASE("a long name is rejected by its length, not by a recursive regex", "[scene][errors][limits]") {
  // std::regex_match recursed per character and overflowed the stack from a few thousand characters.
  const std::string long_name(100000, 'a');
  const auto msg = error_of(with("name: t", "name: " + long_name));
  CHECK_THAT(msg, Contains("scene.yaml:1: name: found a name of 100000 characters, more than the limit 128"));
  const std::string long_bad = std::string(100, 'a') + "X";
  CHECK_THAT(error_of(with("name: t", "name: " + long_bad)), Contains("which has characters outside [a-z0-9_-]"));
  test::TempDir dir;
  CHECK_NOTHROW(load_scene(dir.write("scene.yaml", with("name: t", "name: " + std::string(128, 'z')))));
}

TEST_CASE("positions, poses and bounds beyond 1e4 m are rejected at load", "[scene][errors][limits]") {
  SECTION("obstacle pose 1e18") {
    const auto msg = error_of(with("pose: [0.5, -0.3]", "pose: [1e18, -0.3]"));
    CHECK_THAT(msg, Contains("scene.yaml:11: obstacles[1].pose[0]: found '1e18', outside [-10000, 10000] m"));
  }
  SECTION("obstacle pose 2^70") {
    const auto msg = error_of(with("pose: [0.5, -0.3]", "pose: [0.5, 1180591620717411303424]"));
    CHECK_THAT(msg, Contains("obstacles[1].pose[1]: found '1180591620717411303424', outside"));
  }
  SECTION("obstacle pose -1e308") {
    CHECK_THAT(error_of(with("pose: [0.5, -0.3]", "pose: [-1e308, -0.3]")), Contains("obstacles[1].pose[0]"));
  }
  SECTION("yaw in degrees") {
    const auto msg = error_of(with("pose: [-0.4, 0.0]", "pose: [-0.4, 0.0, 90]"));
    CHECK_THAT(msg, Contains("obstacles[0].pose[2]: found '90'"));
    CHECK_THAT(msg, Contains("angles are in radians"));
  }
  SECTION("bounds") {
    CHECK_THAT(error_of(with("bounds: [-1.0, -1.0, 1.0, 1.0]", "bounds: [-1e6, -1.0, 1e6, 1.0]")),
               Contains("scene.yaml:2: bounds[0]: found '-1e6', outside [-10000, 10000] m"));
  }
  SECTION("starts and goal") {
    CHECK_THAT(error_of(with("agent_start: [-0.6, -0.6]", "agent_start: [-0.6, 1e300]")), Contains("agent_start[1]"));
    CHECK_THAT(error_of(with("start: [0.0, -0.5]", "start: [2e4, -0.5]")), Contains("object.start[0]"));
    CHECK_THAT(error_of(with("center: [0.5, 0.6]", "center: [0.5, 1e18]")), Contains("goal.center[1]"));
  }
}

TEST_CASE("sizes larger than twice the bounds are rejected at load", "[scene][errors][limits]") {
  // The bounds are 2 m across: sizes up to 4 m are accepted.
  CHECK_THAT(error_of(with("box: [1.2, 0.1, 0.3]", "box: [1e18, 0.1, 0.3]")),
             Contains("scene.yaml:10: obstacles[0].shape.box[0]: found '1e18', larger than the limit 4"));
  CHECK_THAT(error_of(with("cylinder: [0.05, 0.3]", "cylinder: [0.05, 4.5]")),
             Contains("obstacles[1].shape.cylinder[1]: found '4.5', larger than the limit 4"));
  CHECK_THAT(error_of(with("size: [0.2, 0.2]", "size: [0.2, 1e300]")), Contains("goal.size[1]"));
  CHECK_THAT(error_of(with("  start: [0.0, -0.5]\n", "  start: [0.0, -0.5]\n  mass: 1e300\n")),
             Contains("object.mass: found '1e300', larger than the limit 10000"));
  test::TempDir dir;
  CHECK_NOTHROW(load_scene(dir.write("scene.yaml", with("box: [1.2, 0.1, 0.3]", "box: [4.0, 0.1, 0.3]"))));
}

TEST_CASE("a mesh scaled beyond the scene is rejected at load", "[scene][errors][limits][mesh]") {
  const std::string ell = test::source("scenes/meshes/ell.obj").string();
  const auto scene = with("  - {shape: {cylinder: [0.05, 0.3]}, pose: [0.5, -0.3]}\n",
                          "  - {shape: {mesh: {file: " + ell + ", scale: 1e3}}, pose: [0.5, 0.5]}\n");
  const auto msg = error_of(scene);
  CHECK_THAT(msg, Contains("obstacles[1].shape.mesh.scale: the mesh"));
  CHECK_THAT(msg, Contains("more than the limit 4 m"));
  CHECK_THAT(error_of(with("scale: 1e3", "scale: 1e300", scene)), Contains("larger than the limit 10000"));
}

TEST_CASE("keys that are lists or maps are named as such", "[scene][errors]") {
  const auto msg = error_of(with("  start: [0.0, -0.5]\n", "  start: [0.0, -0.5]\n  [a, b]: 1\n"));
  CHECK_THAT(msg, Contains("scene.yaml:8: object: found a list of 2 used as a key, expected a plain key name"));
  CHECK_THAT(error_of(with("name: t\n", "name: t\n{a: 1}: 2\n")), Contains("found a map with keys {a} used as a key"));
  // The shape's one key is its kind: a list there printed as "object.shape.: unknown shape kind ''".
  CHECK_THAT(error_of(with("shape: {box: [0.4, 0.1, 0.1]}", "shape: {[box]: [0.4, 0.1, 0.1]}")),
             Contains("scene.yaml:6: object.shape: found a list of 1 used as the shape kind, expected box, cylinder, mesh or compound"));
  CHECK_THAT(error_of(with("{shape: {box: [1.2, 0.1, 0.3]}", "{shape: {{box: 1}: [1.2, 0.1, 0.3]}")),
             Contains("obstacles[0].shape: found a map with keys {box} used as the shape kind"));
}
