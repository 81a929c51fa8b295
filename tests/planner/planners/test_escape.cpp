// The agent's way out when movables shut it in (issue 15, planners/escape.h), cross-checked against
// use_grasp's own transit seed (an independent grid search) and the physics replay.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "blocker_checks.h"
#include "fixture.h"
#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "core/scene.h"
#include "nlp/lgp.h"
#include "planners/blockers.h"
#include "planners/escape.h"
#include "planners/planner.h"
#include "sim/replay.h"

using namespace regrasp;

namespace {

Scene test_scene(const std::string& name) {
  return load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes" / "test" / (name + ".yaml"));
}

/// Whether use_grasp's transit seed reaches the target's left-side grasp from `p_WA` with the
/// movables where `at` puts them.
bool agent_reaches_target(const Scene& scene, const Arrangement& at, const Vec2& p_WA) {
  const Scene sub = single_object_scene(scene, scene.object.name, at);
  const CollisionWorld world(sub);
  const Esdf esdf(sub, 0.02);
  const Problem problem{&sub, &world, &esdf};
  const Vec2 grasp(-(0.1 + scene.agent.radius), 0.0);  // touching the 0.2 m box from the left
  return transit_seed_exists(problem, Config{p_WA, at.p_WO}, grasp, planner_nlp_defaults(), sub.bounds);
}

}  // namespace

TEST_CASE("escape: a shut-in agent gets a way out of short moves, and only then reaches the target", "[escape]") {
  const Scene scene = test_scene("shut_in");
  const Arrangement start = scene.start_arrangement();
  REQUIRE_FALSE(agent_reaches_target(scene, start, scene.agent_start));
  const EscapePlan way = escape_moves(scene, start, scene.agent_start, "target", {}, EscapeOptions{},
                                      Deadline::max());
  REQUIRE(way.shut_in);
  REQUIRE(way.found);
  REQUIRE_FALSE(way.moves.empty());
  Arrangement at = start;
  Vec2 agent = scene.agent_start;
  for (const EscapeMove& m : way.moves) {
    REQUIRE(m.movable >= 0);
    REQUIRE(m.movable < static_cast<int>(scene.movables.size()));
    const Vec2 from = at.p_WM[static_cast<size_t>(m.movable)];
    CHECK((m.to - from).norm() <= EscapeOptions{}.max_shift_m + 1e-9);
    // The agent holds the movable about touching: within the clearance and a cell or two.
    const CollisionWorld world = resting_world(scene, scene.movables[static_cast<size_t>(m.movable)].name, at);
    CHECK(world.agent_object(from + m.p_OA, from).distance < 0.03);
    at.p_WM[static_cast<size_t>(m.movable)] = m.to;
    agent = m.to + m.p_OA;
  }
  CHECK(agent_reaches_target(scene, at, agent));
  // From there the agent is not shut in any more.
  const EscapePlan again = escape_moves(scene, at, agent, "target", {}, EscapeOptions{}, Deadline::max());
  CHECK_FALSE(again.shut_in);
}

TEST_CASE("escape: a free agent, or movables it may not move, get no moves", "[escape]") {
  const Scene pocket = test_scene("blocked_pocket");  // the agent is free; the target's pocket is blocked
  const EscapePlan free = escape_moves(pocket, pocket.start_arrangement(), pocket.agent_start, "target", {},
                                       EscapeOptions{}, Deadline::max());
  CHECK_FALSE(free.shut_in);
  CHECK(free.moves.empty());
  const Scene scene = test_scene("shut_in");
  const EscapePlan fixed = escape_moves(scene, scene.start_arrangement(), scene.agent_start, "target",
                                        {"lid", "door"}, EscapeOptions{}, Deadline::max());
  CHECK(fixed.shut_in);
  CHECK_FALSE(fixed.found);
  CHECK_THROWS_AS(escape_moves(scene, scene.start_arrangement(), scene.agent_start, "nobody", {}, EscapeOptions{},
                               Deadline::max()),
                  std::invalid_argument);
}

TEST_CASE("escape: the blocker planner opens the way out, then solves, and the replay validates", "[escape]") {
  // Neither bar can be carried far from inside the corner, so parking alone cannot free the agent.
  const Scene scene = test_scene("shut_in");
  PlannerOptions options;
  const BlockerPlanResult b = plan_with_blockers(scene, "rmp", options, test::budget());
  INFO(b.result.message);
  REQUIRE(b.result.solved());
  REQUIRE_FALSE(b.moved.empty());
  CHECK(b.moved.front() == "door");
  test::check_at_goal_and_validated(scene, b);
}

