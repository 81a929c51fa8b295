/// \file The planner-independent reference for movable problems (see movable_reference.h).
#include "bench/movable_reference.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <utility>
#include <vector>

namespace regrasp::bench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kGraspGapM = 0.005;  ///< gap between the agent disc and what it holds (m)
constexpr int kParkTries = 40;        ///< parking places per grasp checked with the agent's flood
/// The straight last step of a walk onto a grasp, off the lattice, is at most this many grid steps:
/// a grasp lies within the clearance of what it holds, so the nearest free lattice points lie farther.
constexpr double kLastStep = 2.0;

struct V final {
  double x = 0.0, y = 0.0;
};
V operator+(V a, V b) { return {a.x + b.x, a.y + b.y}; }
V operator-(V a, V b) { return {a.x - b.x, a.y - b.y}; }
V operator*(double k, V a) { return {k * a.x, k * a.y}; }
double norm(V a) { return std::hypot(a.x, a.y); }

/// Distance between two parts placed at `a` and `b` (negative or 0 when they overlap).
double distance(const Part& p, V a, const Part& q, V b) {
  const V pc = a + V{p.cx, p.cy}, qc = b + V{q.cx, q.cy};
  if (p.disc && q.disc) return norm(pc - qc) - p.sx - q.sx;
  if (p.disc || q.disc) {
    const Part& r = p.disc ? q : p;
    const V rc = p.disc ? qc : pc, dc = p.disc ? pc : qc;
    const double radius = p.disc ? p.sx : q.sx;
    const double dx = std::abs(dc.x - rc.x) - 0.5 * r.sx, dy = std::abs(dc.y - rc.y) - 0.5 * r.sy;
    const double d = dx > 0 || dy > 0 ? std::hypot(std::max(dx, 0.0), std::max(dy, 0.0)) : std::max(dx, dy);
    return d - radius;
  }
  const double gx = std::abs(pc.x - qc.x) - 0.5 * (p.sx + q.sx), gy = std::abs(pc.y - qc.y) - 0.5 * (p.sy + q.sy);
  return gx > 0 || gy > 0 ? std::hypot(std::max(gx, 0.0), std::max(gy, 0.0)) : std::max(gx, gy);
}

/// A body of the world: its parts at `at`; id -1 for a wall, 0 the target, 1 + i movables[i].
struct Body final {
  int id = -1;
  const std::vector<Part>* parts = nullptr;
  V at;
};

double body_distance(const std::vector<Part>& a, V pa, const std::vector<Part>& b, V pb) {
  double d = kInf;
  for (const Part& p : a)
    for (const Part& q : b) d = std::min(d, distance(p, pa, q, pb));
  return d;
}

class Reference final {
 public:
  Reference(const MovableProblem& p, const ReferenceOptions& o) : p_(p), o_(o) {
    disc_.push_back(Part{true, 0.0, 0.0, p.agent_radius, 0.0});
    wall_parts_.reserve(p.walls.size());
    for (const WallBox& w : p.walls) wall_parts_.push_back({Part{false, 0.0, 0.0, w.sx, w.sy}});
    for (size_t k = 0; k < p.walls.size(); ++k) walls_.push_back({-1, &wall_parts_[k], {p.walls[k].cx, p.walls[k].cy}});
    pos_.push_back({p.target.x, p.target.y});
    for (const MovableSpec& m : p.movables) pos_.push_back({m.x, m.y});
    agent_ = {p.agent_start[0], p.agent_start[1]};
  }

  ReferenceResult run() {
    ReferenceResult out;
    // The lane: the target carried with every movable removed.
    if (!target_lane(lane_, lane_grasp_)) {
      out.why = "no carry of the target at an axis grasp with every movable removed";
      return out;
    }
    std::vector<int> pending;
    for (size_t i = 0; i < p_.movables.size(); ++i)
      if (lane_distance(parts(static_cast<int>(i) + 1), pos_[i + 1]) < o_.clearance_m) pending.push_back(static_cast<int>(i) + 1);
    const V target_grasp_point = pos_[0] + lane_grasp_;
    std::string moves;
    while (!pending.empty()) {
      if (!park_one(pending, target_grasp_point, moves)) {
        out.why = "no reachable blocker can be parked off the lane (" + std::to_string(pending.size()) +
                  " left)" + moves;
        return out;
      }
      ++out.moved;
    }
    if (!reaches(agent_, target_grasp_point, everything(), 0)) {
      out.why = "the agent does not reach the target's grasp at the end" + moves;
      return out;
    }
    out.feasible = true;
    out.why = std::to_string(out.moved) + " blocker(s) parked" + moves;
    return out;
  }

 private:
  struct Route final {
    std::vector<V> object;  ///< object centres along the carry
    std::vector<V> agent;   ///< agent centres of the walk before it
  };

  const std::vector<Part>& parts(int id) const {
    return id == 0 ? p_.target.parts : p_.movables[static_cast<size_t>(id - 1)].parts;
  }

