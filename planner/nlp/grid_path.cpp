/// \file A* grid paths for the NLP initialisation (see grid_path.h).
#include "nlp/grid_path.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>

namespace regrasp::nlp {
namespace {

struct Grid {
  Vec2 origin;  // centre of cell (0, 0)
  double cell = 0.05;
  int nx = 0, ny = 0;
  [[nodiscard]] Vec2 center(int i, int j) const { return origin + cell * Vec2(i, j); }
  [[nodiscard]] int index(int i, int j) const { return j * nx + i; }
  [[nodiscard]] bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < nx && j < ny; }
};

/// Lazily evaluated free cells.
class CellCache {
 public:
  CellCache(const Grid& grid, const FreeFn& free)
      : grid_(grid), free_(free), state_(static_cast<size_t>(grid.nx * grid.ny), -1) {}
  bool operator()(int i, int j) {
    if (!grid_.inside(i, j)) return false;
    int8_t& s = state_[static_cast<size_t>(grid_.index(i, j))];
    if (s < 0) s = free_(grid_.center(i, j)) ? 1 : 0;
    return s == 1;
  }
  /// True iff every cell the segment a-b passes (sampled at a third of a cell) is free.
  bool segment(const Vec2& a, const Vec2& b) {
    const int n = std::max(1, static_cast<int>(std::ceil(3.0 * (b - a).norm() / grid_.cell)));
    for (int t = 0; t <= n; ++t) {
      const Vec2 p = a + (b - a) * (static_cast<double>(t) / n);
      const Vec2 q = (p - grid_.origin) / grid_.cell;
      if (!(*this)(static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y()))))
        return false;
    }
    return true;
  }

 private:
  const Grid& grid_;
  const FreeFn& free_;
  std::vector<int8_t> state_;
};

/// Nearest free cell within two cells of p, or -1.
int snap(const Grid& g, CellCache& cells, const Vec2& p) {
  const Vec2 q = (p - g.origin) / g.cell;
  const int ci = static_cast<int>(std::lround(q.x())), cj = static_cast<int>(std::lround(q.y()));
  int best = -1;
  double best_d = 1e300;
  for (int dj = -2; dj <= 2; ++dj)
    for (int di = -2; di <= 2; ++di) {
      const int i = ci + di, j = cj + dj;
      if (!cells(i, j)) continue;
      const double d = (g.center(i, j) - p).squaredNorm();
      if (d < best_d) { best_d = d; best = g.index(i, j); }
    }
  return best;
}

}  // namespace

std::vector<Vec2> grid_path(const Rect& box, double cell, const Vec2& start, const Vec2& goal,
                            const FreeFn& free, int max_expansions) {
  if (box.empty() || !(cell > 0.0)) return {};
  // Sizes in double first: a grid too large for int indices (or memory) has no path here.
  const double nx = std::max(1.0, std::floor(box.size().x() / cell)), ny = std::max(1.0, std::floor(box.size().y() / cell));
  if (!(nx * ny <= kMaxGridPathCells)) return {};
  Grid g;
  g.cell = cell;
  g.origin = box.lo + Vec2(0.5 * cell, 0.5 * cell);
  g.nx = static_cast<int>(nx);
  g.ny = static_cast<int>(ny);
  // Centre the cells in the box.
  g.origin = box.center() - 0.5 * cell * Vec2(g.nx - 1, g.ny - 1);
  CellCache cells(g, free);
  const int s = snap(g, cells, start), t = snap(g, cells, goal);
  if (s < 0 || t < 0) return {};
  const int n = g.nx * g.ny;
  std::vector<double> cost(static_cast<size_t>(n), 1e300);
  std::vector<int> parent(static_cast<size_t>(n), -1);
  std::vector<char> closed(static_cast<size_t>(n), 0);
  const int ti = t % g.nx, tj = t / g.nx;
  auto heuristic = [&](int i, int j) {  // octile distance in cells
    const double dx = std::abs(i - ti), dy = std::abs(j - tj);
    return std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy);
  };
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  cost[static_cast<size_t>(s)] = 0.0;
  open.emplace(heuristic(s % g.nx, s / g.nx), s);
  int expansions = 0;
  bool found = false;
  while (!open.empty()) {
    const int u = open.top().second;
    open.pop();
    if (closed[static_cast<size_t>(u)]) continue;
    closed[static_cast<size_t>(u)] = 1;
    if (u == t) { found = true; break; }
    if (++expansions > max_expansions) break;
    const int ui = u % g.nx, uj = u / g.nx;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        if (di == 0 && dj == 0) continue;
        const int vi = ui + di, vj = uj + dj;
        if (!cells(vi, vj)) continue;
        // Diagonal moves must not cut a blocked corner.
        if (di != 0 && dj != 0 && (!cells(ui + di, uj) || !cells(ui, uj + dj))) continue;
        const int v = g.index(vi, vj);
        const double c = cost[static_cast<size_t>(u)] + ((di != 0 && dj != 0) ? std::sqrt(2.0) : 1.0);
        if (c < cost[static_cast<size_t>(v)]) {
          cost[static_cast<size_t>(v)] = c;
          parent[static_cast<size_t>(v)] = u;
          open.emplace(c + heuristic(vi, vj), v);
        }
      }
  }
  if (!found) return {};
  std::vector<Vec2> cellpath;
  for (int v = t; v >= 0; v = parent[static_cast<size_t>(v)]) cellpath.push_back(g.center(v % g.nx, v / g.nx));
  std::reverse(cellpath.begin(), cellpath.end());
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

FreeFn agent_free_fn(const Problem& problem, const Vec2& p_WO, double clearance) {
  const double r = problem.scene->agent.radius;
  const double reach = circumradius(problem.scene->object.shape) + r + clearance;
  const Problem pb = problem;
  return [pb, p_WO, clearance, r, reach](const Vec2& p) {
    if (!pb.scene->agent_center_bounds().contains(p)) return false;
    if ((p - p_WO).norm() < reach && pb.world->agent_object(p, p_WO).distance < clearance) return false;
    if (pb.esdf != nullptr) {
      const double d = pb.esdf->distance(p), err = pb.esdf->error_bound();
      if (d - err >= r + clearance) return true;
      if (d + err < r + clearance) return false;
    }
    return pb.world->agent_free(p, clearance);
  };
}

FreeFn carried_free_fn(const Problem& problem, const Vec2& p_OA, double clearance) {
  const double r = problem.scene->agent.radius;
  const double rc = circumradius(problem.scene->object.shape);
  const Problem pb = problem;
  return [pb, p_OA, clearance, r, rc](const Vec2& q) {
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
    return object_known || pb.world->object_free(q, clearance);
  };
}

}  // namespace regrasp::nlp
