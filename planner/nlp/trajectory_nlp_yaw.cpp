/// \file The trajectory NLP's yaw mode as an Ipopt TNLP (formulation: trajectory_nlp.h, "Yaw mode").
///
/// Rows are generic: each has a fixed list of variables (no repeats) and, at a point, a value, its
/// gradient over those variables and Gauss-Newton terms w v v^T (v over the same variables), which
/// give the Hessian: exact for the quadratic rows (steps, anchor), J^T J for the obstacle hinges.
#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>

#include <coin/IpTNLP.hpp>

#include "core/error.h"
#include "nlp/obstacle_hinges.h"
#include "nlp/tnlp_base.h"
#include "nlp/trajectory_nlp.h"

namespace regrasp::nlp {
namespace {

using Ipopt::Index;
using Ipopt::Number;
using namespace tnlp;

enum class RowType { kObsAgent, kObsObject, kObsObjectMid, kAgentObject, kTouch, kPickEq, kZeroVel, kZeroVelYaw,
                     kPlaceEq, kPlaceYaw, kObjBound, kStep, kYawStep, kAnchor };

struct Row {
  RowType type;
  int s = 0, k = 0, axis = 0;
  double lo = 0.0, hi = 0.0;
  std::vector<int> vars;  // fixed, no repeats
};

/// A row at a point: value, gradient over Row::vars, Gauss-Newton terms (weight, vector over Row::vars).
struct RowEval {
  double value = 0.0;
  std::vector<double> grad;
  std::vector<std::pair<double, std::vector<double>>> gn;
};

Eigen::Matrix2d rot(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return (Eigen::Matrix2d() << c, -s, s, c).finished();
}
Vec2 perp(const Vec2& v) { return {-v.y(), v.x()}; }

class YawTnlp final : public TnlpBase {
 public:
  YawTnlp(const Problem& problem, const SkeletonSpec& spec, const TrajectoryValues& guess, const NlpOptions& options,
          Deadline deadline)
      : TnlpBase(deadline), problem_(problem), spec_(spec), guess_(guess), options_(options),
        joint_(*problem.scene->agent.yaw), body_(!problem.scene->agent.round()) {
    n_ = spec.total_steps();
    pairs_ = spec.pairs();
    StepLayout layout(spec);
    phase_of_ = std::move(layout.phase_of);
    last_ = std::move(layout.last_of_phase);
    for (int s = 1; s <= n_; ++s)
      if (last_[s] && phase_of_[s] % 2 == 0) pick_.push_back(s);
    cutoff_ = options.margin_m + kBand;
    const Shape& shape = problem.scene->object.shape;
    grasp_reach_ = circumradius(shape) + problem.scene->agent.radius + 0.05;
    max_yaw_step_ = max_yaw_step(problem, spec.max_step);
    build_rows();
    build_hessian_structure();
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = n_vars();
    m = static_cast<Index>(rows_.size());
    nnz_jac = 0;
    for (const Row& r : rows_) nnz_jac += static_cast<Index>(r.vars.size());
    nnz_h = static_cast<Index>(h_entries_.size());
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    position_bounds(*problem_.scene, spec_, grasp_reach_, x_l, x_u);
    for (int s = 1; s <= n_; ++s) {
      x_l[yi(s)] = joint_.continuous ? -kInf : joint_.lower + 1e-5;
      x_u[yi(s)] = joint_.continuous ? kInf : joint_.upper - 1e-5;
    }
    for (int k = 0; k < pairs_; ++k) {
      const SkeletonSpec::YawRange yr =
          spec_.place_yaws.empty() ? SkeletonSpec::YawRange{} : spec_.place_yaws[static_cast<size_t>(k)];
      x_l[ti(k)] = std::isfinite(yr.lo) ? yr.lo : -kInf;
      x_u[ti(k)] = std::isfinite(yr.hi) ? yr.hi : kInf;
    }
    for (Index i = 0; i < n; ++i)
      if (x_l[i] > x_u[i]) x_u[i] = x_l[i];  // empty range: infeasible, reported by the check
    for (Index i = 0; i < m; ++i) {
      g_l[i] = rows_[static_cast<size_t>(i)].lo;
      g_u[i] = rows_[static_cast<size_t>(i)].hi;
    }
    return true;
  }

