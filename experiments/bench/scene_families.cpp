/// \file Scene families for the generality sets (see scene_families.h).
#include "bench/scene_families.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "bench/rng.h"
#include "core/error.h"
#include "core/geometry.h"

namespace regrasp::bench {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Small helpers

std::string fmt(const char* f, double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
std::string f3(double v) { return fmt("%.3f", v); }

std::string family_list() {
  std::string s;
  for (const auto& f : family_names()) s += f + ", ";
  return s + "all";
}

void check_range(const char* option, double v, double lo, double hi, const std::string& why = "") {
  if (!(v >= lo && v <= hi))
    throw InputError(std::string(option) + " " + fmt("%g", v) + ": must be in [" + fmt("%g", lo) + ", " +
                     fmt("%g", hi) + "]" + (why.empty() ? "" : " (" + why + ")"));
}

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

// ---------------------------------------------------------------------------------------------
// Parameters

struct Drawn final {
  double r = 0.2, corridor = 1.25, cell = 0.5;
  std::string shape = "box";
  double aspect = 3.0, object_size = 0.5;
};

double draw_radius(const FamilyOptions& o, Rng& rng) {
  return o.agent_radius ? *o.agent_radius : 0.10 + 0.01 * rng.below(16);
}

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
  for (int r = g.h - 1; r >= 0; --r) {
    std::string row;
    for (int c = 0; c < g.w; ++c) row += g.free.count({c, r}) ? '.' : '#';
    p.layout.push_back(row);
  }
}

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

/// Slot family: M dividing walls across x, each with a slot along x that the stick passes and the
/// agent does not; chambers between them; above each chamber a thin wall with a gap of 2r + 2c (the
/// agent's detour into a corridor over all chambers; the stick, longer than the gap, cannot follow).
void make_slot(const FamilyOptions& o, Rng& rng, FamilyProblem& p) {
  constexpr double kPlay = 0.06;     // slot width - stick width (m)
  constexpr double kWindow = 0.3;    // stick length - wall thickness (m)
  constexpr double kTopWall = 0.1;   // thickness of the chamber top walls (m)
  double r = 0, c = 0, aspect = 0, length = 0, width = 0;
  for (int attempt = 0;; ++attempt) {
    r = draw_radius(o, rng);
    c = o.clearance ? *o.clearance : std::round(rng.uniform(0.01, 0.05) * 1000.0) / 1000.0;
    aspect = o.aspect ? *o.aspect : 2.0 + rng.below(4);
    const double w_max = 2.0 * r - 0.04 - kPlay;  // slot at least 4 cm narrower than the agent
    const double l_min = std::max(0.35, 2.0 * r + 2.0 * c + 0.05), l_max = std::min(1.2, aspect * w_max);
    if (l_min <= l_max) {
      length = std::round(rng.uniform(l_min, l_max) * 1000.0) / 1000.0;
      width = std::round(length / aspect * 1000.0) / 1000.0;
      break;
    }
    if ((o.agent_radius && o.aspect && o.clearance) || attempt > 1000)
      throw InputError("--aspect " + fmt("%g", aspect) + " with --agent-radius " + fmt("%g", r) +
                       ": a stick that passes a slot the agent cannot (width <= " + f3(w_max) + " m) is at most " +
                       f3(l_max) + " m long, but it must be longer than the agent's detour gap 2r + 2c + 0.05 = " +
                       f3(l_min) + " m; raise --aspect or --agent-radius, or lower --clearance");
  }
  const int m = o.walls ? *o.walls : rng.between(1, 4);
  const bool mesh = o.mesh_walls ? *o.mesh_walls : rng.below(3) == 0;
  const double thick = length - kWindow, slot = width + kPlay;
  const double height = std::round((width + 4.0 * r + 0.4 + rng.uniform(0.0, 0.6)) * 100.0) / 100.0;
  const double corridor = std::round((2.0 * r + 0.2 + rng.uniform(0.0, 0.3)) * 100.0) / 100.0;
  std::vector<double> cx0, cx1;  // chamber x ranges
  double x = 0.0;
  for (int j = 0; j <= m; ++j) {
    if (j > 0) x += thick;
    cx0.push_back(x);
    x += std::round((length + 4.0 * r + 0.3 + rng.uniform(0.0, 0.5)) * 100.0) / 100.0;
    cx1.push_back(x);
  }
  const double total = x, top = height + kTopWall + corridor;
  const double ox = -0.5 * total, oy = -0.5 * top;
  const auto box = [&](double x0, double y0, double x1, double y1) {
    return WallBox{ox + 0.5 * (x0 + x1), oy + 0.5 * (y0 + y1), x1 - x0, y1 - y0};
  };
  const double y_margin = std::max(0.5 * width, r) + 0.1;
  for (int j = 1; j <= m; ++j) {  // dividing wall j between chambers j - 1 and j, slot at ys
    const double ys = std::round(rng.uniform(y_margin, height - y_margin) * 1000.0) / 1000.0;
    auto& dst = mesh ? p.mesh_walls : p.walls;
    dst.push_back(box(cx1[j - 1], 0.0, cx0[j], ys - 0.5 * slot));
    dst.push_back(box(cx1[j - 1], ys + 0.5 * slot, cx0[j], height + kTopWall));
  }
  const double gap = 2.0 * r + 2.0 * c;
  for (int j = 0; j <= m; ++j) {  // top wall of chamber j with the agent's gap at gx
    const double gx = std::round(rng.uniform(cx0[j] + 0.05, cx1[j] - gap - 0.05) * 1000.0) / 1000.0;
    p.walls.push_back(box(cx0[j], height, gx, height + kTopWall));
    p.walls.push_back(box(gx + gap, height, cx1[j], height + kTopWall));
  }
  p.agent_radius = r;
  p.shape = "stick";
  p.object_x = length;
  p.object_y = width;
  p.bounds = {ox, oy, -ox, -oy};
  const auto in = [&](double lo, double hi) { return std::round(rng.uniform(lo, hi) * 1000.0) / 1000.0; };
  const double sx = in(cx0[0] + 2.0 * r + 0.5 * length + 0.05, cx1[0] - 0.5 * length - 0.05);
  const double sy = in(0.5 * width + 0.05, height - 0.5 * width - 0.05);
  p.object_start = {ox + sx, oy + sy};
  p.goal_size = 0.3;
  p.goal_center = {ox + in(cx0[m] + 0.5 * length + 0.05, cx1[m] - 0.5 * length - 0.05), oy + in(0.2, height - 0.2)};
  for (int attempt = 0;; ++attempt) {  // the agent somewhere in chamber 0, clear of the stick
    const double ax = in(cx0[0] + r + 0.02, cx1[0] - r - 0.02), ay = in(r + 0.02, height - r - 0.02);
    const double dx = std::max(0.0, std::abs(ax - sx) - 0.5 * length), dy = std::max(0.0, std::abs(ay - sy) - 0.5 * width);
    if (std::hypot(dx, dy) > r + 0.02) {
      p.agent_start = {ox + ax, oy + ay};
      break;
    }
    if (attempt > 10000) throw InputError("slot: no free agent start (internal)");
  }
  p.expected_regrasps = m == 1 ? 1 : -1;
  p.params = "agent_radius=" + fmt("%.3f", r) + " shape=stick aspect=" + fmt("%g", aspect) + " object=" + f3(length) +
             "x" + f3(width) + " walls=" + std::to_string(m) + " clearance=" + f3(c) + " gap=" + f3(gap) +
             " slot=" + f3(slot) + " wall_thickness=" + f3(thick) + (mesh ? " mesh_walls=stl_mm" : "");
}


// ---------------------------------------------------------------------------------------------
// Files

void write_file(const fs::path& file, const std::string& text) {
  if (!file.parent_path().empty()) fs::create_directories(file.parent_path());
  std::ofstream f(file, std::ios::binary);
  f << text;
  if (!f) throw InputError(file.string() + ": cannot write; check --out and its permissions");
}

/// ASCII STL (millimetres) of an axis-aligned box centred at the origin, sizes in metres.
std::string box_stl_mm(const std::string& name, double sx, double sy, double sz) {
  const double hx = 500.0 * sx, hy = 500.0 * sy;
  const double v[8][3] = {{-hx, -hy, 0}, {hx, -hy, 0}, {hx, hy, 0}, {-hx, hy, 0},
                          {-hx, -hy, 1000.0 * sz}, {hx, -hy, 1000.0 * sz}, {hx, hy, 1000.0 * sz}, {-hx, hy, 1000.0 * sz}};
  const int faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                            {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::ostringstream out;
  out << "solid " << name << "\n";
  for (const auto& f : faces) {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for (int k : f) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "      vertex %.1f %.1f %.1f\n", v[k][0], v[k][1], v[k][2]);
      out << buf;
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << name << "\n";
  return out.str();
}

std::string pair_text(const std::array<double, 2>& v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "[%.3f, %.3f]", v[0], v[1]);
  return buf;
}

/// The object of `p` unturned, as the scene file's shape has it (the ell mesh as its two boxes).
Shape object_shape(const FamilyProblem& p) {
  if (p.shape == "cylinder") return CylinderShape{0.5 * p.object_x, p.object_h};
  if (p.shape != "ell") return BoxShape{Vec3(p.object_x, p.object_y, p.object_h)};
  const double k = p.object_x / 0.6;  // ell_mesh_obj(): boxes 0.6 x 0.1 at (0, -0.25), 0.1 x 0.5 at (-0.25, 0.05)
  return CompoundShape{{CompoundPart{BoxShape{Vec3(0.6 * k, 0.1 * k, p.object_h)}, Pose2{0.0, -0.25 * k, 0.0}},
                        CompoundPart{BoxShape{Vec3(0.1 * k, 0.5 * k, p.object_h)}, Pose2{-0.25 * k, 0.05 * k, 0.0}}}};
}

/// True iff the object of `p` turned by `yaw` starts free of the walls and the agent, inside the
/// bounds, and its centre can still reach the goal (what the scene loader checks).
bool turned_start_fits(const FamilyProblem& p, double yaw) {
  const Shape shape = turned(object_shape(p), yaw);
  const Vec2 start(p.object_start[0], p.object_start[1]);
  const Footprint object = footprint(shape, Pose2{start.x(), start.y(), 0.0});
  Rect box{start, start};  // the turned footprint's extent about its centre
  for (const auto& poly : object.polygons)
    for (const Vec2& v : poly) box = {box.lo.cwiseMin(v), box.hi.cwiseMax(v)};
  for (const auto& [c, r] : object.discs) box = {box.lo.cwiseMin(c - Vec2(r, r)), box.hi.cwiseMax(c + Vec2(r, r))};
  const Rect centres{Vec2(p.bounds[0], p.bounds[1]) + (start - box.lo), Vec2(p.bounds[2], p.bounds[3]) - (box.hi - start)};
  const Vec2 g(p.goal_center[0], p.goal_center[1]);
  const double h = 0.5 * p.goal_size;
  if (!centres.contains(start) || g.x() + h < centres.lo.x() || g.x() - h > centres.hi.x() ||
      g.y() + h < centres.lo.y() || g.y() - h > centres.hi.y())
    return false;
  Footprint agent;
  agent.discs.emplace_back(Vec2(p.agent_start[0], p.agent_start[1]), p.agent_radius);
  if (overlaps(object, agent)) return false;
  for (const auto* walls : {&p.walls, &p.mesh_walls})
    for (const WallBox& w : *walls)
      if (overlaps(object, footprint(BoxShape{Vec3(w.sx, w.sy, 0.4)}, Pose2{w.cx, w.cy, 0.0}))) return false;
  return true;
}

/// FamilyOptions::yaw "random": the first of kYawDraws uniform yaws (3 decimals) that fits.
void draw_start_yaw(FamilyProblem& p, Rng rng) {
  for (int i = 0; i < kYawDraws; ++i) {
    const double yaw = std::round(rng.uniform(-M_PI, M_PI) * 1000.0) / 1000.0;
    if (turned_start_fits(p, yaw)) {
      p.object_yaw = yaw;
      p.params += " yaw=" + fmt("%.3f", yaw);
      return;
    }
  }
  p.params += " yaw=none-fits";
}

}  // namespace

