/// \file Maze layouts, problems, scene files and the r1-r4 classification (see maze_gen.h).
#include "bench/maze_gen.h"
#include "bench/scene_emit.h"

#include <algorithm>
#include <cstdio>
#include <deque>
#include <fstream>
#include <sstream>

#include "bench/manifest_lines.h"
#include "bench/rng.h"
#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "core/error.h"
#include "core/scene.h"
#include "map/grasp_cache.h"
#include "map/random.h"
#include "map/regrasp_plans.h"

namespace regrasp::bench {
namespace {

constexpr Cell kDirs[4] = {{-1, 0}, {0, 1}, {1, 0}, {0, -1}};  // up, right, down, left
Cell add(const Cell& a, const Cell& d, int k = 1) { return {a.row + k * d.row, a.col + k * d.col}; }
Cell perpendicular(const Cell& d, bool left) { return left ? Cell{-d.col, d.row} : Cell{d.col, -d.row}; }

/// Carves pieces (corridors and rooms, numbered in order) into an n x n grid. A new piece p may only
/// touch cells of pieces p and p - 1: corridors stay one cell wide and never run beside each other.
class Carver final {
 public:
  explicit Carver(int n) : n_(n), piece_(static_cast<size_t>(n * n), -1) {}
  [[nodiscard]] bool inside(const Cell& c) const { return c.row >= 0 && c.col >= 0 && c.row < n_ && c.col < n_; }
  [[nodiscard]] int piece(const Cell& c) const { return piece_[static_cast<size_t>(c.row * n_ + c.col)]; }
  /// Adds the not yet carved cells of `cells` as piece p if all of them may be added; else changes nothing.
  bool try_add(const std::vector<Cell>& cells, int p) {
    std::vector<Cell> fresh;
    for (const Cell& c : cells) {
      if (!inside(c)) return false;
      const int q = piece(c);
      if (q >= 0) {
        if (q < p - 1) return false;
        continue;
      }
      for (const Cell& d : kDirs) {
        const Cell nb = add(c, d);
        if (inside(nb) && piece(nb) >= 0 && piece(nb) < p - 1) return false;
      }
      fresh.push_back(c);
    }
    for (const Cell& c : fresh) piece_[static_cast<size_t>(c.row * n_ + c.col)] = p;
    return true;
  }
  [[nodiscard]] MazeLayout layout(double cell) const {
    MazeLayout out;
    out.cell = cell;
    for (int r = 0; r < n_; ++r) {
      std::string row;
      for (int c = 0; c < n_; ++c) row += piece({r, c}) >= 0 ? '.' : '#';
      out.rows.push_back(row);
    }
    return out;
  }

