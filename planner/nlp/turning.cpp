/// \file Turning what it carries: the one-turn seed and the yaw-mode pick/place (see turning.h).
#include "nlp/turning.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <unordered_map>
#include <unordered_set>

#include "core/carried_pose.h"
#include "core/clock.h"
#include "core/error.h"
#include "nlp/astar.h"
#include "nlp/grid_path.h"
#include "nlp/phases.h"
#include "nlp/trajectory_nlp.h"

namespace regrasp {
namespace {

/// The seed grids of turning_use_grasp(), in turn: a shift (cells) and TurnSeedOptions::snap_steps.
struct SeedGrid final {
  Vec2 shift;
  int snap_steps = 0;
};

/// Seed grids of turning_use_grasp(): unshifted, then shifted by half a cell diagonally, along x,
/// along y, then, only where none of them gave a seed for any grasp, unshifted with nodes snapped to
/// free points 1/8 cell apart (kTurnSeedSnapSteps), within what is left of the expansion budget.
/// Orientation dev set: the three sofa failures had a doorway 4 cm wider than the agent (2 cm
/// slack, 1.6 cm after the seed clearance) and no row of the unshifted grid within it, so shifts: a
/// 5 cm grid has a row of cells within 1.25 cm of any line in one of the four. They do not help where
/// one way passes several such passages at unrelated positions: yawed-slot_dev_012 of the 60-problem
/// dev set (seeds 1-60; three detour gaps of 2r + 4 cm, 1.6 cm of play either side of their centre
/// lines after the seed clearance) had each gap's centre line 2.0-2.3 cm from the columns of one of
/// the two x offsets, so no grid held all three and no seed was found (seeds 1-3). The snapped grid
/// comes last and only where no grid gave a seed: second, or wherever a seed existed, its seeds
/// replaced the shifted grids' (yawed-staircase_dev_005: start turn of 4 NLPs solved, 25 s, before;
/// 6 failed NLPs, 51 s, with it second) or, slightly shorter, passed kMaxTurnTransferSteps into yaw
/// NLPs that ran to max_cpu_time (yawed-serpentine_dev_005: 10 s before, a timeout). No budget of its
/// own: with one, every call that found no seed ran 3M expansions more, and three yawed serpentines
/// that try up to 6 final turns timed out.
const std::array<SeedGrid, 5> kTurnSeedGrids = {SeedGrid{Vec2(0.0, 0.0), 0}, SeedGrid{Vec2(0.5, 0.5), 0},
                                                SeedGrid{Vec2(0.5, 0.0), 0}, SeedGrid{Vec2(0.0, 0.5), 0},
                                                SeedGrid{Vec2(0.0, 0.0), kTurnSeedSnapSteps}};

/// The (agent cell, turn) grid of turning_seed(): cells of `cell` over the agent's bounds, turns
/// t * step for t in [t_lo, t_hi]; node key ((t - t_lo) * ny + j) * nx + i.
struct YawGrid {
  Vec2 origin;  // centre of cell (0, 0)
  double cell = 0.05, step = 0.1;
  int nx = 0, ny = 0, t_lo = 0, t_hi = 0;
  [[nodiscard]] long long key(int i, int j, int t) const {
    return (static_cast<long long>(t - t_lo) * ny + j) * nx + i;
  }
  [[nodiscard]] int i_of(long long k) const { return static_cast<int>(k % nx); }
  [[nodiscard]] int j_of(long long k) const { return static_cast<int>((k / nx) % ny); }
  [[nodiscard]] int t_of(long long k) const { return static_cast<int>(k / (static_cast<long long>(nx) * ny)) + t_lo; }
  [[nodiscard]] Vec2 center(long long k) const { return origin + cell * Vec2(i_of(k), j_of(k)); }
  [[nodiscard]] bool inside(int i, int j, int t) const { return i >= 0 && j >= 0 && i < nx && j < ny && t >= t_lo && t <= t_hi; }
};

/// Appends `moves` evenly spaced points of the segment (a, ya) - (b, yb), a left out.
void append_segment(const Vec2& a, double ya, const Vec2& b, double yb, int moves, std::vector<Vec2>& agent,
                    std::vector<double>& yaws) {
  for (int i = 1; i <= moves; ++i) {
    const double u = static_cast<double>(i) / moves;
    agent.push_back(a + u * (b - a));
    yaws.push_back(ya + u * (yb - ya));
  }
}

/// Moves per segment of the seed's transfer: at most 0.7 of the step rule `step` (m) and of the
/// largest turn per step `yaw_step` (rad) each.
std::vector<int> transfer_moves(const TurnSeed& seed, double step, double yaw_step) {
  std::vector<int> moves;
  for (size_t i = 0; i + 1 < seed.agent.size(); ++i) {
    const double dp = (seed.agent[i + 1] - seed.agent[i]).norm(), dt = std::abs(seed.turn[i + 1] - seed.turn[i]);
    moves.push_back(static_cast<int>(std::ceil(std::max(dp / (0.7 * step), dt / (0.7 * yaw_step)))));
  }
  return moves;
}

/// The points of a cell turning_seed() tries for a node (cells, relative to its centre): the centre,
/// then with `steps` > 0 the offsets +-k / (2 steps) along x, then along y, k = 1 .. steps.
std::vector<Vec2> snap_offsets(int steps) {
  std::vector<Vec2> out = {Vec2(0.0, 0.0)};
  for (const int axis : {0, 1})
    for (int k = 1; k <= steps; ++k)
      for (const double sign : {1.0, -1.0}) {
        Vec2 o(0.0, 0.0);
        o[axis] = sign * k / (2.0 * steps);
        out.push_back(o);
      }
  return out;
}

/// The (agent cell, turn) grid of a seed from the joint's value psi_A: cells over the agent's bounds,
/// centred and shifted by TurnSeedOptions::shift_cells, turns within the joint's limits.
YawGrid yaw_grid(const Scene& scene, double psi_A, const TurnSeedOptions& o) {
  const YawJoint& joint = *scene.agent.yaw;
  YawGrid grid;
  grid.cell = o.cell_m;
  grid.step = 2.0 * M_PI / o.bins;
  const Rect abox = scene.agent_center_bounds();
  grid.nx = std::max(1, static_cast<int>(std::floor(abox.size().x() / grid.cell)));
  grid.ny = std::max(1, static_cast<int>(std::floor(abox.size().y() / grid.cell)));
  // Centred, then shifted by at most half a cell: every cell centre stays inside abox.
  grid.origin = abox.center() - 0.5 * grid.cell * Vec2(grid.nx - 1, grid.ny - 1) +
                grid.cell * o.shift_cells.cwiseMax(0.0).cwiseMin(0.5);
  grid.t_lo = joint.continuous ? -o.bins : static_cast<int>(std::ceil((joint.lower - psi_A) / grid.step));
  grid.t_hi = joint.continuous ? o.bins : static_cast<int>(std::floor((joint.upper - psi_A) / grid.step));
  return grid;
}

/// The free node at turn t nearest p (by at(key), its agent position) within 2 cells; -1 if none.
template <class Free, class At>
long long nearest_node(const YawGrid& grid, Free&& free, At&& at, const Vec2& p, int t) {
  const Vec2 q = (p - grid.origin) / grid.cell;
  const int ci = static_cast<int>(std::lround(q.x())), cj = static_cast<int>(std::lround(q.y()));
  long long best = -1;
  double best_d = 1e300;
  for (int dj = -2; dj <= 2; ++dj)
    for (int di = -2; di <= 2; ++di)
      if (free(ci + di, cj + dj, t)) {
        const double d = (at(grid.key(ci + di, cj + dj, t)) - p).squaredNorm();
        if (d < best_d) { best_d = d; best = grid.key(ci + di, cj + dj, t); }
      }
  return best;
}

/// A*'s moves on the grid: to the 8 neighbour cells (a diagonal only where both side cells are free,
/// cost 1 or sqrt 2) or one bin's turn in place (cost turn_cost).
template <class Free, class Relax>
void grid_moves(const YawGrid& grid, Free&& free, double turn_cost, long long u, Relax&& relax) {
  const int ui = grid.i_of(u), uj = grid.j_of(u), ut = grid.t_of(u);
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      if ((di == 0 && dj == 0) || !free(ui + di, uj + dj, ut)) continue;
      if (di != 0 && dj != 0 && (!free(ui + di, uj, ut) || !free(ui, uj + dj, ut))) continue;
      relax(grid.key(ui + di, uj + dj, ut), (di != 0 && dj != 0) ? std::sqrt(2.0) : 1.0);
    }
  for (int dt : {-1, 1})
    if (free(ui, uj, ut + dt)) relax(grid.key(ui, uj, ut + dt), turn_cost);
}

/// The octile distance to the goal's cell plus turn_cost per bin to t_goal (cells).
double grid_heuristic(const YawGrid& grid, long long goal, int t_goal, double turn_cost, long long v) {
  const double dx = std::abs(grid.i_of(v) - grid.i_of(goal)), dy = std::abs(grid.j_of(v) - grid.j_of(goal));
  return std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy) + turn_cost * std::abs(grid.t_of(v) - t_goal);
}

}  // namespace