std::uint64_t family_seed(const std::string& family, std::uint64_t seed) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a of the family name, mixed with the seed
  for (char ch : family) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
  SplitMix64 g(h ^ seed);
  return g.next();
}

const std::vector<std::string>& family_names() {
  static const std::vector<std::string> f{"maze", "staircase", "serpentine", "slot"};
  return f;
}

const std::vector<std::string>& object_shapes() {
  static const std::vector<std::string> s{"box", "stick", "cylinder", "ell"};
  return s;
}

void check_family_options(const FamilyOptions& o) {
  const auto& fams = family_names();
  if (std::find(fams.begin(), fams.end(), o.family) == fams.end())
    throw InputError("--family: unknown family `" + o.family + "`; use one of " + family_list());
  if (o.yaw != "none" && o.yaw != "random")
    throw InputError("--yaw: unknown `" + o.yaw + "`; use none (unturned objects, the committed sets) or random "
                     "(start yaw uniform in [-pi, pi))");
  if (o.agent_radius) check_range("--agent-radius", *o.agent_radius, 0.1, 0.25, "m");
  if (o.corridor)
    check_range("--corridor", *o.corridor, 1.1, 3.0,
                "corridor width / agent diameter; below 1.1 the agent fits nowhere in the corridors");
  if (o.shape) {
    const auto& s = object_shapes();
    if (std::find(s.begin(), s.end(), *o.shape) == s.end())
      throw InputError("--shape: unknown shape `" + *o.shape + "`; use box, stick, cylinder or ell");
    if (o.family == "slot" && *o.shape != "stick")
      throw InputError("--shape " + *o.shape + ": the slot family pushes a stick through its slots; pass --shape stick");
  }
  if (o.aspect) check_range("--aspect", *o.aspect, 2.0, 5.0, "stick length / width");
  if (o.object_size) check_range("--object-size", *o.object_size, 0.2, 0.8, "longest object side / corridor width");
  if (o.size) check_range("--size", *o.size, 7, 40, "maze cells per side");
  if (o.corners) check_range("--corners", *o.corners, 1, 60);
  if (o.run) {
    if (o.family == "serpentine")
      check_range("--run", *o.run, 2, 40, "corridor cells of a serpentine's long runs");
    else
      check_range("--run", *o.run, 1, 8, "corridor cells between two staircase rooms");
  }
  if (o.walls) check_range("--walls", *o.walls, 1, 8);
  if (o.clearance) check_range("--clearance", *o.clearance, 0.01, 0.1, "m per side of the agent's detour gaps");
}

