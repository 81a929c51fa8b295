/// \file Grasps, placements, initial guesses, timing and the densified check (see phases.h).
#include "nlp/phases.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/carried_pose.h"
#include "nlp/grid_path.h"

namespace regrasp::nlp {

Vec2 touch_grasp(const Problem& problem, double angle, double offset) {
  const Footprint object = footprint(problem.scene->object.shape, Pose2{});
  const double r = problem.scene->agent.radius;
  const Vec2 u(std::cos(angle), std::sin(angle));
  // Distance agent - object along the ray is increasing for a star-shaped footprint: bisect.
  double lo = 0.0, hi = circumradius(problem.scene->object.shape) + r + offset + 1e-3;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (signed_distance(object, mid * u) - r < offset ? lo : hi) = mid;
  }
  return hi * u;
}

bool agent_ok(const Problem& problem, const Vec2& p_WA, double clearance) {
  return problem.scene->agent_center_bounds().contains(p_WA) && problem.world->agent_free(p_WA, clearance);
}

bool object_ok(const Problem& problem, const Vec2& p_WO, double clearance) {
  return problem.scene->object_center_bounds().contains(p_WO) &&
         problem.world->object_free(p_WO, clearance);
}

std::optional<Vec2> find_placement(const Problem& problem, const Rect& region, const Vec2& p_OA,
                                   double clearance, bool centre_first, std::mt19937_64& rng, double yaw) {
  const Rect o = problem.scene->object_center_bounds();
  const Rect a = problem.scene->agent_center_bounds();
  Rect box{region.lo.cwiseMax(o.lo).cwiseMax(a.lo - p_OA), region.hi.cwiseMin(o.hi).cwiseMin(a.hi - p_OA)};
  if (box.empty()) return std::nullopt;
  auto ok = [&](const Vec2& q) {
    const bool object = yaw == 0.0 ? object_ok(problem, q, clearance)
                                   : o.contains(q) && problem.world->object_free(Pose2{q.x(), q.y(), yaw}, clearance);
    return object && agent_ok(problem, q + p_OA, clearance);
  };
  std::vector<Vec2> candidates;
  if (centre_first) {
    candidates.push_back(box.center());
    const int n = 4;  // a (2n+1)^2 grid ordered by distance to the centre
    std::vector<Vec2> grid;
    for (int j = -n; j <= n; ++j)
      for (int i = -n; i <= n; ++i)
        grid.push_back(box.center() + Vec2(i * box.size().x(), j * box.size().y()) / (2.0 * n));
    std::stable_sort(grid.begin(), grid.end(), [&](const Vec2& p, const Vec2& q) {
      return (p - box.center()).squaredNorm() < (q - box.center()).squaredNorm();
    });
    candidates.insert(candidates.end(), grid.begin() + 1, grid.end());
  }
  std::uniform_real_distribution<double> ux(box.lo.x(), box.hi.x()), uy(box.lo.y(), box.hi.y());
  for (int i = 0; i < 64; ++i) candidates.emplace_back(ux(rng), uy(rng));
  for (const auto& q : candidates)
    if (ok(q)) return q;
  return std::nullopt;
}

namespace {

/// A seed path (seed_path: the clearance, then the narrow-passage one, finer grids in narrow
/// passages); a straight line if none exists.
std::vector<Vec2> phase_path(const Rect& box, double cell, const Vec2& from, const Vec2& to,
                             const std::function<FreeFn(double)>& make_free, double clearance,
                             double comfort, double min_clearance, Deadline deadline, bool& ok,
                             std::vector<bool>* narrow) {
  bool tight = false;
  auto path = seed_path(box, cell, from, to, make_free, clearance, comfort, min_clearance, cell / 8.0,
                        deadline, &tight);
  if (narrow) narrow->push_back(tight);
  if (!path.empty()) return path;
  ok = false;
  return {from, to};
}

}  // namespace

