// The agent's way out when movables shut it in: a best-first search over short moves (escape.h).
#include "planners/escape.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "collision/collision_world.h"

namespace regrasp {
namespace {

constexpr int kDirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
constexpr int kNeighbours[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
constexpr double kShiftStepM = 0.1;  ///< besides the longest move, shorter ones every this much (m)
constexpr double kMaxCells = 250000.0;  ///< cells of a search's grid at most (a 5 x 5 m scene at 1 cm)
constexpr double kAvoidM = 0.01;     ///< a move ending this near an avoided one's end is avoided (m)

/// Cells of agent centres over the agent's centre bounds.
struct Grid final {
  Vec2 lo{0.0, 0.0};
  double cell = 0.01;
  int nx = 0, ny = 0;
  [[nodiscard]] Vec2 center(int i, int j) const { return lo + Vec2((i + 0.5) * cell, (j + 0.5) * cell); }
  [[nodiscard]] bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < nx && j < ny; }
  [[nodiscard]] int index(int i, int j) const { return j * nx + i; }
  [[nodiscard]] std::pair<int, int> cell_of(const Vec2& p) const {
    return {static_cast<int>(std::floor((p.x() - lo.x()) / cell)), static_cast<int>(std::floor((p.y() - lo.y()) / cell))};
  }
};

/// The search's cell (m): EscapeOptions::cell_m, coarser in a large scene so that a grid holds at most
/// kMaxCells cells (each costs one agent query).
double grid_cell(const Scene& scene, const EscapeOptions& options) {
  const Vec2 size = scene.agent_center_bounds().size();
  return std::max(options.cell_m, std::sqrt(size.x() * size.y() / kMaxCells));
}

/// The cells whose agent disc comes nearer than the clearance to a movable at its base position;
/// shifted by whole cells it is exact for the movable shifted by as much.
struct Stencil final {
  int i0 = 0, j0 = 0, w = 0, h = 0;
  std::vector<std::uint8_t> blocked;
  [[nodiscard]] bool at(int i, int j, int di, int dj) const {
    i -= i0 + di;
    j -= j0 + dj;
    return i >= 0 && j >= 0 && i < w && j < h && blocked[static_cast<size_t>(j * w + i)];
  }
};

Stencil make_stencil(const Grid& g, const Shape& shape, const Vec2& p, double reach) {
  const Footprint f = footprint(shape, Pose2{p.x(), p.y(), 0.0});
  const double r = circumradius(shape) + reach + g.cell;
  const auto [ilo, jlo] = g.cell_of(p - Vec2(r, r));
  const auto [ihi, jhi] = g.cell_of(p + Vec2(r, r));
  Stencil s{ilo, jlo, ihi - ilo + 1, jhi - jlo + 1, {}};
  s.blocked.assign(static_cast<size_t>(s.w * s.h), 0);
  for (int j = 0; j < s.h; ++j)
    for (int i = 0; i < s.w; ++i)
      s.blocked[static_cast<size_t>(j * s.w + i)] = signed_distance(f, g.center(ilo + i, jlo + j)) < reach;
  return s;
}

/// A movable body of the search: the target (index -1) or Scene::movables[index].
struct Body final {
  int index = -1;
  const MovableObject* object = nullptr;
  Vec2 base{0.0, 0.0};  ///< centre where the search starts (m)
  Stencil stencil;
  bool may_move = false;
};

/// A node of the search: every body's shift from its base (cells), where the agent is, how it got there.
struct Node final {
  std::vector<std::pair<int, int>> shift;
  int agent = -1;  ///< cell index
  std::vector<EscapeMove> moves;
  double h = 0.0;  ///< walls-only distance from the region to the wanted object (cells)
};

class Escape final {
 public:
  Escape(const Scene& scene, const Arrangement& at, const std::string& wanted, const std::set<std::string>& fixed,
         const EscapeOptions& options, double clearance)
      : scene_(scene), at_(at), opt_(options), clearance_(clearance) {
    const Rect box = scene.agent_center_bounds();
    grid_.lo = box.lo;
    grid_.cell = grid_cell(scene, options);
    grid_.nx = std::max(1, static_cast<int>(std::ceil(box.size().x() / grid_.cell)));
    grid_.ny = std::max(1, static_cast<int>(std::ceil(box.size().y() / grid_.cell)));
    Scene walls = single_object_scene(scene, wanted, at);
    walls.obstacles.erase(std::remove_if(walls.obstacles.begin(), walls.obstacles.end(),
                                         [](const Obstacle& o) { return !o.movable.empty(); }),
                          walls.obstacles.end());
    std::vector<Vec2> centres;
    centres.reserve(static_cast<size_t>(grid_.nx * grid_.ny));
    for (int j = 0; j < grid_.ny; ++j)
      for (int i = 0; i < grid_.nx; ++i) centres.push_back(grid_.center(i, j));
    static_free_.assign(centres.size(), 0);
    CollisionWorld(walls).agent_free(centres, clearance, static_free_);
    for (size_t c = 0; c < centres.size(); ++c)
      if (!box.contains(centres[c])) static_free_[c] = 0;
    const double reach = scene.agent.radius + clearance;
    auto add = [&](int index, const MovableObject& m, const Vec2& p) {
      const bool may = index >= 0 && m.name != wanted && !fixed.count(m.name);
      if (m.name == wanted) wanted_ = static_cast<int>(bodies_.size());
      bodies_.push_back(Body{index, &m, p, make_stencil(grid_, m.shape, p, reach), may});
    };
    add(-1, scene.object, at.p_WO);
    for (size_t i = 0; i < scene.movables.size(); ++i) add(static_cast<int>(i), scene.movables[i], at.p_WM[i]);
    if (wanted_ < 0) throw std::invalid_argument("escape_moves: no movable '" + wanted + "'");
    mark_.assign(centres.size(), 0);
  }

