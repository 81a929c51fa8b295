// `regrasp bench` and `regrasp bench-merge` end to end, with a scripted worker (the runner's
// behaviour, not the planners: the planners have their own tests), and `regrasp mazes` errors.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "planner/core/test_files.h"
#include "bench/results.h"

namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) { return regrasp::test::named_temp_dir("bench_cli_" + name); }

int sh(const std::string& command) {
  const int s = std::system(command.c_str());
  return WIFEXITED(s) ? WEXITSTATUS(s) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Solves and validates every run except method rnd on maze1 (not solved).
fs::path worker(const fs::path& dir) {
  const fs::path w = dir / "worker.sh";
  std::ofstream(w) << R"(#!/bin/sh
scene=$2; shift 2
while [ $# -gt 0 ]; do case $1 in --method) m=$2; shift 2;; --seed) s=$2; shift 2;; -o) o=$2; shift 2;; *) shift;; esac; done
case "$scene:$m" in
  *maze1*:rnd) printf '{"solved":false,"validated":null,"time_s":2.0,"status":"timeout"}' > "$o"; exit 1;;
  *) printf '{"solved":true,"validated":true,"time_s":%s.5,"map_time_s":1.0,"refine_time_s":0.5,"nlp_solves":3,"regrasps":1,"status":"solved"}' "$s" > "$o";;
esac
)";
  fs::permissions(w, fs::perms::owner_all);
  return w;
}

}  // namespace

TEST_CASE("bench --shard slices merge into the same tables as one bench", "[bench][cli]") {
  const fs::path d = temp_dir("merge");
  const std::string bin = REGRASP_BIN;
  const std::string common = bin + " bench --suite quick --quiet --worker " + worker(d).string() + " --root " +
                             REGRASP_SOURCE_DIR + " --out ";
  REQUIRE(sh(common + (d / "all").string()) == 0);
  REQUIRE(sh(common + (d / "s0").string() + " --shard 0/2") == 0);
  REQUIRE(sh(common + (d / "s1").string() + " --shard 1/2") == 0);
  const auto all = regrasp::bench::read_results(d / "all" / "results.csv");
  const auto s0 = regrasp::bench::read_results(d / "s0" / "results.csv");
  const auto s1 = regrasp::bench::read_results(d / "s1" / "results.csv");
  REQUIRE(all.size() == 6);
  REQUIRE(s0.size() + s1.size() == 6);
  REQUIRE(sh(bin + " bench-merge " + (d / "s0").string() + " " + (d / "s1").string() + " " + (d / "s0").string() +
             " --out " + (d / "merged").string() + " > /dev/null") == 0);
  const auto merged = regrasp::bench::read_results(d / "merged" / "results.csv");
  REQUIRE(merged.size() == 6);  // s0 given twice: its runs are taken once
  for (const char* f : {"table1.md", "table2.md", "fig5.png", "ompl.log"}) CHECK(fs::exists(d / "merged" / f));
  // The tables depend only on the runs (not their order): same rows as the single bench.
  const auto rows = [](const std::string& table) {
    std::istringstream in(table);
    std::string out;
    for (std::string l; std::getline(in, l);)
      if (l.rfind("| ", 0) == 0) out += l + "\n";
    return out;
  };
  CHECK(rows(slurp(d / "merged" / "table1.md")) == rows(slurp(d / "all" / "table1.md")));
  CHECK(rows(slurp(d / "merged" / "table2.md")) == rows(slurp(d / "all" / "table2.md")));
  CHECK(slurp(d / "all" / "table1.md").find("| Maze1 (1) | **100.0** (1/1) / n/a | **0.0** (0/1) / n/a |") !=
        std::string::npos);
  // A folder without bench.json (results.csv alone) merges too, and the base seed stays the runs'.
  fs::create_directories(d / "bare");
  fs::copy_file(d / "s1" / "results.csv", d / "bare" / "results.csv");
  REQUIRE(sh(bin + " bench-merge " + (d / "s0").string() + " " + (d / "bare").string() + " --out " +
             (d / "merged2").string() + " > /dev/null") == 0);
  CHECK(nlohmann::json::parse(slurp(d / "merged2" / "bench.json")).value("seed", 0) == 1);
  // Every bench.json names the build's commit and the machine; a merge of one commit's shards names it once.
  const auto settings = nlohmann::json::parse(slurp(d / "s0" / "bench.json"));
  const std::string commit = settings.value("commit", ""), machine = settings.value("machine", "");
  CHECK_FALSE(commit.empty());
  CHECK(machine.find(" cores") != std::string::npos);
  const auto merged_settings = nlohmann::json::parse(slurp(d / "merged" / "bench.json"));
  CHECK(merged_settings.value("commit", "") == commit);
  CHECK(merged_settings.value("machine", "") == machine);
  CHECK(slurp(d / "merged" / "table1.md").find("Commit: " + commit) != std::string::npos);
  // Resume: the same command again runs nothing new.
  REQUIRE(sh(common + (d / "all").string()) == 0);
  CHECK(regrasp::bench::read_results(d / "all" / "results.csv").size() == 6);
}