int steps_for(double length, const SkeletonSpec& spec, const NlpOptions& options) {
  const int moves = static_cast<int>(std::ceil(length / (0.7 * spec.max_step)));
  return std::clamp(moves + 1, options.steps_per_phase, options.max_steps_per_phase);
}

SeedClearances seed_clearances(const NlpOptions& options) {
  SeedClearances c;
  c.clearance = options.margin_m + 0.01;
  const double floor = options.seed_min_clearance_m;
  c.min_clearance = std::min(0.25 * c.clearance, floor >= 0.0 ? std::max(options.min_margin_m, floor) : floor);
  c.comfort = std::max(options.margin_m, c.min_clearance);
  return c;
}

std::vector<Vec2> transit_seed(const Problem& problem, const Config& from, const Vec2& to, const Rect& box,
                               const NlpOptions& options, Deadline deadline) {
  const SeedClearances c = seed_clearances(options);
  return seed_path(box, options.grid_m, from.p_WA, to,
                   [&](double cl) { return agent_free_fn(problem, from.p_WO, cl, from.theta_O); }, c.clearance, c.comfort,
                   c.min_clearance, options.grid_m / 8.0, deadline);
}

bool initial_guess(const Problem& problem, SkeletonSpec& spec, const std::vector<Vec2>& grasps,
                   const std::vector<Vec2>& places, const NlpOptions& options, TrajectoryValues& guess,
                   Deadline deadline, std::vector<bool>* narrow) {
  bool ok = true;
  if (narrow) narrow->clear();
  const auto [clearance, comfort, min_clearance] = seed_clearances(options);
  const double cell = options.grid_m;
  guess = TrajectoryValues{};
  guess.grasps = grasps;
  guess.places = places;
  spec.steps.clear();
  Vec2 agent = spec.p_WA0, rest = spec.p_WO0;
  auto append = [&](const std::vector<Vec2>& path, const Vec2& offset, int steps) {
    // steps - 1 moves along the path, then the zero-velocity hold at the end.
    const auto pts = resample(path, steps - 1);
    for (int i = 1; i < steps; ++i) guess.agent.push_back(pts[static_cast<size_t>(i)] + offset);
    guess.agent.push_back(path.back() + offset);
  };
  for (size_t k = 0; k < grasps.size(); ++k) {
    const Vec2 pick = rest + grasps[k];
    if (spec.keyframes) {
      spec.steps.push_back(1);
      guess.agent.push_back(pick);
    } else {
      const auto transit = phase_path(problem.scene->agent_center_bounds(), cell, agent, pick,
                                      [&](double c) { return agent_free_fn(problem, rest, c); }, clearance,
                                      comfort, min_clearance, deadline, ok, narrow);
      const int steps = steps_for(path_length(transit), spec, options);
      spec.steps.push_back(steps);
      append(transit, Vec2::Zero(), steps);
    }
    if (spec.keyframes) {
      spec.steps.push_back(1);
      guess.agent.push_back(places[k] + grasps[k]);
    } else {
      const auto transfer = phase_path(problem.scene->object_center_bounds(), cell, rest, places[k],
                                       [&](double c) { return carried_free_fn(problem, grasps[k], c); },
                                       clearance, comfort, min_clearance, deadline, ok, narrow);
      const int steps = steps_for(path_length(transfer), spec, options);
      spec.steps.push_back(steps);
      append(transfer, grasps[k], steps);
    }
    agent = places[k] + grasps[k];
    rest = places[k];
  }
  return ok;
}

double phase_speed(double margin_m, const NlpOptions& options) {
  return options.max_speed_mps * std::clamp(margin_m / clearance::kComfortM, 0.25, 1.0);
}