  [[nodiscard]] const Grid& grid() const { return grid_; }
  [[nodiscard]] std::vector<std::pair<int, int>> no_shift() const { return std::vector<std::pair<int, int>>(bodies_.size(), {0, 0}); }

  /// Cell `c` free for the agent with the bodies shifted by `shift`, body `except` ignored (-1: none).
  [[nodiscard]] bool free(int i, int j, const std::vector<std::pair<int, int>>& shift, int except) const {
    if (!grid_.inside(i, j) || !static_free_[static_cast<size_t>(grid_.index(i, j))]) return false;
    for (size_t b = 0; b < bodies_.size(); ++b)
      if (static_cast<int>(b) != except && bodies_[b].stencil.at(i, j, shift[b].first, shift[b].second)) return false;
    return true;
  }

  /// The agent's region from cell `start` (4-connected), every body an obstacle (none: `walls_only`),
  /// in breadth-first order; `steps` (if given) gets each cell's grid distance from `start`.
  std::vector<int> flood(int start, const std::vector<std::pair<int, int>>& shift, bool walls_only = false,
                         std::vector<int>* steps = nullptr) {
    std::vector<int> region;
    if (steps) steps->clear();
    ++stamp_;
    const int si = start % grid_.nx, sj = start / grid_.nx;
    auto ok = [&](int i, int j) {
      return walls_only ? grid_.inside(i, j) && static_free_[static_cast<size_t>(grid_.index(i, j))] : free(i, j, shift, -1);
    };
    if (!ok(si, sj)) return region;
    mark_[static_cast<size_t>(start)] = stamp_;
    region.push_back(start);
    if (steps) steps->push_back(0);
    for (size_t q = 0; q < region.size(); ++q) {
      const int i = region[q] % grid_.nx, j = region[q] / grid_.nx;
      for (const auto& d : kNeighbours) {
        const int a = i + d[0], b = j + d[1];
        if (!grid_.inside(a, b)) continue;
        const int n = grid_.index(a, b);
        if (mark_[static_cast<size_t>(n)] == stamp_ || !ok(a, b)) continue;
        mark_[static_cast<size_t>(n)] = stamp_;
        region.push_back(n);
        if (steps) steps->push_back((*steps)[q] + 1);
      }
    }
    return region;
  }

