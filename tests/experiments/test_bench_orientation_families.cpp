// The orientation families (issue 30 item 5): valid, deterministic scenes with the yaw disc, labels
// by construction cross-checked by the planner-independent reference flood (which proves the
// constructed problems, never a blocked one, and never carries an unturned bar into a goal that
// needs a turn), MANIFEST and suite groups, `regrasp scenes` errors for the orientation options.
#include <catch2/catch.hpp>

#include <filesystem>

#include "bench/orientation_families.h"
#include "bench/orientation_reference.h"
#include "bench/suites.h"
#include "bench_test_util.h"
#include "core/scene.h"
#include "planner/core/test_files.h"

namespace fs = std::filesystem;
using namespace regrasp;
using namespace regrasp::bench;

namespace {

fs::path temp_dir(const std::string& name) { return regrasp::test::named_temp_dir("orientation_" + name); }

OrientationQuery query(const OrientationProblem& p) { return orientation_query(p); }

}  // namespace

TEST_CASE("the piano family writes scenes that load, deterministically, with the yaw disc and a 2-DoF twin",
          "[bench][orientation]") {
  const fs::path d = temp_dir("valid");
  int rooms = 0, bends = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const OrientationProblem p = make_orientation_problem({}, seed);
    INFO("seed " << seed << ": " << p.params << "; " << p.why);
    const fs::path file = write_orientation_problem(p, "piano_" + std::to_string(seed), d, "test");
    Scene s;
    REQUIRE_NOTHROW(s = load_scene(file));
    CHECK(s.agent.yaw.has_value());
    CHECK(s.agent.radius >= 0.1 - 1e-9);
    CHECK(s.agent.radius <= 0.25 + 1e-9);
    const double aspect = p.bar_length / p.bar_width;
    CHECK(aspect >= 4.0 - 0.05);
    CHECK(aspect <= 10.0 + 0.05);
    const double corridor = 2 * p.agent_radius + p.bar_width;  // at least the corridor's width less its play
    CHECK(corridor < p.bar_length);
    const fs::path twin = write_orientation_problem(p, "piano_" + std::to_string(seed) + "_2dof", d / "2dof", "t", true);
    Scene t;
    REQUIRE_NOTHROW(t = load_scene(twin));
    CHECK_FALSE(t.agent.yaw.has_value());
    const OrientationProblem again = make_orientation_problem({}, seed);
    CHECK(again.params == p.params);
    CHECK(again.feasible == p.feasible);
    CHECK(testing::slurp(write_orientation_problem(again, "piano_" + std::to_string(seed), d / "again", "test")) ==
          testing::slurp(file));
    (p.kind == "room" ? rooms : bends)++;
  }
  CHECK(rooms > 0);
  CHECK(bends > 0);
}

TEST_CASE("the reference proves every constructed piano problem and never an unturned carry into its goal",
          "[bench][orientation][reference]") {
  OrientationFamilyOptions room;
  room.kind = "room";
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const OrientationProblem p = make_orientation_problem(room, seed);
    INFO("seed " << seed << ": " << p.params << "; " << p.reference);
    CHECK(p.label_by == "construction");
    CHECK(p.needs_turn);
    CHECK(p.reference_found);  // the construction's claim, checked by the independent flood
    OrientationQuery q = query(p);
    q.allow_turn = false;  // the 2-DoF agent: the construction says no unturned placement is in the goal
    CHECK_FALSE(orientation_reference(q).found);
    // A wall across the far leg, between the corner and the goal: nothing reaches the goal.
    OrientationQuery blocked = query(p);
    const double dir = p.goal[1] > 0 ? 1.0 : -1.0;
    blocked.walls.push_back({p.goal[0], p.goal[1] - dir * 0.3, 2.0, 0.05});
    CHECK_FALSE(orientation_reference(blocked).found);
    // The goal moved into the start leg, beside the bar: reached unturned (the check can succeed).
    OrientationQuery near = query(p);
    near.allow_turn = false;
    near.goal = {p.bar_start[0] + (p.bar_start[0] < 0 ? 0.2 : -0.2), p.bar_start[1], 0.1, 0.1};
    const auto r = orientation_reference(near);
    CHECK(r.found);
    CHECK(r.yaw_steps == 0);
  }
}

TEST_CASE("turned-slot and sofa problems load, start turned, need a turn, and the reference decides them",
          "[bench][orientation][reference]") {
  const fs::path d = temp_dir("slot");
  for (const std::string family : {"turned-slot", "sofa"}) {
    OrientationFamilyOptions o;
    o.family = family;
    int found = 0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const OrientationProblem p = make_orientation_problem(o, seed);
      INFO(family << " seed " << seed << ": " << p.params << "; " << p.reference);
      Scene s;
      REQUIRE_NOTHROW(s = load_scene(write_orientation_problem(p, family + std::to_string(seed), d, "test")));
      CHECK(s.object.yaw == Approx(p.bar_start[2]).margin(1e-9));
      if (family == "turned-slot") CHECK(std::abs(p.bar_start[2]) <= 65.0 * 3.14159265 / 180.0 + 1e-3);
      if (family == "sofa") CHECK(std::abs(std::abs(p.bar_start[2]) - 1.5707963) <= 0.3 + 1e-3);
      CHECK(p.label_by == "reference");
      CHECK(p.needs_turn);
      found += p.reference_found;
      OrientationQuery q = query(p);
      q.allow_turn = false;  // unturned it never reaches the goal
      CHECK_FALSE(orientation_reference(q).found);
    }
    CHECK(found > 0);
  }
}