  bool get_starting_point(Index, bool init_x, Number* x, bool init_z, Number*, Number*, Index, bool init_lambda,
                          Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (int s = 1; s <= n_; ++s) {
      const Vec2& p = guess_.agent[static_cast<size_t>(s - 1)];
      x[xi(s)] = p.x(); x[xi(s) + 1] = p.y();
      x[yi(s)] = guess_.yaws[static_cast<size_t>(s - 1)];
    }
    for (int k = 0; k < pairs_; ++k) {
      const Vec2& g = guess_.grasps[static_cast<size_t>(k)];
      const Vec2& q = guess_.places[static_cast<size_t>(k)];
      x[gi(k)] = g.x(); x[gi(k) + 1] = g.y();
      x[pi(k)] = q.x(); x[pi(k) + 1] = q.y();
      x[ti(k)] = guess_.place_yaws[static_cast<size_t>(k)];
    }
    return true;
  }

  /// The cost's terms: per step and coordinate (x, y, yaw) a weighted square of a linear combination
  /// of consecutive values; f(x) = sum w (sum c_i v_i)^2, v_i = that coordinate at step s_i.
  template <class Term>
  void cost_terms(Term term) const {
    const double wy = options_.yaw_weight_m2;
    for (int s = 1; s <= n_; ++s)
      for (int c = 0; c < 3; ++c) {
        const double w = c < 2 ? 1.0 : wy;
        term(c, std::array<std::pair<int, double>, 3>{{{s, 1.0}, {s - 1, -2.0}, {s - 2, 1.0}}}, kCostScale * w);
        term(c, std::array<std::pair<int, double>, 3>{{{s, 1.0}, {s - 1, -1.0}, {s - 1, 0.0}}},
             kCostScale * kLengthWeight * w);
      }
  }
  /// Coordinate c (0, 1: position, 2: yaw) at step s (s <= 0: the start), and its variable (-1: fixed).
  [[nodiscard]] double coord(const Number* x, int c, int s) const {
    if (s >= 1) return x[var_of(c, s)];
    return c == 2 ? spec_.psi0 : spec_.p_WA0[c];
  }
  [[nodiscard]] int var_of(int c, int s) const {
    if (s < 1) return -1;
    return static_cast<int>(c == 2 ? yi(s) : xi(s) + c);
  }

  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = 0.0;
    cost_terms([&](int c, const auto& t, double w) {
      double v = 0.0;
      for (const auto& [s, a] : t) v += a * coord(x, c, s);
      f += w * v * v;
    });
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    std::fill(grad, grad + n, 0.0);
    cost_terms([&](int c, const auto& t, double w) {
      double v = 0.0;
      for (const auto& [s, a] : t) v += a * coord(x, c, s);
      for (const auto& [s, a] : t)
        if (const int i = var_of(c, s); i >= 0) grad[i] += 2.0 * w * v * a;
    });
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    update(x);
    for (Index i = 0; i < m; ++i) g[i] = evals_[static_cast<size_t>(i)].value;
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* iRow, Index* jCol, Number* values) override {
    Index z = 0;
    if (values == nullptr) {
      for (size_t i = 0; i < rows_.size(); ++i)
        for (int v : rows_[i].vars) { iRow[z] = static_cast<Index>(i); jCol[z] = v; ++z; }
      return true;
    }
    update(x);
    for (const RowEval& e : evals_)
      for (double d : e.grad) values[z++] = d;
    return true;
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool, Index, Index* iRow,
              Index* jCol, Number* values) override {
    if (values == nullptr) {
      for (size_t i = 0; i < h_entries_.size(); ++i) {
        iRow[i] = h_entries_[i].first;
        jCol[i] = h_entries_[i].second;
      }
      return true;
    }
    update(x);
    std::fill(values, values + h_entries_.size(), 0.0);
    cost_terms([&](int c, const auto& t, double w) {
      for (const auto& [si, ai] : t)
        for (const auto& [sj, aj] : t) {
          const int i = var_of(c, si), j = var_of(c, sj);
          if (i >= 0 && j >= 0 && i >= j && ai != 0.0 && aj != 0.0) values[h_at(i, j)] += 2.0 * obj_factor * w * ai * aj;
        }
    });
    for (size_t r = 0; r < rows_.size(); ++r) {
      const auto& vars = rows_[r].vars;
      for (const auto& [w, v] : evals_[r].gn)
        for (size_t a = 0; a < vars.size(); ++a)
          for (size_t b = 0; b < vars.size(); ++b)
            if (vars[a] >= vars[b] && v[a] != 0.0 && v[b] != 0.0) values[h_at(vars[a], vars[b])] += lambda[r] * w * v[a] * v[b];
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    finish(status, x, obj, values_at(x));
  }

  TrajectoryValues values_at(const Number* x) const {
    TrajectoryValues v;
    for (int s = 1; s <= n_; ++s) {
      v.agent.emplace_back(x[xi(s)], x[xi(s) + 1]);
      v.yaws.push_back(x[yi(s)]);
    }
    for (int k = 0; k < pairs_; ++k) {
      v.grasps.emplace_back(x[gi(k)], x[gi(k) + 1]);
      v.places.emplace_back(x[pi(k)], x[pi(k) + 1]);
      v.place_yaws.push_back(x[ti(k)]);
    }
    return v;
  }

 private:
  [[nodiscard]] Index variables() const override { return n_vars(); }
  [[nodiscard]] Index rows() const override { return static_cast<Index>(rows_.size()); }
  // Variables: x_1..x_N (2 each), g_k, P_k (2 each), psi_1..psi_N, Theta_1..Theta_pairs.
  [[nodiscard]] Index n_vars() const { return static_cast<Index>(3 * n_ + 5 * pairs_); }
  [[nodiscard]] static Index xi(int s) { return static_cast<Index>(2 * (s - 1)); }
  [[nodiscard]] Index gi(int k) const { return static_cast<Index>(2 * n_ + 2 * k); }
  [[nodiscard]] Index pi(int k) const { return static_cast<Index>(2 * n_ + 2 * pairs_ + 2 * k); }
  [[nodiscard]] Index yi(int s) const { return static_cast<Index>(2 * n_ + 4 * pairs_ + s - 1); }
  [[nodiscard]] Index ti(int k) const { return static_cast<Index>(3 * n_ + 4 * pairs_ + k); }
  /// Variable of the resting object's yaw before pick k (Theta_{k-1}); -1 for the fixed start.
  [[nodiscard]] int rest_yaw_var(int k) const { return k == 0 ? -1 : static_cast<int>(ti(k - 1)); }

  [[nodiscard]] bool transit(int s) const { return phase_of_[static_cast<size_t>(s)] % 2 == 0; }
  [[nodiscard]] int pair_of(int s) const { return phase_of_[static_cast<size_t>(s)] / 2; }
  [[nodiscard]] Vec2 X(const Number* x, int s) const { return s >= 1 ? Vec2(x[xi(s)], x[xi(s) + 1]) : spec_.p_WA0; }
  [[nodiscard]] double Psi(const Number* x, int s) const { return s >= 1 ? x[yi(s)] : spec_.psi0; }
  [[nodiscard]] Vec2 G(const Number* x, int k) const { return {x[gi(k)], x[gi(k) + 1]}; }
  [[nodiscard]] Vec2 Rest(const Number* x, int k) const {
    return k == 0 ? spec_.p_WO0 : Vec2(x[pi(k - 1)], x[pi(k - 1) + 1]);
  }
  [[nodiscard]] double RestYaw(const Number* x, int k) const { return k == 0 ? spec_.theta0 : x[ti(k - 1)]; }

  void add_row(RowType type, int s, int k, int axis, double lo, double hi, std::initializer_list<int> vars) {
    Row r{type, s, k, axis, lo, hi, {}};
    for (int v : vars)
      if (v >= 0 && std::find(r.vars.begin(), r.vars.end(), v) == r.vars.end()) r.vars.push_back(v);
    rows_.push_back(std::move(r));
  }

  void build_rows() {
    const double c = cutoff_;
    const Rect o = problem_.scene->object_center_bounds().shrunk(1e-5);
    const int none = -1;
    for (int s = 1; s <= n_; ++s) {
      const int k = pair_of(s);
      const int x0 = static_cast<int>(xi(s)), x1 = x0 + 1;
      const int p0 = s > 1 ? static_cast<int>(xi(s - 1)) : none, p1 = s > 1 ? p0 + 1 : none;
      const int ys = static_cast<int>(yi(s)), yp = s > 1 ? static_cast<int>(yi(s - 1)) : none;
      const int g0 = static_cast<int>(gi(k)), g1 = g0 + 1;
      const int ypick = static_cast<int>(yi(pick_[static_cast<size_t>(k)]));
      const int th = rest_yaw_var(k);
      const double m = spec_.step_margins.empty() ? options_.margin_m
                                                  : std::min(spec_.step_margins[static_cast<size_t>(s - 1)], c);
      const double hinge_max = (c - m) * (c - m);
      const int yb = body_ ? ys : none;  // the agent's own yaw: only a body's distances depend on it
      add_row(RowType::kObsAgent, s, k, 0, -kInf, hinge_max, {x0, x1, yb});
      if (transit(s)) {
        const int r0 = k > 0 ? static_cast<int>(pi(k - 1)) : none, r1 = k > 0 ? r0 + 1 : none;
        if (last_[static_cast<size_t>(s)]) {
          const double touch = 0.5 * options_.touch_max_m;
          add_row(RowType::kTouch, s, k, 0, touch, touch, {x0, x1, r0, r1, th, yb});
          add_row(RowType::kPickEq, s, k, 0, 0.0, 0.0, {x0, g0, r0});
          add_row(RowType::kPickEq, s, k, 1, 0.0, 0.0, {x1, g1, r1});
        } else if (!last_[static_cast<size_t>(s + 1)]) {
          add_row(RowType::kAgentObject, s, k, 0, options_.object_clearance_m, kInf, {x0, x1, r0, r1, th, yb});
        }
      } else {
        add_row(RowType::kObsObject, s, k, 0, -kInf, hinge_max, {x0, x1, g0, g1, ys, ypick, th});
        if (spec_.object_midpoints)
          add_row(RowType::kObsObjectMid, s, k, 0, -kInf, hinge_max, {x0, x1, p0, p1, g0, g1, ys, yp, ypick, th});
        add_row(RowType::kObjBound, s, k, 0, o.lo.x(), o.hi.x(), {x0, g0, g1, ys, ypick});
        add_row(RowType::kObjBound, s, k, 1, o.lo.y(), o.hi.y(), {x1, g0, g1, ys, ypick});
        if (last_[static_cast<size_t>(s)]) {
          const int q0 = static_cast<int>(pi(k));
          add_row(RowType::kPlaceEq, s, k, 0, 0.0, 0.0, {x0, g0, g1, ys, ypick, q0});
          add_row(RowType::kPlaceEq, s, k, 1, 0.0, 0.0, {x1, g0, g1, ys, ypick, q0 + 1});
          add_row(RowType::kPlaceYaw, s, k, 0, 0.0, 0.0, {static_cast<int>(ti(k)), th, ys, ypick});
        }
      }
      if (last_[static_cast<size_t>(s)]) {
        add_row(RowType::kZeroVel, s, k, 0, 0.0, 0.0, {x0, p0});
        add_row(RowType::kZeroVel, s, k, 1, 0.0, 0.0, {x1, p1});
        add_row(RowType::kZeroVelYaw, s, k, 0, 0.0, 0.0, {ys, yp});
      }
      add_row(RowType::kStep, s, k, 0, -kInf, spec_.max_step * spec_.max_step, {x0, x1, p0, p1});
      add_row(RowType::kYawStep, s, k, 0, -kInf, max_yaw_step_ * max_yaw_step_, {ys, yp});
    }
    const double tol2 = options_.anchor_tol_m * options_.anchor_tol_m;
    for (int k = 0; k < pairs_; ++k)
      if (spec_.anchors[static_cast<size_t>(k)])
        add_row(RowType::kAnchor, 0, k, 0, -kInf, tol2, {static_cast<int>(gi(k)), static_cast<int>(gi(k)) + 1});
  }

  static long long key(Index i, Index j) { return (static_cast<long long>(i) << 32) | static_cast<long long>(j); }
  void add_entry(Index i, Index j) {
    if (i < j) std::swap(i, j);
    if (h_index_.emplace(key(i, j), static_cast<int>(h_entries_.size())).second) h_entries_.emplace_back(i, j);
  }
  [[nodiscard]] int h_at(Index i, Index j) const { return h_index_.at(key(std::max(i, j), std::min(i, j))); }
  void build_hessian_structure() {
    cost_terms([&](int c, const auto& t, double) {
      for (const auto& [si, ai] : t)
        for (const auto& [sj, aj] : t)
          if (const int i = var_of(c, si), j = var_of(c, sj); i >= 0 && j >= 0 && ai != 0.0 && aj != 0.0) add_entry(i, j);
    });
    for (const Row& r : rows_)
      for (int a : r.vars)
        for (int b : r.vars) add_entry(a, b);
  }

  /// Accumulates a gradient over a row's variables (a variable -1 is fixed: left out).
  struct Grad {
    const std::vector<int>& vars;
    std::vector<double> v;
    explicit Grad(const std::vector<int>& vs) : vars(vs), v(vs.size(), 0.0) {}
    void add(int var, double d) {
      if (var < 0) return;
      const auto it = std::find(vars.begin(), vars.end(), var);
      v[static_cast<size_t>(it - vars.begin())] += d;
    }
    void add2(Index var, const Vec2& d) { add(static_cast<int>(var), d.x()); add(static_cast<int>(var) + 1, d.y()); }
  };

  /// The carried object of pair k with the agent at p, yaw psi: its pose and R(psi - psi_pick) g.
  struct Carried {
    Pose2 X;
    Vec2 Rg;
    Eigen::Matrix2d R;
  };
  [[nodiscard]] Carried carried(const Number* x, int k, const Vec2& p, double psi) const {
    const double a = psi - Psi(x, pick_[static_cast<size_t>(k)]);
    const Eigen::Matrix2d R = rot(a);
    const Vec2 Rg = R * G(x, k);
    const Vec2 c = p - Rg;
    return {{c.x(), c.y(), RestYaw(x, k) + a}, Rg, R};
  }

  /// Obstacle hinge sum (c - d_i)^2 of the contacts within the cutoff (one per surface, as the 2-D
  /// mode), with each contact's gradient from `grad_of(contact, Grad&)`.
  template <class GradOf>
  void hinge(std::vector<Contact> contacts, const Row& r, RowEval& e, GradOf grad_of) const {
    for (const Contact& ct : hinge_contacts(std::move(contacts), cutoff_)) {
      const double gap = cutoff_ - ct.distance;
      Grad g(r.vars);
      grad_of(ct, g);
      e.value += gap * gap;
      for (size_t j = 0; j < g.v.size(); ++j) e.grad[j] += -2.0 * gap * g.v[j];
      e.gn.emplace_back(2.0, g.v);
    }
  }


  RowEval eval_row(const Row& r, const Number* x) const {
    const CollisionWorld& world = *problem_.world;
    RowEval e;
    e.grad.assign(r.vars.size(), 0.0);
    Grad g(r.vars);
    const int s = r.s, k = r.k;
    auto finish = [&] { e.grad = g.v; };
    switch (r.type) {
      case RowType::kObsAgent:
        if (body_) {  // the agent's body at its yaw: the yaw's gradient as the turned object's
          const Vec2 p = X(x, s);
          hinge(world.agent_contacts(Pose2{p.x(), p.y(), Psi(x, s)}, cutoff_), r, e, [&](const Contact& ct, Grad& gg) {
            gg.add2(xi(s), ct.normal);
            gg.add(static_cast<int>(yi(s)), turn_rate(ct, p));
          });
        } else {
          hinge(world.agent_contacts(X(x, s), cutoff_), r, e, [&](const Contact& ct, Grad& gg) { gg.add2(xi(s), ct.normal); });
        }
        break;
      case RowType::kObsObject: {
        const Carried c = carried(x, k, X(x, s), Psi(x, s));
        hinge(world.object_contacts(c.X, cutoff_), r, e, [&](const Contact& ct, Grad& gg) {
          const double turn = turn_rate(ct, X(x, s));
          gg.add2(xi(s), ct.normal);
          gg.add2(gi(k), -c.R.transpose() * ct.normal);
          gg.add(static_cast<int>(yi(s)), turn);
          gg.add(static_cast<int>(yi(pick_[static_cast<size_t>(k)])), -turn);
          gg.add(rest_yaw_var(k), turn_rate(ct, c.X.position()));
        });
        break;
      }
      case RowType::kObsObjectMid: {
        const Vec2 pm = 0.5 * (X(x, s) + X(x, s - 1));
        const Carried c = carried(x, k, pm, 0.5 * (Psi(x, s) + Psi(x, s - 1)));
        hinge(world.object_contacts(c.X, cutoff_), r, e, [&](const Contact& ct, Grad& gg) {
          const double turn = turn_rate(ct, pm);
          if (s > 1) gg.add2(xi(s - 1), 0.5 * ct.normal);
          gg.add2(xi(s), 0.5 * ct.normal);
          gg.add2(gi(k), -c.R.transpose() * ct.normal);
          gg.add(static_cast<int>(yi(s)), 0.5 * turn);
          if (s > 1) gg.add(static_cast<int>(yi(s - 1)), 0.5 * turn);
          gg.add(static_cast<int>(yi(pick_[static_cast<size_t>(k)])), -turn);
          gg.add(rest_yaw_var(k), turn_rate(ct, c.X.position()));
        });
        break;
      }
      case RowType::kAgentObject:
      case RowType::kTouch: {
        const Vec2 rest = Rest(x, k), p = X(x, s);
        const Pose2 X_WO{rest.x(), rest.y(), RestYaw(x, k)};
        const Contact ct = body_ ? world.agent_object(Pose2{p.x(), p.y(), Psi(x, s)}, X_WO) : world.agent_object(p, X_WO);
        e.value = ct.distance;
        g.add2(xi(s), ct.normal);
        if (body_) g.add(static_cast<int>(yi(s)), turn_rate(ct, p));
        if (k > 0) g.add2(pi(k - 1), -ct.normal);
        g.add(rest_yaw_var(k), -turn_rate(ct, rest));
        finish();
        break;
      }
      case RowType::kPickEq:
        e.value = (X(x, s) - G(x, k) - Rest(x, k))[r.axis];
        g.add(static_cast<int>(xi(s)) + r.axis, 1.0);
        g.add(static_cast<int>(gi(k)) + r.axis, -1.0);
        if (k > 0) g.add(static_cast<int>(pi(k - 1)) + r.axis, -1.0);
        finish();
        break;
      case RowType::kZeroVel:
        e.value = (X(x, s) - X(x, s - 1))[r.axis];
        g.add(static_cast<int>(xi(s)) + r.axis, 1.0);
        if (s > 1) g.add(static_cast<int>(xi(s - 1)) + r.axis, -1.0);
        finish();
        break;
      case RowType::kZeroVelYaw:
        e.value = Psi(x, s) - Psi(x, s - 1);
        g.add(static_cast<int>(yi(s)), 1.0);
        if (s > 1) g.add(static_cast<int>(yi(s - 1)), -1.0);
        finish();
        break;
      case RowType::kObjBound:
      case RowType::kPlaceEq: {
        const Carried c = carried(x, k, X(x, s), Psi(x, s));
        const Vec2 dc_da = -perp(c.Rg);  // d centre / d (psi_s - psi_pick)
        e.value = c.X.position()[r.axis];
        g.add(static_cast<int>(xi(s)) + r.axis, 1.0);
        g.add2(gi(k), -c.R.row(r.axis).transpose());
        g.add(static_cast<int>(yi(s)), dc_da[r.axis]);
        g.add(static_cast<int>(yi(pick_[static_cast<size_t>(k)])), -dc_da[r.axis]);
        if (r.type == RowType::kPlaceEq) {
          e.value -= x[pi(k) + r.axis];
          g.add(static_cast<int>(pi(k)) + r.axis, -1.0);
        }
        finish();
        break;
      }
      case RowType::kPlaceYaw:
        e.value = x[ti(k)] - RestYaw(x, k) - (Psi(x, s) - Psi(x, pick_[static_cast<size_t>(k)]));
        g.add(static_cast<int>(ti(k)), 1.0);
        g.add(rest_yaw_var(k), -1.0);
        g.add(static_cast<int>(yi(s)), -1.0);
        g.add(static_cast<int>(yi(pick_[static_cast<size_t>(k)])), 1.0);
        finish();
        break;
      case RowType::kStep: {
        const Vec2 d = X(x, s) - X(x, s - 1);
        e.value = d.squaredNorm();
        g.add2(xi(s), 2.0 * d);
        if (s > 1) g.add2(xi(s - 1), -2.0 * d);
        finish();
        for (int a = 0; a < 2; ++a) {
          Grad v(r.vars);
          v.add(static_cast<int>(xi(s)) + a, 1.0);
          if (s > 1) v.add(static_cast<int>(xi(s - 1)) + a, -1.0);
          e.gn.emplace_back(2.0, v.v);
        }
        break;
      }
      case RowType::kYawStep: {
        const double d = Psi(x, s) - Psi(x, s - 1);
        e.value = d * d;
        g.add(static_cast<int>(yi(s)), 2.0 * d);
        if (s > 1) g.add(static_cast<int>(yi(s - 1)), -2.0 * d);
        finish();
        Grad v(r.vars);
        v.add(static_cast<int>(yi(s)), 1.0);
        if (s > 1) v.add(static_cast<int>(yi(s - 1)), -1.0);
        e.gn.emplace_back(2.0, v.v);
        break;
      }
      case RowType::kAnchor: {
        const Vec2 d = G(x, k) - *spec_.anchors[static_cast<size_t>(k)];
        e.value = d.squaredNorm();
        g.add2(gi(k), 2.0 * d);
        finish();
        for (int a = 0; a < 2; ++a) {
          Grad v(r.vars);
          v.add(static_cast<int>(gi(k)) + a, 1.0);
          e.gn.emplace_back(2.0, v.v);
        }
        break;
      }
    }
    return e;
  }

  void update(const Number* x) {
    const size_t n = static_cast<size_t>(n_vars());
    if (cached_.size() == n && std::equal(cached_.begin(), cached_.end(), x)) return;
    cached_.assign(x, x + n);
    evals_.resize(rows_.size());
    for (size_t i = 0; i < rows_.size(); ++i) evals_[i] = eval_row(rows_[i], x);
  }

  const Problem& problem_;
  const SkeletonSpec& spec_;
  const TrajectoryValues& guess_;
  const NlpOptions& options_;
  YawJoint joint_;
  bool body_ = false;  ///< the agent is not one disc: its distances depend on its yaw (AgentModel::body)
  int n_ = 0, pairs_ = 0;
  double cutoff_ = 0.0, grasp_reach_ = 1.0, max_yaw_step_ = 0.1;
  std::vector<int> phase_of_, pick_;
  std::vector<bool> last_;
  std::vector<Row> rows_;
  std::vector<RowEval> evals_;
  std::vector<double> cached_;
  std::vector<std::pair<Index, Index>> h_entries_;
  std::unordered_map<long long, int> h_index_;
};

void check_yaw_input(const Problem& problem, const SkeletonSpec& spec, const TrajectoryValues& values) {
  if (!problem.scene->agent.yaw)
    throw InputError("nlp: yaw mode: the scene's agent has no yaw joint; give a guess without yaws");
  if (spec.keyframes || spec.window_last > 0)
    throw InputError("nlp: yaw mode: keyframes and window mode are not supported; solve the full trajectory");
  if (values.yaws.size() != static_cast<size_t>(spec.total_steps()) ||
      values.place_yaws.size() != static_cast<size_t>(spec.pairs()))
    throw InputError("nlp: yaw mode: the guess needs one yaw per step and one place yaw per pair");
  if (!spec.place_yaws.empty() && spec.place_yaws.size() != static_cast<size_t>(spec.pairs()))
    throw InputError("nlp: yaw mode: place_yaws needs one range per pair (or none)");
}

}  // namespace

double max_yaw_step(const Problem& problem, double max_step) {
  const double rc = circumradius(problem.scene->object.shape);
  return max_step / (2.0 * rc + problem.scene->agent.radius + 0.05);  // grasp reach (see YawTnlp) + rc
}

double yaw_max_violation(const Problem& problem, const SkeletonSpec& spec, const TrajectoryValues& values,
                         const NlpOptions& options) {
  check_yaw_input(problem, spec, values);
  YawTnlp tnlp(problem, spec, values, options, Deadline::max());
  return tnlp.guess_violation();
}

TrajectoryResult solve_yaw_trajectory(const Problem& problem, const SkeletonSpec& spec, const TrajectoryValues& guess,
                                      const NlpOptions& options, Deadline deadline, const SolveDebug& debug) {
  check_yaw_input(problem, spec, guess);
  if (std::chrono::steady_clock::now() >= deadline) {
    TrajectoryResult fail;
    fail.values = guess;
    fail.status = "deadline";
    return fail;
  }
  return run_tnlp(new YawTnlp(problem, spec, guess, options, deadline), spec, guess, options, debug);
}

}  // namespace regrasp::nlp