  /// True iff cell (i, j) is next to body `b`'s stencil at `shift`.
  [[nodiscard]] bool touches(int b, int i, int j, const std::pair<int, int>& shift) const {
    for (const auto& d : kNeighbours)
      if (bodies_[static_cast<size_t>(b)].stencil.at(i + d[0], j + d[1], shift.first, shift.second)) return true;
    return false;
  }

  /// Walls-only distance (cells) from every cell to the nearest cell next to the wanted object.
  void distances_to_wanted() {
    dist_.assign(static_free_.size(), std::numeric_limits<int>::max());
    std::deque<int> q;
    const auto zero = no_shift();
    for (int j = 0; j < grid_.ny; ++j)
      for (int i = 0; i < grid_.nx; ++i)
        if (free(i, j, zero, -1) && touches(wanted_, i, j, zero[static_cast<size_t>(wanted_)])) {
          dist_[static_cast<size_t>(grid_.index(i, j))] = 0;
          q.push_back(grid_.index(i, j));
        }
    while (!q.empty()) {
      const int c = q.front();
      q.pop_front();
      const int i = c % grid_.nx, j = c / grid_.nx;
      for (const auto& d : kNeighbours) {
        const int a = i + d[0], b = j + d[1];
        if (!grid_.inside(a, b) || !static_free_[static_cast<size_t>(grid_.index(a, b))]) continue;
        if (bodies_[static_cast<size_t>(wanted_)].stencil.at(a, b, 0, 0)) continue;
        const int n = grid_.index(a, b);
        if (dist_[static_cast<size_t>(n)] != std::numeric_limits<int>::max()) continue;
        dist_[static_cast<size_t>(n)] = dist_[static_cast<size_t>(c)] + 1;
        q.push_back(n);
      }
    }
  }

  /// The region's walls-only distance to the wanted object (cells; 0: it touches it).
  [[nodiscard]] double distance(const std::vector<int>& region) const {
    int best = std::numeric_limits<int>::max();
    for (int c : region) best = std::min(best, dist_[static_cast<size_t>(c)]);
    return best == std::numeric_limits<int>::max() ? std::numeric_limits<double>::infinity() : best;
  }

  /// Children of `node` (whose region is `region`): each movable next to the region carried in each
  /// direction as far as it and the agent keep the clearance, and shorter every kShiftStepM.
  std::vector<Node> children(const Node& node, const std::vector<int>& region) {
    std::vector<Node> out;
    for (size_t b = 0; b < bodies_.size(); ++b) {
      const Body& body = bodies_[b];
      if (!body.may_move) continue;
      std::vector<int> grasps;
      for (int c : region)
        if (touches(static_cast<int>(b), c % grid_.nx, c / grid_.nx, node.shift[b])) grasps.push_back(c);
      if (grasps.empty()) continue;
      Arrangement now = at_;
      for (size_t o = 0; o < bodies_.size(); ++o) place(now, o, node.shift[o]);
      const Vec2 p = position(b, node.shift[b]);
      const CollisionWorld world = resting_world(scene_, body.object->name, now);
      const Rect bounds = scene_.movable_center_bounds(*body.object);
      const int max_k = static_cast<int>(opt_.max_shift_m / grid_.cell);
      for (const auto& d : kDirs) {
        int k_obj = 0;
        for (int k = 1; k <= max_k; ++k) {
          const Vec2 q = p + Vec2(d[0], d[1]) * (k * grid_.cell);
          if (!bounds.contains(q) || !world.object_free(q, opt_.object_clearance_m)) break;
          k_obj = k;
        }
        int best = 0, grasp = -1;
        for (int g : grasps) {
          const int gi = g % grid_.nx, gj = g / grid_.nx;
          int k = 0;
          while (k < k_obj && free(gi + (k + 1) * d[0], gj + (k + 1) * d[1], node.shift, static_cast<int>(b))) ++k;
          if (k > best) best = k, grasp = g;
        }
        const int step = std::max(1, static_cast<int>(std::lround(kShiftStepM / grid_.cell)));
        for (int k = best; k >= 2; k -= step) {
          Node child = node;
          child.shift[b].first += k * d[0];
          child.shift[b].second += k * d[1];
          child.agent = grasp + k * d[0] + k * d[1] * grid_.nx;
          const Vec2 g = grid_.center(grasp % grid_.nx, grasp / grid_.nx);
          const bool unstopped = k * grid_.cell * std::hypot(d[0], d[1]) >= opt_.max_shift_m - grid_.cell;
          child.moves.push_back(EscapeMove{body.index, g - p, position(b, child.shift[b]), unstopped});
          out.push_back(std::move(child));
        }
      }
    }
    return out;
  }

