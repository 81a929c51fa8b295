/// \file Grasp anchors: Ipopt grasp NLPs from random starts, then seeded k-means++ (see grasps.h).
#include "map/grasps.h"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpIpoptData.hpp>
#include <coin/IpTNLP.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <variant>
#include <string>

#include "core/error.h"
#include "map/feasibility.h"
#include "map/random.h"

namespace regrasp {
namespace {

using Ipopt::Index;
using Ipopt::Number;

/// Signed distance (m) between a disc of radius r at p and a footprint (union of convex CCW polygons
/// and discs), with its gradient in p: per polygon the distance to the closest boundary point outside
/// and the largest edge-line offset inside; the smallest over the pieces.
Contact footprint_contact(const Footprint& f, const Vec2& p, double r) {
  Contact best;
  for (const auto& poly : f.polygons) {
    double inside = -std::numeric_limits<double>::infinity(), outside = std::numeric_limits<double>::infinity();
    Vec2 n_in(1.0, 0.0), n_out(1.0, 0.0);
    for (size_t e = 0; e < poly.size(); ++e) {
      const Vec2 a = poly[e], d = poly[(e + 1) % poly.size()] - a;
      const double len2 = d.squaredNorm();
      if (!(len2 > 0.0)) continue;
      const Vec2 n = Vec2(d.y(), -d.x()) / std::sqrt(len2);  // outward for counter-clockwise vertices
      const double offset = n.dot(p - a);
      if (offset > inside) { inside = offset; n_in = n; }
      const Vec2 q = a + std::clamp((p - a).dot(d) / len2, 0.0, 1.0) * d;
      const double dist = (p - q).norm();
      if (dist < outside) { outside = dist; n_out = dist > 0.0 ? Vec2((p - q) / dist) : n; }
    }
    const bool in = poly.size() >= 3 && inside <= 0.0;
    const double d = in ? inside : outside;
    if (d - r < best.distance) {
      best.distance = d - r;
      best.normal = in ? n_in : n_out;
    }
  }
  for (const auto& [c, rad] : f.discs) {
    const double dist = (p - c).norm();
    if (dist - rad - r < best.distance) {
      best.distance = dist - rad - r;
      best.normal = dist > 0.0 ? Vec2((p - c) / dist) : Vec2(1.0, 0.0);
    }
  }
  return best;
}

/// Agent-object contact with the object at the origin, as the grasp NLPs see it. Boxes and cylinders:
/// Bullet's exact query. Meshes: the 2-D footprint (the convex hull of each part's outline), which is
/// what the agent disc touches in the plane; Bullet's hull-hull GJK made the 300 grasp NLPs of a
/// two-part mesh take 156 s, the footprint takes milliseconds.
class ObjectDistance final {
 public:
  explicit ObjectDistance(const CollisionWorld& world) : world_(world) {
    if (std::holds_alternative<MeshShape>(world.scene().object.shape))
      footprint_ = footprint(world.scene().object.shape, Pose2{});
  }
  [[nodiscard]] Contact at(const Vec2& p_OA) const {
    return footprint_ ? footprint_contact(*footprint_, p_OA, world_.agent_radius())
                      : world_.agent_object(p_OA, Vec2::Zero());
  }

 private:
  const CollisionWorld& world_;
  std::optional<Footprint> footprint_;
};

/// min ||p - p0||^2  s.t.  d(p) = 0, d = signed distance agent disc at p / object at the origin.
class GraspNlp final : public Ipopt::TNLP {
 public:
  GraspNlp(const ObjectDistance& world, const Vec2& p0) : world_(world), p0_(p0) {}
  /// Re-targets the problem to a new start (for IpoptApplication::ReOptimizeTNLP).
  void reset(const Vec2& p0) {
    p0_ = p0;
    cached_ = false;
    converged_ = false;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = 2;
    m = 1;
    nnz_jac_g = 2;
    nnz_h_lag = 0;  // limited-memory Hessian
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    x_l[0] = x_l[1] = -1e19;
    x_u[0] = x_u[1] = 1e19;
    g_l[0] = g_u[0] = 0.0;
    return true;
  }
  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    x[0] = p0_.x();
    x[1] = p0_.y();
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = (Vec2(x[0], x[1]) - p0_).squaredNorm();
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
    g[0] = 2.0 * (x[0] - p0_.x());
    g[1] = 2.0 * (x[1] - p0_.y());
    return true;
  }
  bool eval_g(Index, const Number* x, bool new_x, Index, Number* g) override {
    if (!query(x, new_x)) return false;
    g[0] = contact_.distance;
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool new_x, Index, Index, Index* i_row, Index* j_col,
                  Number* values) override {
    if (values == nullptr) {
      i_row[0] = i_row[1] = 0;
      j_col[0] = 0;
      j_col[1] = 1;
      return true;
    }
    if (!query(x, new_x)) return false;
    values[0] = contact_.normal.x();
    values[1] = contact_.normal.y();
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData* data, Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = data ? data->iter_count() : 0;
    converged_ = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
    solution_ = Vec2(x[0], x[1]);
  }

