/// \file A* grid paths for the NLP initialisation (see grid_path.h).
#include "nlp/grid_path.h"

#include "nlp/astar.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <queue>
#include <unordered_map>
#include <utility>

namespace regrasp::nlp {
namespace {

struct Grid {
  Vec2 origin;  // centre of cell (0, 0)
  double cell = 0.05;
  int nx = 0, ny = 0;
  [[nodiscard]] Vec2 center(int i, int j) const { return origin + cell * Vec2(i, j); }
  [[nodiscard]] long long index(int i, int j) const { return static_cast<long long>(j) * nx + i; }
  [[nodiscard]] bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < nx && j < ny; }
  /// Indices (i, j) of the cell whose centre is nearest p (possibly outside the grid).
  [[nodiscard]] std::pair<int, int> nearest(const Vec2& p) const {
    const Vec2 q = (p - origin) / cell;
    return {static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y()))};
  }
};

/// The grid of `cell` (m) centred in `box`; empty for an empty box, a cell <= 0 or more than 1e12
/// cells (beyond any search budget).
std::optional<Grid> grid_in(const Rect& box, double cell) {
  if (box.empty() || !(cell > 0.0)) return std::nullopt;
  const double cells_x = std::floor(box.size().x() / cell), cells_y = std::floor(box.size().y() / cell);
  if (!(cells_x * cells_y <= 1e12)) return std::nullopt;
  Grid g;
  g.cell = cell;
  g.nx = std::max(1, static_cast<int>(cells_x));
  g.ny = std::max(1, static_cast<int>(cells_y));
  g.origin = box.center() - 0.5 * cell * Vec2(g.nx - 1, g.ny - 1);
  return g;
}

/// Lazily evaluated free cells, stored sparsely: a search touches a thin band of a fine grid.
class CellCache {
 public:
  CellCache(const Grid& grid, const FreeFn& free) : grid_(grid), free_(free) {}
  bool operator()(int i, int j) {
    if (!grid_.inside(i, j)) return false;
    const auto [it, fresh] = state_.try_emplace(grid_.index(i, j), false);
    if (fresh) it->second = free_(grid_.center(i, j));
    return it->second;
  }
  /// True iff every cell the segment a-b passes (sampled at a third of a cell) is free.
  bool segment(const Vec2& a, const Vec2& b) {
    const int n = std::max(1, static_cast<int>(std::ceil(3.0 * (b - a).norm() / grid_.cell)));
    for (int t = 0; t <= n; ++t) {
      const auto [i, j] = grid_.nearest(a + (b - a) * (static_cast<double>(t) / n));
      if (!(*this)(i, j)) return false;
    }
    return true;
  }

 private:
  const Grid& grid_;
  const FreeFn& free_;
  std::unordered_map<long long, bool> state_;
};

/// Nearest free cell within `radius` cells of p, or -1.
long long snap(const Grid& g, CellCache& cells, const Vec2& p, int radius) {
  const auto [ci, cj] = g.nearest(p);
  long long best = -1;
  double best_d = 1e300;
  for (int dj = -radius; dj <= radius; ++dj)
    for (int di = -radius; di <= radius; ++di) {
      const int i = ci + di, j = cj + dj;
      if (!cells(i, j)) continue;
      const double d = (g.center(i, j) - p).squaredNorm();
      if (d < best_d) { best_d = d; best = g.index(i, j); }
    }
  return best;
}

}  // namespace

