// The movable families (issue 29): valid scenes for every family, deterministic, labels by
// construction cross-checked by the planner-independent reference, trapped plugs the reference
// cannot clear, MANIFEST and suite groups, `regrasp scenes` errors for the movables options.
#include <catch2/catch.hpp>

#include <filesystem>
#include <set>

#include "planner/core/test_files.h"
#include "bench/movable_families.h"
#include "bench/movable_reference.h"
#include "bench/suites.h"
#include "bench_test_util.h"
#include "core/scene.h"

namespace fs = std::filesystem;
using namespace regrasp;
using namespace regrasp::bench;

namespace {

fs::path temp_dir(const std::string& name) { return regrasp::test::named_temp_dir("movables_" + name); }

}  // namespace

TEST_CASE("every movable family writes scenes that load, deterministically", "[bench][movables]") {
  const fs::path d = temp_dir("valid");
  std::set<std::string> kinds;
  for (const auto& family : movable_family_names()) {
    MovableFamilyOptions o;
    o.family = family;
    for (std::uint64_t seed = 1; seed <= 12; ++seed) {
      const MovableProblem p = make_movable_problem(o, seed);
      const fs::path file = write_movable_problem(p, family + "_" + std::to_string(seed), d, "test");
      INFO(file.string() << ": " << p.params << "; " << p.why);
      Scene s;
      REQUIRE_NOTHROW(s = load_scene(file));  // rejects overlapping starts and starts out of bounds
      CHECK(s.movables.size() == p.movables.size());
      CHECK(s.agent.radius >= 0.1 - 1e-9);
      CHECK(s.agent.radius <= 0.25 + 1e-9);
      const MovableProblem again = make_movable_problem(o, seed);
      CHECK(again.params == p.params);
      CHECK(again.feasible == p.feasible);
      for (const auto& m : p.movables) kinds.insert(m.kind);
    }
  }
  CHECK(kinds == std::set<std::string>{"bar", "box", "cylinder", "ell"});
}

TEST_CASE("the reference never proves a trapped plug feasible and proves most constructed ones",
          "[bench][movables][reference]") {
  // The reference is conservative (one grasp per carry, no regrasp, a greedy order): it may leave a
  // feasible problem undecided, never prove an infeasible one.
  for (const std::string family : {"doorways", "corridor"}) {
    for (const bool trapped : {false, true}) {
      MovableFamilyOptions o;
      o.family = family;
      o.count = 2;
      o.infeasible = trapped;
      int proven = 0;
      for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        const MovableProblem p = make_movable_problem(o, seed);
        INFO(family << " seed " << seed << " trapped " << trapped << ": " << p.params);
        CHECK(p.feasible == !trapped);
        const ReferenceResult ref = reference_feasible(p);
        INFO(ref.why);
        if (trapped) CHECK_FALSE(ref.feasible);
        if (ref.feasible) CHECK(ref.moved >= 1);
        proven += ref.feasible;
      }
      INFO(family << " trapped " << trapped);
      CHECK(proven >= (trapped ? 0 : 3));
    }
  }
}

TEST_CASE("a movables set has a MANIFEST with labels, read back as suite groups", "[bench][movables]") {
  const fs::path d = temp_dir("set");
  MovableFamilyOptions o;
  const auto entries = generate_movable_set(d, {"doorways", "clutter"}, "dev", 3, o);
  REQUIRE(entries.size() == 6);
  const auto back = read_movable_manifest(d / "MANIFEST");
  REQUIRE(back.size() == 6);
  for (size_t k = 0; k < back.size(); ++k) {
    CHECK(back[k].name == entries[k].name);
    CHECK(back[k].feasible == entries[k].feasible);
    CHECK(fs::exists(d / (back[k].name + ".yaml")));
  }
  for (const auto& e : back)
    if (e.family == "clutter") CHECK(e.label_by == "reference");
  SuiteRequest q;
  q.scenes_dir = d;
  q.methods = {"rmp"};
  const auto runs = make_runs(q);
  REQUIRE(runs.size() == 6);
  for (const auto& r : runs) {
    const auto it = std::find_if(back.begin(), back.end(), [&](const MovableEntry& e) { return e.name == r.scene; });
    REQUIRE(it != back.end());
    CHECK(r.group == it->family + (it->feasible ? "" : "-infeasible"));
  }
  // Test seeds never meet dev seeds.
  const auto test = generate_movable_set(temp_dir("test_set"), {"doorways"}, "test", 2, o);
  for (const auto& e : test) CHECK(e.seed > 1000000);
}

TEST_CASE("regrasp scenes refuses bad movables options with exit 2", "[bench][movables][cli]") {
  const fs::path d = temp_dir("cli");
  const std::string bin = REGRASP_BIN;
  CHECK(testing::sh(bin + " scenes --family doorways --movables 9 --out " + d.string() + " 2>/dev/null") == 2);
  CHECK(testing::sh(bin + " scenes --family shutin --movables 2 --out " + d.string() + " 2>/dev/null") == 2);
  CHECK(testing::sh(bin + " scenes --family clutter --infeasible true --out " + d.string() + " 2>/dev/null") == 2);
  CHECK(testing::sh(bin + " scenes --family maze --movables 2 --out " + d.string() + " 2>/dev/null") == 2);
  CHECK(testing::sh(bin + " scenes --family corridor --size 9 --out " + d.string() + " 2>/dev/null") == 2);
  CHECK(testing::sh(bin + " scenes --family corridor --count 2 --quiet --out " + d.string() + " >/dev/null") == 0);
  CHECK(read_movable_manifest(d / "MANIFEST").size() == 2);
}