 private:
  int n_;
  std::vector<int> piece_;
};

/// One attempt at a layout; false if the corridor got stuck before min_turns corners.
bool carve_layout(Rng& rng, const MazeOptions& o, Carver& cv) {
  const int turns = o.min_turns + rng.below(o.max_turns - o.min_turns + 1);
  Cell cur{rng.below(o.n), rng.below(o.n)};
  Cell d = kDirs[rng.below(4)];
  int p = 0;
  const Cell s0 = perpendicular(d, rng.coin());
  if (!(rng.coin() && cv.try_add({cur, add(cur, s0), add(cur, d, -1), add(add(cur, d, -1), s0)}, p)) &&
      !cv.try_add({cur}, p))
    return false;
  int made = 0;
  for (;;) {
    ++p;  // corridor
    const int length = 2 + rng.below(4);
    int steps = 0;
    while (steps < length && cv.try_add({add(cur, d)}, p)) {
      cur = add(cur, d);
      ++steps;
    }
    if (steps < 2 || made == turns) break;
    const bool left_first = rng.coin();
    const bool outside_first = rng.coin();
    bool turned = false;
    for (int t = 0; t < 4 && !turned; ++t) {
      const Cell out = perpendicular(d, (t / 2 == 0) == left_first);
      const bool outside = (t % 2 == 0) == outside_first;
      if (outside) {  // room ahead of the corner, on the outgoing side
        turned = cv.try_add({add(cur, d), add(cur, out), add(add(cur, d), out)}, p + 1);
      } else {  // room inside the turn
        turned = cv.try_add({add(cur, out), add(add(cur, d, -1), out)}, p + 1);
      }
      if (turned) cur = add(cur, out);  // the corridor leaves from the room's cell beside the corner
      if (turned) d = out;
    }
    if (!turned) break;
    ++p;
    ++made;
  }
  if (made < o.min_turns) return false;
  if (rng.coin()) {  // a room at the far end, if it fits
    const Cell s = perpendicular(d, rng.coin());
    (void)cv.try_add({add(cur, d), add(cur, s), add(add(cur, d), s)}, p + 1);
  }
  return true;
}

/// BFS distances (in cells) over the free cells from `from`; -1 where unreachable.
std::vector<int> distances(const MazeLayout& layout, const Cell& from) {
  const int n = layout.n();
  std::vector<int> dist(static_cast<size_t>(n * n), -1);
  std::deque<Cell> queue{from};
  dist[static_cast<size_t>(from.row * n + from.col)] = 0;
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    for (const Cell& d : kDirs) {
      const Cell nb = add(c, d);
      if (!layout.free(nb) || dist[static_cast<size_t>(nb.row * n + nb.col)] >= 0) continue;
      dist[static_cast<size_t>(nb.row * n + nb.col)] = dist[static_cast<size_t>(c.row * n + c.col)] + 1;
      queue.push_back(nb);
    }
  }
  return dist;
}

void check_options(const MazeOptions& o) {
  if (o.n < 6 || o.n > 16) throw InputError("mazes: n = " + std::to_string(o.n) + " must be in [6, 16]; pass 8");
  if (!(o.cell > 0.0)) throw InputError("mazes: cell must be a positive length (m); pass 0.5");
  if (o.min_turns < 0 || o.max_turns < o.min_turns)
    throw InputError("mazes: turns must satisfy 0 <= min_turns <= max_turns; pass 2 and 6");
  if (o.min_goal_distance < 1) throw InputError("mazes: min_goal_distance must be >= 1 cell");
}

}  // namespace

std::vector<Cell> MazeLayout::free_cells() const {
  std::vector<Cell> out;
  for (int r = 0; r < n(); ++r)
    for (int c = 0; c < n(); ++c)
      if (free({r, c})) out.push_back({r, c});
  return out;
}

std::array<double, 2> MazeLayout::center(const Cell& c) const {
  const double half = 0.5 * n() * cell;
  return {-half + (c.col + 0.5) * cell, half - (c.row + 0.5) * cell};
}

MazeLayout random_layout(std::uint64_t seed, const MazeOptions& options) {
  check_options(options);
  Rng rng(seed);
  for (int attempt = 0; attempt < 10000; ++attempt) {
    Carver cv(options.n);
    if (!carve_layout(rng, options, cv)) continue;
    MazeLayout layout = cv.layout(options.cell);
    if (layout.free_cells().size() >= 12) return layout;
  }
  throw InputError("mazes: no layout with " + std::to_string(options.min_turns) + " corners fits in " +
                   std::to_string(options.n) + " x " + std::to_string(options.n) + " cells; lower min_turns");
}

