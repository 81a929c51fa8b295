/// \file One skeleton's trajectory NLP from seed to checked Segment (segment_solve.h), and the step
/// rule max_step() and the failure-cause names of lgp.h.
#include "nlp/segment_solve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

#include "core/error.h"
#include "nlp/phases.h"

namespace regrasp {
namespace nlp {
namespace {

/// The NLP options for a seed whose comfortable NLP failed and some of whose phases' seed paths exist
/// only below margin_m (`narrow`: a detour or slot with less room; seed_path).
/// Then the seed and step rule are redone for the narrow-passage margin min_margin_m, which the steps
/// of those phases keep; the other phases keep margin_m (spec.step_margins).
NlpOptions options_for_seed(const Problem& problem, SkeletonSpec& spec, TrajectoryValues& guess,
                            const std::vector<bool>& narrow, const NlpOptions& options, double step_scale,
                            Deadline deadline) {
  spec.step_margins.clear();
  if (options.min_margin_m >= options.margin_m || spec.keyframes || narrow.size() != spec.steps.size())
    return options;
  NlpOptions tight = options;
  tight.margin_m = options.min_margin_m;
  spec.max_step = step_scale * max_step(problem, tight);
  const auto grasps = guess.grasps, places = guess.places;
  initial_guess(problem, spec, grasps, places, tight, guess, deadline);
  for (size_t j = 0; j < spec.steps.size(); ++j)
    spec.step_margins.insert(spec.step_margins.end(), static_cast<size_t>(spec.steps[j]),
                             narrow[j] ? options.min_margin_m : options.margin_m);
  return tight;
}

/// A long trajectory NLP solved piece by piece along the path: windows of NlpOptions::long_nlp_steps
/// steps overlapping by a quarter, each an NLP over its own steps only (SkeletonSpec window mode:
/// the other steps, the grasps and the placements stay where the guess, updated by the windows
/// before, has them). A window that ends without converging keeps its iterate if that is feasible
/// (a less smooth piece, not a wrong one), else the guess it started from. Feasible iff the joined
/// trajectory passes max_violation(). On the 1,300-2,000-step seeds of tight 20 m mazes (generality
/// dev maze 16) the whole NLP ran out of iterations in 3-10 s; its 400-step windows take 0.3-0.4 s.
TrajectoryResult solve_in_windows(const Problem& problem, SkeletonSpec& spec,
                                       const TrajectoryValues& guess, const NlpOptions& options,
                                       Deadline deadline, int& nlp_solves) {
  const int n = spec.total_steps(), width = std::max(8, options.long_nlp_steps), overlap = width / 4;
  // The windows keep the grasps and placements where the guess has them, so the pick and place poses
  // (the last two steps of every phase: hold and pick, hold and place) cannot move away from a wall.
  // They were chosen with the narrow-passage margin at least (anchored_grasp, placement), so that is
  // the margin they keep. (Generality dev maze 22: the anchored pick 6.6 mm from a wall failed every
  // window at the 13 mm margin, 20 use_grasps in a row.)
  if (spec.step_margins.empty()) spec.step_margins.assign(static_cast<size_t>(n), options.margin_m);
  for (int s = 1; s <= n; ++s)
    if (spec.ends_phase(s))
      spec.step_margins[static_cast<size_t>(s - 1)] =
          std::min(spec.step_margins[static_cast<size_t>(s - 1)], options.min_margin_m);
  TrajectoryResult out;
  out.values = guess;
  std::string failed;  // the last window that neither converged nor ended feasible
  for (int first = 1;; first += width - overlap) {
    spec.window_first = first;
    spec.window_last = std::min(n, first + width - 1);
    auto res = solve_trajectory(problem, spec, out.values, options, deadline);
    ++nlp_solves;
    out.iterations += res.iterations;
    if (res.status == "deadline") {
      spec.window_first = spec.window_last = 0;
      return res;
    }
    if (res.feasible || res.max_violation <= 1e-4) {
      out.values = res.values;
      out.cost = res.cost;
      out.fallbacks |= res.fallbacks | (res.feasible ? 0u : kFallbackUnconvergedWindow);
    } else {
      out.fallbacks |= kFallbackSeed;  // the window's piece stays the guess's, if the join passes
      failed = "window " + std::to_string(first) + "-" + std::to_string(spec.window_last) + " of " +
               std::to_string(n) + " steps: " + res.status;
    }
    if (spec.window_last == n) break;
  }
  spec.window_first = spec.window_last = 0;
  out.max_violation = max_violation(problem, spec, out.values, options);
  out.feasible = out.max_violation <= 1e-4;
  if (out.feasible) out.status = "success";
  else out.status = failed.empty() ? "windows joined with violation " + std::to_string(out.max_violation) : failed;
  return out;
}

}  // namespace

void validate(const Problem& problem, const NlpOptions& o) {
  if (problem.scene == nullptr || problem.world == nullptr)
    throw InputError("nlp: Problem: scene and world are null; pass the loaded scene and its CollisionWorld");
  auto bad = [](const char* key, const char* want) {
    throw InputError(std::string("nlp: NlpOptions.") + key + ": " + want);
  };
  if (o.steps_per_phase < 2) bad("steps_per_phase", "must be >= 2");
  if (o.max_steps_per_phase < o.steps_per_phase) bad("max_steps_per_phase", "must be >= steps_per_phase");
  if (o.max_iterations < 1) bad("max_iterations", "must be >= 1");
  if (!(o.max_cpu_time_s > 0.0)) bad("max_cpu_time_s", "must be > 0");
  if (o.long_nlp_steps < 1) bad("long_nlp_steps", "must be >= 1");
  if (!(o.margin_m >= -1e-3)) bad("margin_m", "must be >= -1e-3");
  if (!(o.min_margin_m >= -1e-3 && o.min_margin_m <= o.margin_m)) bad("min_margin_m", "must be in [-1e-3, margin_m]");
  if (!(o.touch_max_m > 0.0)) bad("touch_max_m", "must be > 0");
  if (!(o.object_clearance_m >= -1e-3)) bad("object_clearance_m", "must be >= -1e-3");
  if (!(o.seed_min_clearance_m >= -0.05 && o.seed_min_clearance_m < 0.05))
    bad("seed_min_clearance_m", "must be in [-0.05, 0.05)");
  if (!(o.anchor_tol_m > 0.0)) bad("anchor_tol_m", "must be > 0");
  if (!(o.penetration_tol_m > 0.0)) bad("penetration_tol_m", "must be > 0");
  if (!(o.max_speed_mps > 0.0)) bad("max_speed_mps", "must be > 0");
  if (!(o.min_step_time_s > 0.0)) bad("min_step_time_s", "must be > 0");
  if (!(o.grid_m > 0.0)) bad("grid_m", "must be > 0");
  if (o.restarts < 1) bad("restarts", "must be >= 1");
  if (!(o.yaw_weight_m2 >= 0.0)) bad("yaw_weight_m2", "must be >= 0");
  if (!(o.yaw_rate_fraction > 0.0 && o.yaw_rate_fraction <= 1.0)) bad("yaw_rate_fraction", "must be in (0, 1]");
}

double angle_of(const Vec2& v) { return std::atan2(v.y(), v.x()); }

/// True iff the carried object can meet an obstacle corner to corner (polygon against polygon): then
/// the trajectory NLP also constrains the object half way between steps (see max_step()).
bool sharp_corners(const Scene& scene) {
  if (std::holds_alternative<CylinderShape>(scene.object.shape)) return false;
  return std::any_of(scene.obstacles.begin(), scene.obstacles.end(),
                     [](const Obstacle& o) { return !std::holds_alternative<CylinderShape>(o.shape); });
}

Segment success_segment(const Problem& problem, const SkeletonSpec& spec,
                        const TrajectoryResult& res, const NlpOptions& options,
                        const Rect& goal, std::string& failure) {
  const TrajectoryValues& v = res.values;
  Segment seg;
  seg.phases = to_phases(spec, v, options);
  for (Phase& ph : seg.phases) ph.fallbacks = res.fallbacks;
  failure = check_phases(problem, seg.phases, spec.p_WO0, goal, options);
  seg.success = failure.empty();
  seg.end = {v.agent.back(), v.places.back()};
  return seg;
}

/// A free placement in `region` for grasp p_OA keeping the comfortable margin, else the
/// narrow-passage one (find_placement).
std::optional<Vec2> placement(const Problem& problem, const Rect& region, const Vec2& p_OA,
                              const NlpOptions& options, bool centre_first, std::mt19937_64& rng) {
  if (auto q = find_placement(problem, region, p_OA, options.margin_m, centre_first, rng)) return q;
  if (options.min_margin_m >= options.margin_m) return std::nullopt;
  return find_placement(problem, region, p_OA, options.min_margin_m, centre_first, rng);
}

/// The trajectory NLP at the comfortable margin; where it fails and some phase's seed exists only
/// below that margin (`narrow`), once more with the narrow-passage margin in those phases
/// (options_for_seed). Returns the last result and the options it was solved with.
std::pair<TrajectoryResult, NlpOptions> solve_with_margins(
    const Problem& problem, SkeletonSpec& spec, TrajectoryValues& guess, const std::vector<bool>& narrow,
    const NlpOptions& options, double step_scale, Deadline deadline, int& nlp_solves) {
  spec.step_margins.clear();  // the comfortable margin everywhere (a spec reused from a tight solve)
  const bool any_narrow = std::any_of(narrow.begin(), narrow.end(), [](bool b) { return b; });
  if (spec.total_steps() > options.long_nlp_steps) {
    // A long seed that is narrow somewhere starts far from feasible at the comfortable margin (dev
    // maze 16: every window there failed): it keeps the narrow-passage margin in its narrow phases.
    const NlpOptions used =
        any_narrow ? options_for_seed(problem, spec, guess, narrow, options, step_scale, deadline) : options;
    return {solve_in_windows(problem, spec, guess, used, deadline, nlp_solves), used};
  }
  auto res = solve_trajectory(problem, spec, guess, options, deadline);
  ++nlp_solves;
  if (res.feasible || res.status == "deadline" || !any_narrow) return {res, options};
  const NlpOptions tight = options_for_seed(problem, spec, guess, narrow, options, step_scale, deadline);
  res = solve_trajectory(problem, spec, guess, tight, deadline);
  ++nlp_solves;
  return {res, tight};
}

/// The cause of a failed trajectory NLP from its status.
FailureCause nlp_cause(const std::string& status) {
  if (status == "deadline") return FailureCause::kDeadline;
  const auto ends_with = [&](const char* tail) {
    const std::string t(tail);
    return status.size() >= t.size() && status.compare(status.size() - t.size(), t.size(), t) == 0;
  };
  if (ends_with("max_iter") || ends_with("max_cpu_time")) return FailureCause::kNlpBudget;  // also a window's
  return FailureCause::kNlpInfeasible;
}

}  // namespace nlp

const char* to_string(FailureCause cause) {
  switch (cause) {
    case FailureCause::kNone: return "none";
    case FailureCause::kNoPlacement: return "no_placement";
    case FailureCause::kNoPathSeed: return "no_path_seed";
    case FailureCause::kPoseBound: return "pose_bound";
    case FailureCause::kKeyframeBound: return "keyframe_bound";
    case FailureCause::kNlpInfeasible: return "nlp_infeasible";
    case FailureCause::kNlpBudget: return "nlp_budget";
    case FailureCause::kDensifiedCheck: return "densified_check";
    case FailureCause::kDeadline: return "deadline";
    case FailureCause::kReplayRejected: return "replay_rejected";
    case FailureCause::kNoProgress: return "no_progress";
  }
  return "unknown";
}

double max_step(const Problem& problem, const NlpOptions& o) {
  // A straight segment between two waypoints that keep clearance m from a convex corner of radius
  // rho (of the Minkowski sum of the moving body and an obstacle) passes within
  // sqrt((rho + m)^2 - L^2 / 4) of the corner's centre, so it penetrates at most tol if
  //   L <= 2 sqrt((rho + m)^2 - (rho - tol)^2).
  // No tunnelling: a step shorter than the thinnest obstacle plus the thinnest moving body cannot
  // jump across it. The agent disc gives rho = r against every obstacle; the resting object is kept
  // object_clearance away (tolerating 0.5 mm); the carried object's corner radius is its own radius
  // (cylinder) or the smallest post radius (box among posts). Sharp corners (box against box) would
  // need L <= 2 sqrt 2 (m + tol) (a right-angle corner is cut L / (2 sqrt 2) - m deep), about 4 cm:
  // instead of paying that everywhere, the rule ignores them and every solution is checked along the
  // densified path; a violation re-solves with 0.6 times the step (use_grasp).
  const Scene& sc = *problem.scene;
  const double m = o.margin_m, tol = o.penetration_tol_m, r = sc.agent.radius;
  auto disc_rule = [](double rho, double clear, double pen) {
    const double inner = std::max(rho - pen, 0.0);
    return 2.0 * std::sqrt(std::max((rho + clear) * (rho + clear) - inner * inner, 0.0));
  };
  double L = std::min(disc_rule(r, m, tol), disc_rule(r, o.object_clearance_m, 5e-4));
  const bool object_disc = std::holds_alternative<CylinderShape>(sc.object.shape);
  double rho = object_disc ? std::get<CylinderShape>(sc.object.shape).radius
                           : std::numeric_limits<double>::infinity();
  double thin = std::numeric_limits<double>::infinity();
  for (const auto& ob : sc.obstacles) {
    thin = std::min(thin, 2.0 * inradius(ob.shape));
    if (object_disc) continue;
    if (const auto* c = std::get_if<CylinderShape>(&ob.shape)) rho = std::min(rho, c->radius);
    else rho = 0.0;
  }
  if (std::isfinite(rho) && rho > 0.0) L = std::min(L, disc_rule(rho, m, tol));
  if (std::isfinite(thin)) L = std::min(L, 0.9 * (thin + 2.0 * std::min(r, inradius(sc.object.shape))));
  return L;
}

}  // namespace regrasp
