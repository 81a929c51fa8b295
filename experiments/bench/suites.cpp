/// \file Suites, run lists and shards (see suites.h).
#include "bench/suites.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "bench/maze_gen.h"
#include "bench/movable_families.h"
#include "bench/orientation_families.h"
#include "bench/scene_families.h"
#include "core/error.h"
#include "core/rai_g.h"
#include "planners/planner.h"

namespace regrasp::bench {
namespace {

namespace fs = std::filesystem;

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

/// One scene file: group = its stem (single scene) or `group`.
void add_scene(std::vector<RunSpec>& out, const std::string& suite, const std::string& group, const fs::path& file,
               const std::vector<std::string>& methods, int runs, std::uint64_t seed, int min_regrasps = -1) {
  if (!fs::exists(file)) throw InputError(file.string() + ": scene file not found; pass --root PROJECT_DIR");
  const std::string scene = file.stem().string();
  for (int r = 0; r < runs; ++r)
    for (const auto& m : methods)
      out.push_back({suite, group.empty() ? scene : group, scene, file.lexically_normal().string(), m,
                     seed + static_cast<std::uint64_t>(r), min_regrasps});
}

void add_named(std::vector<RunSpec>& out, const SuiteRequest& q, const std::vector<std::string>& scenes,
               const std::string& suite, const std::vector<std::string>& methods, int runs) {
  for (const auto& s : scenes) add_scene(out, suite, "", q.root / "scenes" / (s + ".yaml"), methods, runs, q.seed);
}

void add_maze(std::vector<RunSpec>& out, const SuiteRequest& q, const std::vector<std::string>& methods, int runs) {
  const fs::path dir = q.root / "scenes" / "maze_sets";
  for (const auto& e : read_manifest(dir / "MANIFEST"))
    add_scene(out, "maze", e.set, dir / e.set / (e.name + ".yaml"), methods, runs, q.seed, e.min_regrasps);
}

/// MANIFEST entries by scene name if `dir` holds a generality or movables MANIFEST (`regrasp scenes`;
/// movables: set = family, `-infeasible` appended for an infeasible problem), else none.
std::map<std::string, ManifestEntry> family_manifest(const fs::path& dir) {
  std::map<std::string, ManifestEntry> out;
  std::ifstream in(dir / "MANIFEST");
  std::stringstream text;
  text << in.rdbuf();
  if (text.str().find(kMovableManifestColumns) != std::string::npos) {  // movables: group = family (and label)
    for (const auto& e : read_movable_manifest(dir / "MANIFEST"))
      out[e.name] = ManifestEntry{e.name, e.family + (e.feasible ? "" : "-infeasible"), -1, e.seed};
    return out;
  }
  if (text.str().find(kOrientationManifestColumns) != std::string::npos) {  // orientation: as movables
    for (const auto& e : read_orientation_manifest(dir / "MANIFEST"))
      out[e.name] = ManifestEntry{e.name, e.family + (e.feasible ? "" : "-infeasible"), -1, e.seed};
    return out;
  }
  if (text.str().find(kFamilyManifestColumns) == std::string::npos &&
      text.str().find(kLabelledFamilyManifestColumns) == std::string::npos)
    return out;
  for (const auto& e : read_manifest(dir / "MANIFEST")) out[e.name] = e;
  return out;
}

/// The `.g` files that `file` Includes (directly or through others); none if it does not parse (the
/// run itself then reports the error).
std::set<fs::path> included_files(const fs::path& file) {
  std::set<fs::path> out;
  try {
    for (const auto& item : rai::read_g_file(file))
      if (item.file != file) out.insert(fs::weakly_canonical(item.file));
  } catch (const InputError&) {
  }
  return out;
}

/// The scene files of a folder, sorted: every *.yaml / *.yml in it, and every *.g in it or below it
/// (rai puzzle folders keep one scene per subfolder) except those another one Includes (parts of a
/// world, such as base-walls-min.g). Hidden folders (.regrasp-cache) are skipped.
std::vector<fs::path> scene_files(const fs::path& dir) {
  std::vector<fs::path> files, g_files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml" || e.path().extension() == ".yml") files.push_back(e.path());
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    if (it->is_directory() && it->path().filename().string().rfind('.', 0) == 0) it.disable_recursion_pending();
    else if (it->path().extension() == ".g" && it->is_regular_file()) g_files.push_back(it->path());
  }
  std::set<fs::path> parts;
  for (const auto& g : g_files)
    for (auto& inc : included_files(g)) parts.insert(std::move(inc));
  for (const auto& g : g_files)
    if (!parts.count(fs::weakly_canonical(g))) files.push_back(g);
  std::sort(files.begin(), files.end());
  return files;
}

/// Every scene file of a folder (scene_files()) as `suite`; group and min_regrasps from a generality
/// MANIFEST. Throws InputError if two files share a name (their runs would share keys).
void add_folder(std::vector<RunSpec>& out, const fs::path& dir, const std::string& suite,
                const std::vector<std::string>& methods, int runs, std::uint64_t seed) {
  if (!fs::is_directory(dir))
    throw InputError("--scenes " + dir.string() + ": not a folder; pass a folder of scene files");
  const auto files = scene_files(dir);
  if (files.empty())
    throw InputError("--scenes " + dir.string() + ": no *.yaml scene files in it (nor *.g files in or below it)");
  const auto manifest = family_manifest(dir);
  std::map<std::string, fs::path> names;
  for (const auto& s : out) names.emplace(s.scene, s.scene_file);
  for (const auto& f : files) {
    const auto [seen, fresh] = names.emplace(f.stem().string(), f.lexically_normal());
    if (!fresh && seen->second != f.lexically_normal().string())
      throw InputError(f.string() + ": a second scene named `" + f.stem().string() + "` (the first is " +
                       seen->second.string() + "); scene names key the runs: rename one of the files");
    const auto it = manifest.find(f.stem().string());
    if (it == manifest.end())
      add_scene(out, suite, "", f, methods, runs, seed);
    else
      add_scene(out, suite, it->second.set, f, methods, runs, seed, it->second.min_regrasps);
  }
}

}  // namespace

