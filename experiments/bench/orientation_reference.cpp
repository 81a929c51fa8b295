/// \file The orientation families' reference flood (see orientation_reference.h).
#include "bench/orientation_reference.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <tuple>

#include "bench/reference_geometry.h"
#include "core/error.h"

namespace regrasp::bench {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kApproach = 0.02;  ///< the last straight approach to a grasp, along the bar's normal (m)

/// A turned rectangle: centre, half sides along its own axes, yaw.
struct Rect final {
  double cx, cy, hx, hy, yaw;
};

/// True iff the turned rectangle r overlaps the box w grown by `grow` on every side (separating axes;
/// touching counts as apart). The grown box contains every point within `grow` of w.
bool overlaps(const Rect& r, const WallBox& w, double grow) {
  const double c = std::abs(std::cos(r.yaw)), s = std::abs(std::sin(r.yaw));
  const double bx = 0.5 * w.sx + grow, by = 0.5 * w.sy + grow;
  const double dx = w.cx - r.cx, dy = w.cy - r.cy;
  if (std::abs(dx) >= bx + r.hx * c + r.hy * s) return false;
  if (std::abs(dy) >= by + r.hx * s + r.hy * c) return false;
  const double cu = std::cos(r.yaw), su = std::sin(r.yaw);
  if (std::abs(dx * cu + dy * su) >= r.hx + bx * c + by * s) return false;
  if (std::abs(-dx * su + dy * cu) >= r.hy + bx * s + by * c) return false;
  return true;
}

/// One fixed grasp: the agent's centre in the bar's frame and the unit normal it approaches along.
struct Grasp final {
  std::string name;
  double ax, ay, nx, ny;
};

/// The carried body's parts: OrientationQuery::body, or the bar.
std::vector<BodyPart> body_parts(const OrientationQuery& q) {
  if (!q.body.empty()) return q.body;
  return {BodyPart{0.0, 0.0, 0.5 * q.bar_length, 0.5 * q.bar_width, false}};
}

/// Distance from the point (px, py) of the body frame to a part (0 inside).
double part_distance(double px, double py, const BodyPart& b) {
  if (b.disc) return std::max(std::hypot(px - b.cx, py - b.cy) - b.hx, 0.0);
  return reference::point_box_distance(px, py, b.cx, b.cy, b.hx, b.hy);
}

std::vector<Grasp> grasps(const OrientationQuery& q) {
  std::vector<Grasp> g;
  if (q.body.empty()) {
    const double hx = 0.5 * q.bar_length, side = 0.5 * q.bar_width + q.agent_radius;
    for (const double sgn : {1.0, -1.0}) {
      const std::string s = sgn > 0 ? "side+" : "side-";
      g.push_back({s + " middle", 0.0, sgn * side, 0.0, sgn});
      g.push_back({s + " +0.25L", 0.5 * hx, sgn * side, 0.0, sgn});
      g.push_back({s + " -0.25L", -0.5 * hx, sgn * side, 0.0, sgn});
    }
    g.push_back({"end+", hx + q.agent_radius, 0.0, 1.0, 0.0});
    g.push_back({"end-", -hx - q.agent_radius, 0.0, -1.0, 0.0});
    return g;
  }
  const double r = q.agent_radius;
  std::vector<Grasp> all;
  for (size_t k = 0; k < q.body.size(); ++k) {
    const BodyPart& b = q.body[k];
    const std::string part = "part" + std::to_string(k + 1) + " ";
    if (b.disc) {
      for (int a = 0; a < 8; ++a) {
        const double t = a * kPi / 4.0, c = std::cos(t), s = std::sin(t);
        all.push_back({part + std::to_string(45 * a) + "deg", b.cx + (b.hx + r) * c, b.cy + (b.hx + r) * s, c, s});
      }
      continue;
    }
    // The middles first (the likelier carries), then the quarter points, of the sides +y, -y, +x, -x.
    for (const double f : {0.0, 0.5, -0.5})
      for (const auto& [nx, ny, name] : {std::tuple(0.0, 1.0, "+y"), std::tuple(0.0, -1.0, "-y"),
                                         std::tuple(1.0, 0.0, "+x"), std::tuple(-1.0, 0.0, "-x")}) {
        const double along = f * (ny != 0.0 ? b.hx : b.hy);
        const double ax = b.cx + nx * (b.hx + r) + (ny != 0.0 ? along : 0.0);
        const double ay = b.cy + ny * (b.hy + r) + (nx != 0.0 ? along : 0.0);
        char label[48];
        std::snprintf(label, sizeof label, "side%s %+.2f", name, 0.5 * f);
        all.push_back({part + label, ax, ay, nx, ny});
      }
  }
  for (const Grasp& c : all) {  // the agent disc must touch the body, not overlap it
    double d = 1e9;
    for (const BodyPart& b : q.body) d = std::min(d, part_distance(c.ax, c.ay, b));
    if (d >= r - 1e-9) g.push_back(c);
  }
  return g;
}

/// The flood of one grasp.
class Flood final {
 public:
  Flood(const OrientationQuery& q, const OrientationReferenceOptions& o, const Grasp& g)
      : q_(q), o_(o), g_(g), parts_(body_parts(q)) {
    const double c = std::cos(q.bar_start[2]), s = std::sin(q.bar_start[2]);
    x0_ = q.bar_start[0] + c * g.ax - s * g.ay;
    y0_ = q.bar_start[1] + s * g.ax + c * g.ay;
    imin_ = static_cast<int>(std::ceil((q.bounds[0] - x0_) / o.step));
    jmin_ = static_cast<int>(std::ceil((q.bounds[1] - y0_) / o.step));
    nx_ = static_cast<int>(std::floor((q.bounds[2] - x0_) / o.step)) - imin_ + 1;
    ny_ = static_cast<int>(std::floor((q.bounds[3] - y0_) / o.step)) - jmin_ + 1;
    nk_ = q.allow_turn ? o.yaw_bins : 1;
    dyaw_ = 2.0 * kPi / o.yaw_bins;
    double reach = 0.0;  // the farthest point of the body from the agent's centre
    for (const BodyPart& b : parts_)
      reach = std::max(reach, b.disc ? std::hypot(g.ax - b.cx, g.ay - b.cy) + b.hx
                                     : std::hypot(std::abs(g.ax - b.cx) + b.hx, std::abs(g.ay - b.cy) + b.hy));
    grow_t_ = 0.5 * o.step;
    grow_r_ = 0.5 * dyaw_ * reach;
  }