std::vector<Vec2> grid_path(const Rect& box, double cell, const Vec2& start, const Vec2& goal,
                            const FreeFn& free, const GridSearchOptions& options) {
  const auto grid = grid_in(box, cell);
  if (!grid) return {};
  const Grid& g = *grid;
  CellCache cells(g, free);
  const int radius = std::max(2, static_cast<int>(std::ceil(options.snap_radius_m / cell)));
  const long long s = snap(g, cells, start, radius), t = snap(g, cells, goal, radius);
  if (s < 0 || t < 0) return {};
  const int ti = static_cast<int>(t % g.nx), tj = static_cast<int>(t / g.nx);
  auto heuristic = [&](long long v) {  // octile distance in cells, inflated by the weight
    const double dx = std::abs(static_cast<int>(v % g.nx) - ti), dy = std::abs(static_cast<int>(v / g.nx) - tj);
    return options.heuristic_weight * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
  };
  auto expand = [&](long long u, auto&& relax) {
    const int ui = static_cast<int>(u % g.nx), uj = static_cast<int>(u / g.nx);
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        if (di == 0 && dj == 0) continue;
        const int vi = ui + di, vj = uj + dj;
        if (!cells(vi, vj)) continue;
        // Diagonal moves must not cut a blocked corner.
        if (di != 0 && dj != 0 && (!cells(ui + di, uj) || !cells(ui, uj + dj))) continue;
        relax(g.index(vi, vj), (di != 0 && dj != 0) ? std::sqrt(2.0) : 1.0);
      }
  };
  const std::vector<long long> keys = astar(s, t, expand, heuristic, options.max_expansions, options.deadline);
  if (keys.empty()) return {};
  std::vector<Vec2> cellpath;
  for (long long v : keys) cellpath.push_back(g.center(static_cast<int>(v % g.nx), static_cast<int>(v / g.nx)));
  // Line-of-sight shortening over the free cells (greedy, farthest visible point first).
  std::vector<Vec2> path{start, cellpath.front()};
  size_t i = 0;
  while (i + 1 < cellpath.size()) {
    size_t j = cellpath.size() - 1;
    while (j > i + 1 && !cells.segment(cellpath[i], cellpath[j])) --j;
    path.push_back(cellpath[j]);
    i = j;
  }
  path.push_back(goal);
  // Drop consecutive duplicates.
  path.erase(std::unique(path.begin(), path.end(), [](const Vec2& a, const Vec2& b) {
               return (a - b).norm() < 1e-9;
             }), path.end());
  if (path.size() == 1) path.push_back(goal);
  return path;
}

std::vector<Vec2> seed_path(const Rect& box, double cell, const Vec2& start, const Vec2& goal,
                            const std::function<FreeFn(double)>& free_at, double clearance,
                            double comfort, double min_clearance, double min_cell, Deadline deadline,
                            bool* narrow) {
  if (narrow) *narrow = false;
  GridSearchOptions coarse;
  coarse.deadline = deadline;
  // 1. The coarse grid, at the preferred clearance, the comfortable one, then the smallest one.
  for (double c : {clearance, comfort, min_clearance}) {
    auto path = grid_path(box, cell, start, goal, free_at(c), coarse);
    if (!path.empty()) {
      if (narrow) *narrow = c < comfort;
      return path;
    }
  }
  // 2. Narrow passages: a free window for the centre narrower than a cell can fall between the cell
  //    centres. Distances are 1-Lipschitz, so a cell that holds a point with clearance c has its
  //    centre at clearance >= c - cell / sqrt 2: the coarse grid with that relaxed test is a
  //    necessary condition (no path there: no path at any resolution). If it holds, search finer
  //    grids (weighted A*, sparse storage) at the smallest clearance down to `min_cell`.
  if (grid_path(box, cell, start, goal, free_at(min_clearance - cell / std::sqrt(2.0)), coarse).empty()) return {};
  GridSearchOptions fine;
  fine.deadline = deadline;
  fine.heuristic_weight = 1.5;
  fine.max_expansions = 400000;
  for (double h = 0.5 * cell; h >= min_cell - 1e-12; h *= 0.5) {
    auto path = grid_path(box, h, start, goal, free_at(min_clearance), fine);
    if (!path.empty()) {
      if (narrow) *narrow = true;
      return path;
    }
    // The same necessary condition on this grid: if it fails, no finer grid can succeed.
    if (h * 0.5 >= min_cell - 1e-12 &&
        grid_path(box, h, start, goal, free_at(min_clearance - h / std::sqrt(2.0)), fine).empty())
      return {};
  }
  return {};
}

