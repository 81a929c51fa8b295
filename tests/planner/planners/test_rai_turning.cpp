// A rai `.g` agent that turns (joint:transXYPhi): scenes/test/turn_door.g, the sofa pattern of rai's
// LGP puzzles (a box that must turn to pass a doorway, a poseEq goal turned by 90 degrees), is planned
// by RMP within an NLP-solve budget and validated by the physics replay; with a transXY agent the
// same file is infeasible.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "fixture.h"
#include "core/scene.h"
#include "planners/planner.h"
#include "sim/replay.h"

using namespace regrasp;

namespace {

std::filesystem::path door_file(const std::string& ext) {
  return std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes" / "test" / ("turn_door" + ext);
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("a transXYPhi disc turns the box through the doorway into its poseEq goal, and the replay validates it",
          "[planners][yaw][rai]") {
  const test::Fixture f(load_scene(door_file(".g")));
  REQUIRE(f.scene.agent.yaw);
  REQUIRE(f.scene.goal_yaw);
  PlannerOptions options;
  options.validate = sim::plan_validator();
  const PlanResult r = make_planner("rmp", options)->solve(f.problem(), test::budget(20));
  INFO(r.message);
  REQUIRE(r.solved());
  Plan plan = r.plan;
  plan.with_yaw = true;
  const sim::Verdict v = sim::replay(f.scene, plan);
  INFO(sim::describe(v));
  CHECK(v.validated);
  // It ends in the goal turned by about 90 degrees: through the 0.3 m doorway only turned.
  CHECK(f.scene.goal.contains(Vec2(v.final_object_pose.x, v.final_object_pose.y)));
  REQUIRE(v.final_yaw_error_rad);
  CHECK(*v.final_yaw_error_rad <= f.scene.goal_yaw->tolerance);
  CHECK(std::abs(std::remainder(v.final_object_pose.yaw, 2.0 * M_PI)) > 1.4);  // started at 0
}

TEST_CASE("the same doorway with a transXY agent is infeasible (it cannot turn what it carries)", "[planners][yaw][rai]") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "regrasp-test-rai-door-2dof";
  std::filesystem::create_directories(dir);
  std::string g = slurp(door_file(".g"));
  const std::string turning = "joint:transXYPhi, limits:[-1 -1 -4 1 1 4]";
  REQUIRE(g.find(turning) != std::string::npos);
  g.replace(g.find(turning), turning.size(), "joint:transXY, limits:[-1 -1 1 1]");
  std::ofstream(dir / "door.g") << g;
  std::ofstream(dir / "door.lgp") << slurp(door_file(".lgp"));
  const test::Fixture f(load_scene(dir / "door.g"));
  REQUIRE_FALSE(f.scene.agent.yaw);
  REQUIRE_FALSE(f.scene.goal_yaw);  // positions only with a 2-DoF agent
  const PlanResult r = make_planner("rmp", PlannerOptions{})->solve(f.problem(), test::budget(20));
  CHECK_FALSE(r.solved());
  CHECK(r.status == PlanStatus::kInfeasible);
}
