// The generality scene families: valid scenes for every family, deterministic files, disjoint dev and
// test seeds, the map's min_regrasps where the construction fixes it, `regrasp scenes` errors, and the
// min_regrasps column of the bench.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "planner/core/test_files.h"
#include "bench/results.h"
#include "bench/scene_families.h"
#include "bench/suites.h"
#include "bench_test_util.h"
#include "core/scene.h"

namespace fs = std::filesystem;
using namespace regrasp;
using namespace regrasp::bench;

namespace {

fs::path temp_dir(const std::string& name) { return regrasp::test::named_temp_dir("families_" + name); }

using testing::sh;
using testing::slurp;
using testing::tree;

/// Small instances whose fewest regrasps the construction fixes (agent 0.2 m, 0.5 m corridors, box
/// 0.25 m: the agent never fits beside the object in a corridor).
FamilyOptions small(const std::string& family) {
  FamilyOptions o;
  o.family = family;
  o.agent_radius = 0.2;
  if (family != "slot") {
    o.corridor = 1.25;
    o.shape = "box";
    o.object_size = 0.5;
  }
  return o;
}

ClassifyOptions quick_classify() {
  ClassifyOptions c;
  c.voxel = 0.025;
  return c;
}

}  // namespace

TEST_CASE("every family writes scenes that load, with the agent and object starting free", "[bench][families]") {
  const fs::path d = temp_dir("valid");
  std::set<std::string> shapes;
  std::set<std::string> radii;
  for (const auto& family : family_names()) {
    FamilyOptions o;
    o.family = family;
    if (family == "maze") o.size = 13;  // keep the files small; sizes are checked below
    if (family != "maze") o.corners = 6;
    for (std::uint64_t seed = 1; seed <= 25; ++seed) {
      const FamilyProblem p = make_problem(o, seed);
      const std::string name = family + "_" + std::to_string(seed);
      const fs::path file = write_problem(p, name, d, "test");
      INFO(file.string() << ": " << p.params);
      Scene s;
      REQUIRE_NOTHROW(s = load_scene(file));  // load_scene rejects starts in collision or out of bounds
      CHECK(s.agent.radius == Approx(p.agent_radius));
      CHECK(s.agent.radius >= 0.1 - 1e-9);
      CHECK(s.agent.radius <= 0.25 + 1e-9);
      CHECK(s.agent_center_bounds().contains(s.agent_start));
      shapes.insert(p.shape);
      radii.insert(agent_urdf_name(p.agent_radius));
      // The same seed gives the same problem; another seed another one.
      CHECK(make_problem(o, seed).params == p.params);
      CHECK(make_problem(o, seed).walls.size() == p.walls.size());
    }
  }
  CHECK(shapes == std::set<std::string>(object_shapes().begin(), object_shapes().end()));
  CHECK(radii.size() >= 8);
}

TEST_CASE("scenes of every size share one agent URDF per radius", "[bench][families]") {
  // A later, smaller scene must not narrow the joint limits of an earlier, larger one beside it.
  const fs::path d = temp_dir("shared_urdf");
  FamilyOptions o = small("maze");
  std::vector<fs::path> files;
  for (int n : {40, 7}) {
    o.size = n;
    files.push_back(write_problem(make_problem(o, 11), "maze_" + std::to_string(n), d, "test"));
  }
  for (const auto& f : files) {
    INFO(f.string());
    const Scene s = load_scene(f);
    CHECK(s.agent_center_bounds().size().x() == Approx(s.bounds.size().x() - 0.4));
  }
}

TEST_CASE("maze sizes span 7 to 40 cells and the largest loads", "[bench][families]") {
  const fs::path d = temp_dir("maze_sizes");
  FamilyOptions o = small("maze");
  for (int n : {7, 40}) {
    o.size = n;
    const FamilyProblem p = make_problem(o, 3);
    REQUIRE(static_cast<int>(p.layout.size()) == n);
    CHECK(p.bounds[2] - p.bounds[0] == Approx(0.5 * n));
    REQUIRE_NOTHROW(load_scene(write_problem(p, "maze_" + std::to_string(n), d, "test")));
  }
}

TEST_CASE("the map needs one regrasp per staircase or serpentine corner and one per single slot wall",
          "[bench][families][classify]") {
  const fs::path d = temp_dir("classify");
  GraspMemo grasps;
  for (const std::string family : {"staircase", "serpentine"}) {
    for (int k : {2, 3}) {
      FamilyOptions o = small(family);
      o.corners = k;
      o.run = 2;
      const FamilyProblem p = make_problem(o, 7);
      REQUIRE(p.expected_regrasps == k);
      const fs::path file = write_problem(p, family + std::to_string(k), d, "test");
      INFO(file.string());
      CHECK(classify_scene(file, quick_classify(), grasps) == k);
    }
  }
  FamilyOptions o = small("slot");
  o.walls = 1;
  o.aspect = 4;
  o.clearance = 0.01;
  for (std::uint64_t seed : {1, 2}) {
    const FamilyProblem p = make_problem(o, seed);
    REQUIRE(p.expected_regrasps == 1);
    const fs::path file = write_problem(p, "slot" + std::to_string(seed), d, "test");
    INFO(file.string() << ": " << p.params);
    CHECK(classify_scene(file, quick_classify(), grasps) == 1);
  }
}

