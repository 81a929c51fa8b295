#pragma once
/// \file The trajectory NLP of a fixed skeleton: `pairs` pick/place pairs, i.e. phases transit,
/// transfer, transit, transfer, ... (KOMO-style, k = 2 Markov). Internal to regrasp::nlp; lgp.h is
/// the public interface.
///
/// Variables: agent positions x_1 .. x_N (x_0 = start, fixed), grasp g_k = p_OA of every transfer
/// phase, placement P_k of the object after every place (P_0 = start, fixed).
/// Cost: sum |x_s - 2 x_{s-1} + x_{s-2}|^2 (x_{-1} = x_0, starts at rest) + w sum |x_s - x_{s-1}|^2.
/// Constraints (analytic sparse Jacobians):
///   obstacles   every step: h(agent at x_s) <= (c - m)^2, h = sum over obstacles within the cutoff c of
///               (c - d_i)^2 (a smooth conservative min-distance, d_i signed distances from Bullet);
///               transfer steps also h(object at x_s - g_k) <= (c - m)^2;
///               with object_midpoints, also h(object at (x_s + x_{s-1}) / 2 - g_k) <= (c - m)^2;
///   transit     d(agent x_s, object P_{k-1}) >= object clearance (never pushes the resting object;
///               not at the hold step before the pick, which equals the pick);
///   pick        d(x_s, P_{k-1}) = touch / 2, x_s - g_k - P_{k-1} = 0, x_s - x_{s-1} = 0;
///   anchor      |g_k - u_k|^2 <= tol^2 (optional pose constraint);
///   transfer    object centre bounds: lo <= x_s - g_k <= hi (rigid attachment is the shared g_k);
///   place       x_s - g_k - P_k = 0, x_s - x_{s-1} = 0, P_k inside its region (variable bounds);
///   step        |x_s - x_{s-1}|^2 <= L^2 (the step-length rule).
/// In keyframe mode (one step per phase) the velocity and step constraints are dropped and the cost is
/// the squared path length: this is the keyframe bound of MBTS.
///
/// Yaw mode (issue 30; an agent with a yaw joint, a guess with TrajectoryValues::yaws; not with
/// keyframes or windows): also a yaw psi_s per step (the joint's value, psi_0 = SkeletonSpec::psi0
/// fixed) and the object's yaw Theta_k after every place (relative to Scene::object.shape, Theta_0 =
/// SkeletonSpec::theta0 fixed). Convention: g_k = x_pick - P_{k-1}, the grasp in world axes at the
/// pick (the object frame at the pick for the first pick; Phase::grasp is R(-Theta_{k-1}) g_k, the
/// object frame's). In a transfer the object turns with the agent about the grasp: at step s its yaw
/// is Theta_{k-1} + psi_s - psi_pick and its centre x_s - R(psi_s - psi_pick) g_k. Rows as above with
/// the turned object (obstacle hinges, midpoints, centre bounds, place equalities; transit and touch
/// against the resting object at yaw Theta_{k-1}), plus Theta_k = Theta_{k-1} + psi_place - psi_pick,
/// psi_s - psi_{s-1} = 0 where x holds, (psi_s - psi_{s-1})^2 <= (L / r)^2 with r the farthest a
/// carried point can be from the agent centre (no point moves more than L per step by the turn),
/// psi_s within the joint's limits, Theta_k within SkeletonSpec::place_yaws. The cost adds
/// NlpOptions::yaw_weight_m2 times the same acceleration and step terms of psi. Jacobians analytic
/// (yaw gradients from turn_rate()); Hessian Gauss-Newton for the hinges and quadratic rows, the
/// curvature of the turned rows (R(psi) g) dropped. An agent that is not one disc (AgentModel::body):
/// its own rows (obstacle hinges, transit and touch against the resting object) take the body at psi_s
/// (exact Bullet distances of the turned pieces, yaw gradient turn_rate(contact, x_s)); a disc's rows
/// do not depend on psi_s, as before.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "nlp/lgp.h"