MazeProblem random_problem(std::uint64_t seed, const MazeOptions& options) {
  MazeProblem p;
  p.seed = seed;
  p.layout = random_layout(seed, options);
  Rng rng(seed ^ 0x5DEECE66Dull);
  const std::vector<Cell> cells = p.layout.free_cells();
  const int n = p.layout.n();
  for (int attempt = 0; attempt < 1000; ++attempt) {
    p.object = cells[static_cast<size_t>(rng.below(static_cast<int>(cells.size())))];
    const std::vector<int> dist = distances(p.layout, p.object);
    std::vector<Cell> goals;
    for (const Cell& c : cells)
      if (dist[static_cast<size_t>(c.row * n + c.col)] >= options.min_goal_distance) goals.push_back(c);
    if (goals.empty()) continue;
    if (rng.coin()) {  // half of the problems: a goal among the farthest cells (longer transports)
      int far = 0;
      for (const Cell& c : goals) far = std::max(far, dist[static_cast<size_t>(c.row * n + c.col)]);
      std::erase_if(goals, [&](const Cell& c) { return 4 * dist[static_cast<size_t>(c.row * n + c.col)] < 3 * far; });
    }
    p.goal = goals[static_cast<size_t>(rng.below(static_cast<int>(goals.size())))];
    do {
      p.agent = cells[static_cast<size_t>(rng.below(static_cast<int>(cells.size())))];
    } while (p.agent == p.object || p.agent == p.goal);
    return p;
  }
  throw InputError("mazes: no goal cell " + std::to_string(options.min_goal_distance) +
                   " cells from the object in layout of seed " + std::to_string(seed));
}

std::string scene_yaml(const MazeProblem& problem, const std::string& name, const std::string& robot,
                       const std::string& comment) {
  using emit::nums;
  const MazeLayout& l = problem.layout;
  const int n = l.n();
  const double half = 0.5 * n * l.cell;
  std::string more = "Layout (" + std::to_string(n) + " x " + std::to_string(n) + " cells of " + emit::num(l.cell) +
                     " m; '#' wall block):\n";
  for (const auto& row : l.rows) more += "  " + row + "\n";
  const auto pos = [&](const Cell& c) {
    const auto p = l.center(c);
    return nums({p[0], p[1]});
  };
  const auto agent = l.center(problem.agent);
  YAML::Emitter e;
  emit::begin_scene(e, {comment, more, name, {-half, -half, half, half}, robot, {agent[0], agent[1]}});
  e << YAML::Key << "object" << YAML::Value << YAML::BeginMap << YAML::Key << "shape" << YAML::Value;
  e << YAML::Flow << YAML::BeginMap << YAML::Key << "box" << YAML::Value << emit::Seq{{"0.25", "0.25", "0.2"}}
    << YAML::EndMap;
  e << YAML::Key << "start" << YAML::Value << pos(problem.object) << YAML::EndMap;
  e << YAML::Key << "goal" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "center" << YAML::Value
    << pos(problem.goal) << YAML::Key << "size" << YAML::Value << emit::Seq{{"0.3", "0.3"}} << YAML::EndMap;
  e << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n;) {
      if (l.rows[r][c] != '#') {
        ++c;
        continue;
      }
      int end = c;
      while (end < n && l.rows[r][end] == '#') ++end;
      const double x0 = -half + c * l.cell, x1 = -half + end * l.cell, y = half - (r + 0.5) * l.cell;
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "shape" << YAML::Value << YAML::BeginMap << YAML::Key << "box"
        << YAML::Value << emit::Seq{{emit::num(x1 - x0, 2), emit::num(l.cell, 2), "0.4"}} << YAML::EndMap
        << YAML::Key << "pose" << YAML::Value << nums({0.5 * (x0 + x1), y}) << YAML::EndMap;
      c = end;
    }
  }
  e << YAML::EndSeq;
  return emit::end_scene(e);
}

int classify_scene(const std::filesystem::path& scene_file, const ClassifyOptions& options, GraspMemo& memo) {
  const Scene scene = load_scene(scene_file);
  const CollisionWorld world(scene);
  const std::string key = grasp_cache_key(world, options.grasps);
  auto it = memo.find(key);
  if (it == memo.end()) it = memo.emplace(key, generate_grasps(world, options.grasps)).first;
  const GraspSet& cache = it->second;
  MapOptions mo;
  mo.voxel = options.voxel;
  mo.min_voxel = options.voxel;
  mo.threads = options.threads;
  const Esdf esdf(scene, mo.esdf_voxel);
  return find_regrasp_plans(world, &esdf, cache, mo).min_regrasps;
}

