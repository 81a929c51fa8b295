/// \file use_grasp (the refiner's 2-phase NLP) and solve_lgp (multi-bound tree search over skeletons).
#include "nlp/lgp.h"

#include <algorithm>
#include <cmath>
#include <limits>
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
  if (!(o.margin_m >= 0.0)) bad("margin_m", "must be >= 0");
  if (!(o.min_margin_m >= 0.0 && o.min_margin_m <= o.margin_m)) bad("min_margin_m", "must be in [0, margin_m]");
  if (!(o.touch_max_m > 0.0)) bad("touch_max_m", "must be > 0");
  if (!(o.object_clearance_m >= 0.0)) bad("object_clearance_m", "must be >= 0");
  if (!(o.anchor_tol_m > 0.0)) bad("anchor_tol_m", "must be > 0");
  if (!(o.penetration_tol_m > 0.0)) bad("penetration_tol_m", "must be > 0");
  if (!(o.max_speed_mps > 0.0)) bad("max_speed_mps", "must be > 0");
  if (!(o.min_step_time_s > 0.0)) bad("min_step_time_s", "must be > 0");
  if (!(o.grid_m > 0.0)) bad("grid_m", "must be > 0");
  if (o.restarts < 1) bad("restarts", "must be >= 1");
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
  const auto free = nlp::agent_free_fn(problem, from.p_WO, options.min_margin_m - cell_m / std::sqrt(2.0));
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

