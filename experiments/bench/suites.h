#pragma once
/// \file The experiment grid: which scenes, methods and seeds a suite runs, and shards of it.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bench/results.h"

namespace regrasp::bench {

/// The methods of the paper, in its order (planner_methods()).
[[nodiscard]] const std::vector<std::string>& all_methods();
/// The six named scenes (scenes/NAME.yaml), in the paper's order.
[[nodiscard]] const std::vector<std::string>& named_scenes();

/// What to run. Suites: `scenes` (the six named scenes x `runs`, default 10, as in the paper), `maze`
/// (every problem of scenes/maze_sets/MANIFEST, default 1 run), `paper` (both), `quick` (cage_small,
/// tunnel, maze1 x rmp, rnd x 1 run: a few minutes, for CI). With `scenes_dir`: every *.yaml of that
/// folder and every rai `.g` world in or below it (not those another `.g` Includes), sorted by path,
/// as suite <folder name>, default 1 run; each file is its own group. `generality-dev`,
/// `generality-validation`, `generality-test2`: every scene of scenes/generality/{dev,validation,test2} (1 run;
/// `generality-test` is refused: that set was spent and renamed validation). For a folder with a
/// generality MANIFEST (`regrasp scenes`) the group is the problem's family and min_regrasps comes
/// from the MANIFEST. `puzzles`: the public puzzles, `benchmarks`/puzzles (YAML) and
/// `benchmarks`/rai-puzzles (`.g`), 10 runs each, one group per scene. `movables-dev`, `movables-test`:
/// every scene of scenes/movables/{dev,test} (1 run, 60 s), grouped by family, `FAMILY-infeasible`
/// for the problems their MANIFEST labels infeasible (movable_families.h). `orientation-dev`,
/// `orientation-test`: every scene of scenes/orientation/{dev,test} (1 run, 60 s), grouped the same
/// way (orientation_families.h); their 2-DoF twins run with `--scenes scenes/orientation/SET/2dof`.
struct SuiteRequest final {
  std::string suite = "paper";
  std::filesystem::path scenes_dir;   ///< non-empty: run this folder instead of a named suite
  std::filesystem::path root = ".";   ///< folder holding scenes/ (the project root)
  /// Folder holding puzzles/ and rai-puzzles/ (suite puzzles); empty: root/../shared/benchmarks.
  std::filesystem::path benchmarks;
  /// Empty: all five (quick: rmp, rnd). A method may carry option sets (parse_method()), e.g.
  /// rmp+no-premap: its runs are keyed, reported and run (`--method rmp+no-premap`) under that name.
  std::vector<std::string> methods;
  /// True: every method runs under the contact clearance model, as METHOD+contact (core/clearance.h).
  bool contact = false;
  /// True: every method's plans are replayed strictly, as METHOD+strict (sim::PhysicsParams::strict_hold).
  bool strict = false;
  int runs = -1;                      ///< runs per scene; < 0: the suite's default
  std::uint64_t seed = 1;             ///< run r of a scene uses seed + r (same seeds for every method)
};

/// The run list, scene by scene, seed by seed, method by method. Throws InputError on an unknown
/// suite or method, a missing scene file, MANIFEST or puzzle folder, an empty --scenes folder, or two
/// scene files of one name.
[[nodiscard]] std::vector<RunSpec> make_runs(const SuiteRequest& request);

/// Default per-run time limit (s) of a suite: quick 30, puzzles 60 (the published puzzles' target),
/// otherwise 300.
[[nodiscard]] double default_time_limit(const std::string& suite);

/// The project root: `.` if ./scenes/cage.yaml exists, else the compiled-in source folder.
[[nodiscard]] std::filesystem::path default_root();

/// "I/N" with 0 <= I < N. Throws InputError otherwise.
struct Shard final {
  int index = 0;
  int count = 1;
};
[[nodiscard]] Shard parse_shard(const std::string& text);
/// The I-th of N disjoint slices: runs i with i % N == I (round robin, so slices take similar time).
[[nodiscard]] std::vector<RunSpec> shard_runs(const std::vector<RunSpec>& runs, const Shard& shard);
/// A sample of the scenes, the same for every method: within each group, in run-list order, the 1st,
/// (every+1)-th, (2 every+1)-th, ... scene, with all its methods and seeds. every 1: all runs. Used to run
/// the slow baselines on a fixed, stated part of a test set (`bench --every K`). Throws InputError if
/// every < 1.
[[nodiscard]] std::vector<RunSpec> every_kth_scene(const std::vector<RunSpec>& runs, int every);

}  // namespace regrasp::bench