std::vector<int> turning_transfer_moves(const Problem& problem, const TurnSeed& seed, const NlpOptions& options) {
  const double step = max_step(problem, options);
  return transfer_moves(seed, step, nlp::max_yaw_step(problem, step));
}

std::optional<TurnSeed> turning_seed(const Problem& problem, const Config& from, const Vec2& p_OA, const Rect& region,
                                     const std::optional<std::pair<double, double>>& final_yaw,
                                     const NlpOptions& options, const TurnSeedOptions& seed_options,
                                     Deadline deadline, long long* expanded) {
  const Scene& scene = *problem.scene;
  if (!scene.agent.yaw) return std::nullopt;
  const double clearance = nlp::seed_clearances(options).min_clearance;
  const YawGrid grid = yaw_grid(scene, from.psi_A, seed_options);
  // Free nodes: the agent and the object it carries turned by t * step keep the clearance.
  std::vector<nlp::FreeFn> free_t;
  for (int t = grid.t_lo; t <= grid.t_hi; ++t) {
    const double turn = t * grid.step;
    free_t.push_back(nlp::carried_free_fn(problem, rotated(turn, p_OA), clearance, from.theta_O + turn));
  }
  // A node's agent position: its cell centre, or with snap_steps the first free point of
  // snap_offsets() in its cell (NaN where none is free).
  const std::vector<Vec2> offsets = snap_offsets(seed_options.snap_steps);
  std::unordered_map<long long, Vec2> cache;
  auto where = [&](long long k) -> const Vec2& {
    const auto [it, fresh] = cache.try_emplace(k, Vec2(std::nan(""), 0.0));
    if (fresh) {
      const int t = grid.t_of(k);
      const nlp::FreeFn& is_free = free_t[static_cast<size_t>(t - grid.t_lo)];
      const Vec2 g = rotated(t * grid.step, p_OA);
      for (const Vec2& o : offsets) {
        const Vec2 p = grid.center(k) + grid.cell * o;
        if (is_free(p - g)) { it->second = p; break; }
      }
    }
    return it->second;
  };
  auto free = [&](int i, int j, int t) { return grid.inside(i, j, t) && !std::isnan(where(grid.key(i, j, t)).x()); };
  const double reach = p_OA.norm() + circumradius(scene.object.shape);
  const double turn_cost = reach * grid.step / grid.cell;  // the farthest point's arc, in cells
  auto nearest_free = [&](const Vec2& p, int t) { return nearest_node(grid, free, where, p, t); };
  std::mt19937_64 rng(options.seed);
  const Vec2 pick = from.p_WO + p_OA;
  const long long start = nearest_free(pick, 0);
  if (start < 0) return std::nullopt;
  // Once one goal turn's A* has run out of open nodes, the nodes it closed are all the start reaches:
  // a later goal outside them is skipped (the same seeds, without a full search per goal turn).
  std::unordered_set<long long> component;
  bool component_known = false;
  long long used = 0;  // A* expansions of this call
  // Goal turns +1, -1, +2, ... bins up to half a turn, then none at all (a way that turns and turns
  // back, as through a doorway). With a final yaw, those within half a bin of its range: the NLP
  // places the yaw inside it.
  std::vector<int> goal_turns;
  for (int t = 1; t <= seed_options.bins / 2; ++t) goal_turns.insert(goal_turns.end(), {t, -t});
  goal_turns.push_back(0);
  for (const int t_goal : goal_turns) {
    if (Clock::now() >= deadline || used >= seed_options.max_total_expansions) return std::nullopt;
    if (t_goal < grid.t_lo || t_goal > grid.t_hi) continue;
    const double turn = t_goal * grid.step;
    if (final_yaw && angle_between(from.theta_O + turn, 0.5 * (final_yaw->first + final_yaw->second)) >
                         0.5 * (final_yaw->second - final_yaw->first) + 0.5 * grid.step)
      continue;
    const Vec2 g = rotated(turn, p_OA);
    std::optional<Vec2> q;
    for (const double margin : {options.margin_m, options.min_margin_m})
      if (!q) q = nlp::find_placement(problem, region, g, margin, true, rng, from.theta_O + turn);
    if (!q) continue;
    const long long goal = nearest_free(*q + g, t_goal);
    if (goal < 0 || (component_known && !component.count(goal))) continue;
    auto heuristic = [&](long long v) { return grid_heuristic(grid, goal, t_goal, turn_cost, v); };
    auto expand = [&](long long u, auto&& relax) { grid_moves(grid, free, turn_cost, u, relax); };
    int n = 0;
    const int budget = static_cast<int>(std::min<long long>(seed_options.max_expansions,
                                                            seed_options.max_total_expansions - used));
    const auto keys = nlp::astar(start, goal, expand, heuristic, budget, deadline,
                                 component_known ? nullptr : &component, &n);
    used += n;
    if (expanded != nullptr) *expanded += n;
    if (keys.empty()) {
      component_known = component_known || !component.empty();
      continue;
    }
    TurnSeed seed;
    seed.agent.push_back(pick);
    seed.turn.push_back(0.0);
    for (long long k : keys) {
      seed.agent.push_back(where(k));
      seed.turn.push_back(grid.t_of(k) * grid.step);
    }
    seed.agent.push_back(*q + g);
    seed.turn.push_back(turn);
    seed.place = *q;
    seed.place_turn = turn;
    return seed;
  }
  return std::nullopt;
}

