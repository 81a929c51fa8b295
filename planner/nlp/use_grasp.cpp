/// \file use_grasp (the refiner's 2-phase NLP: pick at a grasp, carry, place in a region) and the
/// cheap reachability queries the planners ask before it (lgp.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include "core/error.h"
#include "nlp/grid_path.h"
#include "nlp/lgp.h"
#include "nlp/phases.h"
#include "nlp/segment_solve.h"

namespace regrasp {

std::vector<bool> reachable_grasps(const Problem& problem, const Config& from, const std::vector<Vec2>& grasps,
                                   const NlpOptions& options, const Rect& window, double cell_m, int max_cells,
                                   Deadline deadline) {
  nlp::validate(problem, options);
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
  nlp::validate(problem, options);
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
  const double a0 = nlp::angle_of(anchor);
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
  nlp::validate(problem, options);
  Segment out;
  out.failure = "no attempt made (deadline)";
  out.cause = FailureCause::kDeadline;
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> unit_angle(-M_PI, M_PI);
  const double offset = 0.5 * options.touch_max_m;
  double step_scale = 1.0;
  for (int attempt = 0; attempt < options.restarts && nlp::Clock::now() < deadline; ++attempt) {
    nlp::SkeletonSpec spec;
    spec.p_WA0 = from.p_WA;
    spec.p_WO0 = from.p_WO;
    spec.anchors = {anchor_p_OA};
    spec.place_regions = {place.region};
    spec.max_step = step_scale * max_step(problem, options);
    spec.object_midpoints = nlp::sharp_corners(*problem.scene);
    nlp::TrajectoryValues guess;
    std::vector<bool> narrow;  // per phase: the seed keeps only the narrow-passage clearance
    Vec2 grasp;
    bool ready = false, placed = false;
    if (anchor_p_OA) {
      grasp = anchored_grasp(problem, from.p_WO, *anchor_p_OA, options);
      const auto q = nlp::placement(problem, place.region, grasp, options, attempt == 0, rng);
      placed = q.has_value();
      ready = q && nlp::initial_guess(problem, spec, {grasp}, {*q}, options, guess, deadline, &narrow);
    } else {
      // Free grasp: among 17 directions (towards the agent on the first attempt, a random one later,
      // then 16 evenly spaced ones: at multiples of 22.5 degrees first, at a random phase later) whose
      // pick pose is free, by decreasing pick clearance (capped at 5 cm, ties keep that order), the
      // first with a free placement in the region (a pose bound) and grid paths (at most 4 path
      // trials). The even directions find the few free picks of an object in a narrow corridor.
      std::vector<std::pair<double, Vec2>> cands;
      const double first = attempt == 0 ? nlp::angle_of(from.p_WA - from.p_WO) : unit_angle(rng);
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
        nlp::solve_with_margins(problem, spec, guess, narrow, options, step_scale, deadline, out.nlp_solves);
    if (!res.feasible) {
      out.failure = "trajectory NLP: " + res.status;
      out.cause = nlp::nlp_cause(res.status);
      continue;
    }
    std::string failure;
    Segment seg = nlp::success_segment(problem, spec, res, nopt, place.region, failure);
    seg.nlp_solves = out.nlp_solves;
    if (seg.success) return seg;
    out.failure = "densified check: " + failure;
    out.cause = FailureCause::kDensifiedCheck;
    step_scale *= 0.6;  // corner cutting between waypoints: retry with shorter steps
  }
  return out;
}

}  // namespace regrasp
