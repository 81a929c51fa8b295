/// \file The generality families' reference search (see regrasp_reference.h).
#include "bench/regrasp_reference.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <unordered_map>
#include <vector>

#include "core/error.h"
#include "bench/family_generators.h"
#include "bench/reference_geometry.h"
#include "bench/scene_families.h"

namespace regrasp::bench {
namespace {

struct P final {
  double x = 0.0, y = 0.0;
};
P operator+(P a, P b) { return {a.x + b.x, a.y + b.y}; }

/// An axis-aligned box (centre, half sides; a point when both are 0).
struct Box final {
  double cx, cy, hx, hy;
};

/// A body: a box, or a capsule (the segment a-b grown by rho; a disc when a == b).
struct Body final {
  bool box = true;
  Box b{};
  P a, c;
  double rho = 0.0;
};

double point_box(P p, const Box& w) { return reference::point_box_distance(p.x, p.y, w.cx, w.cy, w.hx, w.hy); }

double point_segment(P p, P a, P b) {
  const double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
  const double t = l2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - a.x - t * dx, p.y - a.y - t * dy);
}

/// True iff the segment a-b meets the closed box (Liang-Barsky clipping).
bool segment_meets_box(P a, P b, const Box& w) {
  double t0 = 0.0, t1 = 1.0;
  const double d[2] = {b.x - a.x, b.y - a.y}, lo[2] = {w.cx - w.hx - a.x, w.cy - w.hy - a.y},
               hi[2] = {w.cx + w.hx - a.x, w.cy + w.hy - a.y};
  for (int k = 0; k < 2; ++k) {
    if (d[k] == 0.0) {
      if (lo[k] > 0.0 || hi[k] < 0.0) return false;
      continue;
    }
    double u = lo[k] / d[k], v = hi[k] / d[k];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    if (t0 > t1) return false;
  }
  return true;
}

/// Distance between the segment a-b and the box (0 if they meet): attained at an endpoint or a corner.
double segment_box(P a, P b, const Box& w) {
  if (segment_meets_box(a, b, w)) return 0.0;
  double d = std::min(point_box(a, w), point_box(b, w));
  for (const double sx : {-1.0, 1.0})
    for (const double sy : {-1.0, 1.0}) d = std::min(d, point_segment({w.cx + sx * w.hx, w.cy + sy * w.hy}, a, b));
  return d;
}

/// Signed distance of two boxes: their gap, or minus the smaller overlap depth when they overlap.
double box_box(const Box& u, const Box& w) {
  const double gx = std::abs(u.cx - w.cx) - u.hx - w.hx, gy = std::abs(u.cy - w.cy) - u.hy - w.hy;
  if (gx <= 0.0 && gy <= 0.0) return std::max(gx, gy);
  return std::hypot(std::max(gx, 0.0), std::max(gy, 0.0));
}

/// Distance from body s to the box w; negative (not the depth) when they overlap. Only "at least c"
/// is ever asked, and the sign is exact.
double body_box(const Body& s, const Box& w) { return s.box ? box_box(s.b, w) : segment_box(s.a, s.c, w) - s.rho; }

/// Distance between two bodies, at least one a capsule or both boxes.
double body_body(const Body& s, const Body& t) {
  if (t.box) return body_box(s, t.b);
  if (s.box) return body_box(t, s.b);
  // Two capsules: the segments' distance (they are disjoint or the bodies overlap anyway).
  const double d = std::min({point_segment(s.a, t.a, t.c), point_segment(s.c, t.a, t.c), point_segment(t.a, s.a, s.c),
                             point_segment(t.c, s.a, s.c)});
  return d - s.rho - t.rho;
}

Box bounds_of(const Body& s) {
  if (s.box) return s.b;
  return {0.5 * (s.a.x + s.c.x), 0.5 * (s.a.y + s.c.y), 0.5 * std::abs(s.a.x - s.c.x) + s.rho,
          0.5 * std::abs(s.a.y - s.c.y) + s.rho};
}

/// A part of the object in its own frame: a box, or a disc (radius r about the centre).
struct Part final {
  Box b;
  double r = 0.0;
  bool disc = false;
};

/// The object's part translated by t (a point), or swept from t to t + d along an axis.
Body part_body(const Part& q, P t, P d = {}) {
  const P c{t.x + q.b.cx, t.y + q.b.cy};
  if (q.disc) return Body{false, {}, c, c + d, q.r};
  return Body{true, {c.x + 0.5 * d.x, c.y + 0.5 * d.y, q.b.hx + 0.5 * std::abs(d.x), q.b.hy + 0.5 * std::abs(d.y)}, {}, {}, 0.0};
}

Body disc_body(P a, P b, double r) { return Body{false, {}, a, b, r}; }

std::vector<Part> object_parts(const FamilyProblem& p) {
  if (p.shape == "cylinder") return {Part{{0.0, 0.0, 0.0, 0.0}, 0.5 * p.object_x, true}};
  if (p.shape == "ell") {  // ell_mesh_obj() scaled by object_x / 0.6 (scene_families.cpp object_shape)
    const double k = p.object_x / 0.6;
    return {Part{{0.0, -0.25 * k, 0.3 * k, 0.05 * k}}, Part{{-0.25 * k, 0.05 * k, 0.05 * k, 0.25 * k}}};
  }
  return {Part{{0.0, 0.0, 0.5 * p.object_x, 0.5 * p.object_y}}};
}

/// The fixed grasps: agent centres relative to the object origin, touching a part (the middle and quarter
/// points of every box side, every box corner along its diagonal, 8 points round a disc) and overlapping none.
std::vector<P> grasp_offsets(const std::vector<Part>& parts, double r) {
  std::vector<P> all, out;
  for (const Part& q : parts) {
    if (q.disc) {
      for (int k = 0; k < 8; ++k) {
        const double t = k * 3.14159265358979323846 / 4.0;
        all.push_back({q.b.cx + (q.r + r) * std::cos(t), q.b.cy + (q.r + r) * std::sin(t)});
      }
      continue;
    }
    for (const double f : {0.0, 0.5, -0.5}) {
      all.push_back({q.b.cx + f * q.b.hx, q.b.cy + q.b.hy + r});
      all.push_back({q.b.cx + f * q.b.hx, q.b.cy - q.b.hy - r});
      all.push_back({q.b.cx + q.b.hx + r, q.b.cy + f * q.b.hy});
      all.push_back({q.b.cx - q.b.hx - r, q.b.cy + f * q.b.hy});
    }
    const double d = r / std::sqrt(2.0);  // touching a corner, along its diagonal
    for (const double sx : {1.0, -1.0})
      for (const double sy : {1.0, -1.0}) all.push_back({q.b.cx + sx * (q.b.hx + d), q.b.cy + sy * (q.b.hy + d)});
  }
  for (const P& g : all) {
    bool ok = true;
    for (const Part& q : parts)
      ok = ok && (q.disc ? std::hypot(g.x - q.b.cx, g.y - q.b.cy) : point_box(g, q.b) + q.r) >= (q.disc ? q.r : 0.0) + r - 1e-9;
    if (ok) out.push_back(g);
  }
  return out;
}

/// The walls, binned for distance queries.
class Walls final {
 public:
  Walls(const FamilyProblem& p) : lo_{p.bounds[0], p.bounds[1]}, hi_{p.bounds[2], p.bounds[3]} {
    for (const auto* list : {&p.walls, &p.mesh_walls})
      for (const WallBox& w : *list) boxes_.push_back({w.cx, w.cy, 0.5 * w.sx, 0.5 * w.sy});
    nx_ = std::max(1, static_cast<int>(std::ceil((hi_.x - lo_.x) / kBin)));
    ny_ = std::max(1, static_cast<int>(std::ceil((hi_.y - lo_.y) / kBin)));
    bins_.resize(static_cast<size_t>(nx_) * ny_);
    for (int k = 0; k < static_cast<int>(boxes_.size()); ++k) {
      const Box& w = boxes_[k];
      for (int j = bin_y(w.cy - w.hy); j <= bin_y(w.cy + w.hy); ++j)
        for (int i = bin_x(w.cx - w.hx); i <= bin_x(w.cx + w.hx); ++i) bins_[j * nx_ + i].push_back(k);
    }
    stamp_.assign(boxes_.size(), 0);
  }

