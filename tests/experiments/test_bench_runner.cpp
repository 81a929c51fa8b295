// The benchmark runner with a scripted worker (/bin/sh): statuses, the parent's hard time limit,
// process-group kill, resumability; results.csv round trip; suites and shards.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "planner/core/test_files.h"
#include "bench/results.h"
#include "bench/runner.h"
#include "bench/suites.h"

namespace fs = std::filesystem;
using namespace regrasp::bench;

namespace {

fs::path temp_dir(const std::string& name) { return regrasp::test::named_temp_dir("bench_runner_" + name); }

/// A worker speaking the `regrasp plan` command line: $1 = plan, $2 = scene, then --method M --seed S
/// --time-limit T -o FILE. Behaviour by method: rmp solves and validates, rnd does not solve, rndh
/// hangs (with a child process in its group), rmpfix exits 2 (bad input), rmpfree dies by a signal.
fs::path write_worker(const fs::path& dir) {
  const fs::path script = dir / "worker.sh";
  std::ofstream(script) << R"(#!/bin/sh
[ "$1" = plan ] || exit 2
scene=$2; shift 2
while [ $# -gt 0 ]; do
  case $1 in
    --method) method=$2; shift 2;;
    --seed) seed=$2; shift 2;;
    --time-limit) limit=$2; shift 2;;
    -o) out=$2; shift 2;;
    *) shift;;
  esac
done
echo "worker: $scene $method $seed $limit"
case $method in
  rmp) printf '{"scene":"%s","method":"%s","seed":%s,"solved":true,"validated":true,"time_s":1.5,"map_time_s":1.0,"refine_time_s":0.25,"nlp_solves":7,"regrasps":2,"status":"solved"}' "$scene" "$method" "$seed" > "$out";;
  rnd) printf '{"solved":false,"validated":null,"time_s":0.5,"status":"infeasible"}' > "$out"; exit 1;;
  rndh) sleep 1000 & echo $! > "$(dirname "$out")/child.pid"; wait;;
  rmpfix) echo "error: bad scene" >&2; exit 2;;
  rmpfree) kill -SEGV $$;;
esac
)";
  fs::permissions(script, fs::perms::owner_all);
  return script;
}

RunSpec spec(const std::string& method, std::uint64_t seed = 1) {
  return {"test", "g", "s", "scenes/s.yaml", method, seed};
}

/// True once the process is gone or a zombie (polls up to 10 s).
bool process_ended(pid_t pid) {
  for (int i = 0; i < 500; ++i) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    if (!stat) return true;
    std::string s;
    std::getline(stat, s);
    const auto close = s.rfind(')');
    if (close != std::string::npos && close + 2 < s.size() && s[close + 2] == 'Z') return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

}  // namespace

TEST_CASE("worker_args follow the regrasp plan command line", "[bench][runner]") {
  RunnerOptions o;
  o.time_limit = 12.5;
  const auto a = worker_args(spec("rmp", 3), o, "out/r.json");
  REQUIRE(a == std::vector<std::string>{"plan", "scenes/s.yaml", "--method", "rmp", "--seed", "3", "--time-limit",
                                        "12.5", "-o", "out/r.json"});
  o.replay = false;
  REQUIRE(worker_args(spec("rmp"), o, "r.json").back() == "--no-replay");
}

