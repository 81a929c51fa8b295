#pragma once
/// \file What the trajectory NLPs (2-D and yaw mode) share: constants, Ipopt's options, a TNLP base
/// with the deadline, the status and the independent feasibility check, and the solve with its seed
/// fallback. Internal to
/// regrasp::nlp.
#include <string>
#include <vector>

#include <coin/IpOptionsList.hpp>
#include <coin/IpTNLP.hpp>

#include "nlp/trajectory_nlp.h"

namespace regrasp::nlp {

/// Constants of both trajectory NLPs (2-D and yaw mode).
namespace tnlp {
constexpr double kInf = 2e19;          ///< Ipopt's "no bound"
constexpr double kFeasTol = 1e-4;      ///< accepted constraint violation at the solution (m or m^2)
constexpr double kCostScale = 100.0;   ///< objective weight of the squared accelerations
constexpr double kLengthWeight = 0.1;  ///< relative weight of the squared step lengths
constexpr double kBand = 0.02;         ///< obstacle band: hinge cutoff c = margin + band (m)
/// cos of the largest angle between the normals of contacts that count as one surface in a hinge
constexpr double kSameSurface = 0.99;
}  // namespace tnlp

/// The steps s = 1..N of a skeleton's phases in order (index 0 unused): the phase of each, and whether
/// it is that phase's last step (the hold before a pick in an even phase, before a place in an odd one).
struct StepLayout final {
  explicit StepLayout(const SkeletonSpec& spec) {
    phase_of.assign(static_cast<size_t>(spec.total_steps()) + 1, 0);
    last_of_phase.assign(phase_of.size(), false);
    size_t s = 1;
    for (size_t j = 0; j < spec.steps.size(); ++j)
      for (int i = 0; i < spec.steps[j]; ++i, ++s) {
        phase_of[s] = static_cast<int>(j);
        last_of_phase[s] = i + 1 == spec.steps[j];
      }
  }
  std::vector<int> phase_of;
  std::vector<bool> last_of_phase;
};

/// Print level, tolerances, barrier strategy (adaptive probing; monotone from mu = 0.01 for NLPs of
/// more than NlpOptions::long_nlp_steps free steps), iteration and CPU budgets, MUMPS settings, and
/// the debug switches (derivative test, log file; REGRASP_IPOPT_LOG=DIR).
void set_ipopt_options(Ipopt::OptionsList& opt, const SkeletonSpec& spec, const NlpOptions& options,
                       const SolveDebug& debug);

/// Bounds of the variables both modes share, x_1..x_N, g_1..g_pairs, P_1..P_pairs (2 each, in this
/// order from index 0): agent centres in Scene::agent_center_bounds(), grasps within +-grasp_reach
/// (m), placements in their region (shrunk by up to 2 cm) and the object's centre bounds.
void position_bounds(const Scene& scene, const SkeletonSpec& spec, double grasp_reach, Ipopt::Number* x_l,
                     Ipopt::Number* x_u);

/// Base of both trajectory TNLPs: stops at the deadline (intermediate callback), checks a point
/// independently (bounds and eval_g rows) and fills the result at Ipopt's end.
class TnlpBase : public Ipopt::TNLP {
 public:
  [[nodiscard]] const TrajectoryResult& result() const { return result_; }
  /// The largest bound or row violation at x (m, or m^2 for the hinge rows).
  double violation(const Ipopt::Number* x);
  /// The initial guess as Ipopt's variable vector, its violation() and objective.
  std::vector<Ipopt::Number> starting_point();
  double guess_violation();
  double guess_cost();
  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override;

 protected:
  explicit TnlpBase(Deadline deadline) : deadline_(deadline) {}
  [[nodiscard]] virtual Ipopt::Index variables() const = 0;
  [[nodiscard]] virtual Ipopt::Index rows() const = 0;
  /// For finalize_solution: the values at x, cost, violation, feasibility and status.
  void finish(Ipopt::SolverReturn status, const Ipopt::Number* x, Ipopt::Number obj, TrajectoryValues values);

  Deadline deadline_;
  TrajectoryResult result_;
  bool timed_out_ = false;
};

/// Solves `tnlp` from `guess` with set_ipopt_options(); a failed solve whose guess satisfies every
/// constraint returns the guess (NlpOptions::seed_fallback, status "seed (...)").
[[nodiscard]] TrajectoryResult run_tnlp(const Ipopt::SmartPtr<TnlpBase>& tnlp, const SkeletonSpec& spec,
                                        const TrajectoryValues& guess, const NlpOptions& options,
                                        const SolveDebug& debug);

}  // namespace regrasp::nlp