  /// True iff `s` stays inside the bounds and keeps at least c from every wall.
  bool clear(const Body& s, double c) {
    const Box e = bounds_of(s);
    if (e.cx - e.hx < lo_.x || e.cy - e.hy < lo_.y || e.cx + e.hx > hi_.x || e.cy + e.hy > hi_.y) return false;
    ++tick_;
    for (int j = bin_y(e.cy - e.hy - c); j <= bin_y(e.cy + e.hy + c); ++j)
      for (int i = bin_x(e.cx - e.hx - c); i <= bin_x(e.cx + e.hx + c); ++i)
        for (const int k : bins_[j * nx_ + i]) {
          if (stamp_[k] == tick_) continue;
          stamp_[k] = tick_;
          if (body_box(s, boxes_[k]) < c) return false;
        }
    return true;
  }

 private:
  static constexpr double kBin = 0.5;  ///< bin side (m)
  int bin_x(double x) const { return std::clamp(static_cast<int>(std::floor((x - lo_.x) / kBin)), 0, nx_ - 1); }
  int bin_y(double y) const { return std::clamp(static_cast<int>(std::floor((y - lo_.y) / kBin)), 0, ny_ - 1); }
  P lo_, hi_;
  std::vector<Box> boxes_;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> bins_;
  std::vector<unsigned> stamp_;
  unsigned tick_ = 0;
};

/// Lazily evaluated yes/no per index: 0 unknown, 1 yes, 2 no.
class Memo final {
 public:
  explicit Memo(size_t n) : v_(n, 0) {}
  template <class F>
  bool get(size_t i, F&& f) {
    if (v_[i] == 0) v_[i] = f() ? 1 : 2;
    return v_[i] == 1;
  }