namespace regrasp::nlp {

struct SkeletonSpec final {
  Vec2 p_WA0{0.0, 0.0};            ///< agent start (fixed)
  Vec2 p_WO0{0.0, 0.0};            ///< object resting at the start (fixed)
  std::vector<int> steps;          ///< steps per phase, 2 * pairs entries, each >= 1 (>= 2 unless keyframes)
  std::vector<std::optional<Vec2>> anchors;  ///< per pair: grasp anchor u_k or none
  std::vector<Rect> place_regions; ///< per pair: region of P_k (last = the goal of the skeleton)
  bool keyframes = false;
  double max_step = 0.1;           ///< L (m); ignored in keyframe mode
  /// Also constrain the carried object half way between consecutive steps (for sharp corners: box
  /// object among box obstacles, where straight segments can cut a corner; see max_step()).
  bool object_midpoints = false;
  /// Per step 1..N (entry s - 1): the obstacle clearance that step must keep (m), in
  /// [0, NlpOptions::margin_m + 2 cm]; empty: NlpOptions::margin_m everywhere. Narrow passages get
  /// the small margin only where the seed needs it (options_for_seed in segment_solve.cpp).
  std::vector<double> step_margins;
  /// Window mode, for solving a long trajectory piece by piece (solve_in_windows in segment_solve.cpp): if
  /// window_last > 0, only the agent positions of steps window_first .. window_last (1-based,
  /// inclusive) are variables; every other step, grasp and placement stays at the initial guess, and
  /// the rows over fixed variables only are left out (the full check is max_violation()).
  int window_first = 0;
  int window_last = 0;
  /// Yaw mode only (see above): the agent's yaw (rad, the joint's value) and the object's yaw
  /// relative to its shape (rad) at the start, both fixed.
  double psi0 = 0.0;
  double theta0 = 0.0;
  double yaw_max_velocity = 0.0;  ///< yaw mode: the joint's YawJoint::max_velocity (rad/s), for to_phases()
  /// Yaw mode only: per pair, the range of the object's yaw Theta_k after the place (rad, relative to
  /// Scene::object.shape; lo <= hi, no wrap: give the branch the search should use); empty: free.
  struct YawRange {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
  };
  std::vector<YawRange> place_yaws;
  [[nodiscard]] int pairs() const { return static_cast<int>(place_regions.size()); }
  [[nodiscard]] int total_steps() const;
  /// True iff step s (1-based) is one of the last two of its phase: the zero-velocity hold and the
  /// pose the phase ends at (the pick or the place), fixed by the grasp and placement.
  [[nodiscard]] bool ends_phase(int s) const;
};

/// A point of the NLP's variable space (also the initial guess).
struct TrajectoryValues final {
  std::vector<Vec2> agent;   ///< x_1 .. x_N
  std::vector<Vec2> grasps;  ///< g_1 .. g_pairs
  std::vector<Vec2> places;  ///< P_1 .. P_pairs
  /// Yaw mode iff non-empty: psi_1 .. psi_N (rad, the agent's yaw joint) and Theta_1 .. Theta_pairs
  /// (rad, the object's yaw after each place, relative to Scene::object.shape).
  std::vector<double> yaws;
  std::vector<double> place_yaws;
};

struct TrajectoryResult final {
  bool feasible = false;        ///< Ipopt converged (or acceptable) and every constraint holds to 1e-4
  std::string status;           ///< Ipopt status or the reason of failure
  TrajectoryValues values;
  double cost = 0.0;
  double max_violation = 0.0;   ///< largest constraint or bound violation at the returned point
  int iterations = 0;
  /// PhaseFallback bits (core/plan.h) of how the returned point came about: kFallbackSeed (the
  /// seed fallback), kFallbackAcceptable (Ipopt's acceptable level), kFallbackUnconvergedWindow
  /// (solve_in_windows kept a window's unconverged feasible iterate); 0 for a converged solve.
  unsigned fallbacks = 0;
};

/// Extra switches for tests.
struct SolveDebug final {
  bool derivative_test = false;   ///< run Ipopt's first-order derivative checker
  std::string output_file;        ///< if set, Ipopt's output at file_print_level 5 goes there
  int max_iterations = -1;        ///< overrides options.max_iterations when >= 0
};

/// The largest violation of any bound or constraint of the skeleton's NLP at `values` (window mode
/// ignored: every row). Units as the rows' (m, or m^2 for the obstacle hinges); <= 1e-4 passes.
[[nodiscard]] double max_violation(const Problem& problem, const SkeletonSpec& spec, const TrajectoryValues& values,
                                   const NlpOptions& options);

/// The trajectory NLP: the yaw mode's (trajectory_nlp_yaw.cpp) when guess.yaws is set, else the 2-D one.
[[nodiscard]] TrajectoryResult solve_trajectory(const Problem& problem, const SkeletonSpec& spec,
                                                const TrajectoryValues& guess,
                                                const NlpOptions& options, Deadline deadline,
                                                const SolveDebug& debug = {});

/// The yaw mode's largest turn per step (rad): max_step over the farthest a carried point can be from
/// the agent centre (the grasp's reach plus the object's circumradius), so that no point of the
/// carried object moves more than max_step by the turn alone.
[[nodiscard]] double max_yaw_step(const Problem& problem, double max_step);

/// The yaw mode's NLP and its max_violation() (trajectory_nlp_yaw.cpp); solve_trajectory() and
/// max_violation() call them for a guess with yaws. Throws InputError if the scene's agent has no yaw
/// joint or the spec asks for keyframes or windows.
[[nodiscard]] TrajectoryResult solve_yaw_trajectory(const Problem& problem, const SkeletonSpec& spec,
                                                    const TrajectoryValues& guess, const NlpOptions& options,
                                                    Deadline deadline, const SolveDebug& debug);
[[nodiscard]] double yaw_max_violation(const Problem& problem, const SkeletonSpec& spec,
                                       const TrajectoryValues& values, const NlpOptions& options);

}  // namespace regrasp::nlp
