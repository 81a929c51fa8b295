/// \file The grid families of the generality sets: maze, staircase, serpentine (scene_families.h).
#include <algorithm>
#include <cmath>
#include <set>
#include <utility>
#include <vector>

#include "bench/family_generators.h"
#include "bench/rng.h"
#include "core/error.h"

namespace regrasp::bench::detail {
namespace {
/// Grid position (x right, y up), in cells.
struct P final {
  int x = 0;
  int y = 0;
  bool operator<(const P& o) const { return std::pair(x, y) < std::pair(o.x, o.y); }
  bool operator==(const P& o) const = default;
};
P operator+(P a, P b) { return {a.x + b.x, a.y + b.y}; }
constexpr P kE{1, 0}, kN{0, 1}, kW{-1, 0}, kS{0, -1};

/// A rectangular grid of free cells (y up) with the agent, object and goal cells.
struct GridProblem final {
  int w = 0, h = 0;
  std::set<P> free;
  P agent, object, goal;
  int expected = -1;
};

/// Shifts the cells so that the free cells' bounding box starts at (1, 1) and adds a wall ring.
void frame(GridProblem& g) {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -(1 << 30), y1 = -(1 << 30);
  for (const P& p : g.free) {
    x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  }
  const P d{1 - x0, 1 - y0};
  std::set<P> moved;
  for (const P& p : g.free) moved.insert(p + d);
  g.free = std::move(moved);
  g.agent = g.agent + d, g.object = g.object + d, g.goal = g.goal + d;
  g.w = x1 - x0 + 3;
  g.h = y1 - y0 + 3;
}

/// Corridors along `runs` (direction, cells) with a 2 x 2 room at every corner, a start room (the
/// object in its exit cell, the agent in another of its cells) and an end room (the goal in its far
/// cell along the last run). At least two runs. Room at a corner from d to d': entry e, e + d, e + d', e + d + d'; the
/// next corridor leaves from e + d + d' (diagonally opposite the entry), so the object must cross the
/// room and the agent change sides: one regrasp per corner.
GridProblem carve_path(const std::vector<std::pair<P, int>>& runs, Rng& rng) {
  GridProblem g;
  const P d1 = runs.front().first;
  const P c0{0, 0};
  for (const P& p : {c0, c0 + d1, c0 + kS, c0 + d1 + kS}) g.free.insert(p);
  g.object = c0 + d1;
  const P agent_cells[3] = {c0, c0 + kS, c0 + d1 + kS};
  g.agent = agent_cells[rng.below(3)];
  P cur = g.object;
  for (size_t i = 0; i < runs.size(); ++i) {
    const P d = runs[i].first;
    for (int k = 0; k < runs[i].second; ++k) g.free.insert(cur = cur + d);
    const P e = cur + d;
    // The end room turns north after a run along x, else back towards the run before (never
    // towards earlier pieces: staircases and serpentines advance east and north).
    const P out = i + 1 < runs.size() ? runs[i + 1].first : d.y == 0 ? kN : runs[i - 1].first;
    for (const P& p : {e, e + d, e + out, e + d + out}) g.free.insert(p);
    if (i + 1 == runs.size()) g.goal = e + d;
    cur = e + d + out;
  }
  g.expected = static_cast<int>(runs.size()) - 1;
  frame(g);
  return g;
}

/// A random spanning-tree (depth-first) maze on m x m nodes, m = (n - 1) / 3, in an n x n grid: node
/// (a, b) is the cell block (3a + 1.., 3b + 1..); a node where the corridor goes straight through is
/// a corridor cell pair, every other node (corner, junction, dead end) a 2 x 2 room; tree edges are
/// one corridor cell through the one-cell wall between nodes.
GridProblem carve_tree_maze(int n, Rng& rng) {
  const int m = (n - 1) / 3;
  std::vector<int> links(static_cast<size_t>(m * m), 0);  // bit k: edge in direction k (E N W S)
  const P dirs[4] = {kE, kN, kW, kS};
  const auto id = [m](P p) { return p.y * m + p.x; };
  const auto inside = [m](P p) { return p.x >= 0 && p.y >= 0 && p.x < m && p.y < m; };
  std::vector<bool> seen(links.size(), false);
  std::vector<P> stack{{rng.below(m), rng.below(m)}};
  seen[static_cast<size_t>(id(stack.back()))] = true;
  while (!stack.empty()) {
    const P c = stack.back();
    int options[4], count = 0;
    for (int k = 0; k < 4; ++k)
      if (inside(c + dirs[k]) && !seen[static_cast<size_t>(id(c + dirs[k]))]) options[count++] = k;
    if (count == 0) {
      stack.pop_back();
      continue;
    }
    const int k = options[rng.below(count)];
    const P nb = c + dirs[k];
    links[static_cast<size_t>(id(c))] |= 1 << k;
    links[static_cast<size_t>(id(nb))] |= 1 << ((k + 2) % 4);
    seen[static_cast<size_t>(id(nb))] = true;
    stack.push_back(nb);
  }
  GridProblem g;
  g.w = g.h = n;
  for (int b = 0; b < m; ++b)
    for (int a = 0; a < m; ++a) {
      const int l = links[static_cast<size_t>(id({a, b}))];
      const P base{3 * a + 1, 3 * b + 1};
      g.free.insert(base);
      if (l == 0b0101) {  // straight east-west
        g.free.insert(base + kE);
      } else if (l == 0b1010) {  // straight north-south
        g.free.insert(base + kN);
      } else {
        for (const P& p : {base + kE, base + kN, base + kE + kN}) g.free.insert(p);
      }
      if (l & 1) g.free.insert({3 * a + 3, 3 * b + 1});
      if (l & 2) g.free.insert({3 * a + 1, 3 * b + 3});
    }
  // Object and goal at node cells, the goal at least two nodes away along the tree; for half of the
  // seeds among the farthest quarter (long transports, many corners).
  std::vector<P> nodes;
  for (int b = 0; b < m; ++b)
    for (int a = 0; a < m; ++a) nodes.push_back({a, b});
  const P from = nodes[static_cast<size_t>(rng.below(static_cast<int>(nodes.size())))];
  std::vector<int> dist(links.size(), -1);
  std::vector<P> queue{from};
  dist[static_cast<size_t>(id(from))] = 0;
  for (size_t q = 0; q < queue.size(); ++q)
    for (int k = 0; k < 4; ++k)
      if (links[static_cast<size_t>(id(queue[q]))] & (1 << k)) {
        const P nb = queue[q] + dirs[k];
        if (dist[static_cast<size_t>(id(nb))] < 0) {
          dist[static_cast<size_t>(id(nb))] = dist[static_cast<size_t>(id(queue[q]))] + 1;
          queue.push_back(nb);
        }
      }
  const int far = *std::max_element(dist.begin(), dist.end());
  const int min_dist = std::min(far, rng.coin() ? std::max(2, (3 * far + 3) / 4) : 2);
  std::vector<P> goals;
  for (const P& p : nodes)
    if (dist[static_cast<size_t>(id(p))] >= min_dist) goals.push_back(p);
  const P to = goals[static_cast<size_t>(rng.below(static_cast<int>(goals.size())))];
  g.object = {3 * from.x + 1, 3 * from.y + 1};
  g.goal = {3 * to.x + 1, 3 * to.y + 1};
  std::vector<P> cells(g.free.begin(), g.free.end());
  do {
    g.agent = cells[static_cast<size_t>(rng.below(static_cast<int>(cells.size())))];
  } while (g.agent == g.object || g.agent == g.goal);
  return g;
}

/// Wall boxes covering the non-free cells of a grid: maximal runs along x, merged upwards when the
/// row above has the same run.
std::vector<WallBox> grid_walls(const GridProblem& g, double cell, double x0, double y0) {
  struct Run {
    int c0, c1, r0, r1;
  };
  std::vector<Run> done, open;
  for (int r = 0; r < g.h; ++r) {
    std::vector<Run> row;
    for (int c = 0; c < g.w;) {
      if (g.free.count({c, r})) {
        ++c;
        continue;
      }
      int e = c;
      while (e < g.w && !g.free.count({e, r})) ++e;
      row.push_back({c, e, r, r + 1});
      c = e;
    }
    std::vector<Run> next;
    for (Run& run : row) {
      auto it = std::find_if(open.begin(), open.end(), [&](const Run& o) { return o.c0 == run.c0 && o.c1 == run.c1; });
      if (it != open.end()) {
        run.r0 = it->r0;
        open.erase(it);
      }
      next.push_back(run);
    }
    done.insert(done.end(), open.begin(), open.end());
    open = std::move(next);
  }
  done.insert(done.end(), open.begin(), open.end());
  std::sort(done.begin(), done.end(), [](const Run& a, const Run& b) { return std::pair(a.r0, a.c0) < std::pair(b.r0, b.c0); });
  std::vector<WallBox> out;
  for (const Run& r : done)
    out.push_back({x0 + 0.5 * (r.c0 + r.c1) * cell, y0 + 0.5 * (r.r0 + r.r1) * cell, (r.c1 - r.c0) * cell,
                   (r.r1 - r.r0) * cell});
  return out;
}

struct Drawn final {
  double r = 0.2, corridor = 1.25, cell = 0.5;
  std::string shape = "box";
  double aspect = 3.0, object_size = 0.5;
};

/// Agent, corridor and object of a grid family.
Drawn draw_grid_params(const FamilyOptions& o, Rng& rng, FamilyProblem& p) {
  Drawn d;
  d.r = draw_radius(o, rng);
  d.corridor = o.corridor ? *o.corridor : std::round(rng.uniform(1.15, 1.5) * 100.0) / 100.0;
  d.cell = std::round(d.corridor * 2.0 * d.r * 1000.0) / 1000.0;
  d.shape = o.shape ? *o.shape : object_shapes()[static_cast<size_t>(rng.below(4))];
  d.aspect = o.aspect ? *o.aspect : 2.0 + rng.below(4);
  d.object_size = o.object_size ? *o.object_size : std::round(rng.uniform(0.4, 0.7) * 100.0) / 100.0;
  const double s = std::round(d.object_size * d.cell * 1000.0) / 1000.0;
  p.agent_radius = d.r;
  p.shape = d.shape;
  p.object_x = p.object_y = s;
  if (d.shape == "stick") {
    const double w = std::round(s / d.aspect * 1000.0) / 1000.0;
    (rng.coin() ? p.object_y : p.object_x) = w;
  }
  if (d.shape == "ell") p.object_h = 0.4 * s / 0.6;
  p.goal_size = std::round(0.6 * d.cell * 1000.0) / 1000.0;
  p.params = "agent_radius=" + fmt("%.3f", d.r) + " corridor=" + fmt("%.2f", d.corridor) + " cell=" + f3(d.cell) +
             " shape=" + d.shape + (d.shape == "stick" ? " aspect=" + fmt("%g", d.aspect) : "") +
             " object=" + f3(p.object_x) + "x" + f3(p.object_y);
  return d;
}

/// Fills bounds, walls and positions of a grid problem with cells of `cell` m centred on the origin.
void place_grid(const GridProblem& g, double cell, FamilyProblem& p) {
  const double x0 = -0.5 * g.w * cell, y0 = -0.5 * g.h * cell;
  p.bounds = {x0, y0, -x0, -y0};
  const auto at = [&](P c) { return std::array<double, 2>{x0 + (c.x + 0.5) * cell, y0 + (c.y + 0.5) * cell}; };
  p.agent_start = at(g.agent);
  p.object_start = at(g.object);
  p.goal_center = at(g.goal);
  p.walls = grid_walls(g, cell, x0, y0);
  p.expected_regrasps = g.expected;
  p.agent_play = 0.5 * (cell - 2.0 * p.agent_radius);
  for (int r = g.h - 1; r >= 0; --r) {
    std::string row;
    for (int c = 0; c < g.w; ++c) row += g.free.count({c, r}) ? '.' : '#';
    p.layout.push_back(row);
  }
}

}  // namespace

void make_grid_family(const FamilyOptions& o, Rng& rng, FamilyProblem& p) {
  const Drawn d = draw_grid_params(o, rng, p);
  GridProblem g;
  if (o.family == "maze") {
    const int n = o.size ? *o.size : rng.between(7, 40);
    g = carve_tree_maze(n, rng);
    p.params += " size=" + std::to_string(n);
  } else {
    const bool stairs = o.family == "staircase";
    const int k = o.corners ? *o.corners : (stairs ? rng.between(1, 32) : rng.between(2, 32));
    const int run = o.run ? *o.run : (stairs ? rng.between(1, 3) : rng.between(3, 12));
    std::vector<std::pair<P, int>> runs;
    for (int i = 0; i <= k; ++i) {
      if (stairs) {
        runs.push_back({i % 2 == 0 ? kE : kN, run});
      } else {  // long runs east and west, joined by one corridor cell northwards
        runs.push_back({i % 2 == 1 ? kN : (i % 4 == 0 ? kE : kW), i % 2 == 1 ? 1 : run});
      }
    }
    g = carve_path(runs, rng);
    p.params += " corners=" + std::to_string(k) + " run=" + std::to_string(run);
  }
  place_grid(g, d.cell, p);
}

}  // namespace regrasp::bench::detail
