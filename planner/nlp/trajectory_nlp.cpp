/// \file The trajectory NLP as an Ipopt TNLP (see trajectory_nlp.h for the formulation).
#include "nlp/trajectory_nlp.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>

#include <coin/IpTNLP.hpp>

#include "core/error.h"
#include "nlp/obstacle_hinges.h"
#include "nlp/tnlp_base.h"

namespace regrasp::nlp {
namespace {

using Ipopt::Index;
using Ipopt::Number;

using namespace tnlp;  // kInf, kFeasTol, kCostScale, kLengthWeight, kBand (shared with the yaw mode)

enum class RowType { kObsAgent, kObsObject, kObsObjectMid, kAgentObject, kTouch, kPickEq, kZeroVel, kPlaceEq,
                     kObjBound, kStep, kAnchor };

struct Row {
  RowType type;
  int s = 0;     // step 1..N (0 if none)
  int k = 0;     // pair
  int axis = 0;  // 0 = x, 1 = y for the scalar rows; the side (0..3) of an obstacle hinge row
  double lo = 0.0, hi = 0.0;
};


/// Distances of one step at the current point.
struct StepEval {
  Hinges agent;                  // obstacle hinges of the agent (per side; [0] only without sides)
  Hinges object;                 // ... of the carried object (transfer steps)
  Hinges mid;                    // ... of the carried object half way from step s - 1
  double d_ao = 0.0;             // agent - resting object distance (transit steps)
  Vec2 n_ao{0.0, 0.0};           // its gradient w.r.t. the agent position
  Eigen::Matrix2d hess_ao = Eigen::Matrix2d::Zero();    // Hessian of d_ao (pick steps only)
};

class TrajectoryTnlp final : public TnlpBase {
 public:
  TrajectoryTnlp(const Problem& problem, const SkeletonSpec& spec, const TrajectoryValues& guess,
                 const NlpOptions& options, Deadline deadline)
      : TnlpBase(deadline), problem_(problem), spec_(spec), guess_(guess), options_(options) {
    n_steps_ = spec.total_steps();
    pairs_ = spec.pairs();
    StepLayout layout(spec);
    phase_of_ = std::move(layout.phase_of);
    last_of_phase_ = std::move(layout.last_of_phase);
    cutoff_ = options.margin_m + kBand;
    sides_ = options.sided_hinges ? kMaxSides : 1;
    build_rows();
    if (windowed()) drop_fixed_rows();
    if (options.hessian == NlpOptions::Hessian::kGaussNewton) build_hessian_structure();
    eval_.resize(n_steps_ + 1);
  }


  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = n_vars();
    m = static_cast<Index>(rows_.size());
    nnz_jac = 0;
    for (const auto& row : rows_) nnz_jac += static_cast<Index>(row_vars(row).size());
    nnz_h = static_cast<Index>(h_entries_.size());
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    position_bounds(*problem_.scene, spec_, grasp_reach_, x_l, x_u);
    for (Index i = 0; i < n; ++i)
      if (x_l[i] > x_u[i]) x_u[i] = x_l[i];  // empty region: infeasible, reported by the check
    if (windowed()) {  // everything outside the window stays at the initial guess
      std::vector<Number> x0(static_cast<size_t>(n));
      (void)get_starting_point(n, true, x0.data(), false, nullptr, nullptr, m, false, nullptr);
      for (Index i = 0; i < n; ++i)
        if (!free_var(i)) x_l[i] = x_u[i] = x0[static_cast<size_t>(i)];
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = rows_[static_cast<size_t>(i)].lo;
      g_u[i] = rows_[static_cast<size_t>(i)].hi;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (int s = 1; s <= n_steps_; ++s) set2(x, xi(s), guess_.agent[static_cast<size_t>(s - 1)]);
    for (int k = 0; k < pairs_; ++k) {
      set2(x, gi(k), guess_.grasps[static_cast<size_t>(k)]);
      set2(x, pi(k), guess_.places[static_cast<size_t>(k)]);
    }
    (void)n;
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = 0.0;
    for (int s = 1; s <= n_steps_; ++s) {
      const Vec2 v = X(x, s) - X(x, s - 1);
      if (spec_.keyframes) { f += v.squaredNorm(); continue; }
      const Vec2 acc = X(x, s) - 2.0 * X(x, s - 1) + X(x, s - 2);
      f += kCostScale * (acc.squaredNorm() + kLengthWeight * v.squaredNorm());
    }
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    std::fill(grad, grad + n, 0.0);
    auto add = [&](int s, const Vec2& v) {
      if (s >= 1) { grad[xi(s)] += v.x(); grad[xi(s) + 1] += v.y(); }
    };
    for (int s = 1; s <= n_steps_; ++s) {
      const Vec2 v = X(x, s) - X(x, s - 1);
      if (spec_.keyframes) { add(s, 2.0 * v); add(s - 1, -2.0 * v); continue; }
      const Vec2 acc = X(x, s) - 2.0 * X(x, s - 1) + X(x, s - 2);
      const Vec2 ga = 2.0 * kCostScale * acc, gv = 2.0 * kCostScale * kLengthWeight * v;
      add(s, ga + gv);
      add(s - 1, -2.0 * ga - gv);
      add(s - 2, ga);
    }
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    update(x);
    for (Index i = 0; i < m; ++i) g[i] = row_value(rows_[static_cast<size_t>(i)], x);
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    Index z = 0;
    if (values == nullptr) {
      for (size_t i = 0; i < rows_.size(); ++i)
        for (int var : row_vars(rows_[i])) { iRow[z] = static_cast<Index>(i); jCol[z] = var; ++z; }
      return true;
    }
    update(x);
    for (const auto& row : rows_) z = row_jacobian(row, x, values, z);
    return true;
  }

  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index, Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {
      for (size_t i = 0; i < h_entries_.size(); ++i) {
        iRow[i] = h_entries_[i].first;
        jCol[i] = h_entries_[i].second;
      }
      return true;
    }
    update(x);
    h_values_ = values;
    std::fill(values, values + h_entries_.size(), 0.0);
    const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
    // Cost: exact (quadratic). Each term w |sum_i c_i x_{s_i}|^2 adds 2 w c_i c_j I.
    auto quad = [&](std::initializer_list<std::pair<int, double>> terms, double w) {
      for (const auto& [si, ci] : terms)
        for (const auto& [sj, cj] : terms)
          if (si >= 1 && sj >= 1 && si >= sj) add_block(xi(si), xi(sj), 2.0 * w * ci * cj * I, si == sj);
    };
    for (int s = 1; s <= n_steps_; ++s) {
      if (spec_.keyframes) { quad({{s, 1.0}, {s - 1, -1.0}}, obj_factor); continue; }
      quad({{s, 1.0}, {s - 1, -2.0}, {s - 2, 1.0}}, obj_factor * kCostScale);
      quad({{s, 1.0}, {s - 1, -1.0}}, obj_factor * kCostScale * kLengthWeight);
    }
    // Constraints: exact for the quadratic rows, Gauss-Newton for the obstacle hinges (the curvature
    // of the signed distances is dropped), zero for the distance rows and the linear rows.
    for (size_t i = 0; i < rows_.size(); ++i) {
      const Row& r = rows_[i];
      const double l = lambda[i];
      const StepEval& e = eval_[static_cast<size_t>(r.s)];
      switch (r.type) {
        case RowType::kObsAgent: add_block(xi(r.s), xi(r.s), l * e.agent[r.axis].gn, true); break;
        case RowType::kObsObject: {
          const Eigen::Matrix2d& gn = e.object[r.axis].gn;
          add_block(xi(r.s), xi(r.s), l * gn, true);
          add_block(gi(r.k), gi(r.k), l * gn, true);
          add_block(gi(r.k), xi(r.s), -l * gn, false);
          break;
        }
        case RowType::kObsObjectMid: {  // object at (x_s + x_{s-1}) / 2 - g
          const Eigen::Matrix2d M = l * e.mid[r.axis].gn;
          add_block(xi(r.s), xi(r.s), 0.25 * M, true);
          add_block(xi(r.s - 1), xi(r.s - 1), 0.25 * M, true);
          add_block(xi(r.s), xi(r.s - 1), 0.25 * M, false);
          add_block(gi(r.k), gi(r.k), M, true);
          add_block(gi(r.k), xi(r.s), -0.5 * M, false);
          add_block(gi(r.k), xi(r.s - 1), -0.5 * M, false);
          break;
        }
        case RowType::kStep:
          add_block(xi(r.s), xi(r.s), 2.0 * l * I, true);
          if (r.s > 1) {
            add_block(xi(r.s - 1), xi(r.s - 1), 2.0 * l * I, true);
            add_block(xi(r.s), xi(r.s - 1), -2.0 * l * I, false);
          }
          break;
        case RowType::kAnchor: add_block(gi(r.k), gi(r.k), 2.0 * l * I, true); break;
        case RowType::kTouch:  // curvature of the object boundary, so Newton steps follow it
          add_block(xi(r.s), xi(r.s), l * e.hess_ao, true);
          if (r.k > 0) {
            add_block(pi(r.k - 1), pi(r.k - 1), l * e.hess_ao, true);
            add_block(pi(r.k - 1), xi(r.s), -l * e.hess_ao, false);
          }
          break;
        default: break;
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    TrajectoryValues v;
    v.agent.resize(static_cast<size_t>(n_steps_));
    for (int s = 1; s <= n_steps_; ++s) v.agent[static_cast<size_t>(s - 1)] = X(x, s);
    v.grasps.resize(static_cast<size_t>(pairs_));
    v.places.resize(static_cast<size_t>(pairs_));
    for (int k = 0; k < pairs_; ++k) {
      v.grasps[static_cast<size_t>(k)] = Vec2(x[gi(k)], x[gi(k) + 1]);
      v.places[static_cast<size_t>(k)] = Vec2(x[pi(k)], x[pi(k) + 1]);
    }
    finish(status, x, obj, std::move(v));
  }

 private:
  [[nodiscard]] bool windowed() const { return spec_.window_last > 0; }
  /// False for the variables window mode keeps at the guess.
  [[nodiscard]] bool free_var(Index i) const {
    if (!windowed()) return true;
    if (i >= 2 * n_steps_) return false;  // grasps and placements
    const int s = static_cast<int>(i / 2) + 1;
    return s >= spec_.window_first && s <= spec_.window_last;
  }
  /// Window mode: leaves out the rows that depend on fixed variables only (constants here).
  void drop_fixed_rows() {
    std::vector<Row> kept;
    for (const auto& r : rows_) {
      const auto vars = row_vars(r);
      if (std::any_of(vars.begin(), vars.end(), [&](int v) { return free_var(v); })) kept.push_back(r);
    }
    rows_ = std::move(kept);
  }

  [[nodiscard]] Index variables() const override { return n_vars(); }
  [[nodiscard]] Index rows() const override { return static_cast<Index>(rows_.size()); }
  [[nodiscard]] Index n_vars() const { return static_cast<Index>(2 * n_steps_ + 4 * pairs_); }
  [[nodiscard]] static Index xi(int s) { return static_cast<Index>(2 * (s - 1)); }
  [[nodiscard]] Index gi(int k) const { return static_cast<Index>(2 * n_steps_ + 2 * k); }
  [[nodiscard]] Index pi(int k) const { return static_cast<Index>(2 * n_steps_ + 2 * pairs_ + 2 * k); }
  static void set2(Number* x, Index i, const Vec2& v) { x[i] = v.x(); x[i + 1] = v.y(); }
  /// Agent position at step s (s <= 0: the fixed start).
  [[nodiscard]] Vec2 X(const Number* x, int s) const {
    return s >= 1 ? Vec2(x[xi(s)], x[xi(s) + 1]) : spec_.p_WA0;
  }
  [[nodiscard]] Vec2 G(const Number* x, int k) const { return {x[gi(k)], x[gi(k) + 1]}; }
  /// The resting object during the transit of pair k: the start or the previous placement.
  [[nodiscard]] Vec2 R(const Number* x, int k) const {
    return k == 0 ? spec_.p_WO0 : Vec2(x[pi(k - 1)], x[pi(k - 1) + 1]);
  }
  [[nodiscard]] bool transit(int s) const { return phase_of_[static_cast<size_t>(s)] % 2 == 0; }
  [[nodiscard]] int pair_of(int s) const { return phase_of_[static_cast<size_t>(s)] / 2; }

  void build_rows() {
    const double c = cutoff_;
    const Rect o = problem_.scene->object_center_bounds().shrunk(1e-5);
    const Scene& scene = *problem_.scene;
    grasp_reach_ = circumradius(scene.object.shape) + scene.agent.radius + 0.05;
    for (int s = 1; s <= n_steps_; ++s) {
      const int k = pair_of(s);
      const bool last = last_of_phase_[static_cast<size_t>(s)];
      const double m = spec_.step_margins.empty() ? options_.margin_m
                                                  : std::min(spec_.step_margins[static_cast<size_t>(s - 1)], c);
      const double hinge_max = (c - m) * (c - m);
      for (int side = 0; side < sides_; ++side) rows_.push_back({RowType::kObsAgent, s, k, side, -kInf, hinge_max});
      if (transit(s)) {
        if (last) {
          // Touch as an equality in the middle of [0, touch_max]: a thin band of two inequalities
          // makes the interior point crawl along the object boundary.
          rows_.push_back({RowType::kTouch, s, k, 0, 0.5 * options_.touch_max_m, 0.5 * options_.touch_max_m});
          for (int d = 0; d < 2; ++d) rows_.push_back({RowType::kPickEq, s, k, d, 0.0, 0.0});
        } else if (spec_.keyframes || !last_of_phase_[static_cast<size_t>(s + 1)]) {
          // (The hold step before the pick equals the pick: no row for it.)
          rows_.push_back({RowType::kAgentObject, s, k, 0, options_.object_clearance_m, kInf});
        }
      } else {
        for (int side = 0; side < sides_; ++side) rows_.push_back({RowType::kObsObject, s, k, side, -kInf, hinge_max});
        if (spec_.object_midpoints && !spec_.keyframes)
          for (int side = 0; side < sides_; ++side)
            rows_.push_back({RowType::kObsObjectMid, s, k, side, -kInf, hinge_max});
        for (int d = 0; d < 2; ++d)
          rows_.push_back({RowType::kObjBound, s, k, d, d == 0 ? o.lo.x() : o.lo.y(),
                           d == 0 ? o.hi.x() : o.hi.y()});
        if (last)
          for (int d = 0; d < 2; ++d) rows_.push_back({RowType::kPlaceEq, s, k, d, 0.0, 0.0});
      }
      if (!spec_.keyframes) {
        if (last)
          for (int d = 0; d < 2; ++d) rows_.push_back({RowType::kZeroVel, s, k, d, 0.0, 0.0});
        rows_.push_back({RowType::kStep, s, k, 0, -kInf, spec_.max_step * spec_.max_step});
      }
    }
    const double tol2 = options_.anchor_tol_m * options_.anchor_tol_m;
    for (int k = 0; k < pairs_; ++k)
      if (spec_.anchors[static_cast<size_t>(k)])
        rows_.push_back({RowType::kAnchor, 0, k, 0, -kInf, tol2});
  }

  /// Variables a row depends on, in the order row_jacobian writes them.
  [[nodiscard]] std::vector<int> row_vars(const Row& r) const {
    std::vector<int> v;
    auto push2 = [&](Index i) { v.push_back(static_cast<int>(i)); v.push_back(static_cast<int>(i + 1)); };
    switch (r.type) {
      case RowType::kObsAgent: push2(xi(r.s)); break;
      case RowType::kObsObject: push2(xi(r.s)); push2(gi(r.k)); break;
      case RowType::kObsObjectMid: push2(xi(r.s)); push2(xi(r.s - 1)); push2(gi(r.k)); break;
      case RowType::kAgentObject:
      case RowType::kTouch:
        push2(xi(r.s));
        if (r.k > 0) push2(pi(r.k - 1));
        break;
      case RowType::kPickEq:
        v.push_back(static_cast<int>(xi(r.s)) + r.axis);
        v.push_back(static_cast<int>(gi(r.k)) + r.axis);
        if (r.k > 0) v.push_back(static_cast<int>(pi(r.k - 1)) + r.axis);
        break;
      case RowType::kZeroVel:
        v.push_back(static_cast<int>(xi(r.s)) + r.axis);
        if (r.s > 1) v.push_back(static_cast<int>(xi(r.s - 1)) + r.axis);
        break;
      case RowType::kPlaceEq:
        v.push_back(static_cast<int>(xi(r.s)) + r.axis);
        v.push_back(static_cast<int>(gi(r.k)) + r.axis);
        v.push_back(static_cast<int>(pi(r.k)) + r.axis);
        break;
      case RowType::kObjBound:
        v.push_back(static_cast<int>(xi(r.s)) + r.axis);
        v.push_back(static_cast<int>(gi(r.k)) + r.axis);
        break;
      case RowType::kStep:
        push2(xi(r.s));
        if (r.s > 1) push2(xi(r.s - 1));
        break;
      case RowType::kAnchor: push2(gi(r.k)); break;
    }
    return v;
  }

  [[nodiscard]] double row_value(const Row& r, const Number* x) const {
    const StepEval& e = eval_[static_cast<size_t>(r.s)];
    switch (r.type) {
      case RowType::kObsAgent: return e.agent[r.axis].h;
      case RowType::kObsObject: return e.object[r.axis].h;
      case RowType::kObsObjectMid: return e.mid[r.axis].h;
      case RowType::kAgentObject:
      case RowType::kTouch: return e.d_ao;
      case RowType::kPickEq: return (X(x, r.s) - G(x, r.k) - R(x, r.k))[r.axis];
      case RowType::kZeroVel: return (X(x, r.s) - X(x, r.s - 1))[r.axis];
      case RowType::kPlaceEq: return X(x, r.s)[r.axis] - G(x, r.k)[r.axis] - x[pi(r.k) + r.axis];
      case RowType::kObjBound: return (X(x, r.s) - G(x, r.k))[r.axis];
      case RowType::kStep: return (X(x, r.s) - X(x, r.s - 1)).squaredNorm();
      case RowType::kAnchor: return (G(x, r.k) - *spec_.anchors[static_cast<size_t>(r.k)]).squaredNorm();
    }
    return 0.0;
  }

  Index row_jacobian(const Row& r, const Number* x, Number* out, Index z) const {
    const StepEval& e = eval_[static_cast<size_t>(r.s)];
    auto put2 = [&](const Vec2& v) { out[z++] = v.x(); out[z++] = v.y(); };
    switch (r.type) {
      case RowType::kObsAgent: put2(e.agent[r.axis].dh); break;
      case RowType::kObsObject: put2(e.object[r.axis].dh); put2(-e.object[r.axis].dh); break;
      case RowType::kObsObjectMid: {
        const Vec2& dh = e.mid[r.axis].dh;
        put2(0.5 * dh); put2(0.5 * dh); put2(-dh);
        break;
      }
      case RowType::kAgentObject:
      case RowType::kTouch:
        put2(e.n_ao);
        if (r.k > 0) put2(-e.n_ao);
        break;
      case RowType::kPickEq:
        out[z++] = 1.0; out[z++] = -1.0;
        if (r.k > 0) out[z++] = -1.0;
        break;
      case RowType::kZeroVel:
        out[z++] = 1.0;
        if (r.s > 1) out[z++] = -1.0;
        break;
      case RowType::kPlaceEq: out[z++] = 1.0; out[z++] = -1.0; out[z++] = -1.0; break;
      case RowType::kObjBound: out[z++] = 1.0; out[z++] = -1.0; break;
      case RowType::kStep: {
        const Vec2 d = 2.0 * (X(x, r.s) - X(x, r.s - 1));
        put2(d);
        if (r.s > 1) put2(-d);
        break;
      }
      case RowType::kAnchor: put2(2.0 * (G(x, r.k) - *spec_.anchors[static_cast<size_t>(r.k)])); break;
    }
    return z;
  }

  static long long key(Index i, Index j) { return (static_cast<long long>(i) << 32) | static_cast<long long>(j); }
  void add_entry(Index i, Index j) {
    if (i < j) std::swap(i, j);
    if (h_index_.emplace(key(i, j), static_cast<int>(h_entries_.size())).second) h_entries_.emplace_back(i, j);
  }
  /// Lower-triangle Hessian structure: 2x2 blocks (x_s, x_s), (x_s, x_{s-1}), (x_s, x_{s-2}), and for
  /// transfer steps (g_k, x_s), (g_k, g_k).
  void build_hessian_structure() {
    auto block = [&](Index I, Index J) {
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) add_entry(I + a, J + b);
    };
    for (int s = 1; s <= n_steps_; ++s) {
      block(xi(s), xi(s));
      if (s > 1) block(xi(s), xi(s - 1));
      if (s > 2) block(xi(s), xi(s - 2));
      if (!transit(s)) {
        block(gi(pair_of(s)), xi(s));
        block(gi(pair_of(s)), gi(pair_of(s)));
        if (s > 1) block(gi(pair_of(s)), xi(s - 1));
      }
    }
    for (int k = 0; k < pairs_; ++k) block(gi(k), gi(k));
    for (const auto& r : rows_)
      if (r.type == RowType::kTouch && r.k > 0) { block(pi(r.k - 1), pi(r.k - 1)); block(pi(r.k - 1), xi(r.s)); }
  }
  /// Adds the 2x2 block M at (I, J) (I >= J; `diagonal`: I == J, lower triangle only).
  void add_block(Index I, Index J, const Eigen::Matrix2d& M, bool diagonal) {
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) {
        if (diagonal && b > a) continue;
        Index i = I + a, j = J + b;
        if (i < j) std::swap(i, j);
        h_values_[h_index_.at(key(i, j))] += M(a, b);
      }
  }

