// Tables I and II, the paper numbers file, Fig. 5 and the OMPL log from given results.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <algorithm>
#include <sstream>

#include "planner/core/test_files.h"
#include "bench/report.h"

namespace fs = std::filesystem;
using namespace regrasp::bench;

namespace {

RunResult run(const std::string& group, const std::string& scene, const std::string& method, std::uint64_t seed,
              bool solved, bool validated, double time_s, double map_s = 0.0, double refine_s = 0.0) {
  RunResult r;
  r.spec = {"t", group, scene, scene + ".yaml", method, seed};
  r.solved = solved;
  r.validated = validated;
  r.time_s = time_s;
  r.map_time_s = map_s;
  r.refine_time_s = refine_s;
  r.status = solved ? (validated ? "solved" : "not_validated") : "timeout";
  return r;
}

PaperNumbers paper() { return load_paper_numbers(fs::path(REGRASP_SOURCE_DIR) / "experiments/paper_numbers.json"); }

/// The Markdown row starting with `| label`.
std::string row(const std::string& table, const std::string& label) {
  std::istringstream in(table);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("| " + label, 0) == 0) return line;
  return "";
}

}  // namespace

TEST_CASE("the paper numbers file holds Tables I and II", "[bench][report]") {
  const PaperNumbers p = paper();
  REQUIRE(p.methods.size() == 5);
  CHECK(p.method_label("rmpfree") == "RMPfree");
  CHECK(p.row_label("cage_small") == "Cage-Small");
  CHECK(*p.table1.at("r4").at("rmp") == Approx(77.7));
  CHECK(*p.table1.at("r2").at("rmpfree") == Approx(83.7));
  CHECK_FALSE(p.table1.at("cage").at("rnd").has_value());  // '-' in the paper
  CHECK(p.table2.at("maze2").at("rndh")->mean == Approx(974.43));
  CHECK(*p.table2.at("tunnel").at("rmp")->refine_mean == Approx(34.43));
  CHECK_FALSE(p.table2.at("maze2").at("rmpfix").has_value());
  int sizes = 0;
  for (const auto& r : p.rows) sizes += r.group[0] == 'r' ? r.size : 0;
  CHECK(sizes == 100);
}

TEST_CASE("Table I counts only solved and validated runs, paper value beside", "[bench][report]") {
  const std::vector<RunResult> rs{
      run("cage_small", "cage_small", "rmp", 1, true, true, 2.0),  run("cage_small", "cage_small", "rmp", 2, true, false, 2.0),
      run("cage_small", "cage_small", "rmp", 3, false, false, 30), run("cage_small", "cage_small", "rmp", 4, true, true, 4.0),
      run("r2", "r2_01", "rmp", 1, true, true, 10.0),             run("r2", "r2_02", "rmp", 1, false, false, 60.0),
      run("mine", "mine", "rnd", 1, true, true, 1.0)};
  const std::string t1 = table1_markdown(rs, paper(), {});
  CHECK(row(t1, "Test set") == "| Test set (size) | RMP | RND |");
  CHECK(row(t1, "Cage-Small") == "| Cage-Small (1) | **50.0** (2/4) / 100 | — / 100 |");
  CHECK(row(t1, "r2") == "| r2 (2) | **50.0** (1/2) / 86.4 | — / 72.9 |");
  CHECK(row(t1, "mine") == "| mine (1) | — / n/a | **100.0** (1/1) / n/a |");
  // Paper rows come first, in the paper's order.
  CHECK(t1.find("| Cage-Small") < t1.find("| r2"));
  CHECK(t1.find("| r2") < t1.find("| mine"));
}

TEST_CASE("Table II gives mean and std of successful runs with map and refinement split", "[bench][report]") {
  const std::vector<RunResult> rs{run("tunnel", "tunnel", "rmp", 1, true, true, 10.0, 6.0, 3.0),
                                  run("tunnel", "tunnel", "rmp", 2, true, true, 14.0, 8.0, 5.0),
                                  run("tunnel", "tunnel", "rmp", 3, true, false, 100.0, 1.0, 1.0),
                                  run("tunnel", "tunnel", "rnd", 1, false, false, 30.0),
                                  run("r3", "r3_01", "rmp", 1, true, true, 5.0)};
  const std::string t2 = table2_markdown(rs, paper(), {});
  // mean 12, sample std 2.83; refinement 4 +- 1.41; map 7 +- 1.41.
  CHECK(row(t2, "Tunnel (ours)") == "| Tunnel (ours) | 12.00 ± 2.83 [4.00 ± 1.41] {7.00 ± 1.41} (2) | - |");
  CHECK(row(t2, "Tunnel (paper)") == "| Tunnel (paper) | 94.32 ± 0.86 [34.43 ± 0.50] | - |");
  CHECK(row(t2, "r3") == "");  // sets are in Fig. 5, not in Table II
}