  [[nodiscard]] int wanted() const { return wanted_; }
  [[nodiscard]] size_t bodies() const { return bodies_.size(); }

 private:
  [[nodiscard]] Vec2 position(size_t b, const std::pair<int, int>& s) const {
    return bodies_[b].base + Vec2(s.first, s.second) * grid_.cell;
  }
  void place(Arrangement& a, size_t b, const std::pair<int, int>& s) const {
    const int index = bodies_[b].index;
    (index < 0 ? a.p_WO : a.p_WM[static_cast<size_t>(index)]) = position(b, s);
  }

  const Scene& scene_;
  Arrangement at_;
  EscapeOptions opt_;
  Grid grid_;
  std::vector<std::uint8_t> static_free_;
  std::vector<Body> bodies_;
  int wanted_ = -1;
  std::vector<int> dist_;
  std::vector<std::uint32_t> mark_;
  std::uint32_t stamp_ = 0;
  double clearance_;
};

constexpr double kStepBackM = 0.03;  ///< how far the agent may step back from what it touches (m)

/// The free cell nearest the agent (it may rest touching the movable it just put down, inside that
/// movable's clearance), at most kStepBackM away; -1 if none.
int agent_cell(const Escape& e, const Vec2& p, const std::vector<std::pair<int, int>>& shift) {
  const Grid& g = e.grid();
  const auto [i, j] = g.cell_of(p);
  const int reach = static_cast<int>(std::ceil(kStepBackM / g.cell));
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (int dj = -reach; dj <= reach; ++dj)
    for (int di = -reach; di <= reach; ++di) {
      const double d = (g.center(i + di, j + dj) - p).norm();
      if (d < best_d && d <= kStepBackM + g.cell && e.free(i + di, j + dj, shift, -1)) {
        best = g.index(i + di, j + dj);
        best_d = d;
      }
    }
  return best;
}

/// Whether the agent near `p` reaches a cell next to the wanted object with the bodies at `shift`.
bool reaches_wanted(Escape& e, const Vec2& p, const std::vector<std::pair<int, int>>& shift) {
  const int start = agent_cell(e, p, shift);
  if (start < 0) return false;
  const int w = e.wanted();
  for (int c : e.flood(start, shift))
    if (e.touches(w, c % e.grid().nx, c / e.grid().nx, shift[static_cast<size_t>(w)])) return true;
  return false;
}

/// The shut-in test: relaxed clearance (a necessary condition for a way).
bool shut_in(const Scene& scene, const Arrangement& at, const Vec2& p_WA, const std::string& wanted,
             const EscapeOptions& options) {
  const double cell = grid_cell(scene, options);
  Escape e(scene, at, wanted, {}, options, options.clearance_m - 0.002 - cell * std::sqrt(0.5));
  const auto zero = e.no_shift();
  const int start = agent_cell(e, p_WA, zero);
  if (start < 0 || reaches_wanted(e, p_WA, zero)) return false;
  const size_t region = e.flood(start, zero).size();
  const size_t open = e.flood(start, zero, true).size();
  return static_cast<double>(region) < options.shut_in_fraction * static_cast<double>(open);
}

}  // namespace

std::vector<double> agent_reach(const Scene& scene, const Arrangement& at, const Vec2& p_WA,
                                const EscapeOptions& options) {
  std::vector<std::uint8_t> unused;
  return agent_reach(scene, at, p_WA, options, {}, unused);
}

std::vector<double> agent_reach(const Scene& scene, const Arrangement& at, const Vec2& p_WA,
                                const EscapeOptions& options, const std::vector<Vec2>& points,
                                std::vector<std::uint8_t>& in_region) {
  Escape e(scene, at, scene.object.name, {}, options, options.clearance_m);
  std::vector<double> out(e.bodies(), std::numeric_limits<double>::infinity());
  in_region.assign(points.size(), 0);
  const auto zero = e.no_shift();
  const int start = agent_cell(e, p_WA, zero);
  if (start < 0) return out;
  std::vector<int> steps;
  const std::vector<int> region = e.flood(start, zero, false, &steps);
  const Grid& g = e.grid();
  if (!points.empty()) {
    std::vector<std::uint8_t> mark(static_cast<size_t>(g.nx * g.ny), 0);
    for (int c : region) mark[static_cast<size_t>(c)] = 1;
    for (size_t k = 0; k < points.size(); ++k) {
      const int c = agent_cell(e, points[k], zero);
      in_region[k] = c >= 0 && mark[static_cast<size_t>(c)];
    }
  }
  size_t left = out.size();
  for (size_t k = 0; k < region.size() && left > 0; ++k)
    for (size_t b = 0; b < out.size(); ++b)
      if (!std::isfinite(out[b]) && e.touches(static_cast<int>(b), region[k] % g.nx, region[k] / g.nx, zero[b])) {
        out[b] = steps[k] * g.cell;
        --left;
      }
  return out;
}

EscapePlan escape_moves(const Scene& scene, const Arrangement& at, const Vec2& p_WA, const std::string& wanted,
                        const std::set<std::string>& fixed, const EscapeOptions& options, Deadline deadline,
                        const std::vector<EscapeMove>& avoid) {
  EscapePlan out;
  if (scene.movables.empty() || !shut_in(scene, at, p_WA, wanted, options)) return out;
  out.shut_in = true;
  Escape e(scene, at, wanted, fixed, options, options.clearance_m);
  e.distances_to_wanted();
  // The way out ends where the agent reaches the object at the wider clearance: through a gap that
  // only just keeps clearance_m, the optimizer's paths (which keep their margin where they can) and
  // its seed grids may not pass.
  Escape wide(scene, at, wanted, fixed, options, options.out_clearance_m);
  Node root{e.no_shift(), agent_cell(e, p_WA, e.no_shift()), {}, 0.0};
  if (root.agent < 0) return out;
  // Best first: smaller walls-only distance, then fewer moves, then order of creation.
  using Key = std::tuple<double, size_t, int>;
  std::map<Key, Node> open;
  std::set<std::pair<std::vector<std::pair<int, int>>, int>> seen;
  int created = 0;
  auto push = [&](Node n) {
    const std::vector<int> region = e.flood(n.agent, n.shift);
    if (region.empty()) return false;
    if (!seen.insert({n.shift, *std::min_element(region.begin(), region.end())}).second) return false;
    n.h = e.distance(region);
    if (n.h == 0.0 && !reaches_wanted(wide, e.grid().center(n.agent % e.grid().nx, n.agent / e.grid().nx), n.shift))
      n.h = 0.5;  // through a narrow gap only: not out yet, but next to it
    if (n.h == 0.0) {
      out.found = true;
      out.moves = n.moves;
      return true;
    }
    if (std::isfinite(n.h)) open.emplace(Key{n.h, n.moves.size(), created++}, std::move(n));
    return false;
  };
  if (push(root)) return out;  // reachable at the search's clearance after all: nothing to move
  while (!open.empty() && out.expansions < options.max_expansions && std::chrono::steady_clock::now() < deadline) {
    Node node = std::move(open.begin()->second);
    open.erase(open.begin());
    ++out.expansions;
    if (static_cast<int>(node.moves.size()) >= options.max_moves) continue;
    const std::vector<int> region = e.flood(node.agent, node.shift);
    for (Node& child : e.children(node, region)) {
      const EscapeMove& m = child.moves.back();
      if (std::any_of(avoid.begin(), avoid.end(), [&](const EscapeMove& a) {
            return a.movable == m.movable && (a.to - m.to).norm() < kAvoidM;
          }))
        continue;
      if (push(std::move(child))) return out;
    }
  }
  return out;
}

}  // namespace regrasp