FamilyProblem make_problem(const FamilyOptions& o, std::uint64_t seed) {
  check_family_options(o);
  Rng rng(family_seed(o.family, seed));
  FamilyProblem p;
  p.family = o.family;
  p.seed = seed;
  if (o.family == "slot")
    make_slot(o, rng, p);
  else
    make_grid_family(o, rng, p);
  if (o.yaw == "random") draw_start_yaw(p, Rng(family_seed(o.family + "/yaw", seed)));
  return p;
}

std::string agent_urdf_name(double radius) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "robots/disc_agent_r%03d.urdf", static_cast<int>(std::lround(radius * 1000.0)));
  return buf;
}

std::string agent_urdf(double radius, double limit) {
  const int mm = static_cast<int>(std::lround(radius * 1000.0));
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "<?xml version=\"1.0\"?>\n"
                "<!-- The regrasp disc agent of radius %.3f m (written by `regrasp scenes`): a cylinder translating\n"
                "     in the plane through two prismatic joints (x, then y), joint limits +-%.1f m. -->\n"
                "<robot name=\"disc_agent_r%03d\">\n"
                "  <link name=\"world\"/>\n"
                "  <link name=\"slider_x\">\n"
                "    <inertial><mass value=\"0.5\"/><inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/></inertial>\n"
                "  </link>\n"
                "  <link name=\"agent\">\n"
                "    <inertial><mass value=\"1.0\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.0113\"/></inertial>\n"
                "    <visual><geometry><cylinder radius=\"%.3f\" length=\"0.2\"/></geometry></visual>\n"
                "    <collision><geometry><cylinder radius=\"%.3f\" length=\"0.2\"/></geometry></collision>\n"
                "  </link>\n"
                "  <joint name=\"x\" type=\"prismatic\">\n"
                "    <parent link=\"world\"/><child link=\"slider_x\"/><origin xyz=\"0 0 0.1\"/>\n"
                "    <axis xyz=\"1 0 0\"/><limit lower=\"%.1f\" upper=\"%.1f\" effort=\"100\" velocity=\"2.0\"/>\n"
                "  </joint>\n"
                "  <joint name=\"y\" type=\"prismatic\">\n"
                "    <parent link=\"slider_x\"/><child link=\"agent\"/>\n"
                "    <axis xyz=\"0 1 0\"/><limit lower=\"%.1f\" upper=\"%.1f\" effort=\"100\" velocity=\"2.0\"/>\n"
                "  </joint>\n"
                "</robot>\n",
                radius, limit, mm, radius, radius, -limit, limit, -limit, limit);
  return buf;
}