std::uint64_t candidate_seed(std::uint64_t seed, int i) {
  SplitMix64 g(seed * 0x100000001B3ull + static_cast<std::uint64_t>(i));
  return g.next();
}

std::vector<ManifestEntry> generate_maze_sets(const std::filesystem::path& out, const MazeSetOptions& options,
                                              const std::function<void(const std::string&)>& log) {
  namespace fs = std::filesystem;
  for (int s = 0; s < 4; ++s) {
    if (options.sizes[s] < 0) throw InputError("mazes: set sizes must be >= 0");
    const fs::path dir = out / ("r" + std::to_string(s + 1));
    fs::create_directories(dir);
    for (const auto& e : fs::directory_iterator(dir))  // stale problems of an earlier run
      if (e.path().extension() == ".yaml") fs::remove(e.path());
  }
  const auto write = [](const fs::path& file, const std::string& text) {
    std::ofstream f(file);
    f << text;
    if (!f) throw InputError(file.string() + ": cannot write; check the folder permissions");
  };
  std::array<int, 4> have{0, 0, 0, 0};
  std::vector<ManifestEntry> entries;
  GraspMemo grasps;
  const fs::path candidate = out / "r1" / "candidate.yaml";
  for (int i = 0; have != options.sizes; ++i) {
    if (i >= options.max_candidates)
      throw InputError("mazes: only " + std::to_string(entries.size()) + " problems after " + std::to_string(i) +
                       " candidates; raise --max-candidates");
    const std::uint64_t seed = candidate_seed(options.seed, i);
    const MazeProblem problem = random_problem(seed, options.maze);
    write(candidate, scene_yaml(problem, "candidate", options.robot, "candidate"));
    const int k = classify_scene(candidate, options.classify, grasps);
    fs::remove(candidate);
    const bool keep = k >= 1 && k <= 4 && have[k - 1] < options.sizes[k - 1];
    if (log) log("candidate " + std::to_string(i) + " seed " + std::to_string(seed) + ": min_regrasps " +
                 std::to_string(k) + (keep ? " (kept)" : ""));
    if (!keep) continue;
    ManifestEntry e;
    e.set = "r" + std::to_string(k);
    char name[32];
    std::snprintf(name, sizeof name, "%s_%02d", e.set.c_str(), ++have[k - 1]);
    e.name = name;
    e.min_regrasps = k;
    e.seed = seed;
    const std::string comment =
        e.name + ": maze problem of `regrasp mazes --seed " + std::to_string(options.seed) + "` (candidate " +
        std::to_string(i) + ", seed " + std::to_string(seed) + ").\nCorridors one cell wide, 2 x 2 rooms at the "
        "corners and ends; min_regrasps " + std::to_string(k) + " in a regrasp map at voxel " +
        emit::num(options.classify.voxel) + " m.";
    write(out / e.set / (e.name + ".yaml"), scene_yaml(problem, e.name, options.robot, comment));
    entries.push_back(e);
  }
  std::ostringstream m;
  m << "# Maze sets r1-r4 of `regrasp mazes --seed " << options.seed << "` (voxel " << emit::num(options.classify.voxel)
    << " m, " << options.classify.grasps.count << " grasps).\n# name set min_regrasps seed\n";
  for (const auto& e : entries) m << e.name << " " << e.set << " " << e.min_regrasps << " " << e.seed << "\n";
  write(out / "MANIFEST", m.str());
  return entries;
}

std::vector<ManifestEntry> read_manifest(const std::filesystem::path& file) {
  std::vector<ManifestEntry> out;
  for_each_manifest_line(file, "run `regrasp mazes --out DIR` to create it", [&](std::istringstream& ls, const std::string& where) {
    ManifestEntry e;
    if (!(ls >> e.name >> e.set >> e.min_regrasps >> e.seed))
      throw InputError(where + ": expected `name set min_regrasps seed`; regenerate with `regrasp mazes`");
    out.push_back(e);
  });
  return out;
}

}  // namespace regrasp::bench