 private:
  std::vector<std::uint8_t> v_;
};

class Search final {
 public:
  Search(const FamilyProblem& p, const RegraspReferenceOptions& o)
      : p_(p), o_(o), walls_(p), parts_(object_parts(p)), grasps_(grasp_offsets(parts_, p.agent_radius)),
        r_(p.agent_radius), h_(o.step) {
    const P s{p.object_start[0], p.object_start[1]};
    x0_ = s.x - std::floor((s.x - p.bounds[0]) / h_) * h_;
    y0_ = s.y - std::floor((s.y - p.bounds[1]) / h_) * h_;
    nx_ = static_cast<int>(std::floor((p.bounds[2] - x0_) / h_)) + 1;
    ny_ = static_cast<int>(std::floor((p.bounds[3] - y0_) / h_)) + 1;
    start_ = node(static_cast<int>(std::lround((s.x - x0_) / h_)), static_cast<int>(std::lround((s.y - y0_) / h_)));
    const size_t n = static_cast<size_t>(nx_) * ny_;
    obj_free_ = std::make_unique<Memo>(n);
    agent_free_ = std::make_unique<Memo>(n);
    for (int d = 0; d < 2; ++d) {
      obj_edge_[d] = std::make_unique<Memo>(n);
      agent_edge_[d] = std::make_unique<Memo>(n);
    }
    carry_free_ = std::make_unique<Memo>(n * grasps_.size());
    stamp_.assign(n, 0);
  }

  RegraspReferenceResult run() {
    RegraspReferenceResult res;
    const size_t K = grasps_.size();
    if (!object_free(start_)) return fail(res, "the object's start node is not clear by the clearance");
    std::vector<long> layer, next;
    {  // the agent's walk from its start to the grasps of the object at rest
      const P a{p_.agent_start[0], p_.agent_start[1]};
      std::vector<P> targets;
      for (size_t g = 0; g < K; ++g)
        if (carry_ok(start_, static_cast<int>(g))) targets.push_back(pos(start_) + grasps_[g]);
      const int f = flood(a, start_, false, std::max(o_.regrasp_cells, static_cast<long>(nx_) * ny_), targets);
      for (size_t g = 0; g < K; ++g)
        if (carry_ok(start_, static_cast<int>(g)) && linked(pos(start_) + grasps_[g], start_, f)) layer.push_back(start_ * K + g);
    }
    if (layer.empty()) return fail(res, "the agent reaches no grasp of the object at its start");
    std::vector<std::uint8_t> seen(static_cast<size_t>(nx_) * ny_ * K, 0);
    std::unordered_map<long, std::vector<int>> labels;  // regrasp node -> flood label per grasp (-1 none)
    for (int cost = 0; !layer.empty(); ++cost) {
      std::vector<long> stack = std::move(layer);
      next.clear();
      while (!stack.empty()) {
        const long s = stack.back();
        stack.pop_back();
        if (seen[s]) continue;
        seen[s] = 1;
        if (++res.states > o_.max_states) return fail(res, "state budget reached");
        const long q = s / static_cast<long>(K);
        const int g = static_cast<int>(s % static_cast<long>(K));
        if (in_goal(q)) {
          res.found = true;
          res.regrasps = cost;
          res.why = "carried into the goal with " + std::to_string(cost) + " regrasp(s)";
          return res;
        }
        neighbours(q, [&](long t, long lower, int d) {
          if (!seen[t * K + g] && carry_edge(lower, d, g)) stack.push_back(t * K + g);
        });
        if ((q % nx_ + q / nx_) % o_.regrasp_stride) continue;
        auto& lab = labels[q];
        if (lab.empty()) lab.assign(K, -1);
        if (lab[g] < 0) {  // flood the agent's walk from this grasp with the object resting at q
          std::vector<P> targets;
          for (size_t h = 0; h < K; ++h)
            if (lab[h] < 0 && static_cast<int>(h) != g && carry_ok(q, static_cast<int>(h))) targets.push_back(pos(q) + grasps_[h]);
          const int f = flood(pos(q) + grasps_[g], q, true, o_.regrasp_cells, targets);
          ++res.floods;
          for (size_t h = 0; h < K; ++h)
            if (lab[h] < 0 && (static_cast<int>(h) == g || (carry_ok(q, static_cast<int>(h)) && linked(pos(q) + grasps_[h], q, f))))
              lab[h] = f;
        }
        for (size_t h = 0; h < K; ++h)
          if (static_cast<int>(h) != g && lab[h] == lab[g] && !seen[q * K + h]) next.push_back(q * K + h);
      }
      layer = std::move(next);
      next = {};
    }
    return fail(res, "no way into the goal on the grid with these grasps");
  }

