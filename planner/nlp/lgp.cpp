/// \file use_grasp (the refiner's 2-phase NLP) and solve_lgp (multi-bound tree search over skeletons).
#include "nlp/lgp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <functional>
#include <queue>
#include <random>
#include <utility>
#include <variant>

#include "core/error.h"
#include "nlp/grid_path.h"
#include "nlp/phases.h"
#include "nlp/trajectory_nlp.h"

namespace regrasp {
namespace {

using Clock = std::chrono::steady_clock;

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

Segment success_segment(const Problem& problem, const nlp::SkeletonSpec& spec,
                        const nlp::TrajectoryValues& v, const NlpOptions& options,
                        const Rect& goal, std::string& failure) {
  Segment seg;
  seg.phases = nlp::to_phases(spec, v, options);
  failure = nlp::check_phases(problem, seg.phases, spec.p_WO0, goal, options);
  seg.success = failure.empty();
  seg.end = {v.agent.back(), v.places.back()};
  return seg;
}

/// A free placement in `region` for grasp p_OA keeping the comfortable margin, else the
/// narrow-passage one (find_placement).
std::optional<Vec2> placement(const Problem& problem, const Rect& region, const Vec2& p_OA,
                              const NlpOptions& options, bool centre_first, std::mt19937_64& rng) {
  if (auto q = nlp::find_placement(problem, region, p_OA, options.margin_m, centre_first, rng)) return q;
  if (options.min_margin_m >= options.margin_m) return std::nullopt;
  return nlp::find_placement(problem, region, p_OA, options.min_margin_m, centre_first, rng);
}

/// The NLP options for a seed whose comfortable NLP failed and some of whose phases' seed paths exist
/// only below margin_m (`narrow`: a detour or slot with less room; seed_path).
/// Then the seed and step rule are redone for the narrow-passage margin min_margin_m, which the steps
/// of those phases keep; the other phases keep margin_m (spec.step_margins).
NlpOptions options_for_seed(const Problem& problem, nlp::SkeletonSpec& spec, nlp::TrajectoryValues& guess,
                            const std::vector<bool>& narrow, const NlpOptions& options, double step_scale,
                            Deadline deadline) {
  spec.step_margins.clear();
  if (options.min_margin_m >= options.margin_m || spec.keyframes || narrow.size() != spec.steps.size())
    return options;
  NlpOptions tight = options;
  tight.margin_m = options.min_margin_m;
  spec.max_step = step_scale * max_step(problem, tight);
  const auto grasps = guess.grasps, places = guess.places;
  nlp::initial_guess(problem, spec, grasps, places, tight, guess, deadline);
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
nlp::TrajectoryResult solve_in_windows(const Problem& problem, nlp::SkeletonSpec& spec,
                                       const nlp::TrajectoryValues& guess, const NlpOptions& options,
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
  nlp::TrajectoryResult out;
  out.values = guess;
  std::string failed;  // the last window that neither converged nor ended feasible
  for (int first = 1;; first += width - overlap) {
    spec.window_first = first;
    spec.window_last = std::min(n, first + width - 1);
    auto res = nlp::solve_trajectory(problem, spec, out.values, options, deadline);
    ++nlp_solves;
    out.iterations += res.iterations;
    if (res.status == "deadline") {
      spec.window_first = spec.window_last = 0;
      return res;
    }
    if (res.feasible || res.max_violation <= 1e-4) {
      out.values = res.values;
      out.cost = res.cost;
    } else {
      failed = "window " + std::to_string(first) + "-" + std::to_string(spec.window_last) + " of " +
               std::to_string(n) + " steps: " + res.status;
    }
    if (spec.window_last == n) break;
  }
  spec.window_first = spec.window_last = 0;
  out.max_violation = nlp::max_violation(problem, spec, out.values, options);
  out.feasible = out.max_violation <= 1e-4;
  if (out.feasible) out.status = "success";
  else out.status = failed.empty() ? "windows joined with violation " + std::to_string(out.max_violation) : failed;
  return out;
}

/// The trajectory NLP at the comfortable margin; where it fails and some phase's seed exists only
/// below that margin (`narrow`), once more with the narrow-passage margin in those phases
/// (options_for_seed). Returns the last result and the options it was solved with.
std::pair<nlp::TrajectoryResult, NlpOptions> solve_with_margins(
    const Problem& problem, nlp::SkeletonSpec& spec, nlp::TrajectoryValues& guess, const std::vector<bool>& narrow,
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
  auto res = nlp::solve_trajectory(problem, spec, guess, options, deadline);
  ++nlp_solves;
  if (res.feasible || res.status == "deadline" || !any_narrow) return {res, options};
  const NlpOptions tight = options_for_seed(problem, spec, guess, narrow, options, step_scale, deadline);
  res = nlp::solve_trajectory(problem, spec, guess, tight, deadline);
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

}  // namespace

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

std::vector<bool> reachable_grasps(const Problem& problem, const Config& from, const std::vector<Vec2>& grasps,
                                   const NlpOptions& options, const Rect& window, double cell_m, int max_cells,
                                   Deadline deadline) {
  validate(problem, options);
  if (!(cell_m > 0.0)) throw InputError("nlp: reachable_grasps: cell_m must be > 0");
  const Rect a = problem.scene->agent_center_bounds();
  const Rect box{a.lo.cwiseMax(window.lo), a.hi.cwiseMin(window.hi)};
  std::vector<Vec2> targets;
  targets.reserve(grasps.size());
  for (const Vec2& g : grasps) targets.push_back(from.p_WO + g);
  const auto free = nlp::agent_free_fn(problem, from.p_WO, options.min_margin_m - cell_m / std::sqrt(2.0), from.theta_O);
  const nlp::Reach reach = nlp::reachable(box, cell_m, from.p_WA, targets, free, max_cells, deadline);
  std::vector<bool> out(grasps.size());
  for (size_t k = 0; k < grasps.size(); ++k) out[k] = reach.reached[k] || !reach.complete;
  return out;
}

bool transit_seed_exists(const Problem& problem, const Config& from, const Vec2& p_OA, const NlpOptions& options,
                         const Rect& window, Deadline deadline) {
  validate(problem, options);
  const Rect a = problem.scene->agent_center_bounds();
  const Rect box{a.lo.cwiseMax(window.lo), a.hi.cwiseMin(window.hi)};
  return !nlp::transit_seed(problem, from, from.p_WO + p_OA, box, options, deadline).empty();
}

std::vector<bool> carry_reachable(const Problem& problem, const Vec2& p_WO, const Vec2& p_OA,
                                  const std::vector<Vec2>& targets, double clearance_m, double cell_m,
                                  int max_cells, Deadline deadline) {
  if (problem.scene == nullptr || problem.world == nullptr)
    throw InputError("nlp: carry_reachable: Problem: scene and world are null; pass the loaded scene and its CollisionWorld");
  if (!(cell_m > 0.0)) throw InputError("nlp: carry_reachable: cell_m must be > 0");
  if (!std::isfinite(clearance_m)) throw InputError("nlp: carry_reachable: clearance_m must be finite");
  const auto free = nlp::carried_free_fn(problem, p_OA, clearance_m);
  const nlp::Reach reach =
      nlp::reachable(problem.scene->object_center_bounds(), cell_m, p_WO, targets, free, max_cells, deadline);
  std::vector<bool> out(targets.size());
  for (size_t k = 0; k < targets.size(); ++k) out[k] = reach.reached[k] || !reach.complete;
  return out;
}

Vec2 anchored_grasp(const Problem& problem, const Vec2& p_WO, const Vec2& anchor, const NlpOptions& options) {
  const double offset = 0.5 * options.touch_max_m;
  const double tol = 0.9 * options.anchor_tol_m;
  // Free enough: the nearest direction to the anchor's whose pick keeps the narrow margin (+1 mm).
  // Moving farther than needed starts the NLP at the edge of the anchor ball, which made transfers
  // through generality slots infeasible (slot_dev_006: 4 failed use_grasps, 0 at the anchor).
  const double cap = options.min_margin_m + 1e-3;
  auto score = [&](const Vec2& g) {
    const Vec2 p = p_WO + g;
    if (!problem.scene->agent_center_bounds().contains(p)) return -std::numeric_limits<double>::infinity();
    return std::min(cap, problem.world->agent_nearest(p, cap).distance);
  };
  const double a0 = angle_of(anchor);
  Vec2 best = nlp::touch_grasp(problem, a0, offset);
  if ((best - anchor).norm() > options.anchor_tol_m) best = anchor;
  double best_score = score(best);
  const double r = anchor.norm();
  const double span = r > tol ? std::asin(tol / r) : M_PI;
  for (int i = 1; i <= 8 && best_score < cap; ++i) {
    for (const double side : {-1.0, 1.0}) {
      const Vec2 g = nlp::touch_grasp(problem, a0 + side * span * i / 8.0, offset);
      if ((g - anchor).norm() > tol) continue;
      if (const double s = score(g); s > best_score + 1e-9) {
        best_score = s;
        best = g;
      }
    }
  }
  return best;
}

Segment use_grasp(const Problem& problem, const Config& from, std::optional<Vec2> anchor_p_OA,
                  const PlaceTarget& place, const NlpOptions& options, Deadline deadline) {
  validate(problem, options);
  Segment out;
  out.failure = "no attempt made (deadline)";
  out.cause = FailureCause::kDeadline;
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit_angle(-M_PI, M_PI);
  const double offset = 0.5 * options.touch_max_m;
  double step_scale = 1.0;
  for (int attempt = 0; attempt < options.restarts && Clock::now() < deadline; ++attempt) {
    nlp::SkeletonSpec spec;
    spec.p_WA0 = from.p_WA;
    spec.p_WO0 = from.p_WO;
    spec.anchors = {anchor_p_OA};
    spec.place_regions = {place.region};
    spec.max_step = step_scale * max_step(problem, options);
    spec.object_midpoints = sharp_corners(*problem.scene);
    nlp::TrajectoryValues guess;
    std::vector<bool> narrow;  // per phase: the seed keeps only the narrow-passage clearance
    Vec2 grasp;
    bool ready = false, placed = false;
    if (anchor_p_OA) {
      grasp = anchored_grasp(problem, from.p_WO, *anchor_p_OA, options);
      const auto q = placement(problem, place.region, grasp, options, attempt == 0, rng);
      placed = q.has_value();
      ready = q && nlp::initial_guess(problem, spec, {grasp}, {*q}, options, guess, deadline, &narrow);
    } else {
      // Free grasp: among 17 directions (towards the agent on the first attempt, a random one later,
      // then 16 evenly spaced ones: at multiples of 22.5 degrees first, at a random phase later) whose
      // pick pose is free, by decreasing pick clearance (capped at 5 cm, ties keep that order), the
      // first with a free placement in the region (a pose bound) and grid paths (at most 4 path
      // trials). The even directions find the few free picks of an object in a narrow corridor.
      std::vector<std::pair<double, Vec2>> cands;
      const double first = attempt == 0 ? angle_of(from.p_WA - from.p_WO) : unit_angle(rng);
      const double phase = attempt == 0 ? 0.0 : unit_angle(rng);
      for (int i = 0; i < 17; ++i) {
        const double angle = i == 0 ? first : phase + M_PI / 8.0 * (i - 1);
        const Vec2 g = nlp::touch_grasp(problem, angle, offset);
        if (!nlp::agent_ok(problem, from.p_WO + g, options.min_margin_m)) continue;
        cands.emplace_back(std::min(0.05, problem.world->agent_nearest(from.p_WO + g, 0.05).distance), g);
      }
      std::stable_sort(cands.begin(), cands.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
      // Placements with the comfortable margin for every candidate first, the narrow one after.
      int trials = 0;
      for (const double margin : {options.margin_m, options.min_margin_m}) {
        for (const auto& cand : cands) {
          if (ready || trials >= 4) break;
          grasp = cand.second;
          const auto q = nlp::find_placement(problem, place.region, grasp, margin, attempt == 0, rng);
          if (!q) continue;
          placed = true;
          ++trials;
          ready = nlp::initial_guess(problem, spec, {grasp}, {*q}, options, guess, deadline, &narrow);
        }
        if (ready || trials >= 4 || margin <= options.min_margin_m) break;
      }
    }
    if (!ready) {
      out.cause = placed ? FailureCause::kNoPathSeed : FailureCause::kNoPlacement;
      out.failure = placed ? "no seed path (transit or transfer) for the grasp"
                           : "no free placement in the region for the grasp";
      continue;
    }
    const auto [res, nopt] =
        solve_with_margins(problem, spec, guess, narrow, options, step_scale, deadline, out.nlp_solves);
    if (!res.feasible) {
      out.failure = "trajectory NLP: " + res.status;
      out.cause = nlp_cause(res.status);
      continue;
    }
    std::string failure;
    Segment seg = success_segment(problem, spec, res.values, nopt, place.region, failure);
    seg.nlp_solves = out.nlp_solves;
    if (seg.success) return seg;
    out.failure = "densified check: " + failure;
    out.cause = FailureCause::kDensifiedCheck;
    step_scale *= 0.6;  // corner cutting between waypoints: retry with shorter steps
  }
  return out;
}

namespace {

/// The multi-bound tree search of solve_lgp over grasp-sector skeletons (see lgp.h).
class SkeletonSearch final {
 public:
  SkeletonSearch(const Problem& problem, const Config& from, const Rect& goal, const LgpOptions& options,
                 Deadline deadline)
      : problem_(problem), from_(from), goal_(goal), options_(options), nopt_(options.nlp), deadline_(deadline),
        rng_(options.nlp.seed), anywhere_(problem.scene->object_center_bounds()),
        keyframe_solves_(static_cast<size_t>(options.max_depth) + 1, 0) {}

  Segment run() {
    out_.failure = "pose bound infeasible for every skeleton";
    out_.cause = FailureCause::kPoseBound;
    sample_grasps();
    for (int s = 0; s < options_.sectors; ++s) add_node({s});
    while (Clock::now() < deadline_) {
      // The next depth's skeletons once no skeleton of the deepest one is waiting for its first bound.
      const double deepest = static_cast<double>(depth_);
      if (depth_ < options_.max_depth && (queue_.empty() || queue_.top().first >= deepest + 1.0)) {
        grow();
        continue;
      }
      if (queue_.empty()) break;
      const int n = pop();
      Node& node = nodes_[static_cast<size_t>(n)];
      if (node.level == Level::kPose) {
        int& used = keyframe_solves_[node.sectors.size()];
        if (used >= options_.keyframe_restarts) continue;  // this depth's keyframe budget is spent
        ++used;
        if (keyframe_bound(node)) push(n);
        else retry_or_prune(n);
      } else if (Segment seg = path_bound(node); seg.success) {
        return seg;
      } else {
        node.level = Level::kPose;  // a fresh keyframe initialisation next time, if the budget allows
        retry_or_prune(n);
      }
    }
    if (Clock::now() >= deadline_ && out_.failure.find("deadline") == std::string::npos) {
      out_.failure += " (deadline reached)";
      out_.cause = FailureCause::kDeadline;
    }
    return std::move(out_);
  }

 private:
  enum class Level { kPose, kKeyframe };  ///< the last bound a node passed
  struct Node final {
    std::vector<int> sectors;  ///< per pick/place pair: the sector of its grasp
    Level level = Level::kPose;
    int attempts = 0;          ///< failed keyframe or path bounds of this node
    double fitness = 0.0;      ///< pose bound: fraction of its end sectors' grasps that pass, in [0, 1]
    double keyframe_cost = 0.0;
    nlp::SkeletonSpec spec;    ///< the keyframe NLP's spec and solution (after kKeyframe)
    nlp::TrajectoryValues keyframes;
    std::vector<Vec2> sampled_grasps, sampled_places;  ///< the pose-bound samples it started from
  };
  /// Touching grasps in evenly spaced directions (seeded phase), the ones free at the start, and the
  /// free final configurations in the goal: everything the pose bound reads.
  void sample_grasps() {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double phase = 2.0 * M_PI * unit(rng_);
    const int k = options_.pose_samples;
    for (int i = 0; i < k; ++i)
      grasps_.push_back(nlp::touch_grasp(problem_, phase + 2.0 * M_PI * i / k, 0.5 * nopt_.touch_max_m));
    start_ok_.assign(static_cast<size_t>(k), false);
    for (const double margin : {nopt_.margin_m, nopt_.min_margin_m}) {  // comfortably, else narrowly
      bool any = false;
      for (int i = 0; i < k; ++i)
        if (nlp::agent_ok(problem_, from_.p_WO + grasps_[static_cast<size_t>(i)], margin))
          any = start_ok_[static_cast<size_t>(i)] = true;
      if (any || margin <= nopt_.min_margin_m) break;
    }
    // Placements keep the comfortable margin where any grasp allows one; only a goal that no grasp can
    // reach with it gets the narrow-passage margin (a place near a wall is where the replay is tightest).
    finals_.assign(static_cast<size_t>(k), std::nullopt);
    for (const double margin : {nopt_.margin_m, nopt_.min_margin_m}) {
      bool any = false;
      for (int i = 0; i < k && Clock::now() < deadline_; ++i)
        if ((finals_[static_cast<size_t>(i)] =
                 nlp::find_placement(problem_, goal_, grasps_[static_cast<size_t>(i)], margin, true, rng_)))
          any = true;
      if (any || margin <= nopt_.min_margin_m) break;
    }
  }

  [[nodiscard]] int sector_of(int grasp) const { return grasp * options_.sectors / options_.pose_samples; }

  /// The grasps of `sector` that may serve pair `pair` of a skeleton with `pairs` pairs: free at the
  /// start (first pair), with a free placement in the goal (last pair); any grasp of a middle pair.
  [[nodiscard]] std::vector<int> usable(int sector, int pair, int pairs) const {
    std::vector<int> out;
    for (int i = 0; i < options_.pose_samples; ++i) {
      if (sector_of(i) != sector) continue;
      if (pair == 0 && !start_ok_[static_cast<size_t>(i)]) continue;
      if (pair + 1 == pairs && !finals_[static_cast<size_t>(i)]) continue;
      out.push_back(i);
    }
    return out;
  }

  /// Creates the skeleton `sectors` and runs its pose bound: queued if it passes. Unless its first
  /// pair fails (which fails every extension of it too) it may be extended by grow().
  void add_node(std::vector<int> sectors) {
    const int pairs = static_cast<int>(sectors.size());
    const auto first = usable(sectors.front(), 0, std::max(pairs, 2));  // free at the start
    const auto last = usable(sectors.back(), pairs - 1, pairs);
    if (first.empty()) return;
    if (!last.empty()) {
      Node node;
      node.sectors = sectors;
      const double per_sector = static_cast<double>(options_.pose_samples) / options_.sectors;
      node.fitness = std::min(1.0, static_cast<double>(first.size()) / per_sector) *
                     std::min(1.0, static_cast<double>(last.size()) / per_sector);
      nodes_.push_back(std::move(node));
      push(static_cast<int>(nodes_.size()) - 1);
    }
    frontier_.push_back(std::move(sectors));
  }

  /// One pair more: the children of the deepest skeletons whose first pair passed (in another sector
  /// than their last pair: the same side again, one pair would have done), at most kMaxFrontier.
  void grow() {
    std::vector<std::vector<int>> parents;
    parents.swap(frontier_);
    ++depth_;
    for (const auto& parent : parents) {
      for (int s = 0; s < options_.sectors && frontier_.size() < kMaxFrontier; ++s) {
        if (s == parent.back()) continue;
        std::vector<int> child = parent;
        child.push_back(s);
        add_node(std::move(child));
      }
    }
  }

  /// Best first: fewer pairs; at equal depth, keyframe bounds of all skeletons before path bounds,
  /// keyframe bounds by pose-bound fitness, path bounds by keyframe cost; retries after the others.
  [[nodiscard]] double priority(const Node& node) const {
    const double depth = static_cast<double>(node.sectors.size());
    const double retry = 0.2 * node.attempts;
    if (node.level == Level::kPose) return depth + 0.1 * (1.0 - node.fitness) + retry;
    return depth + 0.5 + 0.4 * node.keyframe_cost / (node.keyframe_cost + 1.0) + retry;
  }

  void push(int n) { queue_.emplace(priority(nodes_[static_cast<size_t>(n)]), n); }
  int pop() {
    const int n = queue_.top().second;
    queue_.pop();
    return n;
  }

  void retry_or_prune(int n) {
    Node& node = nodes_[static_cast<size_t>(n)];
    if (++node.attempts < options_.keyframe_restarts) push(n);
  }

  [[nodiscard]] std::string label(const Node& node) const {
    return std::to_string(node.sectors.size()) + (node.sectors.size() == 1 ? " pair" : " pairs");
  }

  /// The keyframe bound: one configuration per mode switch, solved jointly; the first attempt starts
  /// from the middle of each pair's usable grasps, later ones from random ones.
  bool keyframe_bound(Node& node) {
    const int pairs = static_cast<int>(node.sectors.size());
    std::vector<Vec2> g0, p0;
    for (int k = 0; k < pairs; ++k) {
      const auto cands = usable(node.sectors[static_cast<size_t>(k)], k, pairs);
      const size_t pick = node.attempts == 0 ? cands.size() / 2
                                             : std::uniform_int_distribution<size_t>(0, cands.size() - 1)(rng_);
      const int gi = cands[pick];
      g0.push_back(grasps_[static_cast<size_t>(gi)]);
      if (k + 1 == pairs) {
        p0.push_back(*finals_[static_cast<size_t>(gi)]);
      } else {
        const auto q = placement(problem_, anywhere_, g0.back(), nopt_, false, rng_);
        p0.push_back(q ? *q : anywhere_.center());
      }
    }
    nlp::SkeletonSpec& spec = node.spec;
    spec = {};
    spec.p_WA0 = from_.p_WA;
    spec.p_WO0 = from_.p_WO;
    spec.anchors.assign(static_cast<size_t>(pairs), std::nullopt);
    spec.place_regions.assign(static_cast<size_t>(pairs), anywhere_);
    spec.place_regions.back() = goal_;
    spec.keyframes = true;
    nlp::TrajectoryValues guess;
    nlp::initial_guess(problem_, spec, g0, p0, nopt_, guess, deadline_);
    const auto key = nlp::solve_trajectory(problem_, spec, guess, nopt_, deadline_);
    ++out_.nlp_solves;
    if (!key.feasible) {
      out_.failure = "keyframe bound (" + label(node) + "): " + key.status;
      out_.cause = key.status == "deadline" ? FailureCause::kDeadline : FailureCause::kKeyframeBound;
      return false;
    }
    node.level = Level::kKeyframe;
    node.keyframe_cost = key.cost;
    node.keyframes = key.values;
    node.sampled_grasps = std::move(g0);
    node.sampled_places = std::move(p0);
    return true;
  }

  /// The path bound: the full trajectory NLP initialised from grid paths between the keyframes (or,
  /// where those have no grid path, e.g. a grasp the keyframe NLP moved out of the agent's reach,
  /// between the pose-bound samples the keyframe NLP started from), then the densified check
  /// (re-solved once with 0.6 times the step on a corner cut).
  Segment path_bound(const Node& node) {
    nlp::SkeletonSpec spec = node.spec;
    spec.keyframes = false;
    spec.object_midpoints = sharp_corners(*problem_.scene);
    for (const double step_scale : {1.0, 0.6}) {
      if (Clock::now() >= deadline_) break;
      spec.max_step = step_scale * max_step(problem_, nopt_);
      nlp::TrajectoryValues guess;
      std::vector<bool> narrow;
      if (!nlp::initial_guess(problem_, spec, node.keyframes.grasps, node.keyframes.places, nopt_, guess, deadline_,
                              &narrow) &&
          !nlp::initial_guess(problem_, spec, node.sampled_grasps, node.sampled_places, nopt_, guess, deadline_,
                              &narrow)) {
        out_.failure = "path bound (" + label(node) + "): no seed path between the keyframes";
        out_.cause = FailureCause::kNoPathSeed;
        break;
      }
      const auto [res, popt] =
          solve_with_margins(problem_, spec, guess, narrow, nopt_, step_scale, deadline_, out_.nlp_solves);
      if (!res.feasible) {
        out_.failure = "path bound (" + label(node) + "): " + res.status;
        out_.cause = nlp_cause(res.status);
        break;
      }
      std::string failure;
      Segment seg = success_segment(problem_, spec, res.values, popt, goal_, failure);
      seg.nlp_solves = out_.nlp_solves;
      if (seg.success) return seg;
      out_.failure = "densified check (" + label(node) + "): " + failure;
      out_.cause = FailureCause::kDensifiedCheck;
    }
    return {};
  }

  const Problem& problem_;
  const Config from_;
  const Rect goal_;
  const LgpOptions& options_;
  const NlpOptions& nopt_;
  const Deadline deadline_;
  std::mt19937_64 rng_;
  const Rect anywhere_;          ///< where intermediate places may put the object
  std::vector<Vec2> grasps_;     ///< pose_samples touching grasps p_OA
  std::vector<bool> start_ok_;   ///< per grasp: its pick at the start is free
  std::vector<std::optional<Vec2>> finals_;  ///< per grasp: a free placement in the goal
  std::vector<Node> nodes_;
  /// (priority, node), smallest first; ties by creation order (deterministic).
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> queue_;
  std::vector<int> keyframe_solves_;  ///< per depth: keyframe bounds run
  /// Skeletons of the deepest depth created so far whose first pair passed the pose bound (grow()
  /// extends them); capped so that a large max_depth cannot exhaust memory.
  static constexpr size_t kMaxFrontier = 256;
  std::vector<std::vector<int>> frontier_;
  int depth_ = 1;  ///< the deepest skeletons created so far (pairs)
  Segment out_;
};

}  // namespace

Segment solve_lgp(const Problem& problem, const Config& from, const Rect& goal,
                  const LgpOptions& options, Deadline deadline) {
  validate(problem, options.nlp);
  if (options.max_depth < 1) throw InputError("nlp: LgpOptions.max_depth: must be >= 1");
  if (options.pose_samples < 1) throw InputError("nlp: LgpOptions.pose_samples: must be >= 1");
  if (options.keyframe_restarts < 1) throw InputError("nlp: LgpOptions.keyframe_restarts: must be >= 1");
  if (options.sectors < 1 || options.sectors > options.pose_samples)
    throw InputError("nlp: LgpOptions.sectors: must be in [1, pose_samples]");
  return SkeletonSearch(problem, from, goal, options, deadline).run();
}

}  // namespace regrasp