std::vector<Phase> to_phases(const SkeletonSpec& spec, const TrajectoryValues& values,
                             const NlpOptions& options) {
  std::vector<Phase> phases;
  std::vector<Vec2> x{spec.p_WA0};  // x_0 .. x_N
  x.insert(x.end(), values.agent.begin(), values.agent.end());
  double t = 0.0;
  bool first = true;
  int s0 = 1;  // first step of the phase
  // Yaw mode: the yaw at step s (s = 0: the start), and the time a phase's largest turn needs.
  const bool turning = !values.yaws.empty();
  auto yaw = [&](int s) { return s == 0 ? spec.psi0 : values.yaws[static_cast<size_t>(s - 1)]; };
  auto turn_time = [&](int from, int to) {
    double largest = 0.0;
    for (int s = from; s <= to; ++s) largest = std::max(largest, std::abs(yaw(s) - yaw(s - 1)));
    const double rate = options.yaw_rate_fraction * spec.yaw_max_velocity;
    return rate > 0.0 ? largest / rate : 0.0;
  };
  for (size_t j = 0; j < spec.steps.size(); ++j) {
    const int s1 = s0 + spec.steps[j] - 1;  // last step
    double longest = 0.0, margin = options.margin_m;
    for (int s = s0; s <= s1; ++s) {
      longest = std::max(longest, (x[static_cast<size_t>(s)] - x[static_cast<size_t>(s - 1)]).norm());
      // The pose the phase ends at and its hold are where the agent stops: a narrow margin kept
      // there only (solve_in_windows) does not slow the whole phase down.
      const bool moving = !spec.ends_phase(s) || s1 - s0 < 2;
      if (!spec.step_margins.empty() && moving)
        margin = std::min(margin, spec.step_margins[static_cast<size_t>(s - 1)]);
    }
    double tau = std::max(options.min_step_time_s, longest / phase_speed(margin, options));
    if (turning) tau = std::max(tau, turn_time(s0, s1));
    Phase phase;
    phase.kind = j % 2 == 0 ? PhaseKind::kTransit : PhaseKind::kTransfer;
    if (j % 2 == 1) phase.grasp = values.grasps[j / 2];
    if (j % 2 == 1 && turning) {  // the grasp in the object's frame at the pick (the first: at theta0)
      const double th = -(j >= 3 ? values.place_yaws[j / 2 - 1] : spec.theta0), c = std::cos(th), sn = std::sin(th);
      const Vec2 g = values.grasps[j / 2];
      phase.grasp = Vec2(c * g.x() - sn * g.y(), sn * g.x() + c * g.y());
    }
    // Waypoints x_{s0-1} .. x_{s1-1} (x_{s1} repeats x_{s1-1}: the zero-velocity hold); the first
    // phase starts at t = 0, later ones one step after the previous phase's last waypoint.
    const bool last_phase = j + 1 == spec.steps.size();
    for (int s = s0 - 1; s <= (last_phase ? s1 : s1 - 1); ++s) {
      if (!first) t += tau;
      first = false;
      const Vec2& p = x[static_cast<size_t>(s)];
      phase.path.push_back({t, p.x(), p.y(), turning ? yaw(s) : 0.0});
    }
    phases.push_back(std::move(phase));
    s0 = s1 + 1;
  }
  return phases;
}