Reach reachable(const Rect& box, double cell, const Vec2& start, const std::vector<Vec2>& targets,
                const FreeFn& free, int max_cells, Deadline deadline) {
  Reach out;
  out.reached.assign(targets.size(), false);
  if (targets.empty()) return out;
  const auto grid = grid_in(box, cell);
  if (!grid) {
    out.complete = false;
    return out;
  }
  const Grid& g = *grid;
  CellCache cells(g, free);
  // Each target is reached through its own cell or one of the 8 around it.
  std::unordered_map<long long, std::vector<size_t>> waiting;
  for (size_t t = 0; t < targets.size(); ++t) {
    const auto [ti, tj] = g.nearest(targets[t]);
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        if (g.inside(ti + di, tj + dj)) waiting[g.index(ti + di, tj + dj)].push_back(t);
  }
  size_t left = targets.size();
  std::unordered_map<long long, char> seen;
  std::vector<std::pair<int, int>> stack;
  auto visit = [&](int i, int j) {
    if (!cells(i, j) || !seen.try_emplace(g.index(i, j), 1).second) return;
    stack.emplace_back(i, j);
    if (auto it = waiting.find(g.index(i, j)); it != waiting.end()) {
      for (size_t t : it->second)
        if (!out.reached[t]) { out.reached[t] = true; --left; }
    }
  };
  const auto [si, sj] = g.nearest(start);
  visit(si, sj);
  if (stack.empty())  // the start cell is not free: join a free 8-neighbour
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) visit(si + di, sj + dj);
  int visited = 0;
  while (!stack.empty() && left > 0) {
    if (++visited > max_cells ||
        (visited % 512 == 0 && std::chrono::steady_clock::now() >= deadline)) {
      out.complete = false;
      return out;
    }
    const auto [i, j] = stack.back();
    stack.pop_back();
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di)
        if (di != 0 || dj != 0) visit(i + di, j + dj);
  }
  return out;
}

double path_length(const std::vector<Vec2>& path) {
  double len = 0.0;
  for (size_t i = 1; i < path.size(); ++i) len += (path[i] - path[i - 1]).norm();
  return len;
}

std::vector<Vec2> resample(const std::vector<Vec2>& path, int n) {
  std::vector<Vec2> out;
  out.reserve(static_cast<size_t>(n) + 1);
  const double total = path_length(path);
  if (path.size() < 2 || total <= 0.0) {
    out.assign(static_cast<size_t>(n) + 1, path.empty() ? Vec2::Zero() : path.front());
    return out;
  }
  size_t seg = 1;
  double acc = 0.0;  // arc length at path[seg - 1]
  for (int k = 0; k <= n; ++k) {
    const double target = total * k / n;
    while (seg + 1 < path.size() && acc + (path[seg] - path[seg - 1]).norm() < target) {
      acc += (path[seg] - path[seg - 1]).norm();
      ++seg;
    }
    const double len = (path[seg] - path[seg - 1]).norm();
    const double u = len > 0.0 ? std::clamp((target - acc) / len, 0.0, 1.0) : 0.0;
    out.push_back(path[seg - 1] + u * (path[seg] - path[seg - 1]));
  }
  out.back() = path.back();
  return out;
}

FreeFn agent_free_fn(const Problem& problem, const Vec2& p_WO, double clearance, double yaw) {
  const double r = problem.scene->agent.radius;
  const double reach = circumradius(problem.scene->object.shape) + r + clearance;
  const Problem pb = problem;
  return [pb, p_WO, clearance, r, reach, yaw](const Vec2& p) {
    if (!pb.scene->agent_center_bounds().contains(p)) return false;
    if ((p - p_WO).norm() < reach) {
      const double d = yaw == 0.0 ? pb.world->agent_object(p, p_WO).distance
                                  : pb.world->agent_object(p, Pose2{p_WO.x(), p_WO.y(), yaw}).distance;
      if (d < clearance) return false;
    }
    if (pb.esdf != nullptr) {
      const double d = pb.esdf->distance(p), err = pb.esdf->error_bound();
      if (d - err >= r + clearance) return true;
      if (d + err < r + clearance) return false;
    }
    return pb.world->agent_free(p, clearance);
  };
}

FreeFn carried_free_fn(const Problem& problem, const Vec2& p_OA, double clearance, double yaw) {
  const double r = problem.scene->agent.radius;
  const double rc = circumradius(problem.scene->object.shape);
  const Problem pb = problem;
  return [pb, p_OA, clearance, r, rc, yaw](const Vec2& q) {
    const Vec2 a = q + p_OA;
    if (!pb.scene->agent_center_bounds().contains(a) || !pb.scene->object_center_bounds().contains(q))
      return false;
    bool agent_known = false, object_known = false;
    if (pb.esdf != nullptr) {
      const double err = pb.esdf->error_bound();
      const double da = pb.esdf->distance(a);
      if (da + err < r + clearance) return false;
      agent_known = da - err >= r + clearance;
      object_known = pb.esdf->distance(q) - err >= rc + clearance;
    }
    if (!agent_known && !pb.world->agent_free(a, clearance)) return false;
    if (object_known) return true;
    return yaw == 0.0 ? pb.world->object_free(q, clearance) : pb.world->object_free(Pose2{q.x(), q.y(), yaw}, clearance);
  };
}

}  // namespace regrasp::nlp
