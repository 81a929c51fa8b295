// `regrasp bench` (the experiment grid, resumable, sharded) and `regrasp bench-merge`.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "bench/report.h"
#include "bench/runner.h"
#include "bench/suites.h"
#include "cli/commands.h"
#include "core/error.h"
#include "core/limits.h"
#include "regrasp_build_info.h"

namespace regrasp::cli {
namespace {

namespace fs = std::filesystem;

std::string now_iso() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S %Z", std::localtime(&t));
  return buf;
}

/// "N cores, CPU MODEL, M GiB" of this machine from /proc (Linux); the parts it cannot read are left out.
std::string machine_description() {
  std::string out = std::to_string(std::max(1L, ::sysconf(_SC_NPROCESSORS_ONLN))) + " cores";
  std::ifstream cpu("/proc/cpuinfo");
  for (std::string line; std::getline(cpu, line);)
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) {
      out += ", " + line.substr(line.find(':') + 2);
      break;
    }
  std::ifstream mem("/proc/meminfo");
  std::string key;
  long kib = 0;
  if (mem >> key >> kib && key == "MemTotal:")
    out += ", " + std::to_string(static_cast<int>(std::lround(kib / 1048576.0))) + " GiB";
  return out;
}

std::string command_line(const std::vector<std::string>& args) {
  std::string s = "regrasp";
  for (const auto& a : args) s += " " + a;
  return s;
}

/// DIR/bench.json: the settings of the bench that wrote DIR (read back by bench-merge).
void write_settings(const fs::path& dir, const bench::ReportInfo& info) {
  nlohmann::json j{{"command", info.command}, {"date", info.date},       {"time_limit_s", info.time_limit},
                   {"seed", info.seed},       {"wall_s", info.total_s}, {"commit", info.commit},
                   {"machine", info.machine}};
  std::ofstream(dir / "bench.json") << j.dump(2) << "\n";
}

bench::ReportInfo read_settings(const fs::path& dir) {
  bench::ReportInfo info;
  std::ifstream in(dir / "bench.json");
  if (!in) return info;
  try {
    const auto j = nlohmann::json::parse(in);
    info.command = j.value("command", "");
    info.date = j.value("date", "");
    info.time_limit = j.value("time_limit_s", 0.0);
    info.seed = j.value("seed", std::uint64_t{0});
    info.total_s = j.value("wall_s", 0.0);
    info.commit = j.value("commit", "");    // absent in folders written before 0.2
    info.machine = j.value("machine", "");
  } catch (const std::exception& e) {
    throw InputError((dir / "bench.json").string() + ": not valid JSON (" + e.what() + "); delete it");
  }
  return info;
}

struct BenchArgs {
  std::string suite = "quick";
  std::string scenes;
  std::vector<std::string> methods;
  std::string clearance = "comfort";  ///< --clearance contact: every method with +contact
  int runs = -1;
  double time_limit = -1.0;
  double grace = 15.0;
  int jobs = 1;
  std::string out;
  std::string shard = "0/1";
  int every = 1;  ///< --every K: every K-th scene of each group (all methods and seeds of it)
  std::uint64_t seed = 1;
  bool no_replay = false;
  bool strict_replay = false;  ///< --strict-replay: every method as METHOD+strict
  bool no_grasp_cache = false;
  bool dry_run = false;
  bool quiet = false;
  std::string worker;
  std::string paper;
  std::string root;
  std::string benchmarks;
  std::vector<std::string> argv;
};