Segment solve_lgp(const Problem& problem, const Config& from, const Rect& goal,
                  const LgpOptions& options, Deadline deadline) {
  validate(problem, options.nlp);
  if (options.max_depth < 1) throw InputError("nlp: LgpOptions.max_depth: must be >= 1");
  if (options.pose_samples < 1) throw InputError("nlp: LgpOptions.pose_samples: must be >= 1");
  if (options.keyframe_restarts < 1) throw InputError("nlp: LgpOptions.keyframe_restarts: must be >= 1");
  const NlpOptions& nopt = options.nlp;
  Segment out;
  out.failure = "pose bound infeasible for every skeleton";
  out.cause = FailureCause::kPoseBound;
  std::mt19937_64 rng(nopt.seed);
  const Rect anywhere = problem.scene->object_center_bounds();

  // Candidate grasps: touching grasps in evenly spaced directions (seeded phase). They serve the
  // pose bound and the initialisation of the keyframe bound.
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double phase = 2.0 * M_PI * unit(rng);
  std::vector<Vec2> grasps;
  for (int i = 0; i < options.pose_samples; ++i)
    grasps.push_back(nlp::touch_grasp(problem, phase + 2.0 * M_PI * i / options.pose_samples,
                                      0.5 * nopt.touch_max_m));
  std::vector<int> start_ok;  // grasps whose pick at the start is free (comfortably, else narrowly)
  for (const double margin : {nopt.margin_m, nopt.min_margin_m}) {
    for (int i = 0; i < options.pose_samples; ++i)
      if (nlp::agent_ok(problem, from.p_WO + grasps[static_cast<size_t>(i)], margin)) start_ok.push_back(i);
    if (!start_ok.empty() || margin <= nopt.min_margin_m) break;
  }
  // Pose bound: a final configuration (grasp, placement in the goal) that is free.
  struct Final { int grasp; Vec2 place; };
  std::vector<Final> finals;
  // Placements keep the comfortable margin where any grasp allows one; only a goal that no grasp can
  // reach with it gets the narrow-passage margin (a place near a wall is where the replay is tightest).
  for (const double margin : {nopt.margin_m, nopt.min_margin_m}) {
    for (int i = 0; i < options.pose_samples && Clock::now() < deadline; ++i)
      if (auto q = nlp::find_placement(problem, goal, grasps[static_cast<size_t>(i)], margin, true, rng))
        finals.push_back({i, *q});
    if (!finals.empty() || margin <= nopt.min_margin_m) break;
  }

  for (int depth = 1; depth <= options.max_depth && Clock::now() < deadline; ++depth) {
    // Pose bound of the skeleton with `depth` pick/place pairs: with one pair the same grasp must
    // also be free at the start.
    std::vector<Final> cands;
    for (const auto& f : finals)
      if (depth > 1 || std::find(start_ok.begin(), start_ok.end(), f.grasp) != start_ok.end())
        cands.push_back(f);
    if (cands.empty() || start_ok.empty()) continue;  // pruned by the pose bound

    for (int attempt = 0; attempt < options.keyframe_restarts && Clock::now() < deadline; ++attempt) {
      // Keyframe bound: one configuration per mode switch, solved jointly.
      const Final& fin = attempt == 0 ? cands.front()
                                      : cands[std::uniform_int_distribution<size_t>(0, cands.size() - 1)(rng)];
      std::vector<Vec2> g0(static_cast<size_t>(depth)), p0(static_cast<size_t>(depth));
      std::vector<Rect> regions(static_cast<size_t>(depth), anywhere);
      regions.back() = goal;
      for (int k = 0; k < depth; ++k) {
        const bool last = k + 1 == depth;
        int gi = last ? fin.grasp : -1;
        if (k == 0 && !last) gi = start_ok[std::uniform_int_distribution<size_t>(0, start_ok.size() - 1)(rng)];
        if (gi < 0) gi = std::uniform_int_distribution<int>(0, options.pose_samples - 1)(rng);
        g0[static_cast<size_t>(k)] = grasps[static_cast<size_t>(gi)];
        if (last) {
          p0[static_cast<size_t>(k)] = fin.place;
        } else {
          auto q = placement(problem, anywhere, g0[static_cast<size_t>(k)], nopt, false, rng);
          p0[static_cast<size_t>(k)] = q ? *q : anywhere.center();
        }
      }
      nlp::SkeletonSpec kspec;
      kspec.p_WA0 = from.p_WA;
      kspec.p_WO0 = from.p_WO;
      kspec.anchors.assign(static_cast<size_t>(depth), std::nullopt);
      kspec.place_regions = regions;
      kspec.keyframes = true;
      nlp::TrajectoryValues kguess;
      nlp::initial_guess(problem, kspec, g0, p0, nopt, kguess, deadline);
      const auto key = nlp::solve_trajectory(problem, kspec, kguess, nopt, deadline);
      ++out.nlp_solves;
      if (!key.feasible) {
        out.failure = "keyframe bound (" + std::to_string(depth) + " pairs): " + key.status;
        out.cause = key.status == "deadline" ? FailureCause::kDeadline : FailureCause::kKeyframeBound;
        continue;
      }
      // Path bound: the full trajectory NLP initialised from the keyframes (re-solved once with
      // shorter steps if the densified check finds a corner cut).
      nlp::SkeletonSpec spec = kspec;
      spec.keyframes = false;
      spec.object_midpoints = sharp_corners(*problem.scene);
      for (double step_scale : {1.0, 0.6}) {
        if (Clock::now() >= deadline) break;
        spec.max_step = step_scale * max_step(problem, nopt);
        nlp::TrajectoryValues guess;
        std::vector<bool> narrow;
        if (!nlp::initial_guess(problem, spec, key.values.grasps, key.values.places, nopt, guess, deadline, &narrow)) {
          out.failure = "path bound (" + std::to_string(depth) + " pairs): no seed path between the keyframes";
          out.cause = FailureCause::kNoPathSeed;
          break;
        }
        const auto [res, popt] =
            solve_with_margins(problem, spec, guess, narrow, nopt, step_scale, deadline, out.nlp_solves);
        if (!res.feasible) {
          out.failure = "path bound (" + std::to_string(depth) + " pairs): " + res.status;
          out.cause = nlp_cause(res.status);
          break;
        }
        std::string failure;
        Segment seg = success_segment(problem, spec, res.values, popt, goal, failure);
        seg.nlp_solves = out.nlp_solves;
        if (seg.success) return seg;
        out.failure = "densified check (" + std::to_string(depth) + " pairs): " + failure;
        out.cause = FailureCause::kDensifiedCheck;
      }
    }
  }
  if (Clock::now() >= deadline && out.failure.find("deadline") == std::string::npos) {
    out.failure += " (deadline reached)";
    out.cause = FailureCause::kDeadline;
  }
  return out;
}

}  // namespace regrasp