 private:
  RegraspReferenceResult& fail(RegraspReferenceResult& r, const std::string& why) {
    r.why = why + " (" + std::to_string(grasps_.size()) + " grasps, step " + detail::fmt("%.3f", h_) + " m)";
    return r;
  }
  long node(int i, int j) const { return static_cast<long>(j) * nx_ + i; }
  P pos(long n) const { return {x0_ + static_cast<double>(n % nx_) * h_, y0_ + static_cast<double>(n / nx_) * h_}; }
  bool in_goal(long n) const {
    const P c = pos(n);
    const double s = 0.5 * p_.goal_size;
    return std::abs(c.x - p_.goal_center[0]) <= s && std::abs(c.y - p_.goal_center[1]) <= s;
  }
  P step(int d) const { return d == 0 ? P{h_, 0.0} : P{0.0, h_}; }
  /// Calls f(t, lower, d) for each grid neighbour t of n: the edge is `lower`'s +x (d 0) or +y (d 1) edge.
  template <class F>
  void neighbours(long n, F&& f) const {
    const long i = n % nx_, j = n / nx_;
    if (i + 1 < nx_) f(n + 1, n, 0);
    if (i > 0) f(n - 1, n - 1, 0);
    if (j + 1 < ny_) f(n + nx_, n, 1);
    if (j > 0) f(n - nx_, n - nx_, 1);
  }

