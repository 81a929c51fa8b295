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
  /// the small margin only where the seed needs it (options_for_seed in lgp.cpp).
  std::vector<double> step_margins;
  /// Window mode, for solving a long trajectory piece by piece (solve_in_windows in lgp.cpp): if
  /// window_last > 0, only the agent positions of steps window_first .. window_last (1-based,
  /// inclusive) are variables; every other step, grasp and placement stays at the initial guess, and
  /// the rows over fixed variables only are left out (the full check is max_violation()).
  int window_first = 0;
  int window_last = 0;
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
};

struct TrajectoryResult final {
  bool feasible = false;        ///< Ipopt converged (or acceptable) and every constraint holds to 1e-4
  std::string status;           ///< Ipopt status or the reason of failure
  TrajectoryValues values;
  double cost = 0.0;
  double max_violation = 0.0;   ///< largest constraint or bound violation at the returned point
  int iterations = 0;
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

[[nodiscard]] TrajectoryResult solve_trajectory(const Problem& problem, const SkeletonSpec& spec,
                                                const TrajectoryValues& guess,
                                                const NlpOptions& options, Deadline deadline,
                                                const SolveDebug& debug = {});

}  // namespace regrasp::nlp