std::string ell_mesh_obj() {
  // Two boxes: 0.6 x 0.1 (the long leg, along x at the bottom) and 0.1 x 0.5 (the short leg, up the
  // left side); footprint [-0.3, 0.3]^2, height 0.4 m, as scenes/meshes/ell.obj.
  const double parts[2][4] = {{-0.3, -0.3, 0.3, -0.2}, {-0.3, -0.2, -0.2, 0.3}};
  const char* names[2] = {"long", "short"};
  std::ostringstream out;
  out << "# An L-shaped object (written by `regrasp scenes`): boxes 0.6 x 0.1 and 0.1 x 0.5 m, height 0.4 m,\n"
         "# footprint [-0.3, 0.3]^2, in metres. Two parts, each convex.\n";
  for (int k = 0; k < 2; ++k) {
    const auto& b = parts[k];
    out << "o " << names[k] << "\n";
    for (double z : {0.0, 0.4})
      for (const auto& [x, y] : {std::pair(b[0], b[1]), std::pair(b[2], b[1]), std::pair(b[2], b[3]), std::pair(b[0], b[3])})
        out << "v " << fmt("%g", x) << " " << fmt("%g", y) << " " << fmt("%g", z) << "\n";
    const int o8 = 8 * k;
    const int faces[12][3] = {{1, 3, 2}, {1, 4, 3}, {5, 6, 7}, {5, 7, 8}, {1, 2, 6}, {1, 6, 5},
                              {2, 3, 7}, {2, 7, 6}, {3, 4, 8}, {3, 8, 7}, {4, 1, 5}, {4, 5, 8}};
    for (const auto& f : faces) out << "f " << f[0] + o8 << " " << f[1] + o8 << " " << f[2] + o8 << "\n";
  }
  return out.str();
}