TEST_CASE("methods with option sets are their own columns in both tables", "[bench][report]") {
  const std::vector<RunResult> rs{run("maze1", "maze1", "rmp", 1, true, true, 1.0, 0.5, 0.5),
                                  run("maze1", "maze1", "rmp+paper", 1, true, true, 3.0, 0.5, 2.5),
                                  run("maze1", "maze1", "rmp+no-premap", 1, false, false, 30.0)};
  const PaperNumbers p = paper();
  CHECK(p.method_label("rmp+paper") == "RMP+paper");
  CHECK(p.method_label("rmpfix+tried+no-comfort") == "RMPfix+tried+no-comfort");
  const std::string t1 = table1_markdown(rs, p, {});
  CHECK(row(t1, "Test set") == "| Test set (size) | RMP | RMP+paper | RMP+no-premap |");
  CHECK(row(t1, "Maze1") == "| Maze1 (1) | **100.0** (1/1) / n/a | **100.0** (1/1) / n/a | **0.0** (0/1) / n/a |");
  const std::string t2 = table2_markdown(rs, p, {});
  CHECK(row(t2, "Maze1 (ours)") ==
        "| Maze1 (ours) | 1.00 ± 0.00 [0.50 ± 0.00] {0.50 ± 0.00} (1) | 3.00 ± 0.00 [2.50 ± 0.00] {0.50 ± 0.00} (1) | - |");
  CHECK(row(t2, "Maze1 (paper)") == "| Maze1 (paper) | 30.38 ± 0.17 [17.37 ± 0.12] | n/a | n/a |");
}

