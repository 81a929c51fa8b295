// `regrasp mazes`: the seeded generator of the maze problem sets r1-r4.
#include <chrono>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bench/maze_gen.h"
#include "cli/commands.h"
#include "core/error.h"

namespace regrasp::cli {

std::function<void(const std::string&)> elapsed_log(bool quiet) {
  if (quiet) return {};
  const auto t0 = std::chrono::steady_clock::now();
  return [t0](const std::string& line) {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cerr << "[" << static_cast<int>(t) << " s] " << line << "\n";
  };
}

void add_mazes_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "mazes",
      "Generate the maze problem sets r1-r4 (paper section V): random maze layouts like Maze1-3 (8 x 8\n"
      "cells of 0.5 m, corridors one cell wide, 2 x 2 rooms at the corners), random agent, object and\n"
      "goal cells, each problem classified by min_regrasps of a regrasp map at --voxel and kept until\n"
      "the sets have --sizes problems. Writes OUT/r1..r4/NAME.yaml and OUT/MANIFEST (name set\n"
      "min_regrasps seed). Deterministic: the same --seed writes the same files.\n"
      "With --classify FILE..., prints min_regrasps of each scene file instead.\n"
      "Example: regrasp mazes --out scenes/maze_sets --seed 1");
  struct Args {
    std::string out = "scenes/maze_sets";
    std::uint64_t seed = 1;
    std::vector<int> sizes{36, 37, 18, 9};
    double voxel = 0.025;
    int max_candidates = 20000;
    int grasps = 24;
    bool quiet = false;
    std::vector<std::string> classify;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--out", a->out, "output folder (created)")->capture_default_str();
  cmd->add_option("--seed", a->seed, "generator seed")->check(non_negative_integer())->capture_default_str();
  cmd->add_option("--sizes", a->sizes, "problems in r1 r2 r3 r4 (4 numbers, comma separated)")
      ->delimiter(',')
      ->expected(4)
      ->capture_default_str();
  cmd->add_option("--voxel", a->voxel, "voxel of the classifying regrasp map (m)")->capture_default_str();
  cmd->add_option("--grasps", a->grasps, "grasp anchors K of the classifying map")->capture_default_str();
  cmd->add_option("--max-candidates", a->max_candidates, "give up after this many candidates")
      ->capture_default_str();
  cmd->add_flag("--quiet", a->quiet, "no per-candidate lines on stderr");
  cmd->add_option("--classify", a->classify, "scene files to classify (prints min_regrasps of each)");
  cmd->callback([a, &exit_code] {
    bench::ClassifyOptions co;
    co.voxel = a->voxel;
    co.grasps.count = a->grasps;
    if (!a->classify.empty()) {
      bench::GraspMemo memo;  // per object and agent: the files may differ in both
      for (const auto& f : a->classify) {
        const int k = bench::classify_scene(f, co, memo);
        std::cout << f << " min_regrasps " << k << "\n";
      }
      exit_code = 0;
      return;
    }
    bench::MazeSetOptions o;
    o.seed = a->seed;
    for (int i = 0; i < 4; ++i) o.sizes[i] = a->sizes[i];
    o.max_candidates = a->max_candidates;
    o.classify = co;
    const auto entries = bench::generate_maze_sets(a->out, o, elapsed_log(a->quiet));
    std::cout << "wrote " << entries.size() << " problems to " << a->out << " (MANIFEST beside)\n";
    exit_code = 0;
  });
}

}  // namespace regrasp::cli