TEST_CASE("run_all records statuses, kills runs past the limit with their group, and resumes", "[bench][runner]") {
  const fs::path dir = temp_dir("run");
  RunnerOptions o;
  o.worker = write_worker(dir);
  o.out = dir / "out";
  // The limit only has to separate the hanging worker from the others: generous, so that a /bin/sh
  // worker that starts slowly on a loaded machine (or under the sanitizers) is not killed as a timeout.
  o.time_limit = 8.0;  // the other workers take milliseconds (2.5 s is what it was: too close under load)
  o.grace = 1.0;
  o.jobs = 3;
  o.quiet = true;
  const std::vector<RunSpec> specs{spec("rmp"), spec("rnd"), spec("rndh"), spec("rmpfix"), spec("rmpfree"),
                                   spec("rmp", 2)};
  const RunSummary s = run_all(specs, o);
  REQUIRE_FALSE(s.interrupted);
  REQUIRE(s.skipped == 0);
  REQUIRE(s.finished == 6);
  REQUIRE(s.succeeded == 2);

  const auto rows = read_results(o.out / "results.csv");
  REQUIRE(rows.size() == 6);
  std::map<std::string, RunResult> by;
  for (const auto& r : rows) by[r.spec.method + std::to_string(r.spec.seed)] = r;
  const RunResult& ok = by.at("rmp1");
  CHECK(ok.success());
  CHECK(ok.status == "solved");
  CHECK(ok.time_s == Approx(1.5));
  CHECK(ok.map_time_s == Approx(1.0));
  CHECK(ok.refine_time_s == Approx(0.25));
  CHECK(ok.nlp_solves == 7);
  CHECK(ok.regrasps == 2);
  CHECK(ok.exit_code == 0);
  // The machine's load when the run ended (Linux: /proc/loadavg), for the tables' "how busy" line.
  REQUIRE(ok.load_avg.has_value());
  CHECK(*ok.load_avg >= 0.0);
  CHECK(by.at("rnd1").status == "infeasible");
  CHECK_FALSE(by.at("rnd1").solved);
  CHECK(by.at("rnd1").exit_code == 1);
  CHECK(by.at("rndh1").status == "timeout");
  CHECK_FALSE(by.at("rndh1").success());
  CHECK(by.at("rmpfix1").status == "bad_input");
  CHECK(by.at("rmpfree1").status == "crashed");
  CHECK(by.at("rmpfree1").exit_code == -1);
  CHECK(by.at("rmp2").success());
  // The worker's output went to its log; the hanging worker's child died with its process group.
  const fs::path run_dir = o.out / "runs" / "test" / "s";
  std::ifstream log(run_dir / "rmp_s1.log");
  std::string first;
  std::getline(log, first);
  CHECK(first == "worker: scenes/s.yaml rmp 1 8");
  pid_t child = 0;
  std::ifstream(run_dir / "child.pid") >> child;
  REQUIRE(child > 0);
  CHECK(process_ended(child));

  // Resume: nothing runs again; a new seed runs alone.
  const RunSummary again = run_all(specs, o);
  CHECK(again.skipped == 6);
  CHECK(again.finished == 0);
  auto more = specs;
  more.push_back(spec("rmp", 3));
  const RunSummary third = run_all(more, o);
  CHECK(third.skipped == 6);
  CHECK(third.finished == 1);
  CHECK(read_results(o.out / "results.csv").size() == 7);
}

TEST_CASE("run_all rejects bad options before running anything", "[bench][runner]") {
  const fs::path dir = temp_dir("bad");
  RunnerOptions o;
  o.out = dir / "out";
  o.worker = dir / "missing";
  REQUIRE_THROWS_WITH(run_all({spec("rmp")}, o), Catch::Contains("not an executable"));
  o.worker = write_worker(dir);
  o.jobs = 0;
  REQUIRE_THROWS_WITH(run_all({spec("rmp")}, o), Catch::Contains("--jobs"));
  o.jobs = 1;
  o.time_limit = 0;
  REQUIRE_THROWS_WITH(run_all({spec("rmp")}, o), Catch::Contains("--time-limit"));
  REQUIRE_FALSE(fs::exists(o.out / "results.csv"));
}

TEST_CASE("results.csv round trip, quoting, truncated last line", "[bench][results]") {
  const fs::path dir = temp_dir("csv");
  RunResult r;
  r.spec = {"my,suite", "g\"q", "s", "a b/s.yaml", "rmp", 42};
  r.solved = true;
  r.validated = true;
  r.time_s = 3.25;
  r.status = "solved";
  r.nlp_solves = 9;
  append_result(dir / "results.csv", r);
  r.spec.seed = 43;
  r.validated = false;
  append_result(dir / "results.csv", r);
  auto rows = read_results(dir / "results.csv");
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].spec.suite == "my,suite");
  CHECK(rows[0].spec.group == "g\"q");
  CHECK(rows[0].spec.scene_file == "a b/s.yaml");
  CHECK(rows[0].spec.seed == 42);
  CHECK(rows[0].success());
  CHECK_FALSE(rows[1].success());
  CHECK(rows[0].time_s == Approx(3.25));
  CHECK(rows[0].nlp_solves == 9);
  CHECK(finished_keys(dir / "results.csv").size() == 2);
  // A bench killed while writing leaves a partial last line: ignored. A bad middle line is an error.
  std::ofstream(dir / "results.csv", std::ios::app) << "test,g,s,x,rmp,7,tr";
  CHECK(read_results(dir / "results.csv").size() == 2);
  std::ofstream(dir / "results.csv", std::ios::app) << "\n" << csv_row(r) << "\n";
  REQUIRE_THROWS_WITH(read_results(dir / "results.csv"), Catch::Contains("line 4"));
  std::ofstream(dir / "other.csv") << "a,b\n";
  REQUIRE_THROWS_WITH(read_results(dir / "other.csv"), Catch::Contains("header"));
}

