/// \file What the 2-D and yaw-mode trajectory NLPs share (tnlp_base.h): the skeleton's step
/// counts, Ipopt's options, the variable bounds, the TNLP base (deadline, independent check, result)
/// and the solve with its seed fallback.
#include "nlp/tnlp_base.h"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>

#include "core/error.h"

namespace regrasp::nlp {

using Ipopt::Index;
using Ipopt::Number;
using namespace tnlp;  // kInf, kFeasTol

int SkeletonSpec::total_steps() const {
  int n = 0;
  for (int s : steps) n += s;
  return n;
}

bool SkeletonSpec::ends_phase(int s) const {
  int end = 0;
  for (int k : steps) {
    end += k;
    if (s <= end) return s >= end - 1;
  }
  return false;
}

void set_ipopt_options(Ipopt::OptionsList& opt, const SkeletonSpec& spec, const NlpOptions& options,
                       const SolveDebug& debug) {
  opt.SetIntegerValue("print_level", 0);
  opt.SetStringValue("sb", "yes");
  // Hessian: Gauss-Newton by default (exact for the quadratic cost, step and anchor rows; J^T J for
  // the obstacle hinges, whose exact Hessian would need the curvature of Bullet's signed distances,
  // which Bullet does not provide). Limited-memory (L-BFGS) needs no second derivatives at all but
  // converges far slower on these long, stiff trajectories.
  if (options.hessian == NlpOptions::Hessian::kLimitedMemory)
    opt.SetStringValue("hessian_approximation", "limited-memory");
  opt.SetIntegerValue("max_iter", debug.max_iterations >= 0 ? debug.max_iterations : options.max_iterations);
  // Long NLPs (the 20-30 m transfers of large mazes) get CPU time in proportion to their size.
  const int free_steps = spec.window_last > 0 ? spec.window_last - spec.window_first + 1 : spec.total_steps();
  const bool long_nlp = free_steps > options.long_nlp_steps;
  opt.SetNumericValue("max_cpu_time",
                      options.max_cpu_time_s * std::max(1.0, free_steps / double(options.long_nlp_steps)));
  opt.SetNumericValue("tol", 1e-4);
  opt.SetNumericValue("acceptable_tol", 1e-2);
  opt.SetIntegerValue("acceptable_iter", 5);
  opt.SetNumericValue("constr_viol_tol", 1e-5);
  opt.SetNumericValue("acceptable_constr_viol_tol", 1e-5);
  // Adaptive barrier with the probing (Mehrotra) oracle: on these warm-started, nearly feasible
  // trajectories it takes fewer and steadier iterations than the default quality-function oracle
  // (bench_nlp: 11-20 ms vs 16-30 ms CPU per solve; Cage-Small free grasp fails without it).
  // Long NLPs: the probing oracle's barrier parameter swings up to mu ~ 8 and the 1,800-step transfer
  // of a 24 m maze (generality dev maze 6) wandered off its feasible seed for 60+ iterations; the
  // monotone barrier from mu = 0.01 stays near the seed and converged in 38 (1.3 s CPU).
  if (long_nlp) {
    opt.SetStringValue("mu_strategy", "monotone");
    opt.SetNumericValue("mu_init", 0.01);
  } else {
    opt.SetStringValue("mu_strategy", "adaptive");
    opt.SetStringValue("mu_oracle", "probing");
  }
  // Small KKT systems: MUMPS' default 1000 % workspace over-allocates (page faults dominate); Ipopt
  // enlarges it on demand. AMD ordering suits the banded trajectory structure.
  opt.SetIntegerValue("mumps_mem_percent", 50);
  opt.SetIntegerValue("mumps_pivot_order", 0);
  if (debug.derivative_test) {
    opt.SetStringValue("derivative_test", "first-order");
    opt.SetNumericValue("derivative_test_perturbation", 1e-7);
    opt.SetNumericValue("derivative_test_tol", 1e-4);
    // At the given point: Ipopt perturbs it at random by up to 10 (default), which leaves the
    // obstacle bands the tests put their points in.
    opt.SetNumericValue("point_perturbation_radius", 0.0);
  }
  // Ipopt's own log, for a developer: SolveDebug::output_file, or with REGRASP_IPOPT_LOG=DIR one file
  // DIR/trajectory-NNNNN-<steps>.txt per solve (numbered in the order of the solves of a process).
  std::string log_file = debug.output_file;
  if (const char* dir = std::getenv("REGRASP_IPOPT_LOG"); log_file.empty() && dir != nullptr && *dir != '\0') {
    static std::atomic<int> solves{0};
    char name[64];
    std::snprintf(name, sizeof name, "trajectory-%05d-%d.txt", solves++, spec.total_steps());
    log_file = (std::filesystem::path(dir) / name).string();
  }
  if (!log_file.empty()) {
    opt.SetStringValue("output_file", log_file);
    opt.SetIntegerValue("file_print_level", 5);
  }
}

namespace {

std::string status_name(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS: return "success";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return "acceptable";
    case Ipopt::MAXITER_EXCEEDED: return "max_iter";
    case Ipopt::CPUTIME_EXCEEDED: return "max_cpu_time";
    case Ipopt::LOCAL_INFEASIBILITY: return "locally_infeasible";
    case Ipopt::USER_REQUESTED_STOP: return "stopped";
    case Ipopt::RESTORATION_FAILURE: return "restoration_failure";
    default: return "ipopt_status_" + std::to_string(static_cast<int>(s));
  }
}

}  // namespace