int run_bench(const BenchArgs& a) {
  bench::SuiteRequest q;
  q.suite = a.suite;
  q.scenes_dir = a.scenes;
  q.root = a.root.empty() ? bench::default_root() : fs::path(a.root);
  q.benchmarks = a.benchmarks;
  q.methods = a.methods;
  q.contact = a.clearance == "contact";
  q.strict = a.strict_replay;
  q.runs = a.runs;
  q.seed = a.seed;
  const auto shard = bench::parse_shard(a.shard);
  const auto all_runs = bench::every_kth_scene(bench::make_runs(q), a.every);
  const auto runs = bench::shard_runs(all_runs, shard);  // may be empty: more shards than runs
  const std::string suite_name = a.scenes.empty() || all_runs.empty() ? a.suite : all_runs.front().suite;
  bench::RunnerOptions o;
  o.worker = a.worker;
  o.time_limit = a.time_limit > 0 ? a.time_limit : bench::default_time_limit(suite_name);
  o.grace = a.grace;
  o.jobs = a.jobs;
  o.replay = !a.no_replay;
  o.out = a.out.empty() ? fs::path("bench-out") / suite_name : fs::path(a.out);
  o.progress_bar = isatty(STDERR_FILENO) != 0;
  o.quiet = a.quiet;
  const auto paper = bench::load_paper_numbers(a.paper.empty() ? bench::default_paper_numbers() : fs::path(a.paper));
  if (a.dry_run) {
    for (const auto& r : runs)
      std::cout << r.suite << " " << r.group << " " << r.scene_file << " " << r.method << " " << r.seed << "\n";
    return 0;
  }
  // The workers inherit the environment: REGRASP_GRASP_CACHE=off turns their grasp cache off; by
  // default they share OUT/grasp-cache, so that a result folder does not depend on caches left
  // beside the scenes by earlier runs and nothing is written into the scene folders (the public
  // puzzles are read where they lie).
  if (a.no_grasp_cache) {
    ::setenv("REGRASP_GRASP_CACHE", "off", 1);
  } else if (const char* env = std::getenv("REGRASP_GRASP_CACHE"); env == nullptr || *env == '\0') {
    fs::create_directories(o.out / "grasp-cache");
    ::setenv("REGRASP_GRASP_CACHE", fs::absolute(o.out / "grasp-cache").c_str(), 1);
  }
  bench::ReportInfo info;
  info.command = command_line(a.argv);
  info.date = now_iso();
  info.commit = REGRASP_COMMIT;
  info.machine = machine_description();
  info.time_limit = o.time_limit;
  info.seed = a.seed;
  const auto summary = bench::run_all(runs, o);
  info.total_s = summary.wall_s;
  const fs::path csv = o.out / "results.csv";
  if (!fs::exists(csv)) bench::write_results(csv, {});  // an empty shard: header only, still mergeable
  const auto results = bench::read_results(csv);
  bench::write_reports(results, paper, info, o.out);
  write_settings(o.out, info);
  if (!a.quiet)
    std::cerr << "bench: " << summary.finished << " runs now (" << summary.succeeded << " solved and validated), "
            << summary.skipped << " resumed; tables in " << o.out.string() << "/{table1.md,table2.md,fig5.png,ompl.log}\n"
            << "bench: judge (a fresh replay after the search) and the search's own replay differ on "
            << summary.judge_differs << " of the " << summary.judged << " plans both replayed\n";
  if (!a.quiet) {
    std::vector<double> loads;
    for (const auto& r : results)
      if (r.load_avg) loads.push_back(*r.load_avg);
    if (!loads.empty()) {
      std::sort(loads.begin(), loads.end());
      char line[160];
      std::snprintf(line, sizeof line,
                    "bench: machine load (1-min average) at run end: median %.2f, max %.2f over %zu runs (results.csv "
                    "load_avg; its own %d workers count)\n",
                    loads[loads.size() / 2], loads.back(), loads.size(), o.jobs);
      std::cerr << line;
    }
  }
  if (summary.interrupted) {
    std::cerr << "bench: interrupted; run the same command again to continue where it stopped\n";
    return 1;
  }
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "bench",
      "Run the paper's experiment grid, each run a worker process `regrasp plan SCENE --method M --seed S\n"
      "--time-limit T -o RUN.json`, --jobs at a time, each killed at time limit + grace (recorded as\n"
      "`timeout`). Results are appended to OUT/results.csv as runs finish; rerunning the same command\n"
      "skips finished runs (resume). Writes OUT/table1.md (success %, ours / paper), OUT/table2.md (time\n"
      "of successful runs, map and refinement split, paper beside), OUT/fig5.png (r2-r4 times, log\n"
      "scale), OUT/ompl.log (OMPL benchmark log for ompl_benchmark_statistics.py / Planner Arena).\n"
      "Suites: paper (scenes + maze), scenes (six scenes x 10 runs), maze (r1-r4, 1 run each), quick\n"
      "(cage_small, tunnel, maze1 x rmp, rnd x 1 run, 30 s limit), puzzles (the public puzzles beside the\n"
      "clone, ../shared/benchmarks/{puzzles,rai-puzzles}: YAML and rai .g, 10 runs each, 60 s limit).\n"
      "A success = solved AND validated. The workers share the grasp cache OUT/grasp-cache (unless\n"
      "REGRASP_GRASP_CACHE is set or --no-grasp-cache): the first run of a scene computes its grasps.\n"
      "Example: regrasp bench --suite paper --jobs 2 --out bench-out/paper\n"
      "Cluster: regrasp bench --suite paper --shard $SLURM_ARRAY_TASK_ID/8 --out out/$SLURM_ARRAY_TASK_ID,\n"
      "then regrasp bench-merge out/* --out merged");
  auto a = std::make_shared<BenchArgs>();
  cmd->add_option("--suite", a->suite, "paper | scenes | maze | quick | puzzles | generality-SET (scenes/generality/SET, 1 run each) |\n"
                  "movables-SET (scenes/movables/SET, 1 run each, 60 s; groups: the family, FAMILY-infeasible for\n"
                  "the problems labelled infeasible) | orientation-SET (scenes/orientation/SET, 1 run each, 60 s;\n"
                  "groups: the family); SET: dev | test | test2 | test3 (see scenes --help); generality: dev |\n"
                  "validation (the first test set, spent and renamed) | test2 | test3")->capture_default_str();
  cmd->add_option("--scenes", a->scenes, "run every *.yaml of this folder and every rai .g world in or below it (not the\n"
                  "files other .g files Include) as a suite (default 1 run each)");
  cmd->add_option("--methods", a->methods, "comma-separated: rmp,rmpfix,rmpfree,rnd,rndh (default all; quick: rmp,rnd), each with\n"
                  "optional option sets as its own method, e.g. rmp+no-premap,rmp+paper (see plan --help)")
      ->delimiter(',');
  cmd->add_option("--clearance", a->clearance,
                  std::string(kClearanceHelp) + ";\ncontact runs every method as METHOD+contact (so named in results.csv and the tables)")
      ->check(CLI::IsMember({"comfort", "contact"}))
      ->capture_default_str();
  cmd->add_option("--runs", a->runs, "runs per scene (default: scenes 10, puzzles 10, maze 1, quick 1, --scenes 1)");
  cmd->add_option("--time-limit", a->time_limit, "per-run limit passed to the worker (s; default quick 30, puzzles and\n"
                  "movables-* 60, else 300)")
      ->check(positive_finite(limits::kMaxTimeLimit));
  cmd->add_option("--grace", a->grace, "extra seconds before the parent kills a worker")
      ->check(finite_range(0.0, limits::kMaxTimeLimit))
      ->capture_default_str();
  cmd->add_option("--jobs,-j", a->jobs, "workers in parallel")->capture_default_str();
  cmd->add_option("--out", a->out, "output folder (default bench-out/SUITE)");
  cmd->add_option("--shard", a->shard, "run only slice I of N (I/N, 0 <= I < N; round robin)")->capture_default_str();
  cmd->add_option("--every", a->every,
                  "run a sample: every K-th scene of each group (the 1st, K+1-th, ...), the same scenes for every "
                  "method (e.g. the slow baselines on a quarter of a test set: --every 4)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", a->seed, "run r of a scene uses seed S + r")->check(non_negative_integer())->capture_default_str();
  cmd->add_flag("--no-replay", a->no_replay, "pass --no-replay to the workers (then nothing counts as a success)");
  cmd->add_flag("--strict-replay", a->strict_replay,
                "replay strictly (the held object keeps its floor contact and friction): every method runs as\n"
                "METHOD+strict (so named in results.csv and the tables)");
  cmd->add_flag("--no-grasp-cache", a->no_grasp_cache, std::string(kNoGraspCacheHelp) + " (in every worker)");
  cmd->add_flag("--dry-run", a->dry_run, "print the run list (suite group scene method seed) and exit");
  cmd->add_flag("--quiet", a->quiet, "no progress output");
  cmd->add_option("--paper", a->paper, "paper numbers (default experiments/paper_numbers.json)");
  cmd->add_option("--root", a->root, "project folder holding scenes/ (default . or the source tree)");
  cmd->add_option("--benchmarks", a->benchmarks, "suite puzzles: the folder holding puzzles/ and rai-puzzles/ (default\n"
                  "ROOT/../shared/benchmarks)");
  cmd->add_option("--worker", a->worker, "worker executable (default: this regrasp)")->group("");
  cmd->callback([cmd, a, &exit_code] {
    a->argv = {"bench"};
    for (const auto* opt : cmd->get_options()) {
      if (opt->get_lnames().empty() || opt->get_lnames().front() == "help") continue;
      const std::string name = "--" + opt->get_lnames().front();
      if (opt->count() == 0) continue;
      std::string values;
      for (const auto& r : opt->results()) values += (values.empty() ? "" : ",") + r;
      a->argv.push_back(opt->get_expected_min() == 0 ? name : name + " " + values);
    }
    exit_code = run_bench(*a);
  });
}

