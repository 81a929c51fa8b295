// The generality families' reference search (experiments/bench/regrasp_reference.h): it proves the
// constructed regrasps, finds nothing where a passage or the agent's walk is closed, honours its
// clearance, and labels `regrasp scenes` sets beside the map.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "planner/core/test_files.h"
#include "bench/regrasp_reference.h"
#include "bench/scene_families.h"

namespace fs = std::filesystem;
using namespace regrasp::bench;

namespace {

/// Staircases and serpentines of box objects in corridors the agent cannot pass beside them: the
/// construction fixes the fewest regrasps (one per corner).
FamilyOptions tight(const std::string& family, int corners) {
  FamilyOptions o;
  o.family = family;
  o.agent_radius = 0.2;
  o.corridor = 1.25;
  o.shape = "box";
  o.object_size = 0.5;
  o.corners = corners;
  return o;
}

FamilyProblem one_slot(double clearance) {
  FamilyOptions o;
  o.family = "slot";
  o.agent_radius = 0.2;
  o.walls = 1;
  o.clearance = clearance;
  o.aspect = 3;
  return make_problem(o, 7);
}

}  // namespace

TEST_CASE("the reference needs exactly one regrasp per corner where the construction forces it", "[bench][reference]") {
  for (const std::string family : {"staircase", "serpentine"})
    for (int k : {2, 4}) {
      const FamilyProblem p = make_problem(tight(family, k), 5);
      INFO(family << " corners " << k << ": " << p.params);
      REQUIRE(p.expected_regrasps >= 1);
      const RegraspReferenceResult r = regrasp_reference(p, reference_options(p, {}));
      CHECK(r.found);
      CHECK(r.regrasps == p.expected_regrasps);
    }
}

TEST_CASE("the reference walks the agent round a slot wall, and finds nothing when that walk is closed",
          "[bench][reference]") {
  FamilyProblem p = one_slot(0.03);
  REQUIRE(p.expected_regrasps == 1);
  const RegraspReferenceResult open = regrasp_reference(p, reference_options(p, {}));
  INFO(p.params << ": " << open.why);
  CHECK(open.found);
  CHECK(open.regrasps == 1);
  CHECK(open.floods > 0);

  // Close the agent's detour gaps above the chambers: the stick still passes the slot, the agent does not
  // get round the wall to pull it on, so no way exists (undecided, never a plan).
  FamilyProblem closed = p;
  double top = -1e9;
  for (const WallBox& w : p.walls) top = std::max(top, w.cy);
  const double width = p.bounds[2] - p.bounds[0];
  for (const WallBox& w : p.walls)
    if (w.cy == top) closed.walls.push_back({0.5 * (p.bounds[0] + p.bounds[2]), top, width, w.sy});
  const RegraspReferenceResult shut = regrasp_reference(closed, reference_options(closed, {}));
  INFO(shut.why);
  CHECK_FALSE(shut.found);

  // The detour gaps leave the agent 3 cm per side: a clearance of 2 cm still passes, 4 cm does not.
  RegraspReferenceOptions wide = reference_options(p, {});
  wide.clearance = 0.02;
  CHECK(regrasp_reference(p, wide).found);
  wide.clearance = 0.04;
  CHECK_FALSE(regrasp_reference(p, wide).found);
}

TEST_CASE("the reference finds nothing when the object's passage is closed", "[bench][reference]") {
  FamilyProblem p = make_problem(tight("staircase", 2), 5);
  REQUIRE(regrasp_reference(p, reference_options(p, {})).found);
  // A wall box over the goal's room: nothing can get the object's centre into the goal.
  p.walls.push_back({p.goal_center[0], p.goal_center[1], 0.2, 0.2});
  const RegraspReferenceResult r = regrasp_reference(p, reference_options(p, {}));
  INFO(r.why);
  CHECK_FALSE(r.found);
}

TEST_CASE("the reference lowers its grid to the agent's narrowest interval", "[bench][reference]") {
  const FamilyProblem p = one_slot(0.01);
  const RegraspReferenceOptions o = reference_options(p, {});
  CHECK(o.step == Approx(0.012));  // 2 (1 cm - 4 mm)
  CHECK(o.regrasp_cells > 1000000000L);
  CHECK(regrasp_reference(p, o).found);
}

TEST_CASE("regrasp scenes labels a 2-DoF set by the reference beside the map", "[bench][reference][families]") {
  const fs::path d = regrasp::test::named_temp_dir("reference_set");
  FamilySetOptions o;
  o.families = {"slot"};
  o.set = "dev";
  o.count = 2;
  o.family.walls = 1;
  const auto entries = generate_family_set(d, o);
  REQUIRE(entries.size() == 2);
  std::ifstream in(d / "MANIFEST");
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str().find(kLabelledFamilyManifestColumns) != std::string::npos);
  for (const auto& e : entries) {
    INFO(e.name << " " << e.label << " " << e.ref_regrasps);
    CHECK((e.label == "reference" || e.label == "map-only"));
    CHECK(text.str().find(e.name + " slot " + std::to_string(e.min_regrasps) + " " + std::to_string(e.seed) + " " +
                          e.label + " " + std::to_string(e.ref_regrasps) + " ") != std::string::npos);
    // One dividing wall the agent cannot pass: at least one regrasp (the reference's fixed grasps may
    // need more than the map's).
    if (e.label == "reference") {
      CHECK(e.ref_regrasps >= 1);
    }
  }
}