TEST_CASE("a slot's detour gap is 2r + 2c and the stick cannot pass it", "[bench][families]") {
  FamilyOptions o = small("slot");
  o.clearance = 0.01;
  o.walls = 2;
  o.mesh_walls = true;
  const FamilyProblem p = make_problem(o, 5);
  CHECK(p.params.find("gap=0.420") != std::string::npos);
  CHECK(p.object_x > 0.42 + 0.05 - 1e-9);       // longer than the gap
  CHECK(p.object_y + 0.06 <= 0.4 - 0.04 + 1e-9);  // slot narrower than the agent
  CHECK(p.mesh_walls.size() == 4);              // two pieces per dividing wall
  const fs::path d = temp_dir("slot_mesh");
  const fs::path file = write_problem(p, "slot_mesh", d, "test");
  CHECK(slurp(file).find("scale: 0.001") != std::string::npos);
  const Scene s = load_scene(file);
  int meshes = 0;
  for (const auto& ob : s.obstacles) meshes += std::holds_alternative<MeshShape>(ob.shape);
  CHECK(meshes == 4);
}

TEST_CASE("a set is deterministic, dev and test seeds are disjoint, the MANIFEST is read by the bench",
          "[bench][families][classify]") {
  FamilySetOptions o;
  o.families = {"staircase", "slot"};
  o.count = 2;
  o.family.agent_radius = 0.2;
  o.family.corners = 2;
  o.family.walls = 1;
  o.classify = quick_classify();
  const fs::path a = temp_dir("set_a"), b = temp_dir("set_b"), t = temp_dir("set_test");
  const auto ea = generate_family_set(a, o, {});
  generate_family_set(b, o, {});
  REQUIRE(ea.size() == 4);
  CHECK(tree(a) == tree(b));
  o.set = "test";
  const auto et = generate_family_set(t, o, {});
  std::set<std::uint64_t> dev_seeds, test_seeds;
  for (const auto& e : ea) dev_seeds.insert(e.seed);
  for (const auto& e : et) test_seeds.insert(e.seed);
  for (auto s : dev_seeds) CHECK(s <= seed_range("dev").last);
  for (auto s : test_seeds) CHECK(s >= seed_range("test").first);
  CHECK(seed_range("dev").last < seed_range("test").first);
  CHECK(seed_range("test").last < seed_range("test2").first);
  CHECK(seed_range("test2").first == 2000001);
  CHECK(seed_range("test2").last < seed_range("test3").first);
  CHECK(seed_range("test3").first == 3000001);
  CHECK_THROWS_AS(seed_range("test4"), InputError);
  CHECK(slurp(a / "staircase_dev_001.yaml") != slurp(t / "staircase_test_001.yaml"));
  for (const auto& e : ea) {
    CHECK(e.min_regrasps >= 1);
    CHECK(fs::exists(a / (e.name + ".yaml")));
  }
  // The bench takes group (family) and min_regrasps from the MANIFEST.
  SuiteRequest q;
  q.scenes_dir = a;
  q.methods = {"rmp"};
  const auto runs = make_runs(q);
  REQUIRE(runs.size() == 4);
  for (const auto& r : runs) {
    const auto it = std::find_if(ea.begin(), ea.end(), [&](const FamilyEntry& e) { return e.name == r.scene; });
    REQUIRE(it != ea.end());
    CHECK(r.group == it->family);
    CHECK(r.min_regrasps == it->min_regrasps);
  }
}

TEST_CASE("results.csv carries min_regrasps after exit_code and still reads files without it", "[bench][families]") {
  const fs::path d = temp_dir("csv");
  RunResult r;
  r.spec = {"generality-dev", "slot", "slot_dev_001", "x.yaml", "rmp", 1, 3};
  r.status = "solved";
  write_results(d / "new.csv", {r});
  const std::string text = slurp(d / "new.csv");
  CHECK(text.substr(0, text.find('\n')).ends_with(",exit_code,min_regrasps,search_validated,load_avg"));
  CHECK(read_results(d / "new.csv").at(0).spec.min_regrasps == 3);
  std::ofstream(d / "old.csv") << "suite,group,scene,scene_file,method,seed,solved,validated,time_s,map_time_s,"
                                  "refine_time_s,nlp_solves,regrasps,status,wall_s,exit_code\n"
                                  "maze,r1,r1_01,a.yaml,rmp,1,true,true,1,0.5,0.5,3,1,solved,1.2,0\n";
  const auto old = read_results(d / "old.csv");
  REQUIRE(old.size() == 1);
  CHECK(old[0].spec.min_regrasps == -1);
  CHECK(old[0].regrasps == 1);
}