std::optional<BodyPath> body_transit_seed(const Problem& problem, const Config& from, const Vec2& to, double to_yaw,
                                          double clearance, const TurnSeedOptions& seed_options, Deadline deadline) {
  const Scene& scene = *problem.scene;
  if (!scene.agent.yaw) return std::nullopt;
  const CollisionWorld& world = *problem.world;
  const YawGrid grid = yaw_grid(scene, from.psi_A, seed_options);
  const Pose2 rest{from.p_WO.x(), from.p_WO.y(), from.theta_O};
  // The body at X keeps the clearance from the obstacles and the resting object.
  auto clear = [&](const Pose2& X) {
    return world.agent_free(X, clearance) && world.agent_object(X, rest).distance >= clearance;
  };
  std::unordered_map<long long, char> known;
  auto free = [&](int i, int j, int t) {
    if (!grid.inside(i, j, t)) return false;
    const auto [it, fresh] = known.try_emplace(grid.key(i, j, t), 0);
    if (fresh) {
      const Vec2 p = grid.center(grid.key(i, j, t));
      const Pose2 X{p.x(), p.y(), from.psi_A + t * grid.step};
      it->second = clear(X) ? 1 : 0;
    }
    return it->second != 0;
  };
  auto centre = [&](long long k) { return grid.center(k); };
  auto nearest_free = [&](const Vec2& p, int t) { return nearest_node(grid, free, centre, p, t); };
  const int t_goal = static_cast<int>(std::lround((to_yaw - from.psi_A) / grid.step));
  const long long start = nearest_free(from.p_WA, 0), goal = nearest_free(to, t_goal);
  if (start < 0 || goal < 0) return std::nullopt;
  const double turn_cost = scene.agent.radius * grid.step / grid.cell;  // the body's farthest point's arc, in cells
  auto heuristic = [&](long long v) { return grid_heuristic(grid, goal, t_goal, turn_cost, v); };
  auto expand = [&](long long u, auto&& relax) { grid_moves(grid, free, turn_cost, u, relax); };
  const auto keys = nlp::astar(start, goal, expand, heuristic, seed_options.max_expansions, deadline);
  if (keys.empty()) return std::nullopt;
  // The nodes shortcut greedily: from each kept node the farthest one the body reaches on a straight
  // piece (position and yaw linear), checked every kBodyShortcutStepM and kBodyShortcutStepRad. A
  // trajectory NLP seeded by the raw 8-neighbour path with its turns in place ended at max_iter on
  // scenes/test/pusher_doorway.yaml; the shortcut one solved (tests/planner/nlp, [seed]).
  auto pose_of = [&](long long k) { return Pose2{grid.center(k).x(), grid.center(k).y(), from.psi_A + grid.t_of(k) * grid.step}; };
  auto straight = [&](const Pose2& a, const Pose2& b) {
    const double len = (b.position() - a.position()).norm(), turn = std::abs(b.yaw - a.yaw);
    const int n = std::max(1, static_cast<int>(std::ceil(std::max(len / kBodyShortcutStepM, turn / kBodyShortcutStepRad))));
    for (int i = 1; i < n; ++i) {
      const double u = static_cast<double>(i) / n;
      const Vec2 p = a.position() + u * (b.position() - a.position());
      const Pose2 X{p.x(), p.y(), a.yaw + u * (b.yaw - a.yaw)};
      if (!clear(X)) return false;
    }
    return true;
  };
  BodyPath path;
  path.agent.push_back(from.p_WA);
  path.yaw.push_back(from.psi_A);
  for (size_t i = 0;;) {
    const Pose2 X = pose_of(keys[i]);
    path.agent.push_back(X.position());
    path.yaw.push_back(X.yaw);
    if (i + 1 >= keys.size()) break;
    size_t j = keys.size() - 1;  // the farthest node a straight piece reaches (the next one at least)
    while (j > i + 1 && !straight(X, pose_of(keys[j]))) --j;
    i = j;
  }
  path.agent.push_back(to);
  path.yaw.push_back(to_yaw);
  return path;
}