  /// The obstacle hinge rows of one body at this step (obstacle_hinges.h).
  void hinge(std::vector<Contact> contacts, Hinges& out) const {
    out = obstacle_hinges(std::move(contacts), cutoff_, sides_);
  }

  /// Runs the collision queries of every step at x (once per new point).
  void update(const Number* x) {
    const size_t n = static_cast<size_t>(n_vars());
    if (cached_.size() == n && std::equal(cached_.begin(), cached_.end(), x)) return;
    cached_.assign(x, x + n);
    const CollisionWorld& world = *problem_.world;
    // Window mode: only the steps that rows are left for (the window and the step after it).
    const int first = windowed() ? std::max(1, spec_.window_first) : 1;
    const int last = windowed() ? std::min(n_steps_, spec_.window_last + 1) : n_steps_;
    for (int s = first; s <= last; ++s) {
      StepEval& e = eval_[static_cast<size_t>(s)];
      const Vec2 p = X(x, s);
      hinge(world.agent_contacts(p, cutoff_), e.agent);
      const int k = pair_of(s);
      if (transit(s)) {
        const Contact ao = world.agent_object(p, R(x, k));
        e.d_ao = ao.distance;
        e.n_ao = ao.normal;
        if (last_of_phase_[static_cast<size_t>(s)] && !h_entries_.empty()) {
          // Hessian of the touch distance by forward differences of its gradient (2 queries).
          constexpr double h = 1e-6;
          for (int d = 0; d < 2; ++d)
            e.hess_ao.col(d) = (world.agent_object(p + h * Vec2::Unit(d), R(x, k)).normal - ao.normal) / h;
          e.hess_ao = 0.5 * (e.hess_ao + e.hess_ao.transpose()).eval();
        }
      } else {
        hinge(world.object_contacts(p - G(x, k), cutoff_), e.object);
        if (spec_.object_midpoints && !spec_.keyframes)
          hinge(world.object_contacts(0.5 * (p + X(x, s - 1)) - G(x, k), cutoff_), e.mid);
      }
    }
  }