  [[nodiscard]] bool converged() const { return converged_; }
  [[nodiscard]] int iterations() const { return iterations_; }
  [[nodiscard]] const Vec2& solution() const { return solution_; }

 private:
  bool query(const Number* x, bool new_x) {
    if (new_x || !cached_) {
      contact_ = world_.at(Vec2(x[0], x[1]));
      cached_ = std::isfinite(contact_.distance) && contact_.normal.allFinite();
    }
    return cached_;
  }

  const ObjectDistance& world_;
  Vec2 p0_;
  Contact contact_;
  bool cached_ = false;
  bool converged_ = false;
  int iterations_ = 0;
  Vec2 solution_{0.0, 0.0};
};

double angle_of(const Vec2& p) {
  const double a = std::atan2(p.y(), p.x());
  return a < 0.0 ? a + 2.0 * M_PI : a;
}

}  // namespace

std::vector<int> kmeans(const std::vector<Vec2>& points, int k, std::uint64_t seed, int iterations,
                        std::vector<Vec2>& centres) {
  const int n = static_cast<int>(points.size());
  if (k < 1 || k > n) throw InputError("kmeans: k = " + std::to_string(k) + " must be in [1, " +
                                       std::to_string(n) + "]; use fewer clusters or more points");
  SplitMix64 rng(seed ^ 0x6b6d65616e73ull);
  centres.clear();
  // k-means++: first centre uniform, then each next with probability proportional to D^2.
  centres.push_back(points[std::min<int>(n - 1, static_cast<int>(rng.uniform() * n))]);
  std::vector<double> d2(n, std::numeric_limits<double>::infinity());
  while (static_cast<int>(centres.size()) < k) {
    double total = 0.0;
    for (int i = 0; i < n; ++i) {
      d2[i] = std::min(d2[i], (points[i] - centres.back()).squaredNorm());
      total += d2[i];
    }
    int pick = n - 1;
    if (total > 0.0) {
      double target = rng.uniform() * total;
      for (int i = 0; i < n; ++i) {
        target -= d2[i];
        if (target < 0.0) { pick = i; break; }
      }
    } else {
      pick = static_cast<int>(centres.size());  // all points coincide with centres
    }
    centres.push_back(points[pick]);
  }
  // Lloyd iterations.
  std::vector<int> label(n, -1);
  for (int it = 0; it < iterations; ++it) {
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      int best = 0;
      double best_d = std::numeric_limits<double>::infinity();
      for (int c = 0; c < k; ++c) {
        const double d = (points[i] - centres[c]).squaredNorm();
        if (d < best_d) { best_d = d; best = c; }
      }
      if (label[i] != best) { label[i] = best; changed = true; }
    }
    if (!changed) break;
    std::vector<Vec2> sum(k, Vec2::Zero());
    std::vector<int> count(k, 0);
    for (int i = 0; i < n; ++i) { sum[label[i]] += points[i]; ++count[label[i]]; }
    for (int c = 0; c < k; ++c)
      if (count[c] > 0) centres[c] = sum[c] / count[c];  // an empty cluster keeps its centre
  }
  return label;
}