  /// The walls and every body (target and movables) where they rest, except `except`.
  std::vector<Body> everything(int except = -2) const {
    std::vector<Body> b = walls_;
    for (size_t id = 0; id < pos_.size(); ++id)
      if (static_cast<int>(id) != except) b.push_back({static_cast<int>(id), &parts(static_cast<int>(id)), pos_[id]});
    return b;
  }

  bool inside(const std::vector<Part>& ps, V at) const {
    for (const Part& q : ps) {
      const double hx = q.disc ? q.sx : 0.5 * q.sx, hy = q.disc ? q.sx : 0.5 * q.sy;
      const V c = at + V{q.cx, q.cy};
      if (c.x - hx < p_.bounds[0] || c.y - hy < p_.bounds[1] || c.x + hx > p_.bounds[2] || c.y + hy > p_.bounds[3])
        return false;
    }
    return true;
  }

  bool free(const std::vector<Part>& ps, V at, const std::vector<Body>& world) const {
    if (!inside(ps, at)) return false;
    for (const Body& b : world)
      if (body_distance(ps, at, *b.parts, b.at) < o_.clearance_m) return false;
    return true;
  }

  /// Breadth-first search on the lattice from + step * (i, j): `ok(point)` says a point is free;
  /// returns the points in visiting order with their parents (index into the same vector).
  template <class Ok>
  std::pair<std::vector<V>, std::vector<int>> flood(V from, Ok ok, size_t limit = 200000) const {
    std::vector<V> pts;
    std::vector<int> parent;
    std::map<std::pair<int, int>, int> seen;
    std::vector<std::pair<int, int>> cell;
    if (!ok(from)) return {pts, parent};
    pts.push_back(from), parent.push_back(-1), cell.push_back({0, 0});
    seen[{0, 0}] = 0;
    const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (size_t k = 0; k < pts.size() && pts.size() < limit; ++k)
      for (const auto& d : nb) {
        const std::pair<int, int> c{cell[k].first + d[0], cell[k].second + d[1]};
        if (seen.count(c)) continue;
        const V q = from + o_.step_m * V{static_cast<double>(c.first), static_cast<double>(c.second)};
        const bool f = ok(q);
        seen[c] = f ? static_cast<int>(pts.size()) : -1;
        if (!f) continue;
        pts.push_back(q), parent.push_back(static_cast<int>(k)), cell.push_back(c);
      }
    return {pts, parent};
  }

  /// True iff the agent at `from` walks to `to` among `world` (lattice, then a straight last step
  /// that may come nearer than the clearance to body `grasped`, the one it is about to hold).
  bool reaches(V from, V to, const std::vector<Body>& world, int grasped, std::vector<V>* path = nullptr) const {
    std::vector<Body> last;
    for (const Body& b : world)
      if (b.id != grasped || grasped < 0) last.push_back(b);
    if (!free(disc_, to, last)) return false;
    const auto [pts, parent] = flood(from, [&](V q) { return free(disc_, q, world); });
    for (size_t k = 0; k < pts.size(); ++k) {
      if (norm(pts[k] - to) > kLastStep * o_.step_m) continue;
      if (!segment_free(pts[k], to, last)) continue;
      if (path) {
        path->clear();
        for (int c = static_cast<int>(k); c >= 0; c = parent[static_cast<size_t>(c)]) path->push_back(pts[static_cast<size_t>(c)]);
        path->push_back(to);
      }
      return true;
    }
    return false;
  }

  bool segment_free(V a, V b, const std::vector<Body>& world) const {
    const int n = std::max(1, static_cast<int>(std::ceil(norm(b - a) / 0.01)));
    for (int k = 0; k <= n; ++k)
      if (!free(disc_, a + (static_cast<double>(k) / n) * (b - a), world)) return false;
    return true;
  }

  /// The four axis grasps of a body: agent centre minus body centre, kGraspGapM from its parts.
  std::vector<V> grasps(const std::vector<Part>& ps) const {
    std::vector<V> out;
    for (const V d : {V{1, 0}, V{-1, 0}, V{0, 1}, V{0, -1}})
      for (double s = 0.0; s < 2.0; s += 0.005)
        if (body_distance(disc_, s * d, ps, {0, 0}) >= kGraspGapM) {
          out.push_back(s * d);
          break;
        }
    return out;
  }

  bool target_lane(Route& best, V& best_grasp) const {
    const std::vector<Body> walls = walls_;
    std::vector<Body> walls_target = walls_;
    walls_target.push_back({0, &p_.target.parts, pos_[0]});
    const double h = 0.5 * p_.goal_size - 0.02;
    size_t best_len = std::numeric_limits<size_t>::max();
    for (const V g : grasps(p_.target.parts)) {
      Route r;
      if (!reaches(agent_, pos_[0] + g, walls_target, 0, &r.agent)) continue;
      const auto [pts, parent] = flood(pos_[0], [&](V q) {
        return free(p_.target.parts, q, walls) && free(disc_, q + g, walls);
      });
      for (size_t k = 0; k < pts.size(); ++k) {
        if (std::abs(pts[k].x - p_.goal_center[0]) > h || std::abs(pts[k].y - p_.goal_center[1]) > h) continue;
        for (int c = static_cast<int>(k); c >= 0; c = parent[static_cast<size_t>(c)]) r.object.push_back(pts[static_cast<size_t>(c)]);
        if (r.object.size() + r.agent.size() < best_len) {
          best_len = r.object.size() + r.agent.size();
          best = r;
          best_grasp = g;
        }
        break;
      }
    }
    return best_len != std::numeric_limits<size_t>::max();
  }