TEST_CASE("Fig. 5 is written as a PNG and the OMPL log lists every run with typed properties", "[bench][report]") {
  const fs::path dir = regrasp::test::named_temp_dir("bench_report");
  std::vector<RunResult> rs;
  for (int i = 0; i < 6; ++i) {
    rs.push_back(run("r2", "r2_0" + std::to_string(i), "rmp", 1, true, true, 3.0 + i));
    rs.push_back(run("r4", "r4_0" + std::to_string(i), "rndh", 1, i % 2 == 0, true, 40.0 * (i + 1)));
  }
  rs.push_back(run("cage", "cage", "rmp", 1, true, true, 8.0));
  ReportInfo info{"regrasp bench --suite x", "2026-01-01", 60.0, 7, 123.0, "0123abcd", "2 cores, Test CPU, 24 GiB"};
  write_reports(rs, paper(), info, dir);
  {  // the tables name the commit and the machine that made them
    std::ifstream t1(dir / "table1.md");
    const std::string md((std::istreambuf_iterator<char>(t1)), std::istreambuf_iterator<char>());
    CHECK(md.find("Commit: 0123abcd") != std::string::npos);
    CHECK(md.find("Machine: 2 cores, Test CPU, 24 GiB") != std::string::npos);
  }
  std::ifstream png(dir / "fig5.png", std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  CHECK(std::string(magic + 1, 3) == "PNG");
  for (const char* f : {"table1.md", "table2.md", "ompl.log"}) CHECK(fs::file_size(dir / f) > 100);

  std::ifstream log(dir / "ompl.log");
  std::vector<std::string> lines;
  for (std::string l; std::getline(log, l);) lines.push_back(l);
  CHECK(lines[1] == "Experiment regrasp_bench");
  CHECK(std::find(lines.begin(), lines.end(), "7 is the random seed") != lines.end());
  CHECK(std::find(lines.begin(), lines.end(), "60 seconds per run") != lines.end());
  const auto planners = std::find(lines.begin(), lines.end(), "3 planners");
  REQUIRE(planners != lines.end());
  // Walk the planner blocks as ompl_benchmark_statistics.py does and count the runs.
  size_t i = static_cast<size_t>(planners - lines.begin()) + 1;
  int runs = 0;
  for (int p = 0; p < 3; ++p) {
    ++i;  // name
    const int common = std::stoi(lines[i++]);
    i += static_cast<size_t>(common);
    const int props = std::stoi(lines[i++]);
    CHECK(props == 10);
    CHECK(lines[i] == "time REAL");
    i += static_cast<size_t>(props);
    const int n = std::stoi(lines[i++]);
    for (int k = 0; k < n; ++k, ++i) CHECK(std::count(lines[i].begin(), lines[i].end(), ';') == props);
    runs += n;
    CHECK(lines[i++] == ".");
  }
  CHECK(runs == static_cast<int>(rs.size()));
  CHECK(i == lines.size());
}

TEST_CASE("the generality report counts per family, plan length against min_regrasps, and the time curve",
          "[bench][report]") {
  auto gen = [](const std::string& family, int k, bool ok, int regrasps, double t, int min_regrasps) {
    RunResult r = run(family, family + "_" + std::to_string(k), "rmp", 1, ok, ok, t);
    r.spec.min_regrasps = min_regrasps;
    r.regrasps = regrasps;
    return r;
  };
  const std::vector<RunResult> results{gen("maze", 1, true, 3, 2.0, 3), gen("maze", 2, true, 9, 4.0, 5),
                                       gen("maze", 3, false, 0, 60.0, 20), gen("slot", 1, true, 1, 1.0, 1)};
  CHECK(has_generality_runs(results));
  CHECK_FALSE(has_generality_runs({run("Tunnel", "tunnel", "rmp", 1, true, true, 1.0)}));
  const std::string md = generality_markdown(results, paper(), ReportInfo{"regrasp bench", "today", 60.0, 1, 1.0, "", ""});
  // Success: 2 of 3 mazes, median of 2 s and 4 s; plan length: one +0, one +4 (3 or more).
  CHECK(row(md, "maze").find("66.7 (2/3), 3.00 s") != std::string::npos);
  CHECK(row(md, "**all**").find("75.0 (3/4)") != std::string::npos);
  CHECK(md.find("| maze | 1 / 0 / 0 / 1; 33.3 % |") != std::string::npos);
  CHECK(md.find("RMP: timeout 1") != std::string::npos);
  CHECK(row(md, "3-5").find("3.00 (2/2)") != std::string::npos);
  CHECK(row(md, "16-20").find("- (0/1)") != std::string::npos);
  // Areas: these scene files do not exist, so no run has one and every area row is empty.
  CHECK(row(md, "0-10").find("- |") != std::string::npos);
  const fs::path png = regrasp::test::named_temp_dir("time_vs_regrasps") / "time_vs_regrasps.png";
  write_time_vs_regrasps(results, paper(), png);
  std::ifstream in(png, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  CHECK(std::string(magic + 1, 3) == "PNG");
  fs::remove(png);
}

TEST_CASE("load_paper_numbers names the file and the problem", "[bench][report]") {
  const fs::path f = regrasp::test::named_temp_dir("paper_numbers") / "paper_numbers.json";
  std::ofstream(f) << R"({"methods": [{"id": "rmp"}], "rows": [], "table1": {}, "table2": {}})";
  REQUIRE_THROWS_WITH(load_paper_numbers(f), Catch::Contains(f.string()) && Catch::Contains("label"));
  std::ofstream(f) << "{";
  REQUIRE_THROWS_WITH(load_paper_numbers(f), Catch::Contains("not JSON"));
}

TEST_CASE("the generality report bins the time by the area of each run's scene file", "[bench][report]") {
  // basic.yaml: bounds 2 x 2 m (4 m²); serpentine_loop.yaml: 8.352 x 7.888 m (65.9 m²).
  auto gen = [](const std::string& file, bool ok, double t) {
    RunResult r = run("f", fs::path(file).stem().string(), "rmp", 1, ok, ok, t);
    r.spec.scene_file = (fs::path(REGRASP_SOURCE_DIR) / "scenes/test" / file).string();
    r.spec.min_regrasps = 1;
    r.regrasps = 1;
    return r;
  };
  CHECK(scene_area(fs::path(REGRASP_SOURCE_DIR) / "scenes/test/basic.yaml") == Approx(4.0));
  CHECK(std::isnan(scene_area("no-such-scene.yaml")));
  const std::vector<RunResult> results{gen("basic.yaml", true, 1.0), gen("basic.yaml", true, 3.0),
                                       gen("serpentine_loop.yaml", false, 60.0),
                                       gen("serpentine_loop.yaml", true, 5.0)};
  const std::string md = generality_markdown(results, paper(), ReportInfo{"regrasp bench", "today", 60.0, 1, 1.0, "", ""});
  CHECK(md.find("against the scene area") != std::string::npos);
  CHECK(row(md, "0-10").find("2.00 (2/2)") != std::string::npos);
  CHECK(row(md, "50-100").find("5.00 (1/2)") != std::string::npos);
  CHECK(row(md, "800+").find("- |") != std::string::npos);
}