TEST_CASE("regrasp scenes: bad options exit 2 naming the option", "[bench][families][cli]") {
  const std::string bin = REGRASP_BIN;
  const fs::path d = temp_dir("cli");
  const auto run = [&](const std::string& args) {
    return sh(bin + " scenes --quiet --out " + (d / "out").string() + " " + args + " 2> " + (d / "err").string());
  };
  const std::vector<std::pair<std::string, std::string>> cases{
      {"--family tree", "--family"},
      {"--count 0", "--count"},
      {"--family maze --size -3", "--size"},
      {"--family maze --size 41", "--size"},
      {"--agent-radius 0.3", "--agent-radius"},
      {"--agent-radius -0.1", "--agent-radius"},
      {"--family maze --corridor 1.0", "--corridor"},
      {"--family slot --agent-radius 0.1 --aspect 2 --clearance 0.05", "--aspect"},
      {"--family slot --shape box", "--shape"},
      {"--family maze --walls 2", "--walls"},
      {"--set train", "--set"},
      {"--family staircase --corners -1", "--corners"},
      {"--shape sphere", "--shape"},
  };
  for (const auto& [args, option] : cases) {
    INFO(args);
    CHECK(run(args) == 2);
    CHECK(slurp(d / "err").find(option) != std::string::npos);
  }
  CHECK(!fs::exists(d / "out" / "MANIFEST"));
  CHECK(sh(bin + " scenes --help > " + (d / "help").string()) == 0);
  const std::string help = slurp(d / "help");
  for (const char* opt : {"--family", "--set", "--count", "--agent-radius", "--corridor", "--shape", "--aspect",
                          "--clearance", "--walls", "--corners", "--size"})
    CHECK(help.find(opt) != std::string::npos);
}

TEST_CASE("the committed generality MANIFESTs hold what the current map says", "[bench][families][classify]") {
  // min_regrasps is the reference of the plan-length target: a map change must regenerate the sets
  // (`regrasp scenes ... --out scenes/generality/SET`). These four changed when the map adopted the one
  // clearance model; they differ in agent and object, so they also share one memo correctly.
  const fs::path dev = fs::path(REGRASP_SOURCE_DIR) / "scenes/generality/dev";
  std::map<std::string, int> manifest;
  for (const auto& e : read_manifest(dev / "MANIFEST")) manifest[e.name] = e.min_regrasps;
  REQUIRE(manifest.size() == 100);
  GraspMemo memo;
  for (const std::string name : {"maze_dev_019", "staircase_dev_020", "serpentine_dev_004", "slot_dev_005"}) {
    INFO(name);
    REQUIRE(manifest.count(name));
    CHECK(classify_scene(dev / (name + ".yaml"), quick_classify(), memo) == manifest[name]);
  }
  CHECK(memo.size() == 4);
}

TEST_CASE("a random start yaw (regrasp scenes --yaw random) turns the object and leaves the rest of the problem", "[bench][families][yaw]") {
  const fs::path d = temp_dir("yaw");
  int turned = 0;
  for (const auto& family : family_names()) {
    FamilyOptions o;
    o.family = family;
    if (family == "maze") o.size = 13;
    if (family != "maze") o.corners = 6;
    FamilyOptions r = o;
    r.yaw = "random";
    for (std::uint64_t seed = 1; seed <= 8; ++seed) {
      const FamilyProblem flat = make_problem(o, seed);
      const FamilyProblem p = make_problem(r, seed);
      INFO(family << " seed " << seed << ": " << p.params);
      CHECK(flat.object_yaw == 0.0);
      CHECK(p.walls.size() == flat.walls.size());
      CHECK(p.object_start == flat.object_start);
      CHECK(p.goal_center == flat.goal_center);
      CHECK(p.params.rfind(flat.params, 0) == 0);  // the same drawn parameters, then yaw=...
      CHECK(p.params.find(" yaw=") != std::string::npos);
      Scene s;
      REQUIRE_NOTHROW(s = load_scene(write_problem(p, family + "_yaw_" + std::to_string(seed), d, "test")));
      CHECK(s.object.yaw == Approx(p.object_yaw));
      CHECK(std::abs(p.object_yaw) <= M_PI);
      turned += p.object_yaw != 0.0;
      CHECK(make_problem(r, seed).object_yaw == p.object_yaw);
    }
  }
  CHECK(turned >= 24);  // of 32: most draws fit
  FamilyOptions bad;
  bad.yaw = "45";
  CHECK_THROWS_WITH(make_problem(bad, 1), Catch::Contains("--yaw: unknown `45`"));
}