TEST_CASE("escape: a shut-in agent in an 11.5 m room (a coarser grid, 250000 cells) still gets out", "[escape]") {
  // shut_in's corner in a 11.5 x 11.5 m room: the search's cells grow to about 2.3 cm (250000 cells).
  Scene scene = test_scene("shut_in");
  scene.bounds.hi = Vec2(10.0, 10.0);
  scene.agent.joint_limits = Rect{Vec2(-20.0, -20.0), Vec2(20.0, 20.0)};
  const EscapePlan way = escape_moves(scene, scene.start_arrangement(), scene.agent_start, "target", {},
                                      EscapeOptions{}, Deadline::max());
  REQUIRE(way.shut_in);
  REQUIRE(way.found);
  Arrangement at = scene.start_arrangement();
  Vec2 agent = scene.agent_start;
  for (const EscapeMove& m : way.moves) {
    at.p_WM[static_cast<size_t>(m.movable)] = m.to;
    agent = m.to + m.p_OA;
  }
  CHECK(agent_reaches_target(scene, at, agent));
}

TEST_CASE("escape: a move nothing stops is marked unstopped, on a coarse grid too", "[escape]") {
  // Without the shelf the lid can be carried up as far as a move goes; the door stops at the lid.
  for (const double room : {1.5, 10.0}) {  // 1 cm cells, then about 2.3 cm
    Scene scene = test_scene("shut_in");
    scene.obstacles.erase(scene.obstacles.begin());  // the shelf above the lid
    scene.bounds.hi = Vec2(room, room);
    scene.agent.joint_limits = Rect{Vec2(-20.0, -20.0), Vec2(20.0, 20.0)};
    const EscapePlan way = escape_moves(scene, scene.start_arrangement(), scene.agent_start, "target", {"door"},
                                        EscapeOptions{}, Deadline::max());
    INFO("room up to " << room << " m");
    REQUIRE(way.found);
    REQUIRE(way.moves.size() == 1);
    const EscapeMove& m = way.moves.front();
    CHECK(scene.movables[static_cast<size_t>(m.movable)].name == "lid");
    // As far as a move goes, to one cell (0.986 m on the coarse grid: a 1 cm tolerance missed it).
    CHECK((m.to - scene.movables[static_cast<size_t>(m.movable)].start).norm() > 0.97);
    CHECK(m.unstopped);
  }
}

TEST_CASE("escape: a move the lid stops is not unstopped", "[escape]") {
  const Scene scene = test_scene("shut_in");  // the door can go up 0.3 m, then the agent meets the lid
  const EscapePlan way = escape_moves(scene, scene.start_arrangement(), scene.agent_start, "target", {},
                                      EscapeOptions{}, Deadline::max());
  REQUIRE(way.found);
  for (const EscapeMove& m : way.moves) CHECK_FALSE(m.unstopped);
}

TEST_CASE("agent_reach: the near box of a row is reached, the ones behind it are not until it moves",
          "[escape][grid]") {
  const Scene scene = load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes" / "test" / "boxes_in_row.yaml");
  EscapeOptions o;
  o.cell_m = 0.02;
  Arrangement at = scene.start_arrangement();
  std::vector<double> d = agent_reach(scene, at, scene.agent_start, o);
  REQUIRE(d.size() == 4);
  CHECK(std::isfinite(d[0]));  // the target
  REQUIRE(std::isfinite(d[1]));  // box1, at the corridor's mouth
  CHECK_FALSE(std::isfinite(d[2]));
  CHECK_FALSE(std::isfinite(d[3]));
  // A grid path is no shorter than the straight gap from the agent to box1's face (less a cell).
  CHECK(d[1] >= (Vec2(-0.55 - 0.17, 0.0) - scene.agent_start).norm() - 0.15 - 0.05);
  at.p_WM[0] = Vec2(-1.2, -1.0);  // box1 out, down in the left room
  d = agent_reach(scene, at, Vec2(-1.9, 0.0), o);
  CHECK(std::isfinite(d[1]));
  CHECK(std::isfinite(d[2]));
  CHECK_FALSE(std::isfinite(d[3]));
}
