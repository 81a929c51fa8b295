// The generality families at random yaw (issue 30 item 5): scenes that load with the yaw disc, a
// turned start and a goal yaw, deterministically; the reference flood over bodies of other shapes
// (cylinder, L) proves a constructed feasible problem and refuses a constructed blocked one; sets
// with MANIFEST lines and 2-DoF twins; the plain families' files unchanged (the committed ones).
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "bench/orientation_families.h"
#include "bench/orientation_reference.h"
#include "bench/scene_families.h"
#include "bench/suites.h"
#include "bench/yawed_families.h"
#include "bench_test_util.h"
#include "core/scene.h"
#include "planner/core/test_files.h"

namespace fs = std::filesystem;
using namespace regrasp;
using namespace regrasp::bench;

namespace {

fs::path temp_dir(const std::string& name) { return regrasp::test::named_temp_dir("yawed_" + name); }

/// A 4 x 2 m room split at x = 0 by a wall with a doorway of `door` m about y = 0; the agent and the
/// body start left, the goal (0.4 m square, yaw `goal_yaw`) lies right.
OrientationQuery doorway(double door, std::vector<BodyPart> body) {
  OrientationQuery q;
  q.bounds = {-2.0, -1.0, 2.0, 1.0};
  q.walls = {{0.0, 0.5 * (-1.0 - 0.5 * door), 0.1, 1.0 - 0.5 * door}, {0.0, 0.5 * (1.0 + 0.5 * door), 0.1, 1.0 - 0.5 * door}};
  q.agent_radius = 0.1;
  q.agent_start = {-1.6, 0.6};
  q.bar_start = {-1.0, 0.0, 0.3};
  q.body = std::move(body);
  q.goal = {1.2, 0.0, 0.4, 0.4};
  q.goal_yaw = -1.0;
  q.goal_yaw_tolerance = kYawedGoalTolerance;
  return q;
}

FamilyOptions family_options(const std::string& family) {
  FamilyOptions o;
  o.family = family;
  return o;
}
OrientationFamilyOptions orientation_options(const std::string& family) {
  OrientationFamilyOptions o;
  o.family = family;
  return o;
}

}  // namespace

TEST_CASE("the reference carries a cylinder and an L through a doorway only where they fit", "[bench][yawed][reference]") {
  // A cylinder of radius 0.2 m held by a 0.1 m agent: the two pass in line through any doorway wider
  // than the cylinder (0.4 m), never through a narrower one.
  const std::vector<BodyPart> disc{{0.0, 0.0, 0.2, 0.2, true}};
  const auto wide = orientation_reference(doorway(0.46, disc));
  INFO(wide.why);
  CHECK(wide.found);
  CHECK(wide.yaw_steps > 0);  // the goal yaw -1.0 from the start 0.3
  CHECK(wide.grasp.rfind("part1 ", 0) == 0);
  CHECK_FALSE(orientation_reference(doorway(0.36, disc)).found);
  // The same without a goal yaw: found with no turn at all.
  OrientationQuery free_yaw = doorway(0.46, disc);
  free_yaw.goal_yaw.reset();
  CHECK(orientation_reference(free_yaw).yaw_steps == 0);
  // An L of legs 0.6 x 0.1 and 0.1 x 0.5 (the ell mesh at scale 1): 0.6 m square, it passes a 0.35 m
  // doorway only turned so that its legs go through one after the other; without turning it does not.
  const std::vector<BodyPart> ell{{0.0, -0.25, 0.3, 0.05, false}, {-0.25, 0.05, 0.05, 0.25, false}};
  OrientationQuery l = doorway(0.35, ell);
  l.goal_yaw.reset();
  l.bar_start[2] = 0.0;
  const auto turned = orientation_reference(l);
  INFO(turned.why);
  CHECK(turned.found);
  l.allow_turn = false;
  CHECK_FALSE(orientation_reference(l).found);
  // A doorway narrower than both legs: refused.
  OrientationQuery shut = doorway(0.08, ell);
  CHECK_FALSE(orientation_reference(shut).found);
}