const std::vector<std::string>& all_methods() { return planner_methods(); }

const std::vector<std::string>& named_scenes() {
  static const std::vector<std::string> s{"cage_small", "cage", "tunnel", "maze1", "maze2", "maze3"};
  return s;
}

double default_time_limit(const std::string& suite) {
  if (suite == "quick") return 30.0;
  return suite == "puzzles" || suite.rfind("movables-", 0) == 0 || suite.rfind("orientation-", 0) == 0 ? 60.0 : 300.0;
}

fs::path default_root() {
  if (fs::exists("scenes/cage.yaml")) return ".";
#ifdef REGRASP_SOURCE_DIR
  return REGRASP_SOURCE_DIR;
#else
  return ".";
#endif
}

std::vector<RunSpec> make_runs(const SuiteRequest& q) {
  std::vector<std::string> methods = q.methods;
  if (methods.empty())
    methods = q.suite == "quick" && q.scenes_dir.empty() ? std::vector<std::string>{"rmp", "rnd"} : all_methods();
  for (const auto& m : methods) {
    if (std::find(all_methods().begin(), all_methods().end(), m) != all_methods().end()) continue;
    try {
      (void)parse_method(m);  // a method with option sets, e.g. rmp+no-premap
    } catch (const InputError& e) {
      throw InputError("--methods: unknown method `" + m + "`; use a comma-separated list of " + join(all_methods()) +
                       ", each optionally with option sets (" + e.what() + ")");
    }
  }
  if (q.contact)  // the contact clearance model as a method option set (planner.h, parse_method)
    for (auto& m : methods)
      if (clearance_model(parse_method(m)) != clearance::Model::kContact) m += "+contact";
  if (q.strict)  // the strict replay, likewise
    for (auto& m : methods)
      if (!strict_replay(parse_method(m))) m += "+strict";
  if (q.runs == 0 || q.runs < -1) throw InputError("--runs: must be >= 1");
  std::vector<RunSpec> out;
  if (!q.scenes_dir.empty()) {
    fs::path name = q.scenes_dir.lexically_normal();
    if (name.filename().empty()) name = name.parent_path();
    add_folder(out, q.scenes_dir, name.filename().string(), methods, q.runs < 0 ? 1 : q.runs, q.seed);
    return out;
  }
  if (q.suite == "scenes") {
    add_named(out, q, named_scenes(), "scenes", methods, q.runs < 0 ? 10 : q.runs);
  } else if (q.suite == "maze") {
    add_maze(out, q, methods, q.runs < 0 ? 1 : q.runs);
  } else if (q.suite == "paper") {
    add_named(out, q, named_scenes(), "scenes", methods, q.runs < 0 ? 10 : q.runs);
    add_maze(out, q, methods, q.runs < 0 ? 1 : q.runs);
  } else if (q.suite == "quick") {
    add_named(out, q, {"cage_small", "tunnel", "maze1"}, "quick", methods, q.runs < 0 ? 1 : q.runs);
  } else if (q.suite == "puzzles") {
    const fs::path dir = q.benchmarks.empty() ? q.root / ".." / "shared" / "benchmarks" : q.benchmarks;
    for (const char* sub : {"puzzles", "rai-puzzles"})
      if (!fs::is_directory(dir / sub))
        throw InputError("--suite puzzles: " + (dir / sub).string() +
                         " not found; pass --benchmarks DIR, the folder holding puzzles/ and rai-puzzles/");
    add_folder(out, dir / "puzzles", "puzzles", methods, q.runs < 0 ? 10 : q.runs, q.seed);
    add_folder(out, dir / "rai-puzzles", "puzzles", methods, q.runs < 0 ? 10 : q.runs, q.seed);
  } else if (q.suite == "generality-test") {
    throw InputError("--suite generality-test: the first generality test set was run and read on many commits, so it "
                     "became development data and was renamed: use generality-validation (scenes/generality/validation); "
                     "the fresh test set is generality-test2");
  } else if (q.suite == "generality-dev" || q.suite == "generality-validation" || q.suite == "generality-test2" ||
             q.suite == "generality-test3") {
    const fs::path dir = q.root / "scenes" / "generality" / q.suite.substr(11);
    if (!fs::exists(dir / "MANIFEST"))
      throw InputError(dir.string() + "/MANIFEST: not found; pass --root PROJECT_DIR or generate the set with "
                       "`regrasp scenes --family all --set " + q.suite.substr(11) + " --out " + dir.string() + "`");
    add_folder(out, dir, q.suite, methods, q.runs < 0 ? 1 : q.runs, q.seed);
  } else if (q.suite == "movables-dev" || q.suite == "movables-test" || q.suite == "movables-test2" ||
             q.suite == "movables-test3") {
    const fs::path dir = q.root / "scenes" / "movables" / q.suite.substr(9);
    if (!fs::exists(dir / "MANIFEST"))
      throw InputError(dir.string() + "/MANIFEST: not found; pass --root PROJECT_DIR or generate the set with "
                       "`regrasp scenes --family movables --set " + q.suite.substr(9) + " --out " + dir.string() + "`");
    add_folder(out, dir, q.suite, methods, q.runs < 0 ? 1 : q.runs, q.seed);
  } else if (q.suite == "orientation-dev" || q.suite == "orientation-test" || q.suite == "orientation-test2" ||
             q.suite == "orientation-test3") {
    const fs::path dir = q.root / "scenes" / "orientation" / q.suite.substr(12);
    if (!fs::exists(dir / "MANIFEST"))
      throw InputError(dir.string() + "/MANIFEST: not found; pass --root PROJECT_DIR or generate the set with "
                       "`regrasp scenes --family orientation --set " + q.suite.substr(12) + " --out " + dir.string() + "`");
    add_folder(out, dir, q.suite, methods, q.runs < 0 ? 1 : q.runs, q.seed);
  } else {
    throw InputError("--suite: unknown suite `" + q.suite +
                     "`; use paper, scenes, maze, quick, puzzles, generality-dev|-validation|-test2|-test3, "
                     "movables-dev|-test|-test2|-test3 or orientation-dev|-test|-test2|-test3 (or --scenes DIR)");
  }
  return out;
}

