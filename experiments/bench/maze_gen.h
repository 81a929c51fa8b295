#pragma once
/// \file The seeded maze problem generator behind the r1-r4 sets (paper section V): random maze
/// layouts like Maze1-3 (an n x n grid of square cells, corridors one cell wide, a 2 x 2 room at every
/// corner and optionally at the ends so that the agent can walk round the object), random agent,
/// object and goal cells, and a classification of each problem by the fewest regrasps of a
/// fine-resolution regrasp map (find_regrasp_plans, min_regrasps). Deterministic for a seed on every
/// platform (SplitMix64, no std distributions).
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "map/grasps.h"

namespace regrasp::bench {

/// A cell of the maze grid: row 0 at the top (largest y), column 0 at the left (smallest x).
struct Cell final {
  int row = 0;
  int col = 0;
  bool operator==(const Cell&) const = default;
};

/// A maze layout: `rows[r][c]` is '#' for a wall block and '.' for free floor. The free cells form one
/// 4-connected region. The grid covers the square [-n*cell/2, n*cell/2]^2 centred on the origin.
struct MazeLayout final {
  double cell = 0.5;               ///< cell side (m)
  std::vector<std::string> rows;   ///< n strings of n characters
  [[nodiscard]] int n() const { return static_cast<int>(rows.size()); }
  [[nodiscard]] bool free(const Cell& c) const {
    return c.row >= 0 && c.col >= 0 && c.row < n() && c.col < n() && rows[c.row][c.col] == '.';
  }
  [[nodiscard]] std::vector<Cell> free_cells() const;
  /// World position (m) of a cell centre.
  [[nodiscard]] std::array<double, 2> center(const Cell& c) const;
};

/// One maze problem: a layout with the agent start, object start and goal (each at a free cell centre).
struct MazeProblem final {
  MazeLayout layout;
  Cell agent;
  Cell object;
  Cell goal;
  std::uint64_t seed = 0;  ///< the candidate seed this problem was drawn from (reproduces it alone)
};

/// Options of the layout and problem sampler.
struct MazeOptions final {
  int n = 8;                 ///< grid cells per side, in [6, 16]
  double cell = 0.5;         ///< m; must exceed the agent diameter (0.4 m for disc_agent_r20)
  int min_turns = 2;         ///< corners of the corridor, per layout
  int max_turns = 7;
  int min_goal_distance = 4; ///< cells between object start and goal along the corridors (BFS), >= 1
};

/// A random layout: a self-avoiding corridor of straight segments (2-5 cells) with a 2 x 2 room at
/// each corner and, at random, at either end; corridors never touch each other side by side.
[[nodiscard]] MazeLayout random_layout(std::uint64_t seed, const MazeOptions& options = {});
/// A random problem on random_layout(seed): distinct agent, object and goal cells, the goal at least
/// options.min_goal_distance cells from the object along the free cells; for half of the seeds the
/// goal is drawn from the farthest quarter of those distances (long transports, more regrasps).
[[nodiscard]] MazeProblem random_problem(std::uint64_t seed, const MazeOptions& options = {});

/// Scene file text (DESIGN.md section 2) of a problem: walls merged into one box per row run,
/// box object 0.25 x 0.25 x 0.2 m, goal 0.3 x 0.3 m, `robot` written as given (relative to the file).
[[nodiscard]] std::string scene_yaml(const MazeProblem& problem, const std::string& name,
                                     const std::string& robot, const std::string& comment);

/// Options of the classifier: a single regrasp map at `voxel` (no coarser levels).
struct ClassifyOptions final {
  double voxel = 0.025;   ///< m
  GraspOptions grasps;    ///< anchors (generated once per object/agent, reused)
  int threads = 0;        ///< map score threads, 0 = all cores (results do not depend on it)
};

/// Grasp anchors already generated, by grasp_cache_key(): scenes with the same object shape, agent
/// radius and grasp options share them (the anchors depend on nothing else).
using GraspMemo = std::map<std::string, GraspSet>;

/// Computes min_regrasps of one scene file (fine map, ClassifyOptions), or -1 if its map has no
/// start-to-goal path. Takes the grasp anchors from `memo` under the scene's grasp_cache_key() and
/// generates (and adds) them if the memo has none: any mix of objects and agents may share one memo.
[[nodiscard]] int classify_scene(const std::filesystem::path& scene_file, const ClassifyOptions& options,
                                 GraspMemo& memo);

/// One line of scenes/maze_sets/MANIFEST.
struct ManifestEntry final {
  std::string name;   ///< scene name, also the file stem
  std::string set;    ///< r1..r4
  int min_regrasps = 0;
  std::uint64_t seed = 0;  ///< candidate seed (random_problem(seed) reproduces the problem)
};

/// Options of generate_maze_sets().
struct MazeSetOptions final {
  std::uint64_t seed = 1;
  std::array<int, 4> sizes{36, 37, 18, 9};  ///< problems wanted with 1, 2, 3, 4 regrasps (paper)
  int max_candidates = 20000;               ///< give up (InputError) after this many candidates
  std::string robot = "../../../robots/disc_agent_r20.urdf";  ///< as written in each scene file
  MazeOptions maze;
  ClassifyOptions classify;
};

/// Draws candidates random_problem(candidate_seed(seed, i)) for i = 0, 1, ..., writes each to
/// out/<set>/<name>.yaml, classifies it, keeps it if its set is not yet full (deletes it otherwise)
/// until every set has its size; writes out/MANIFEST and returns its entries. `robot` must resolve
/// from out/<set>/. `log` (may be empty) receives one line per candidate. Deterministic for a seed.
std::vector<ManifestEntry> generate_maze_sets(const std::filesystem::path& out, const MazeSetOptions& options,
                                              const std::function<void(const std::string&)>& log = {});

/// Seed of candidate i of a generator seeded with `seed` (SplitMix64 of both).
[[nodiscard]] std::uint64_t candidate_seed(std::uint64_t seed, int i);

/// Reads a MANIFEST written by generate_maze_sets(). Throws InputError on malformed lines.
[[nodiscard]] std::vector<ManifestEntry> read_manifest(const std::filesystem::path& file);

}  // namespace regrasp::bench