Segment turning_segment(const Problem& problem, const Config& from, const Vec2& p_OA, const TurnSeed& seed,
                        const Rect& region, const std::optional<std::pair<double, double>>& final_yaw,
                        std::optional<Vec2> anchor_p_OA, const NlpOptions& options, Deadline deadline) {
  const Scene& scene = *problem.scene;
  if (!scene.agent.yaw)
    throw InputError(scene.file.string() + ": robot: turning needs an agent with a yaw joint; use a URDF with one");
  if (seed.agent.size() < 2 || seed.turn.size() != seed.agent.size())
    throw InputError("nlp: turning seed: needs at least 2 agent positions and one turn each");
  Segment out;
  out.cause = FailureCause::kNoPathSeed;
  out.failure = "no transit seed to the pick";
  nlp::SkeletonSpec spec;
  spec.p_WA0 = from.p_WA;
  spec.p_WO0 = from.p_WO;
  spec.psi0 = from.psi_A;
  spec.theta0 = from.theta_O;
  spec.yaw_max_velocity = scene.agent.yaw->max_velocity;
  spec.anchors = {anchor_p_OA};
  spec.place_regions = {region};
  spec.max_step = max_step(problem, options);
  spec.object_midpoints = !std::holds_alternative<CylinderShape>(scene.object.shape);
  const double yaw_step = nlp::max_yaw_step(problem, spec.max_step);
  const Vec2 pick = from.p_WO + p_OA;
  const auto transit = nlp::transit_seed(problem, from, pick, scene.agent_center_bounds(), options, deadline);
  if (transit.empty()) return out;
  nlp::TrajectoryValues guess;
  // The transit: as use_grasp's seed, the yaw held.
  spec.steps = {nlp::steps_for(nlp::path_length(transit), spec, options)};
  const auto pts = nlp::resample(transit, spec.steps[0] - 1);
  for (size_t i = 1; i < pts.size(); ++i) {
    guess.agent.push_back(pts[i]);
    guess.yaws.push_back(from.psi_A);
  }
  guess.agent.push_back(pick);  // the hold before the pick
  guess.yaws.push_back(from.psi_A);
  // The transfer: each segment of the seed in moves of at most 0.7 max_step and 0.7 max_yaw_step (at
  // least steps_per_phase - 1 moves in all: the extra ones at the longest segment), then the hold.
  const size_t n_seg = seed.agent.size() - 1;
  std::vector<int> moves = transfer_moves(seed, spec.max_step, yaw_step);
  int total = 0;
  size_t longest = 0;
  auto size_of = [&](size_t i) {
    return (seed.agent[i + 1] - seed.agent[i]).norm() + std::abs(seed.turn[i + 1] - seed.turn[i]);
  };
  for (size_t i = 0; i < n_seg; ++i) {
    if (size_of(i) > size_of(longest)) longest = i;
    total += moves[i];
  }
  moves[longest] += std::max(0, options.steps_per_phase - 1 - total);
  total = std::max(total, options.steps_per_phase - 1);
  spec.steps.push_back(total + 1);
  if (total + 1 > kMaxTurnTransferSteps) {
    out.failure = "turning seed of " + std::to_string(total + 1) + " transfer steps, more than one yaw-mode NLP takes (" +
                  std::to_string(kMaxTurnTransferSteps) + ")";
    return out;
  }
  for (size_t i = 0; i < n_seg; ++i)
    append_segment(seed.agent[i], from.psi_A + seed.turn[i], seed.agent[i + 1], from.psi_A + seed.turn[i + 1],
                   moves[i], guess.agent, guess.yaws);
  guess.agent.push_back(seed.agent.back());
  guess.yaws.push_back(from.psi_A + seed.place_turn);
  guess.grasps = {p_OA};
  guess.places = {seed.place};
  guess.place_yaws = {from.theta_O + seed.place_turn};
  if (final_yaw) {  // the range on the branch of the seed's final yaw
    const double mid = 0.5 * (final_yaw->first + final_yaw->second);
    const double shift = 2.0 * M_PI * std::round((guess.place_yaws[0] - mid) / (2.0 * M_PI));
    spec.place_yaws = {{final_yaw->first + shift, final_yaw->second + shift}};
  }
  // At the comfortable margin, then (a seed through narrow passages) at the narrow one.
  for (const double margin : {options.margin_m, options.min_margin_m}) {
    if (margin < options.margin_m && options.min_margin_m >= options.margin_m) break;
    NlpOptions used = options;
    used.margin_m = margin;
    const nlp::TrajectoryResult res = nlp::solve_trajectory(problem, spec, guess, used, deadline);
    ++out.nlp_solves;
    if (!res.feasible) {
      out.failure = "trajectory NLP (yaw mode): " + res.status;
      out.cause = res.status == "deadline" ? FailureCause::kDeadline
                  : res.status == "max_iter" || res.status == "max_cpu_time" ? FailureCause::kNlpBudget
                                                                             : FailureCause::kNlpInfeasible;
      if (res.status == "deadline") break;
      continue;
    }
    Segment seg;
    seg.phases = nlp::to_phases(spec, res.values, used);
    for (Phase& ph : seg.phases) ph.fallbacks = res.fallbacks;
    const std::string failure = nlp::check_phases(problem, seg.phases, from.p_WO, region, used, from.theta_O);
    if (!failure.empty()) {
      out.failure = "densified check (yaw mode): " + failure;
      out.cause = FailureCause::kDensifiedCheck;
      continue;
    }
    seg.success = true;
    seg.nlp_solves = out.nlp_solves;
    seg.end = {res.values.agent.back(), res.values.places.back(), res.values.yaws.back(), res.values.place_yaws.back()};
    return seg;
  }
  return out;
}