TEST_CASE("results.csv keeps the search's own verdict beside the judge's, and older files still read", "[bench][results]") {
  const fs::path dir = temp_dir("csv_judge");
  RunResult r;
  r.spec = {"s", "g", "a", "a.yaml", "rmp", 1};
  r.solved = r.validated = true;
  r.search_validated = true;
  append_result(dir / "results.csv", r);
  r.spec.seed = 2;
  r.search_validated = false;  // the judge says valid, the search's replay said not
  append_result(dir / "results.csv", r);
  r.spec.seed = 3;
  r.search_validated.reset();  // the search did not replay this plan
  append_result(dir / "results.csv", r);
  const auto rows = read_results(dir / "results.csv");
  REQUIRE(rows.size() == 3);
  CHECK(rows[0].search_validated == std::optional<bool>(true));
  CHECK_FALSE(rows[0].judge_differs());
  CHECK(rows[1].judge_differs());
  CHECK_FALSE(rows[2].search_validated.has_value());
  CHECK_FALSE(rows[2].judge_differs());
  // A file of an earlier version (17 columns), resumed by one of 18 and then by this one (19: load_avg).
  const auto drop_last = [](std::string line, int fields) {
    for (int k = 0; k < fields; ++k) line = line.substr(0, line.rfind(','));
    return line;
  };
  RunResult loaded = rows[0];
  loaded.load_avg = 1.25;
  const std::string row = csv_row(loaded);
  std::ofstream(dir / "old.csv") << drop_last(csv_header(), 2) << "\n"
                                 << drop_last(row, 2) << "\n"
                                 << drop_last(row, 1) << "\n"
                                 << row << "\n";
  const auto old = read_results(dir / "old.csv");
  REQUIRE(old.size() == 3);
  CHECK_FALSE(old[0].search_validated.has_value());
  CHECK_FALSE(old[1].load_avg.has_value());
  CHECK(old[2].load_avg == std::optional<double>(1.25));
  CHECK(old[2].search_validated == std::optional<bool>(true));
}

TEST_CASE("suites list the paper grid, shards are disjoint and cover it", "[bench][suites]") {
  SuiteRequest q;
  q.root = REGRASP_SOURCE_DIR;
  q.suite = "scenes";
  CHECK(make_runs(q).size() == 6 * 10 * 5);
  q.suite = "maze";
  const auto maze = make_runs(q);
  CHECK(maze.size() == 100 * 5);
  std::map<std::string, int> sets;
  for (const auto& r : maze) sets[r.group] += r.method == "rmp";
  CHECK(sets == std::map<std::string, int>{{"r1", 36}, {"r2", 37}, {"r3", 18}, {"r4", 9}});
  q.suite = "quick";
  const auto quick = make_runs(q);
  CHECK(quick.size() == 6);
  q.suite = "paper";
  q.methods = {"rmp", "rndh"};
  const auto paper = make_runs(q);
  CHECK(paper.size() == (60 + 100) * 2);
  // Seeds: run r uses seed + r, the same for every method.
  q.suite = "scenes";
  q.seed = 100;
  std::set<std::uint64_t> seeds;
  for (const auto& r : make_runs(q)) seeds.insert(r.seed);
  CHECK(seeds == std::set<std::uint64_t>{100, 101, 102, 103, 104, 105, 106, 107, 108, 109});

  std::set<std::string> all;
  size_t total = 0;
  for (int i = 0; i < 3; ++i) {
    const auto part = shard_runs(paper, parse_shard(std::to_string(i) + "/3"));
    total += part.size();
    for (const auto& r : part) all.insert(r.key());
  }
  CHECK(total == paper.size());
  CHECK(all.size() == paper.size());

  // --every 4: every 4th scene of each group, with every method and seed of it (r1 has 36 scenes: 9).
  const auto sample = every_kth_scene(paper, 4);
  std::map<std::string, std::set<std::string>> sampled;  // group -> scenes
  std::map<std::string, int> per_scene;
  for (const auto& r : sample) {
    sampled[r.group].insert(r.scene);
    ++per_scene[r.scene_file];
  }
  CHECK(sampled["r1"].size() == 9);
  CHECK(sampled["r2"].size() == 10);  // 37 scenes: the 1st, 5th, ..., 37th
  CHECK(sampled["r4"].size() == 3);
  CHECK(sampled["cage"].size() == 1);  // a scene of its own group: always in
  for (const auto& [file, n] : per_scene) CHECK(n == (file.find("maze_sets") != std::string::npos ? 2 : 20));
  CHECK(every_kth_scene(paper, 1).size() == paper.size());
  REQUIRE_THROWS_WITH(every_kth_scene(paper, 0), Catch::Contains("--every 0"));

  REQUIRE_THROWS_WITH(parse_shard("3/3"), Catch::Contains("0 <= I < N"));
  REQUIRE_THROWS_WITH(parse_shard("1-3"), Catch::Contains("expected I/N"));
  q.methods = {"rmp", "astar"};
  REQUIRE_THROWS_WITH(make_runs(q), Catch::Contains("unknown method `astar`"));
  // Option sets make methods of their own, keyed and run under their names.
  q.methods = {"rmp", "rmp+paper", "rmpfix+tried"};
  const auto with_sets = make_runs(q);
  CHECK(with_sets.size() == 6 * 10 * 3);
  CHECK(std::count_if(with_sets.begin(), with_sets.end(), [](const RunSpec& r) { return r.method == "rmp+paper"; }) == 60);
  q.methods = {"rmp+no-bogus"};
  REQUIRE_THROWS_WITH(make_runs(q), Catch::Contains("unknown method `rmp+no-bogus`") &&
                                        Catch::Contains("unknown option 'no-bogus'") && Catch::Contains("premap"));
  q.methods = {};
  q.suite = "nope";
  REQUIRE_THROWS_WITH(make_runs(q), Catch::Contains("unknown suite `nope`"));
  q.scenes_dir = temp_dir("empty_scenes");
  REQUIRE_THROWS_WITH(make_runs(q), Catch::Contains("no *.yaml"));
}