TEST_CASE("every yawed family writes scenes that load, with the yaw disc, a turned start and a goal yaw",
          "[bench][yawed]") {
  const fs::path d = temp_dir("valid");
  const YawedCaps small{9, 3, 3, 4, 2};  // small problems: the reference runs three times on each
  for (const auto& f : yawed_family_names()) {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const YawedProblem y = make_yawed_problem(f, std::nullopt, seed, small);
      INFO(f << " seed " << seed << ": " << y.problem.params << "; " << y.reference);
      const std::string name = f + "_" + std::to_string(seed);
      const fs::path file = write_problem(y.problem, name, d, "test");
      Scene s;
      REQUIRE_NOTHROW(s = load_scene(file));
      CHECK(s.agent.yaw.has_value());
      REQUIRE(s.goal_yaw.has_value());
      CHECK(s.goal_yaw->yaw == Approx(*y.problem.goal_yaw));
      CHECK(s.goal_yaw->tolerance == Approx(kYawedGoalTolerance));
      CHECK(s.object.yaw == Approx(y.problem.object_yaw));
      // needs_turn is what the loader says a yaw-holding agent cannot reach.
      CHECK(goal_yaw_unreachable(s).has_value() == y.needs_turn);
      // The reference's claim is the reference's: a way found for the same query.
      CHECK(orientation_reference(family_query(y.problem)).found == y.feasible);
      // Deterministic: the same bytes again.
      const YawedProblem again = make_yawed_problem(f, std::nullopt, seed, small);
      CHECK(testing::slurp(write_problem(again.problem, name, d / "again", "test")) == testing::slurp(file));
      // The 2-DoF twin loads without a yaw joint.
      FamilyProblem twin = y.problem;
      twin.robot_name.clear(), twin.robot_text.clear();
      Scene t;
      REQUIRE_NOTHROW(t = load_scene(write_problem(twin, name + "_2dof", d / "2dof", "twin")));
      CHECK_FALSE(t.agent.yaw.has_value());
    }
  }
  CHECK_THROWS_WITH(make_yawed_problem("yawed-sofa", std::nullopt, 1), Catch::Contains("--family: unknown yawed family"));
  CHECK_THROWS_WITH(make_yawed_problem("yawed-maze", 0.3, 1), Catch::Contains("--agent-radius"));
}

TEST_CASE("a yawed set: reference labels, twins, suite groups, other families kept", "[bench][yawed]") {
  const fs::path d = temp_dir("set");
  const std::string piano = (generate_orientation_set(d, {"piano"}, "dev", 1, {}), testing::slurp(d / "piano_dev_001.yaml"));
  std::vector<std::string> lines;
  const auto entries =
      generate_orientation_set(d, {"yawed-staircase"}, "dev", 3, {}, [&](const std::string& l) { lines.push_back(l); });
  REQUIRE(entries.size() == 3);
  const auto back = read_orientation_manifest(d / "MANIFEST");
  REQUIRE(back.size() == 4);
  CHECK(back[0].family == "piano");
  CHECK(testing::slurp(d / "piano_dev_001.yaml") == piano);
  int skipped = 0;
  for (const auto& l : lines) skipped += l.find("undecided, skipped") != std::string::npos;
  REQUIRE_FALSE(lines.empty());
  CHECK(lines.back().find(std::to_string(skipped) + " candidates undecided") != std::string::npos);
  for (size_t i = 1; i < back.size(); ++i) {
    CHECK(back[i].family == "yawed-staircase");
    CHECK(back[i].feasible);
    CHECK(back[i].label_by == "reference");
    CHECK(back[i].params.find("goal_yaw=") != std::string::npos);
    CHECK(fs::exists(d / "2dof" / (back[i].name + "_2dof.yaml")) == back[i].needs_turn);
    // The label holds: the reference proves the written problem.
    CHECK(make_yawed_problem("yawed-staircase", std::nullopt, back[i].seed).feasible);
  }
  SuiteRequest q;
  q.scenes_dir = d;
  q.methods = {"rmp"};
  int yawed = 0;
  for (const auto& r : make_runs(q)) yawed += r.group == "yawed-staircase";
  CHECK(yawed == 3);
  CHECK_THROWS_WITH(generate_orientation_set(d, {"yawed-maze"}, "dev", 1, [] {
                      OrientationFamilyOptions o;
                      o.kind = "room";
                      return o;
                    }()),
                    Catch::Contains("--kind"));
}

TEST_CASE("without the yawed families the generators write the committed files byte for byte", "[bench][yawed]") {
  // The committed sets were written before the yawed variant: the plain families' and the orientation
  // families' problems of the same seeds must come out the same.
  const fs::path root(REGRASP_SOURCE_DIR);
  const fs::path d = temp_dir("same");
  const fs::path gen = root / "scenes/generality/dev", ori = root / "scenes/orientation/dev";
  const std::set<std::string> names{"staircase_dev_001", "slot_dev_001", "maze_dev_002", "serpentine_dev_003",
                                    "piano_dev_002", "sofa_dev_001", "turned-slot_dev_003"};
  int compared = 0;
  const auto same = [&](const fs::path& written, const fs::path& committed) {
    INFO(committed);
    CHECK(testing::slurp(written) == testing::slurp(committed));
    ++compared;
  };
  for (const auto& e : read_manifest(gen / "MANIFEST"))
    if (names.count(e.name))
      same(write_problem(make_problem(family_options(e.set), e.seed), e.name, d,
                         e.name + ": generality dev problem of `regrasp scenes --family " + e.set + " --set dev`."),
           gen / (e.name + ".yaml"));
  for (const auto& e : read_orientation_manifest(ori / "MANIFEST"))
    if (names.count(e.name))
      same(write_orientation_problem(make_orientation_problem(orientation_options(e.family), e.seed),
                                     e.name, d,
                                     e.name + ": orientation dev problem of `regrasp scenes --family " + e.family +
                                         " --set dev`."),
           ori / (e.name + ".yaml"));
  CHECK(compared == 7);
}