TEST_CASE("bench --no-grasp-cache turns the workers' grasp cache off", "[bench][cli]") {
  // The workers inherit REGRASP_GRASP_CACHE=off; a worker script records what it sees.
  const fs::path d = temp_dir("no_grasp_cache");
  const fs::path w = d / "worker.sh";
  std::ofstream(w) << "#!/bin/sh\necho \"$REGRASP_GRASP_CACHE\" >> " << (d / "seen.txt").string()
                   << "\nexit 1\n";
  fs::permissions(w, fs::perms::owner_all);
  const std::string bench = std::string(REGRASP_BIN) + " bench --suite quick --methods rmp --quiet --worker " +
                            w.string() + " --root " + REGRASP_SOURCE_DIR + " --out ";
  CHECK(sh(bench + (d / "off").string() + " --no-grasp-cache") == 0);
  CHECK(slurp(d / "seen.txt") == "off\noff\noff\n");  // quick: 3 scenes x rmp
}

TEST_CASE("bench: a shard with no runs (more shards than runs) is an empty, mergeable result", "[bench][cli]") {
  const std::string bin = REGRASP_BIN;
  const std::string scenes = std::string(REGRASP_SOURCE_DIR) + "/scenes/test";  // fewer than 100 scene files
  const fs::path out = temp_dir("empty_shard");
  CHECK(sh(bin + " bench --scenes " + scenes + " --methods rmp --shard 99/100 --dry-run > " +
           (out / "list.txt").string()) == 0);
  CHECK(slurp(out / "list.txt").empty());
  CHECK(sh(bin + " bench --scenes " + scenes + " --methods rmp --shard 99/100 --quiet --out " + (out / "b").string()) == 0);
  CHECK(regrasp::bench::read_results(out / "b" / "results.csv").empty());
  CHECK(fs::exists(out / "b" / "table1.md"));
}

TEST_CASE("bench and mazes reject bad arguments with exit code 2", "[bench][cli]") {
  const std::string bin = REGRASP_BIN;
  CHECK(sh(bin + " bench --suite nope --dry-run 2> /dev/null") == 2);
  CHECK(sh(bin + " bench --methods rmp,xyz --dry-run 2> /dev/null") == 2);
  CHECK(sh(bin + " bench --shard 2/2 --dry-run 2> /dev/null") == 2);
  CHECK(sh(bin + " bench --scenes /nonexistent --dry-run 2> /dev/null") == 2);
  CHECK(sh(bin + " bench-merge /nonexistent --out /tmp/x 2> /dev/null") == 2);
  CHECK(sh(bin + " mazes --classify /nonexistent.yaml 2> /dev/null") == 2);
}

TEST_CASE("bench --suite quick runs the real planners and writes every output", "[bench][cli][quick]") {
  const fs::path d = temp_dir("quick");
  const std::string bin = REGRASP_BIN;
  REQUIRE(sh(bin + " bench --suite quick --jobs 2 --quiet --root " + REGRASP_SOURCE_DIR + " --out " + d.string()) == 0);
  const auto rows = regrasp::bench::read_results(d / "results.csv");
  REQUIRE(rows.size() == 6);
  for (const auto& r : rows) {
    INFO(r.spec.scene << " " << r.spec.method << ": " << r.status);
    CHECK(r.status != "crashed");
    CHECK(r.status != "bad_input");
    CHECK(fs::exists(d / "runs" / "quick" / r.spec.scene / (r.spec.method + "_s1.json")));
  }
  for (const char* f : {"table1.md", "table2.md", "fig5.png", "ompl.log", "bench.json"}) CHECK(fs::file_size(d / f) > 0);
}