TEST_CASE("the reference's goal yaw and turn margins", "[bench][orientation][reference]") {
  // An open 3 x 3 m room: the bar 0.8 x 0.1 m, the agent 0.15 m; a goal yaw of 90 deg needs 36 steps of 2.5 deg.
  OrientationQuery q;
  q.bounds = {-1.5, -1.5, 1.5, 1.5};
  q.agent_radius = 0.15;
  q.agent_start = {-1.0, -1.0};
  q.bar_length = 0.8, q.bar_width = 0.1;
  q.bar_start = {0.0, 0.0, 0.0};
  q.goal = {0.0, 0.0, 0.6, 0.6};
  q.goal_yaw = 1.5707963;
  q.goal_yaw_tolerance = 0.01;
  const auto r = orientation_reference(q);
  REQUIRE(r.found);
  CHECK(r.yaw_steps == 36);
  q.allow_turn = false;
  CHECK_FALSE(orientation_reference(q).found);
  // A room too small for the bar to turn in (0.9 x 0.9 m: the bar's diagonal position does not fit with the agent).
  OrientationQuery small = q;
  small.allow_turn = true;
  small.bounds = {-0.45, -0.45, 0.45, 0.45};
  small.agent_start = {0.0, -0.25};
  small.bar_start = {0.0, 0.15, 0.0};
  small.goal = {0.0, 0.15, 0.2, 0.2};
  CHECK_FALSE(orientation_reference(small).found);
}

TEST_CASE("an orientation set: MANIFEST, 2-DoF twins, suite groups, seed ranges", "[bench][orientation]") {
  const fs::path d = temp_dir("set");
  const auto entries = generate_orientation_set(d, {"piano"}, "dev", 4, {});
  REQUIRE(entries.size() == 4);
  const auto back = read_orientation_manifest(d / "MANIFEST");
  REQUIRE(back.size() == 4);
  for (size_t i = 0; i < back.size(); ++i) {
    CHECK(back[i].name == entries[i].name);
    CHECK(back[i].feasible);
    CHECK(back[i].needs_turn);
    CHECK(fs::exists(d / "2dof" / (back[i].name + "_2dof.yaml")));
  }
  SuiteRequest q;
  q.scenes_dir = d;
  q.methods = {"rmp"};
  const auto runs = make_runs(q);
  REQUIRE(runs.size() == 4);  // the twins under 2dof/ are not in the yaw agent's suite
  for (const auto& r : runs) CHECK(r.group == "piano");
  q.scenes_dir = d / "2dof";
  for (const auto& r : make_runs(q)) CHECK(r.group == "piano-infeasible");
  const fs::path t = temp_dir("test_set");
  const auto test = generate_orientation_set(t, {"piano"}, "test", 2, {});
  for (const auto& e : test) CHECK(e.seed > 1000000);
  // Another family joins the set: the piano lines and files stay.
  const std::string piano_file = testing::slurp(t / (test[0].name + ".yaml"));
  generate_orientation_set(t, {"turned-slot"}, "test", 1, {});
  const auto both = read_orientation_manifest(t / "MANIFEST");
  REQUIRE(both.size() == 3);
  CHECK(both[0].name == test[0].name);
  CHECK(both[2].family == "turned-slot");
  CHECK(testing::slurp(t / (test[0].name + ".yaml")) == piano_file);
  CHECK(read_orientation_manifest(t / "2dof" / "MANIFEST").size() == 3);
}

TEST_CASE("regrasp scenes refuses bad orientation options with exit 2", "[bench][orientation][cli]") {
  const fs::path d = temp_dir("cli");
  const std::string bin = REGRASP_BIN;
  CHECK(testing::sh(bin + " scenes --family piano --aspect 3 --out " + d.string() + " 2>/dev/null") == 2);
  CHECK(testing::sh(bin + " scenes --family piano --kind corner --out " + d.string() + " 2>/dev/null") == 2);
  CHECK(testing::sh(bin + " scenes --family piano --agent-radius 0.3 --out " + d.string() + " 2>/dev/null") == 2);
  CHECK(testing::sh(bin + " scenes --family maze --kind room --out " + d.string() + " 2>/dev/null") == 2);
  CHECK(testing::sh(bin + " scenes --family piano --kind bend --count 1 --quiet --out " + d.string() + " >/dev/null") == 0);
  const auto m = read_orientation_manifest(d / "MANIFEST");
  REQUIRE(m.size() == 1);
  CHECK(m[0].label_by == "reference");
}
