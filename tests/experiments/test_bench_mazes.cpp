// The maze set generator: layouts are valid mazes, problems load as scenes, generation is deterministic.
#include <catch2/catch.hpp>

#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "planner/core/test_files.h"
#include "bench/maze_gen.h"
#include "bench_test_util.h"
#include "core/scene.h"

namespace fs = std::filesystem;
using namespace regrasp;
using namespace regrasp::bench;

namespace {

using testing::slurp;
using testing::tree;

int connected_free_cells(const MazeLayout& l) {
  const auto cells = l.free_cells();
  std::vector<std::vector<bool>> seen(l.n(), std::vector<bool>(l.n(), false));
  std::deque<Cell> q{cells.front()};
  seen[cells.front().row][cells.front().col] = true;
  int count = 0;
  while (!q.empty()) {
    const Cell c = q.front();
    q.pop_front();
    ++count;
    for (const Cell d : {Cell{1, 0}, Cell{-1, 0}, Cell{0, 1}, Cell{0, -1}}) {
      const Cell nb{c.row + d.row, c.col + d.col};
      if (l.free(nb) && !seen[nb.row][nb.col]) {
        seen[nb.row][nb.col] = true;
        q.push_back(nb);
      }
    }
  }
  return count;
}

fs::path temp_dir(const std::string& name) { return regrasp::test::named_temp_dir("bench_" + name); }

}  // namespace

TEST_CASE("random layouts are connected mazes with corridors and rooms", "[bench][mazes]") {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const MazeLayout l = random_layout(seed);
    REQUIRE(l.n() == 8);
    const auto cells = l.free_cells();
    REQUIRE(cells.size() >= 12);
    REQUIRE(connected_free_cells(l) == static_cast<int>(cells.size()));
    // No 3 x 3 block of free cells: corridors are one cell wide and rooms 2 x 2 (or 2 x 3 at an end).
    for (int r = 0; r + 2 < l.n(); ++r)
      for (int c = 0; c + 2 < l.n(); ++c) {
        int n = 0;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) n += l.free({r + i, c + j});
        REQUIRE(n < 9);
      }
    // The same seed gives the same layout.
    REQUIRE(random_layout(seed).rows == l.rows);
  }
  // Different seeds give different layouts (at least most of the time).
  int distinct = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) distinct += random_layout(seed).rows != random_layout(seed + 100).rows;
  REQUIRE(distinct >= 15);
}

TEST_CASE("random problems are valid scenes with distinct free cells", "[bench][mazes]") {
  const fs::path dir = temp_dir("problems") / "r1";
  fs::create_directories(dir);
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const MazeProblem p = random_problem(seed);
    REQUIRE(p.layout.free(p.agent));
    REQUIRE(p.layout.free(p.object));
    REQUIRE(p.layout.free(p.goal));
    REQUIRE_FALSE(p.agent == p.object);
    REQUIRE_FALSE(p.goal == p.object);
    const fs::path file = dir / "p.yaml";
    std::ofstream(file) << scene_yaml(p, "p", std::string(REGRASP_SOURCE_DIR) + "/robots/disc_agent_r20.urdf", "test");
    const Scene s = load_scene(file);  // validates: starts collision-free and in bounds, goal in bounds
    REQUIRE(s.agent.radius == Approx(0.2));
    const auto o = p.layout.center(p.object);
    REQUIRE(s.object.start.x() == Approx(o[0]));
    REQUIRE(s.object.start.y() == Approx(o[1]));
    // Agent and object do not overlap: different cells of 0.5 m, agent radius 0.2 + box half-diagonal 0.18.
    REQUIRE((s.agent_start - s.object.start).norm() >= 0.5 - 1e-9);
  }
}

TEST_CASE("generate_maze_sets is deterministic and classifies every kept problem", "[bench][mazes]") {
  MazeSetOptions o;
  o.seed = 7;
  o.sizes = {2, 1, 0, 0};
  o.classify.voxel = 0.05;  // coarse and quick; the committed sets use 0.025 m
  o.classify.grasps.count = 12;
  o.classify.grasps.samples = 120;
  o.robot = std::string(REGRASP_SOURCE_DIR) + "/robots/disc_agent_r20.urdf";
  const fs::path a = temp_dir("gen_a"), b = temp_dir("gen_b");
  const auto ea = generate_maze_sets(a, o);
  o.classify.threads = 1;  // thread count must not change the classification
  const auto eb = generate_maze_sets(b, o);
  REQUIRE(ea.size() == 3);
  REQUIRE(tree(a) == tree(b));
  REQUIRE(tree(a).size() == 4);  // 3 scenes + MANIFEST

  const auto manifest = read_manifest(a / "MANIFEST");
  REQUIRE(manifest.size() == 3);
  GraspMemo cache;
  for (const auto& e : manifest) {
    CHECK(e.set == "r" + std::to_string(e.min_regrasps));
    const fs::path file = a / e.set / (e.name + ".yaml");
    REQUIRE(fs::exists(file));
    CHECK(load_scene(file).name == e.name);
    CHECK(classify_scene(file, o.classify, cache) == e.min_regrasps);
    // The manifest seed reproduces the problem alone.
    const MazeProblem p = random_problem(e.seed);
    CHECK(slurp(file).find("agent_start: [" ) != std::string::npos);
    const auto ob = p.layout.center(p.object);
    CHECK(load_scene(file).object.start.x() == Approx(ob[0]));
  }
  // Another seed, other problems.
  o.seed = 8;
  const fs::path c = temp_dir("gen_c");
  (void)generate_maze_sets(c, o);
  REQUIRE(tree(a) != tree(c));
}

TEST_CASE("read_manifest rejects malformed lines with the line number", "[bench][mazes]") {
  const fs::path d = temp_dir("manifest");
  std::ofstream(d / "MANIFEST") << "# header\nr1_01 r1 1 42\nr1_02 r1 one 43\n";
  REQUIRE_THROWS_WITH(read_manifest(d / "MANIFEST"), Catch::Contains("line 3") && Catch::Contains("name set"));
  REQUIRE_THROWS_WITH(read_manifest(d / "none"), Catch::Contains("cannot open"));
}