  bool object_free(long n) {
    return obj_free_->get(n, [&] {
      for (const Part& q : parts_)
        if (!walls_.clear(part_body(q, pos(n)), o_.clearance)) return false;
      return true;
    });
  }
  /// Object edge from n to its +x (d 0) or +y (d 1) neighbour.
  bool object_edge(long n, int d) {
    return obj_edge_[d]->get(n, [&] {
      for (const Part& q : parts_)
        if (!walls_.clear(part_body(q, pos(n), step(d)), o_.clearance)) return false;
      return true;
    });
  }
  bool agent_free(long n) {
    return agent_free_->get(n, [&] { return walls_.clear(disc_body(pos(n), pos(n), r_), o_.clearance); });
  }
  bool agent_edge(long n, int d) {
    return agent_edge_[d]->get(n, [&] { return walls_.clear(disc_body(pos(n), pos(n) + step(d), r_), o_.clearance); });
  }
  /// Whether the agent body keeps `c` from the object resting at node q.
  bool off_object(const Body& agent, long q, double c) const {
    for (const Part& part : parts_)
      if (body_body(agent, part_body(part, pos(q))) < c) return false;
    return true;
  }
  /// The object at q held at grasp g: both clear of the walls.
  bool carry_ok(long q, int g) {
    return object_free(q) && carry_free_->get(q * grasps_.size() + g, [&] {
      const P a = pos(q) + grasps_[g];
      return walls_.clear(disc_body(a, a, r_), o_.clearance);
    });
  }
  /// Carry edge from n to its neighbour along d (n the lower node) at grasp g.
  bool carry_edge(long n, int d, int g) {
    if (!carry_ok(n, g) || !carry_ok(n + (d == 0 ? 1 : nx_), g) || !object_edge(n, d)) return false;
    const P a = pos(n) + grasps_[g];
    return walls_.clear(disc_body(a, a + step(d), r_), o_.clearance);
  }
  /// An agent node free with the object resting at q.
  bool walk_node(long n, long q) { return agent_free(n) && off_object(disc_body(pos(n), pos(n), r_), q, o_.clearance); }
  bool walk_edge(long n, int d, long q) {
    return agent_edge(n, d) && off_object(disc_body(pos(n), pos(n) + step(d), r_), q, o_.clearance);
  }
  /// The nodes of the 4 x 4 block round a's grid cell that a straight walk from a reaches (a: a grasp, touching the
  /// object at q, when `touching`; else the agent's start, which keeps the clearance).
  std::vector<long> joins(P a, long q, bool touching) {
    std::vector<long> out;
    const int i0 = static_cast<int>(std::floor((a.x - x0_) / h_)), j0 = static_cast<int>(std::floor((a.y - y0_) / h_));
    for (int dj = -1; dj <= 2; ++dj)
      for (int di = -1; di <= 2; ++di) {
        const int i = i0 + di, j = j0 + dj;
        if (i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
        const long n = node(i, j);
        const Body seg = disc_body(a, pos(n), r_);
        if (walk_node(n, q) && walls_.clear(seg, o_.clearance) &&
            off_object(seg, q, touching ? -1e-9 : o_.clearance))
          out.push_back(n);
      }
    return out;
  }
  /// Flood of the agent's walk from a with the object at q, at most `budget` nodes, ending early once
  /// every point of `targets` (grasp positions touching the object) joins a node of it; returns its stamp.
  int flood(P a, long q, bool touching, long budget, const std::vector<P>& targets) {
    const int f = ++flood_id_;
    std::vector<std::pair<long, int>> ends;  // (node, target) joins, sorted by node
    for (int t = 0; t < static_cast<int>(targets.size()); ++t)
      for (const long n : joins(targets[t], q, true)) ends.emplace_back(n, t);
    std::sort(ends.begin(), ends.end());
    std::vector<char> joined(targets.size(), 0);
    size_t left = targets.size();
    const auto stamp = [&](long n) {
      stamp_[n] = f;
      for (auto it = std::lower_bound(ends.begin(), ends.end(), std::pair<long, int>(n, -1)); it != ends.end() && it->first == n; ++it)
        if (!joined[it->second]) {
          joined[it->second] = 1;
          --left;
        }
    };
    std::vector<long> queue = joins(a, q, touching);
    for (const long n : queue) stamp(n);
    for (size_t k = 0; k < queue.size() && left > 0 && static_cast<long>(queue.size()) < budget; ++k) {
      neighbours(queue[k], [&](long t, long lower, int d) {
        if (stamp_[t] == f || !walk_node(t, q) || !walk_edge(lower, d, q)) return;
        stamp(t);
        queue.push_back(t);
      });
    }
    return f;
  }
  /// Whether the grasp position a (touching the object at q) joins a node of flood f.
  bool linked(P a, long q, int f) {
    for (const long n : joins(a, q, true))
      if (stamp_[n] == f) return true;
    return false;
  }

  const FamilyProblem& p_;
  const RegraspReferenceOptions& o_;
  Walls walls_;
  std::vector<Part> parts_;
  std::vector<P> grasps_;
  double r_, h_;
  double x0_ = 0.0, y0_ = 0.0;
  int nx_ = 0, ny_ = 0;
  long start_ = 0;
  std::unique_ptr<Memo> obj_free_, agent_free_, obj_edge_[2], agent_edge_[2], carry_free_;
  std::vector<int> stamp_;
  int flood_id_ = 0;
};

}  // namespace

RegraspReferenceResult regrasp_reference(const FamilyProblem& p, const RegraspReferenceOptions& o) {
  if (p.object_yaw != 0.0 || p.goal_yaw)
    throw InputError("regrasp_reference: " + p.family + " seed " + std::to_string(p.seed) +
                     " has a turned object or a goal yaw; the reference models the 2-DoF families only");
  if (!(o.step > 0.0 && o.step <= 0.1) || !(o.clearance >= 0.0) || o.regrasp_cells < 1 || o.regrasp_stride < 1 ||
      o.max_states < 1)
    throw InputError("regrasp_reference: options out of range (step (0, 0.1] m, clearance >= 0, budgets >= 1)");
  Search s(p, o);
  return s.run();
}

}  // namespace regrasp::bench