GraspSet generate_grasps(const CollisionWorld& world, const GraspOptions& options) {
  const int K = options.count;
  if (K < 1 || K > 64)
    throw InputError("grasps: count = " + std::to_string(K) + " must be in [1, 64]; pass --grasps 1..64");
  if (options.samples < K)
    throw InputError("grasps: samples = " + std::to_string(options.samples) +
                     " must be >= the number of grasps " + std::to_string(K) + "; raise the samples");
  const double r = world.agent_radius();
  const double margin = options.start_margin < 0.0 ? r : options.start_margin;

  // Starting points: uniform in the footprint's bounding box grown by r + margin.
  const Footprint f = footprint(world.scene().object.shape, Pose2{});
  const Rect box = footprint_bounds(f);
  Vec2 lo = box.lo, hi = box.hi;
  lo -= Vec2(r + margin, r + margin);
  hi += Vec2(r + margin, r + margin);

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", options.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", options.tolerance);
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  // A mesh footprint is a union of convex parts: its touching curve has kinks at concave corners,
  // where the projection has no smooth KKT point and Ipopt oscillates until max_iter (measured on
  // scenes/test/mesh_object.yaml: 9 of 300 starts used 1,800 of the 2,095 iterations). Those solves
  // fail either way; smooth starts converge in 1-3 iterations.
  const bool mesh = std::holds_alternative<MeshShape>(world.scene().object.shape);
  app->Options()->SetIntegerValue("max_iter", mesh ? options.mesh_max_iterations : 200);
  app->Options()->SetIntegerValue("mumps_mem_percent", 5);  // 2x2 KKT systems: tiny workspace
  if (app->Initialize() != Ipopt::Solve_Succeeded)
    throw std::runtime_error("grasps: Ipopt failed to initialise");

  GraspSet set;
  SplitMix64 rng(options.seed);
  // One TNLP re-targeted per start: ReOptimizeTNLP skips most of Ipopt's set-up (a fresh
  // OptimizeTNLP costs milliseconds for this 2-variable problem).
  const ObjectDistance distance(world);
  Ipopt::SmartPtr<GraspNlp> nlp = new GraspNlp(distance, Vec2::Zero());
  for (int s = 0; s < options.samples; ++s) {
    if (std::chrono::steady_clock::now() >= options.deadline)
      throw TimeLimitReached("grasps: the time limit ran out after " + std::to_string(s) + " of " +
                             std::to_string(options.samples) + " grasp NLPs; raise --time-limit or lower --grasp-samples");
    const Vec2 p0(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
    nlp->reset(p0);
    if (s == 0) app->OptimizeTNLP(nlp); else app->ReOptimizeTNLP(nlp);
    const Vec2 p = nlp->solution();
    set.iterations += nlp->iterations();
    if (nlp->converged() && p.allFinite() &&
        std::abs(distance.at(p).distance) <= options.touch_tolerance) {
      set.solutions.push_back(p);
    } else {
      ++set.failed_solves;
    }
  }
  if (static_cast<int>(set.solutions.size()) < K)
    throw InputError(world.scene().file.string() + ": object.shape: only " + std::to_string(set.solutions.size()) +
                     " of " + std::to_string(options.samples) + " grasp NLPs found a grasp of " +
                     describe(world.scene().object.shape) + ", fewer than K = " + std::to_string(K) +
                     "; check the object's shape and size, raise --grasp-samples or lower --grasps");

  std::vector<Vec2> centres;
  const std::vector<int> label = kmeans(set.solutions, K, options.seed, options.kmeans_iterations, centres);
  // Anchor = the solution nearest each centre (distinct solutions, even if two centres coincide).
  std::vector<int> anchor_of(K, -1);
  std::vector<bool> used(set.solutions.size(), false);
  for (int c = 0; c < K; ++c) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < set.solutions.size(); ++i) {
      const double d = (set.solutions[i] - centres[c]).squaredNorm();
      if (!used[i] && d < best) { best = d; anchor_of[c] = static_cast<int>(i); }
    }
    used[anchor_of[c]] = true;
  }
  // Sort clusters by the angle of their anchor.
  std::vector<int> order(K);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return angle_of(set.solutions[anchor_of[a]]) < angle_of(set.solutions[anchor_of[b]]);
  });
  std::vector<int> rank(K);
  for (int i = 0; i < K; ++i) {
    rank[order[i]] = i;
    set.anchors.push_back(set.solutions[anchor_of[order[i]]]);
  }
  set.cluster.resize(label.size());
  for (size_t i = 0; i < label.size(); ++i) set.cluster[i] = rank[label[i]];
  return set;
}

}  // namespace regrasp