  /// Distance from a body's parts at `at` to the lane (the target and agent along the carry, the agent's walk).
  double lane_distance(const std::vector<Part>& ps, V at) const {
    double d = kInf;
    for (const V& q : lane_.object) d = std::min({d, body_distance(ps, at, p_.target.parts, q), body_distance(ps, at, disc_, q + lane_grasp_)});
    for (const V& a : lane_.agent) d = std::min(d, body_distance(ps, at, disc_, a));
    return d;
  }

  /// Parks the pending blocker the agent reaches first; false if none can be parked.
  bool park_one(std::vector<int>& pending, V target_grasp_point, std::string& moves) {
    const std::vector<Body> world = everything();
    const auto [reach, parent] = flood(agent_, [&](V q) { return free(disc_, q, world); });
    struct Option {
      size_t steps;
      int id;
      V g;
    };
    std::vector<Option> options;
    for (int id : pending)
      for (const V g : grasps(parts(id))) {
        const V at = pos_[static_cast<size_t>(id)] + g;
        if (!free(disc_, at, everything(id))) continue;
        for (size_t k = 0; k < reach.size(); ++k)
          if (norm(reach[k] - at) <= kLastStep * o_.step_m && segment_free(reach[k], at, everything(id))) {
            options.push_back({k, id, g});
            break;
          }
      }
    std::stable_sort(options.begin(), options.end(), [](const Option& a, const Option& b) { return a.steps < b.steps; });
    // First places that leave the other pending blockers room to be carried past (the widest of
    // them and the agent beside the lane), then any place off the lane.
    double wide = 0.0;
    for (int id : pending)
      for (const Part& q : parts(id))
        wide = std::max({wide, 2.0 * (std::abs(q.cx) + (q.disc ? q.sx : 0.5 * q.sx)),
                         2.0 * (std::abs(q.cy) + (q.disc ? q.sx : 0.5 * q.sy))});
    wide += 2.0 * p_.agent_radius + o_.clearance_m;
    for (const double margin : {wide, o_.clearance_m})
    for (const Option& opt : options) {
      const std::vector<Body> others = everything(opt.id);
      const std::vector<Part>& ps = parts(opt.id);
      const auto [places, up] = flood(pos_[static_cast<size_t>(opt.id)], [&](V q) {
        return free(ps, q, others) && free(disc_, q + opt.g, others);
      });
      int tried = 0;
      for (size_t k = 1; k < places.size() && tried < kParkTries; ++k) {
        if (lane_distance(ps, places[k]) < margin) continue;
        ++tried;
        const V before = pos_[static_cast<size_t>(opt.id)];
        pos_[static_cast<size_t>(opt.id)] = places[k];
        // The agent, from where it puts the blocker down, must still reach the target's grasp with
        // the blockers still pending removed (they move later): else the place cuts it off.
        std::vector<Body> after = walls_;
        for (size_t id = 0; id < pos_.size(); ++id)
          if (std::find(pending.begin(), pending.end(), static_cast<int>(id)) == pending.end() || static_cast<int>(id) == opt.id)
            after.push_back({static_cast<int>(id), &parts(static_cast<int>(id)), pos_[id]});
        // The agent steps back from what it put down, out of the clearance.
        const V back = places[k] + (1.0 + (o_.clearance_m + 0.005) / norm(opt.g)) * opt.g;
        if (free(disc_, back, after) && segment_free(places[k] + opt.g, back, others) &&
            reaches(back, target_grasp_point, after, 0)) {
          agent_ = back;
          char line[160];
          std::snprintf(line, sizeof line, "; %s to (%.2f, %.2f)", p_.movables[static_cast<size_t>(opt.id - 1)].name.c_str(),
                        places[k].x, places[k].y);
          moves += line;
          pending.erase(std::find(pending.begin(), pending.end(), opt.id));
          return true;
        }
        pos_[static_cast<size_t>(opt.id)] = before;
      }
    }
    return false;
  }

  const MovableProblem& p_;
  ReferenceOptions o_;
  std::vector<Part> disc_;
  std::vector<std::vector<Part>> wall_parts_;
  std::vector<Body> walls_;
  std::vector<V> pos_;  ///< target, then movables
  V agent_{0.0, 0.0};
  Route lane_;
  V lane_grasp_;
};

}  // namespace

ReferenceResult reference_feasible(const MovableProblem& p, const ReferenceOptions& options) {
  return Reference(p, options).run();
}

}  // namespace regrasp::bench