  /// Whether the agent, alone, walks from its start to this grasp of the bar at its start.
  bool agent_reaches() const {
    const double r = q_.agent_radius, h = o_.step;
    const double c0 = std::cos(q_.bar_start[2]), s0 = std::sin(q_.bar_start[2]);
    auto body_distance = [&](double x, double y) {  // to the body at its start
      const double dx = x - q_.bar_start[0], dy = y - q_.bar_start[1], u = c0 * dx + s0 * dy, v = -s0 * dx + c0 * dy;
      double d = 1e9;
      for (const BodyPart& b : parts_) d = std::min(d, part_distance(u, v, b));
      return d;
    };
    auto clearance = [&](double x, double y, bool with_bar) {
      double d = std::min({x - q_.bounds[0], y - q_.bounds[1], q_.bounds[2] - x, q_.bounds[3] - y});
      for (const WallBox& w : q_.walls) d = std::min(d, reference::point_box_distance(x, y, w.cx, w.cy, 0.5 * w.sx, 0.5 * w.sy));
      if (with_bar) d = std::min(d, body_distance(x, y));
      return d - r;
    };
    const double nx = c0 * g_.nx - s0 * g_.ny, ny = s0 * g_.nx + c0 * g_.ny;
    const double px = x0_ + kApproach * nx, py = y0_ + kApproach * ny;  // the approach's first point
    // The approach: the disc slides 2 cm along the normal into contact; the walls are >= 1 cm away at both ends.
    if (clearance(x0_, y0_, false) < 0.5 * kApproach || clearance(px, py, true) < 0.5 * kApproach - 1e-9) return false;
    const double ax = q_.agent_start[0], ay = q_.agent_start[1];
    const int ai0 = static_cast<int>(std::ceil((q_.bounds[0] - ax) / h)), aj0 = static_cast<int>(std::ceil((q_.bounds[1] - ay) / h));
    const int anx = static_cast<int>(std::floor((q_.bounds[2] - ax) / h)) - ai0 + 1;
    const int any = static_cast<int>(std::floor((q_.bounds[3] - ay) / h)) - aj0 + 1;
    if (anx <= 0 || any <= 0) return false;
    std::vector<std::int8_t> st(static_cast<size_t>(anx) * any, -1);  // -1 unknown, 0 blocked, 1 free, 2 seen
    auto at = [&](int i, int j) -> std::int8_t& { return st[static_cast<size_t>(j) * anx + i]; };
    auto pos = [&](int i, int j) { return std::array<double, 2>{ax + (i + ai0) * h, ay + (j + aj0) * h}; };
    const int si = -ai0, sj = -aj0;
    if (si < 0 || sj < 0 || si >= anx || sj >= any || clearance(ax, ay, true) < 0.5 * h) return false;
    std::deque<std::pair<int, int>> open{{si, sj}};
    at(si, sj) = 2;
    const double pclear = clearance(px, py, true);
    while (!open.empty()) {
      const auto [i, j] = open.front();
      open.pop_front();
      const auto p = pos(i, j);
      const double d = std::hypot(p[0] - px, p[1] - py);
      if (d <= 1.5 * h && pclear >= 0.5 * d && clearance(p[0], p[1], true) >= 0.5 * d) return true;
      for (const auto& [di, dj] : {std::pair(1, 0), std::pair(-1, 0), std::pair(0, 1), std::pair(0, -1)}) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= anx || b >= any || at(a, b) >= 0) continue;
        const auto pn = pos(a, b);
        at(a, b) = clearance(pn[0], pn[1], true) >= 0.5 * h ? 2 : 0;
        if (at(a, b) == 2) open.emplace_back(a, b);
      }
    }
    return false;
  }

  /// Breadth-first over (i, j, k) from the start; the yaw-bin edges of the way found, or nothing.
  std::optional<int> carry(long& expanded) {
    if (nx_ <= 0 || ny_ <= 0) return std::nullopt;
    cells_.assign(static_cast<size_t>(nx_) * ny_ * nk_, 0);
    const int si = -imin_, sj = -jmin_;
    if (si < 0 || sj < 0 || si >= nx_ || sj >= ny_ || !free(si, sj, 0, false)) return std::nullopt;
    std::deque<std::array<int, 3>> open{{si, sj, 0}};
    cell(si, sj, 0) |= kSeen;
    static constexpr int kMoves[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    while (!open.empty()) {
      const auto [i, j, k] = open.front();
      open.pop_front();
      ++expanded;
      if (in_goal(i, j, k)) return yaw_steps(i, j, k);
      for (int m = 0; m < (nk_ > 1 ? 6 : 4); ++m) {
        const int a = i + kMoves[m][0], b = j + kMoves[m][1], c = (k + kMoves[m][2] + nk_) % nk_;
        if (a < 0 || b < 0 || a >= nx_ || b >= ny_ || (cell(a, b, c) & kSeen)) continue;
        const bool turn = m >= 4;
        if (!free(a, b, c, false) || (turn && (!free(i, j, k, true) || !free(a, b, c, true)))) continue;
        cell(a, b, c) |= kSeen | static_cast<std::uint8_t>(m << 5);
        open.push_back({a, b, c});
      }
    }
    return std::nullopt;
  }

 private:
  static constexpr std::uint8_t kKnownT = 1, kFreeT = 2, kKnownR = 4, kFreeR = 8, kSeen = 16;

  std::uint8_t& cell(int i, int j, int k) { return cells_[(static_cast<size_t>(k) * ny_ + j) * nx_ + i]; }
  double yaw_of(int k) const { return q_.bar_start[2] + k * dyaw_; }
  double ax_of(int i) const { return x0_ + (i + imin_) * o_.step; }
  double ay_of(int j) const { return y0_ + (j + jmin_) * o_.step; }

  /// The body frame's pose (x, y, yaw) at node (i, j, k).
  std::array<double, 3> body_at(int i, int j, int k) const {
    const double t = yaw_of(k), c = std::cos(t), s = std::sin(t);
    return {ax_of(i) - (c * g_.ax - s * g_.ay), ay_of(j) - (s * g_.ax + c * g_.ay), t};
  }

  /// The agent and the bar at node (i, j, k) clear of the walls and the bounds by the translation or turn margin.
  bool free(int i, int j, int k, bool turn) {
    std::uint8_t& f = cell(i, j, k);
    const std::uint8_t known = turn ? kKnownR : kKnownT, yes = turn ? kFreeR : kFreeT;
    if (!(f & known)) {
      f |= known;
      if (clear(i, j, k, turn ? grow_r_ : grow_t_, turn ? 0.0 : grow_t_)) f |= yes;
    }
    return (f & yes) != 0;
  }

  bool clear(int i, int j, int k, double grow, double agent_grow) const {
    const double px = ax_of(i), py = ay_of(j), r = q_.agent_radius + agent_grow;
    if (px - r < q_.bounds[0] || py - r < q_.bounds[1] || px + r > q_.bounds[2] || py + r > q_.bounds[3]) return false;
    for (const WallBox& w : q_.walls)
      if (reference::point_box_distance(px, py, w.cx, w.cy, 0.5 * w.sx, 0.5 * w.sy) < r) return false;
    const auto [bx, by, t] = body_at(i, j, k);
    const double cu = std::cos(t), su = std::sin(t), c = std::abs(cu), s = std::abs(su);
    for (const BodyPart& part : parts_) {
      const double x = bx + cu * part.cx - su * part.cy, y = by + su * part.cx + cu * part.cy;
      if (part.disc) {
        const double e = part.hx + grow;
        if (x - e < q_.bounds[0] || y - e < q_.bounds[1] || x + e > q_.bounds[2] || y + e > q_.bounds[3]) return false;
        for (const WallBox& w : q_.walls)
          if (reference::point_box_distance(x, y, w.cx, w.cy, 0.5 * w.sx, 0.5 * w.sy) < e) return false;
        continue;
      }
      const Rect b{x, y, part.hx, part.hy, t};
      const double ex = b.hx * c + b.hy * s + grow, ey = b.hx * s + b.hy * c + grow;
      if (b.cx - ex < q_.bounds[0] || b.cy - ey < q_.bounds[1] || b.cx + ex > q_.bounds[2] || b.cy + ey > q_.bounds[3])
        return false;
      for (const WallBox& w : q_.walls)
        if (overlaps(b, w, grow)) return false;
    }
    return true;
  }

  bool in_goal(int i, int j, int k) const {
    const auto [bx, by, t] = body_at(i, j, k);
    if (std::abs(bx - q_.goal[0]) >= 0.5 * q_.goal[2] || std::abs(by - q_.goal[1]) >= 0.5 * q_.goal[3]) return false;
    if (!q_.goal_yaw) return true;
    const double d = std::remainder(t - *q_.goal_yaw, 2.0 * kPi);
    return std::abs(d) <= q_.goal_yaw_tolerance;
  }

  int yaw_steps(int i, int j, int k) {
    static constexpr int kBack[6][3] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
    int turns = 0;
    const int si = -imin_, sj = -jmin_;
    while (!(i == si && j == sj && k == 0)) {
      const int m = cell(i, j, k) >> 5;
      turns += m >= 4;
      i += kBack[m][0], j += kBack[m][1], k = (k + kBack[m][2] + nk_) % nk_;
    }
    return turns;
  }

  const OrientationQuery& q_;
  const OrientationReferenceOptions& o_;
  Grasp g_;
  std::vector<BodyPart> parts_;
  double x0_ = 0, y0_ = 0, dyaw_ = 0, grow_t_ = 0, grow_r_ = 0;
  int imin_ = 0, jmin_ = 0, nx_ = 0, ny_ = 0, nk_ = 1;
  std::vector<std::uint8_t> cells_;
};

}  // namespace