Segment turning_use_grasp(const Problem& problem, const Config& from, std::optional<Vec2> anchor_p_OA,
                          const PlaceTarget& place, const NlpOptions& options, Deadline deadline, int max_nlp_solves) {
  if (problem.scene == nullptr || problem.world == nullptr)
    throw InputError("nlp: Problem: scene and world must be set; pass the loaded scene and its world");
  const Scene& scene = *problem.scene;
  if (!scene.agent.yaw)
    throw InputError(scene.file.string() + ": robot: turning needs an agent with a yaw joint; use a URDF with one");
  Segment out;
  out.failure = "no turning seed (transit, turn point or placement) for any grasp";
  out.cause = FailureCause::kNoPathSeed;
  const auto final_yaw = goal_yaw_range(scene, place.region);
  // Grasps in world axes: the anchor's, or touching ones at 17 directions (the first towards the
  // agent, then every 22.5 degrees) whose pick keeps the narrow-passage margin, freest first, every
  // one of them: the freest picks are on an object's long sides, and a box turned through a doorway
  // or a stick into a slot is carried only from an end (orientation dev set: the 4 freest solved
  // 18 of 30 problems, all 27 of 30, the failures in 3.0 s median before and 7.5 s after).
  const double offset = 0.5 * options.touch_max_m;
  std::vector<Vec2> grasps;
  const bool anchored = anchor_p_OA && from.theta_O == 0.0;
  if (anchored) {
    grasps.push_back(anchored_grasp(problem, from.p_WO, *anchor_p_OA, options));
  } else {
    std::vector<std::pair<double, Vec2>> cands;
    const Vec2 to_agent = from.p_WA - from.p_WO;
    for (int i = 0; i < 17; ++i) {
      const double angle = i == 0 ? std::atan2(to_agent.y(), to_agent.x()) : M_PI / 8.0 * (i - 1);
      const Vec2 g = rotated(from.theta_O, nlp::touch_grasp(problem, angle - from.theta_O, offset));
      if (!nlp::agent_ok(problem, from.p_WO + g, options.min_margin_m)) continue;
      cands.emplace_back(std::min(0.05, problem.world->agent_nearest(from.p_WO + g, 0.05).distance), g);
    }
    std::stable_sort(cands.begin(), cands.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& cand : cands) grasps.push_back(cand.second);
  }
  // The unshifted grid first for every grasp (the plans found there are as before), then the shifted
  // and the snapped ones.
  long long expanded = 0;
  // A seed already handed to the NLP for the same grasp (the snapped grid repeats the unshifted one's
  // where its cell centres are free) is not solved again.
  std::vector<std::vector<TurnSeed>> solved_seeds(grasps.size());
  bool seeded = false;  // some grid gave a seed for some grasp
  for (const SeedGrid& seed_grid : kTurnSeedGrids) {
    if (seed_grid.snap_steps > 0 && seeded) continue;
    TurnSeedOptions seed_options;
    seed_options.shift_cells = seed_grid.shift;
    seed_options.snap_steps = seed_grid.snap_steps;
    for (std::size_t gi = 0; gi < grasps.size(); ++gi) {
      const Vec2& g = grasps[gi];
      if (Clock::now() >= deadline) {
        out.cause = FailureCause::kDeadline;
        out.failure = "time limit during the turning seeds";
        return out;
      }
      if (out.nlp_solves >= max_nlp_solves) {
        out.failure = "no turning plan within " + std::to_string(max_nlp_solves) + " NLP solves (last: " +
                      out.failure + ")";
        return out;
      }
      if (expanded >= kTurnUseGraspExpansions) {
        out.failure = "no turning seed within " + std::to_string(kTurnUseGraspExpansions) + " A* expansions";
        return out;
      }
      seed_options.max_total_expansions = std::min(TurnSeedOptions{}.max_total_expansions, kTurnUseGraspExpansions - expanded);
      const auto seed =
          turning_seed(problem, from, g, place.region, final_yaw, options, seed_options, deadline, &expanded);
      seeded = seeded || seed.has_value();
      if (!seed || std::find(solved_seeds[gi].begin(), solved_seeds[gi].end(), *seed) != solved_seeds[gi].end())
        continue;
      solved_seeds[gi].push_back(*seed);
      Segment seg = turning_segment(problem, from, g, *seed, place.region, final_yaw,
                                    anchored ? anchor_p_OA : std::nullopt, options, deadline);
      out.nlp_solves += seg.nlp_solves;
      seg.nlp_solves = out.nlp_solves;
      if (seg.success) return seg;
      out.failure = seg.failure;
      out.cause = seg.cause;
    }
  }
  return out;
}

std::optional<std::pair<double, double>> goal_yaw_range(const Scene& scene, const Rect& region) {
  if (!scene.goal_yaw || !scene.goal.contains(region.lo) || !scene.goal.contains(region.hi)) return std::nullopt;
  // Kept a quarter of the tolerance inside it, as placements keep inside their region, so that settling
  // in the replay cannot leave it: the NLP ends at the range's edge, and with 0.02 rad inside a 0.2 rad
  // tolerance the replay's final yaw errors on the orientation dev set reached 0.187 rad.
  const double mid = scene.goal_yaw->yaw - scene.object.yaw;
  const double tol = 0.75 * scene.goal_yaw->tolerance;
  return std::make_pair(mid - tol, mid + tol);
}

}  // namespace regrasp