fs::path write_problem(const FamilyProblem& p, const std::string& name, const fs::path& out, const std::string& comment) {
  const std::string robot = p.robot_name.empty() ? agent_urdf_name(p.agent_radius) : p.robot_name;
  // One URDF per radius, shared by every scene of the folder: its joint limits must not depend on
  // the scene, so they are wider than any scene's bounds (which then bound the agent alone).
  if (std::max({-p.bounds[0], -p.bounds[1], p.bounds[2], p.bounds[3]}) > kAgentJointLimit)
    throw InputError("the scene is wider than the agent's joint limits (+-" + fmt("%g", kAgentJointLimit) +
                     " m); lower --size, --corners or --run");
  write_file(out / robot, p.robot_name.empty() ? agent_urdf(p.agent_radius, kAgentJointLimit) : p.robot_text);
  std::ostringstream y;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) y << "# " << line << "\n";
  y << "# " << p.family << " seed " << p.seed << ": " << p.params << "\n";
  if (!p.layout.empty()) {
    y << "# Layout ('#' wall cell, '.' free):\n";
    for (const auto& row : p.layout) y << "#   " << row << "\n";
  }
  std::string shape;
  if (p.shape == "cylinder") {
    shape = "{cylinder: [" + f3(0.5 * p.object_x) + ", " + f3(p.object_h) + "]}";
  } else if (p.shape == "ell") {
    write_file(out / kEllMeshName, ell_mesh_obj());
    shape = std::string("{mesh: {file: ") + kEllMeshName + ", scale: " + fmt("%.6g", p.object_x / 0.6) + "}}";
  } else {
    shape = "{box: [" + f3(p.object_x) + ", " + f3(p.object_y) + ", " + f3(p.object_h) + "]}";
  }
  char bounds[128];
  std::snprintf(bounds, sizeof bounds, "[%.3f, %.3f, %.3f, %.3f]", p.bounds[0], p.bounds[1], p.bounds[2], p.bounds[3]);
  y << "name: " << name << "\n"
    << "bounds: " << bounds << "\n"
    << "robot: " << robot << "\n"
    << "agent_start: " << pair_text(p.agent_start) << "\n"
    << "object:\n  shape: " << shape << "\n  start: "
    << (p.object_yaw == 0.0 ? pair_text(p.object_start)
                            : "[" + f3(p.object_start[0]) + ", " + f3(p.object_start[1]) + ", " + f3(p.object_yaw) + "]")
    << "\n"
    << "goal: {center: " << pair_text(p.goal_center) << ", size: [" << f3(p.goal_size) << ", " << f3(p.goal_size)
    << "]" << (p.goal_yaw ? ", yaw: " + f3(*p.goal_yaw) + ", yaw_tolerance: " + f3(p.goal_yaw_tolerance) : "") << "}\n"
    << "obstacles:\n";
  for (const WallBox& w : p.walls) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "  - {shape: {box: [%.3f, %.3f, 0.4]}, pose: [%.3f, %.3f]}\n", w.sx, w.sy, w.cx, w.cy);
    y << buf;
  }
  for (size_t k = 0; k < p.mesh_walls.size(); ++k) {
    const WallBox& w = p.mesh_walls[k];
    const std::string mesh = "meshes/" + name + "_wall" + std::to_string(k + 1) + ".stl";
    write_file(out / mesh, box_stl_mm(name + "_wall" + std::to_string(k + 1), w.sx, w.sy, 0.4));
    char buf[200];
    std::snprintf(buf, sizeof buf, "  - {shape: {mesh: {file: %s, scale: 0.001}}, pose: [%.3f, %.3f]}   # STL in mm\n",
                  mesh.c_str(), w.cx, w.cy);
    y << buf;
  }
  const fs::path file = out / (name + ".yaml");
  write_file(file, y.str());
  return file;
}