void position_bounds(const Scene& scene, const SkeletonSpec& spec, double grasp_reach, Number* x_l, Number* x_u) {
  const int n_steps = spec.total_steps(), pairs = spec.pairs();
  // Rectangles shrunk a little so that Ipopt's bound relaxation cannot leave them.
  const Rect a = scene.agent_center_bounds().shrunk(1e-5);
  for (int s = 0; s < n_steps; ++s) {
    x_l[2 * s] = a.lo.x(); x_u[2 * s] = a.hi.x();
    x_l[2 * s + 1] = a.lo.y(); x_u[2 * s + 1] = a.hi.y();
  }
  const Rect o = scene.object_center_bounds().shrunk(1e-5);
  for (int k = 0; k < pairs; ++k) {
    const int g = 2 * n_steps + 2 * k, p = 2 * n_steps + 2 * pairs + 2 * k;
    for (int d = 0; d < 2; ++d) { x_l[g + d] = -grasp_reach; x_u[g + d] = grasp_reach; }
    // Placements keep a little inside their region (up to 2 cm, a quarter of its size), so that
    // settling in the physics replay cannot leave it.
    const Rect& full = spec.place_regions[static_cast<size_t>(k)];
    const Rect r = full.shrunk(std::max(1e-4, std::min(0.02, 0.25 * full.size().minCoeff())));
    x_l[p] = std::max(r.lo.x(), o.lo.x()); x_u[p] = std::min(r.hi.x(), o.hi.x());
    x_l[p + 1] = std::max(r.lo.y(), o.lo.y()); x_u[p + 1] = std::min(r.hi.y(), o.hi.y());
  }
}

double TnlpBase::violation(const Number* x) {
  const Index n = variables(), m = rows();
  std::vector<Number> xl(static_cast<size_t>(n)), xu(static_cast<size_t>(n)), gl(static_cast<size_t>(m)),
      gu(static_cast<size_t>(m)), g(static_cast<size_t>(m));
  get_bounds_info(n, xl.data(), xu.data(), m, gl.data(), gu.data());
  double viol = 0.0;
  for (Index i = 0; i < n; ++i) viol = std::max({viol, xl[i] - x[i], x[i] - xu[i]});
  (void)eval_g(n, x, true, m, g.data());
  for (Index i = 0; i < m; ++i) viol = std::max({viol, gl[i] - g[i], g[i] - gu[i]});
  return viol;
}

std::vector<Number> TnlpBase::starting_point() {
  std::vector<Number> x(static_cast<size_t>(variables()));
  (void)get_starting_point(variables(), true, x.data(), false, nullptr, nullptr, 0, false, nullptr);
  return x;
}

double TnlpBase::guess_violation() {
  const std::vector<Number> x = starting_point();
  return violation(x.data());
}

double TnlpBase::guess_cost() {
  const std::vector<Number> x = starting_point();
  Number f = 0.0;
  (void)eval_f(variables(), x.data(), true, f);
  return f;
}

bool TnlpBase::intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number, Number,
                                     Number, Number, Index, const Ipopt::IpoptData*,
                                     Ipopt::IpoptCalculatedQuantities*) {
  if (std::chrono::steady_clock::now() >= deadline_) { timed_out_ = true; return false; }
  return true;
}

void TnlpBase::finish(Ipopt::SolverReturn status, const Number* x, Number obj, TrajectoryValues values) {
  result_.values = std::move(values);
  result_.cost = obj;
  const double viol = violation(x);
  result_.max_violation = viol;
  const bool converged = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
  result_.feasible = converged && viol <= kFeasTol;
  result_.status = timed_out_ ? "deadline" : status_name(status);
  if (converged && !result_.feasible) result_.status += " (violation " + std::to_string(viol) + ")";
  if (result_.feasible && status == Ipopt::STOP_AT_ACCEPTABLE_POINT) result_.fallbacks |= kFallbackAcceptable;
}

TrajectoryResult run_tnlp(const Ipopt::SmartPtr<TnlpBase>& tnlp, const SkeletonSpec& spec,
                          const TrajectoryValues& guess, const NlpOptions& options, const SolveDebug& debug) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  set_ipopt_options(*app->Options(), spec, options, debug);
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    TrajectoryResult fail;
    fail.status = "ipopt initialisation failed";
    fail.values = guess;
    return fail;
  }
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
  TrajectoryResult result = tnlp->result();
  if (result.values.agent.empty()) {  // finalize_solution not reached
    result.values = guess;
    result.status = "ipopt status " + std::to_string(static_cast<int>(st));
  }
  if (auto stats = app->Statistics(); IsValid(stats)) result.iterations = stats->IterationCount();
  if (!result.feasible && result.status != "deadline" && options.seed_fallback) {
    // Ipopt left a feasible seed and did not come back (a pick's touch row, dev maze 14): the seed
    // is the best feasible point known.
    if (const double v = tnlp->guess_violation(); v <= kFeasTol) {
      result.status = "seed (" + result.status + ")";
      result.values = guess;
      result.max_violation = v;
      result.cost = tnlp->guess_cost();
      result.feasible = true;
      result.fallbacks = kFallbackSeed;
    }
  }
  return result;
}

}  // namespace regrasp::nlp