Shard parse_shard(const std::string& text) {
  Shard s;
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("index");
    s.count = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("count");
  } catch (const std::exception&) {
    throw InputError("--shard " + text + ": expected I/N, e.g. 0/4 (I from 0 to N-1)");
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count)
    throw InputError("--shard " + text + ": need N >= 1 and 0 <= I < N (e.g. $SLURM_ARRAY_TASK_ID/4 with --array=0-3)");
  return s;
}

std::vector<RunSpec> shard_runs(const std::vector<RunSpec>& runs, const Shard& shard) {
  std::vector<RunSpec> out;
  for (size_t i = 0; i < runs.size(); ++i)
    if (static_cast<int>(i % static_cast<size_t>(shard.count)) == shard.index) out.push_back(runs[i]);
  return out;
}

std::vector<RunSpec> every_kth_scene(const std::vector<RunSpec>& runs, int every) {
  if (every < 1) throw InputError("--every " + std::to_string(every) + ": need K >= 1 (1 runs every scene)");
  std::map<std::string, int> seen_in_group;      // scenes met so far per group
  std::map<std::string, bool> keep;              // scene file -> in the sample
  std::vector<RunSpec> out;
  for (const auto& r : runs) {
    auto [it, fresh] = keep.try_emplace(r.scene_file, false);
    if (fresh) it->second = seen_in_group[r.group]++ % every == 0;
    if (it->second) out.push_back(r);
  }
  return out;
}

}  // namespace regrasp::bench