SeedRange seed_range(const std::string& set) {
  if (set == "dev") return {1, 999999};
  if (set == "test") return {1000001, 1999999};
  throw InputError("--set: unknown set `" + set + "`; use dev (seeds 1-999999, to tune on) or test (seeds "
                   "1000001-1999999, to report)");
}

std::vector<FamilyEntry> generate_family_set(const fs::path& out, const FamilySetOptions& options,
                                             const std::function<void(const std::string&)>& log) {
  if (options.count < 1) throw InputError("--count " + std::to_string(options.count) + ": must be >= 1 problem per family");
  const SeedRange range = seed_range(options.set);
  for (const auto& f : options.families) {
    FamilyOptions fo = options.family;
    fo.family = f;
    check_family_options(fo);
  }
  fs::create_directories(out);
  for (const auto& e : fs::directory_iterator(out)) {  // stale problems of an earlier run of this set
    const std::string n = e.path().filename().string();
    for (const auto& f : options.families)
      if (n.rfind(f + "_" + options.set + "_", 0) == 0 && e.path().extension() == ".yaml") fs::remove(e.path());
  }
  if (fs::is_directory(out / "meshes"))  // slot walls of an earlier run of this set
    for (const auto& e : fs::directory_iterator(out / "meshes"))
      if (e.path().filename().string().rfind("slot_" + options.set + "_", 0) == 0 &&
          std::find(options.families.begin(), options.families.end(), "slot") != options.families.end())
        fs::remove(e.path());
  std::vector<FamilyEntry> entries;
  GraspMemo grasps;
  for (const auto& f : options.families) {
    FamilyOptions fo = options.family;
    fo.family = f;
    int kept = 0;
    for (std::uint64_t seed = range.first; kept < options.count; ++seed) {
      if (static_cast<int>(seed - range.first) >= options.max_candidates || seed > range.last)
        throw InputError(f + ": only " + std::to_string(kept) + " problems with a map path after " +
                         std::to_string(seed - range.first) + " candidates; raise --max-candidates or change the "
                         "family options");
      const FamilyProblem p = make_problem(fo, seed);
      char name[64];
      std::snprintf(name, sizeof name, "%s_%s_%03d", f.c_str(), options.set.c_str(), kept + 1);
      const std::string comment = std::string(name) + ": generality " + options.set + " problem of `regrasp scenes " +
                                  "--family " + f + " --set " + options.set + "`.";
      const fs::path file = write_problem(p, name, out, comment);
      const auto t0 = std::chrono::steady_clock::now();
      const int k = classify_scene(file, options.classify, grasps);
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (log)
        log(f + " seed " + std::to_string(seed) + ": min_regrasps " + std::to_string(k) + " (" + fmt("%.1f", dt) +
            " s; " + p.params + ")" + (k < 0 ? " discarded" : ""));
      if (k < 0) {
        fs::remove(file);
        for (size_t w = 0; w < p.mesh_walls.size(); ++w)
          fs::remove(out / ("meshes/" + std::string(name) + "_wall" + std::to_string(w + 1) + ".stl"));
        continue;
      }
      entries.push_back({name, f, k, seed, p.params, dt});
      ++kept;
    }
  }
  std::vector<std::string> others;  // MANIFEST lines of the families not generated now (kept)
  if (std::ifstream old(out / "MANIFEST"); old) {
    for (std::string line; std::getline(old, line);) {
      std::istringstream ls(line);
      std::string n, f;
      if (line.empty() || line[0] == '#' || !(ls >> n >> f)) continue;
      if (std::find(options.families.begin(), options.families.end(), f) == options.families.end() &&
          n.find("_" + options.set + "_") != std::string::npos)
        others.push_back(line);
    }
  }
  std::ostringstream m;
  m << "# Generality " << options.set << " set of `regrasp scenes --set " << options.set << "`: candidate seeds "
    << range.first << ".." << range.last << " per family, in order; a candidate whose regrasp map (voxel "
    << f3(options.classify.voxel) << " m, " << options.classify.grasps.count
    << " grasps) has no start-to-goal path is skipped.\n" << kFamilyManifestColumns << "\n";
  for (const auto& line : others) m << line << "\n";
  for (const auto& e : entries) m << e.name << " " << e.family << " " << e.min_regrasps << " " << e.seed << " " << e.params << "\n";
  write_file(out / "MANIFEST", m.str());
  return entries;
}

}  // namespace regrasp::bench