  const Problem& problem_;
  const SkeletonSpec& spec_;
  const TrajectoryValues& guess_;
  const NlpOptions& options_;
  int n_steps_ = 0;
  int pairs_ = 0;
  double cutoff_ = 0.0;
  int sides_ = 1;  ///< obstacle rows per body and step (NlpOptions::sided_hinges: kMaxSides)
  double grasp_reach_ = 1.0;
  std::vector<int> phase_of_;
  std::vector<bool> last_of_phase_;
  std::vector<Row> rows_;
  std::vector<StepEval> eval_;
  std::vector<double> cached_;
  std::vector<std::pair<Index, Index>> h_entries_;
  std::unordered_map<long long, int> h_index_;
  Number* h_values_ = nullptr;
};

}  // namespace

double max_violation(const Problem& problem, const SkeletonSpec& spec, const TrajectoryValues& values,
                     const NlpOptions& options) {
  if (!values.yaws.empty()) return yaw_max_violation(problem, spec, values, options);
  SkeletonSpec full = spec;
  full.window_first = full.window_last = 0;
  TrajectoryTnlp tnlp(problem, full, values, options, Deadline::max());
  return tnlp.guess_violation();
}

TrajectoryResult solve_trajectory(const Problem& problem, const SkeletonSpec& spec,
                                  const TrajectoryValues& guess, const NlpOptions& options,
                                  Deadline deadline, const SolveDebug& debug) {
  if (problem.scene == nullptr || problem.world == nullptr)
    throw InputError("nlp: Problem: scene and world must be set; pass the loaded scene and its world");
  if (spec.pairs() < 1 || spec.steps.size() != static_cast<size_t>(2 * spec.pairs()) ||
      spec.anchors.size() != spec.place_regions.size())
    throw InputError("nlp: skeleton: need 2 phases and one anchor entry per pick/place pair");
  for (int s : spec.steps)
    if (s < (spec.keyframes ? 1 : 2))
      throw InputError("nlp: skeleton: steps per phase must be >= 2 (>= 1 for keyframes)");
  if (!spec.step_margins.empty() && spec.step_margins.size() != static_cast<size_t>(spec.total_steps()))
    throw InputError("nlp: skeleton: step_margins needs one entry per step (or none)");
  if (guess.agent.size() != static_cast<size_t>(spec.total_steps()) ||
      guess.grasps.size() != static_cast<size_t>(spec.pairs()) ||
      guess.places.size() != static_cast<size_t>(spec.pairs()))
    throw InputError("nlp: initial guess: sizes do not match the skeleton");

  if (!guess.yaws.empty()) return solve_yaw_trajectory(problem, spec, guess, options, deadline, debug);
  TrajectoryResult fail;
  if (std::chrono::steady_clock::now() >= deadline) {
    fail.status = "deadline";
    fail.values = guess;
    return fail;
  }
  return run_tnlp(new TrajectoryTnlp(problem, spec, guess, options, deadline), spec, guess, options, debug);
}

}  // namespace regrasp::nlp