std::string check_phases(const Problem& problem, const std::vector<Phase>& phases, const Vec2& p_WO0,
                         const Rect& goal, const NlpOptions& options, double theta_O0) {
  const CollisionWorld& world = *problem.world;
  const double tol = options.penetration_tol_m;
  const bool turning = theta_O0 != 0.0 || std::any_of(phases.begin(), phases.end(), [](const Phase& ph) {
    return std::any_of(ph.path.begin(), ph.path.end(), [](const Waypoint& w) { return w.yaw != 0.0; });
  });
  // The farthest a carried point can be from the agent centre: a turn of d rad moves it by at most
  // this times d (turning plans only).
  const double reach = 2.0 * circumradius(problem.scene->object.shape) + problem.scene->agent.radius + 0.05;
  // An agent that is not one disc: its body is checked at the interpolated yaw, and a turn of d rad
  // moves its points by at most its circumradius times d (in transit too).
  const bool body = !problem.scene->agent.round();
  char buf[200];
  Vec2 rest = p_WO0;
  double rest_yaw = theta_O0;  // the resting object's yaw (turning plans)
  std::optional<Waypoint> prev;
  for (size_t j = 0; j < phases.size(); ++j) {
    const Phase& ph = phases[j];
    const bool transfer = ph.kind == PhaseKind::kTransfer;
    const double pick_yaw = ph.path.front().yaw;
    // The carried object's pose with the agent at p, yaw psi.
    auto object_at = [&](const Vec2& p, double psi) -> Pose2 {
      if (!turning) { const Vec2 c = p - *ph.grasp; return {c.x(), c.y(), 0.0}; }
      const double th = rest_yaw + psi - pick_yaw;
      const Vec2 c = p - rotated(th, *ph.grasp);
      return {c.x(), c.y(), th};
    };
    auto resting = [&](const Vec2& p, double psi) {
      if (body) return world.agent_object(Pose2{p.x(), p.y(), psi}, Pose2{rest.x(), rest.y(), rest_yaw});
      return turning ? world.agent_object(p, Pose2{rest.x(), rest.y(), rest_yaw}) : world.agent_object(p, rest);
    };
    if (transfer) {
      const Vec2 a0(ph.path.front().x, ph.path.front().y);
      const Pose2 o0 = object_at(a0, pick_yaw);
      const double d = resting(a0, pick_yaw).distance;
      if ((o0.position() - rest).norm() > 1e-3 || d > options.touch_max_m + 1e-3 || d < -1e-3) {
        std::snprintf(buf, sizeof buf, "phase %zu: the pick does not touch the resting object (distance %.4f m)", j, d);
        return buf;
      }
    }
    for (const Waypoint& w : ph.path) {
      const Vec2 b(w.x, w.y);
      const Vec2 a = prev ? Vec2(prev->x, prev->y) : b;
      const double ya = prev ? prev->yaw : w.yaw;
      const double arc = turning && transfer ? reach * std::abs(w.yaw - ya)
                         : body             ? problem.scene->agent.radius * std::abs(w.yaw - ya)
                                            : 0.0;
      const int n = std::max(1, static_cast<int>(std::ceil(std::max((b - a).norm(), arc) / 0.002)));
      for (int i = prev ? 1 : 0; i <= n; ++i) {
        const double u = static_cast<double>(i) / n;
        const Vec2 p = a + (b - a) * u;
        const double psi = ya + (w.yaw - ya) * u;
        const double da = body ? world.agent_nearest(Pose2{p.x(), p.y(), psi}, 0.05).distance
                               : world.agent_nearest(p, 0.05).distance;
        if (da < -tol) {
          std::snprintf(buf, sizeof buf, "phase %zu: agent penetrates an obstacle by %.4f m at (%.3f, %.3f)", j, -da, p.x(), p.y());
          return buf;
        }
        if (transfer) {
          const Pose2 o = object_at(p, psi);
          const double dobj = turning ? world.object_nearest(o, 0.05).distance
                                      : world.object_nearest(o.position(), 0.05).distance;
          if (dobj < -tol) {
            std::snprintf(buf, sizeof buf, "phase %zu: carried object penetrates an obstacle by %.4f m", j, -dobj);
            return buf;
          }
        } else {
          const double dao = resting(p, psi).distance;
          if (dao < -5e-4) {
            std::snprintf(buf, sizeof buf, "phase %zu: transit pushes the resting object (distance %.4f m)", j, dao);
            return buf;
          }
        }
      }
      prev = w;
    }
    if (transfer) {
      const Pose2 o = object_at(Vec2(ph.path.back().x, ph.path.back().y), ph.path.back().yaw);
      rest = o.position();
      rest_yaw = o.yaw;
    }
  }
  if (!goal.contains(rest)) {
    std::snprintf(buf, sizeof buf, "the object ends at (%.3f, %.3f), outside the goal", rest.x(), rest.y());
    return buf;
  }
  return {};
}

}  // namespace regrasp::nlp
