// Generated scene files written with yaml-cpp's emitter (experiments/bench/scene_emit.h): the text
// they make, and that it loads as the scene it says.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "bench/scene_emit.h"
#include "core/scene.h"
#include "planner/core/test_files.h"

namespace fs = std::filesystem;
using namespace regrasp;
using namespace regrasp::bench;

namespace {

std::string sample_scene(const std::string& robot) {
  YAML::Emitter y;
  emit::begin_scene(y, {"sample: two lines of header", "Layout:\n  #.#\n", "emit-sample_1", {-1.0, -0.75, 1.0, 0.75},
                        robot, {-0.5, 0.0}});
  y << YAML::Key << "object" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "shape" << YAML::Value;
  emit::box(y, 0.3, 0.2, 0.15);
  y << YAML::Key << "start" << YAML::Value << emit::nums({0.0, 0.0, 0.5}) << YAML::EndMap;
  y << YAML::Key << "goal" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "center" << YAML::Value
    << emit::nums({0.5, 0.25}) << YAML::Key << "size" << YAML::Value << emit::Seq{{"0.3", "0.3"}} << YAML::EndMap;
  y << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  emit::wall(y, 0.1, 1.5, "0.4", 0.9, 0.0);
  y << YAML::Comment("east wall");
  y << YAML::Flow << YAML::BeginMap << YAML::Key << "shape" << YAML::Value;
  emit::box(y, 0.1, 0.2, 0.3);
  y << YAML::Key << "pose" << YAML::Value << emit::nums({-0.9, 0.0}, 2) << YAML::EndMap;
  y << YAML::EndSeq;
  return emit::end_scene(y);
}

}  // namespace

TEST_CASE("emit::num writes fixed decimals", "[bench][emit]") {
  CHECK(emit::num(0.25) == "0.250");
  CHECK(emit::num(-0.0004) == "-0.000");
  CHECK(emit::num(1.0 / 3.0, 2) == "0.33");
  CHECK(emit::nums({1.0, -2.5}, 1).items == std::vector<std::string>{"1.0", "-2.5"});
}

TEST_CASE("a scene written with the emitter has the generators' layout", "[bench][emit]") {
  CHECK(sample_scene("robots/disc_agent.urdf") ==
        "# sample: two lines of header\n"
        "# Layout:\n"
        "#   #.#\n"
        "name: emit-sample_1\n"
        "bounds: [-1.000, -0.750, 1.000, 0.750]\n"
        "robot: robots/disc_agent.urdf\n"
        "agent_start: [-0.500, 0.000]\n"
        "object: {shape: {box: [0.300, 0.200, 0.150]}, start: [0.000, 0.000, 0.500]}\n"
        "goal: {center: [0.500, 0.250], size: [0.3, 0.3]}\n"
        "obstacles:\n"
        "  - {shape: {box: [0.100, 1.500, 0.4]}, pose: [0.900, 0.000]}   # east wall\n"
        "  - {shape: {box: [0.100, 0.200, 0.300]}, pose: [-0.90, 0.00]}\n");
}

TEST_CASE("a scene written with the emitter loads as what it says", "[bench][emit]") {
  const fs::path dir = test::named_temp_dir("emit");
  const fs::path file = dir / "emit-sample_1.yaml";
  std::ofstream(file) << sample_scene((fs::path(REGRASP_SOURCE_DIR) / "robots/disc_agent.urdf").string());
  const Scene s = load_scene(file);
  CHECK(s.name == "emit-sample_1");
  CHECK(s.bounds.lo.x() == Approx(-1.0));
  CHECK(s.bounds.hi.y() == Approx(0.75));
  CHECK(s.object.start.x() == Approx(0.0));
  CHECK(s.object.yaw == Approx(0.5));
  CHECK(s.goal.center().x() == Approx(0.5));
  REQUIRE(s.obstacles.size() == 2);
  CHECK(s.obstacles[0].pose.x == Approx(0.9));
  fs::remove_all(dir);
}