OrientationReferenceResult orientation_reference(const OrientationQuery& q, const OrientationReferenceOptions& o) {
  if (!(o.step > 0.0 && o.step <= 0.1)) throw InputError("reference step: must be in (0, 0.1] m");
  if (o.yaw_bins < 4) throw InputError("reference yaw_bins: must be >= 4");
  OrientationReferenceResult res;
  int tried = 0, unreached = 0;
  for (const Grasp& g : grasps(q)) {
    ++tried;
    Flood f(q, o, g);
    if (!f.agent_reaches()) {
      ++unreached;
      continue;
    }
    if (const auto turns = f.carry(res.expanded)) {
      res.found = true;
      res.grasp = g.name;
      res.yaw_steps = *turns;
      char b[200];
      std::snprintf(b, sizeof b, "a way with grasp %s, %d yaw step(s) of %.1f deg (grid %.3f m, %ld nodes expanded)",
                    g.name.c_str(), *turns, 360.0 / o.yaw_bins, o.step, res.expanded);
      res.why = b;
      return res;
    }
  }
  char b[200];
  std::snprintf(b, sizeof b, "no way over %d grasps (%d not reached by the agent; grid %.3f m, %d yaw bins%s, %ld nodes)",
                tried, unreached, o.step, q.allow_turn ? o.yaw_bins : 1, q.allow_turn ? "" : " (no turn)", res.expanded);
  res.why = b;
  return res;
}

}  // namespace regrasp::bench