void add_bench_merge_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "bench-merge",
      "Combine the results.csv of several bench folders (e.g. the shards of a cluster job) into OUT and\n"
      "write the same tables, Fig. 5 and OMPL log there. A run present in several folders (same suite,\n"
      "scene, method, seed) is taken from the first. Example: regrasp bench-merge out/* --out merged");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto paper_file = std::make_shared<std::string>();
  cmd->add_option("DIR", *dirs, "bench output folders")->required();
  cmd->add_option("--out", *out, "merged output folder")->required();
  cmd->add_option("--paper", *paper_file, "paper numbers (default experiments/paper_numbers.json)");
  cmd->callback([dirs, out, paper_file, &exit_code] {
    const auto paper =
        bench::load_paper_numbers(paper_file->empty() ? bench::default_paper_numbers() : fs::path(*paper_file));
    std::vector<bench::RunResult> merged;
    std::set<std::string> keys;
    bench::ReportInfo info;
    info.command = "regrasp bench-merge";
    for (const auto& d : *dirs) {
      info.command += " " + d;
      for (auto& r : bench::read_results(fs::path(d) / "results.csv"))
        if (keys.insert(r.spec.key()).second) merged.push_back(std::move(r));
      const auto s = read_settings(d);
      info.time_limit = std::max(info.time_limit, s.time_limit);
      info.total_s += s.total_s;
      // The shards' commits and machines, each once, in order ("a, b" when they differ).
      for (auto [all, one] : {std::pair{&info.commit, &s.commit}, std::pair{&info.machine, &s.machine}})
        if (!one->empty() && ("; " + *all + "; ").find("; " + *one + "; ") == std::string::npos)
          *all += (all->empty() ? "" : "; ") + *one;
    }
    // The base seed (bench --seed S runs seeds S, S + 1, ...): the smallest of the merged runs, also
    // of folders without bench.json.
    if (!merged.empty())
      info.seed = std::min_element(merged.begin(), merged.end(), [](const auto& a, const auto& b) {
                    return a.spec.seed < b.spec.seed;
                  })->spec.seed;
    info.command += " --out " + *out;
    info.date = now_iso();
    fs::create_directories(*out);
    bench::write_results(fs::path(*out) / "results.csv", merged);
    bench::write_reports(merged, paper, info, *out);
    write_settings(*out, info);
    std::cout << "merged " << merged.size() << " runs from " << dirs->size() << " folders into " << *out << "\n";
    exit_code = 0;
  });
}

}  // namespace regrasp::cli