TEST_CASE("bench --scenes runs every scene file of a folder as its own suite", "[bench][suites]") {
  SuiteRequest q;
  q.scenes_dir = fs::path(REGRASP_SOURCE_DIR) / "scenes" / "maze_sets" / "r4";
  q.methods = {"rmp"};
  const auto runs = make_runs(q);
  REQUIRE(runs.size() == 9);
  CHECK(runs.front().suite == "r4");
  CHECK(runs.front().scene == "r4_01");
  CHECK(runs.front().group == "r4_01");
}

TEST_CASE("bench --scenes and suite puzzles read rai .g worlds below a folder, not their included parts",
          "[bench][suites][rai]") {
  // A folder laid out as the published puzzles are: one YAML scene at the top, .g worlds in subfolders
  // sharing an included base file, and a hidden cache folder.
  const fs::path bench = temp_dir("puzzle_folders");
  const fs::path rai = fs::path(REGRASP_SOURCE_DIR) / "tests" / "data" / "rai";
  fs::create_directories(bench / "puzzles");
  fs::copy_file(fs::path(REGRASP_SOURCE_DIR) / "scenes" / "cage_small.yaml", bench / "puzzles" / "cage_small.yaml");
  fs::create_directories(bench / "rai-puzzles" / "set" / "blocks");
  fs::create_directories(bench / "rai-puzzles" / "set" / "lock");
  fs::create_directories(bench / "rai-puzzles" / ".regrasp-cache");
  fs::copy_file(rai / "base.g", bench / "rai-puzzles" / "set" / "base.g");
  for (const std::string name : {"blocks", "lock"}) {
    std::ifstream in(rai / (name + ".g"));
    std::string line, text;
    while (std::getline(in, line))  // the base file is one folder up now
      text += (line.rfind("Include", 0) == 0 ? std::string("Include: <../base.g>") : line) + "\n";
    std::ofstream(bench / "rai-puzzles" / "set" / name / (name + ".g")) << text;
  }
  std::ofstream(bench / "rai-puzzles" / ".regrasp-cache" / "hidden.g") << "x {}\n";

  SuiteRequest q;
  q.methods = {"rmp"};
  q.scenes_dir = bench / "rai-puzzles";
  auto runs = make_runs(q);
  REQUIRE(runs.size() == 2);
  CHECK(runs[0].scene == "blocks");
  CHECK(runs[1].scene == "lock");
  CHECK(runs[0].suite == "rai-puzzles");
  CHECK(runs[0].group == "blocks");

  q.scenes_dir.clear();
  q.suite = "puzzles";
  q.benchmarks = bench;
  runs = make_runs(q);
  CHECK(runs.size() == 3 * 10);  // three scenes, 10 runs each by default
  std::set<std::string> scenes;
  for (const auto& r : runs) scenes.insert(r.group);
  CHECK(scenes == std::set<std::string>{"cage_small", "blocks", "lock"});
  CHECK(default_time_limit("puzzles") == 60.0);

  // Two worlds of one name would share run keys.
  fs::create_directories(bench / "rai-puzzles" / "other");
  fs::copy_file(bench / "rai-puzzles" / "set" / "lock" / "lock.g", bench / "rai-puzzles" / "other" / "lock.g");
  REQUIRE_THROWS_WITH(make_runs(q), Catch::Contains("a second scene named `lock`") && Catch::Contains("rename"));
  q.benchmarks = bench / "nowhere";
  REQUIRE_THROWS_WITH(make_runs(q), Catch::Contains("--benchmarks DIR") && Catch::Contains("not found"));
}
