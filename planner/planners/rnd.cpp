// RND and RNDh: forward search over randomly sampled intermediate placements.
#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

#include "planners/object_reachability.h"
#include "planners/final_turn.h"
#include "planners/planner_util.h"
#include "planners/planners_impl.h"

namespace regrasp::detail {
namespace {

/// True iff the agent can touch the object resting at q from some free position (16 directions).
bool touchable(const CollisionWorld& world, const Vec2& q) {
  const Rect agent_bounds = world.scene().agent_center_bounds();
  const double reach = circumradius(world.scene().object.shape) + world.agent_radius() + 0.05;
  for (int k = 0; k < 16; ++k) {
    const Vec2 dir(std::cos(k * M_PI / 8), std::sin(k * M_PI / 8));
    double lo = 0.0, hi = reach;  // agent_object(q + lo dir) < 0 <= agent_object(q + hi dir)
    for (int it = 0; it < 30; ++it) {
      const double mid = 0.5 * (lo + hi);
      (world.agent_object(q + mid * dir, q).distance < 0.001 ? lo : hi) = mid;
    }
    const Vec2 p = q + hi * dir;
    if (agent_bounds.contains(p) && world.agent_free(p, 0.005)) return true;
  }
  return false;
}

/// True iff the straight segment a-b is free for the object (object = true) or the agent.
bool line_of_sight(const CollisionWorld& world, const Vec2& a, const Vec2& b, bool object) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.02)));
  for (int s = 0; s <= steps; ++s) {
    const Vec2 p = a + (b - a) * (static_cast<double>(s) / steps);
    if (!(object ? world.object_free(p) : world.agent_free(p))) return false;
  }
  return true;
}

}  // namespace

RandomPlacementPlanner::RandomPlacementPlanner(bool heuristic, const PlannerOptions& options, std::string name)
    : heuristic_(heuristic),
      options_(resolve_options(heuristic ? "rndh" : "rnd", options)),
      name_(name.empty() ? (heuristic ? "rndh" : "rnd") : std::move(name)) {}

PlanResult RandomPlacementPlanner::solve(const Problem& problem, const Termination& termination) {
  const auto t0 = Clock::now();
  PlanResult result;
  const Scene& scene = *problem.scene;
  const CollisionWorld& world = *problem.world;
  NlpOptions nlp = options_.nlp;
  nlp.seed = options_.seed;
  if (decided_by_turning(problem, nlp, termination, options_, result, t0)) return result;
  if (scene.agent.yaw && goal_yaw_unreachable(scene))  // no turn from the start: towards the goal, then turn
    return solve_then_turn(*this, problem, termination, nlp, options_, std::move(result), t0);
  if (decided_before_search(problem, result)) {
    result.stats.total_s = seconds_since(t0);
    return result;
  }
  std::mt19937_64 rng(options_.seed);
  LgpOptions lgp = options_.lgp;
  lgp.nlp.seed = options_.seed;
  const Rect bounds = scene.object_center_bounds();
  const Rect goal = goal_target(scene);
  std::uniform_real_distribution<double> ux(bounds.lo.x(), bounds.hi.x()), uy(bounds.lo.y(), bounds.hi.y());
  const auto sample_free = [&]() -> std::optional<Vec2> {
    for (int i = 0; i < 200; ++i) {
      const Vec2 q(ux(rng), uy(rng));
      if (world.object_free(q, 0.01)) return q;
    }
    return std::nullopt;
  };
  std::optional<ObjectReachability> reach;
  if (heuristic_) {
    reach.emplace(world, 0.05);
    reach->distances_to(scene.goal);
  }

  SearchTree tree({scene.agent_start, scene.object.start});
  bool exhausted = false;
  while (!termination.reached(result.stats.nlp_solves)) {
    // Expand a configuration chosen uniformly at random; each tries the LGP to the goal once.
    std::vector<int> open;
    for (int i = 0; i < tree.size(); ++i)
      if (!tree[i].exhausted) open.push_back(i);
    if (open.empty()) {
      exhausted = true;
      break;
    }
    const int x = open[std::uniform_int_distribution<size_t>(0, open.size() - 1)(rng)];
    ++result.stats.nodes_expanded;
    ++tree[x].expansions;
    if (try_lgp(problem, tree, x, lgp, termination, options_, result, t0)) break;
    if (tree[x].discarded) continue;
    // An agent with a yaw joint: solve_lgp held the yaw, so also turn what it carries from here (once
    // per configuration, traced "turning"), as RMP does where its unturned search ends.
    if (try_turning(problem, tree, x, nlp, termination, options_, result, t0)) break;
    if (tree[x].discarded) continue;
    if (options_.rnd_samples <= 0) {
      tree[x].exhausted = true;
      continue;
    }
    const Config& from = tree[x].config;
    for (int s = 0; s < options_.rnd_samples && !termination.reached(result.stats.nlp_solves); ++s) {
      std::optional<Vec2> q;
      if (!heuristic_) {
        q = sample_free();
      } else {
        // Draw candidates, keep the reachable ones that see the robot or the goal, rank them by the
        // object's grid distance to the goal.
        struct Candidate { Vec2 q; int score; double to_goal; };
        std::vector<Candidate> kept;
        const int component = reach->component(from.p_WO);
        for (int c = 0; c < options_.rndh_candidates; ++c) {
          const auto cq = sample_free();
          // Unresolved start component (-2): the grid cannot tell, so do not filter on it.
          if (!cq || (component >= 0 && reach->component(*cq) != component) || !touchable(world, *cq)) continue;
          // Visibility towards the robot: the object, where the robot picks it up, sees the
          // candidate (a straight carry); towards the goal: the candidate sees the goal.
          const bool sees_goal = line_of_sight(world, *cq, goal.center(), true);
          const bool sees_robot = line_of_sight(world, from.p_WO, *cq, true);
          if (!sees_goal && !sees_robot) continue;
          kept.push_back({*cq, 2 * (sees_goal && sees_robot) + sees_robot, reach->distance_to_goal(*cq)});
        }
        // Rank by the object's grid distance to the goal around the obstacles, visibility breaking ties.
        std::sort(kept.begin(), kept.end(), [](const Candidate& a, const Candidate& b) {
          return a.to_goal != b.to_goal ? a.to_goal < b.to_goal : a.score > b.score;
        });
        // Exploit the ranking half of the time (one of the best three), explore the rest (any kept
        // candidate): the pure greedy choice keeps proposing goal-side placements that need a regrasp.
        if (!kept.empty()) {
          const bool greedy = std::uniform_int_distribution<int>(0, 1)(rng) == 0;
          const size_t top = greedy ? std::min<size_t>(3, kept.size()) : kept.size();
          q = kept[std::uniform_int_distribution<size_t>(0, top - 1)(rng)].q;
        }
      }
      if (!q) continue;
      const Segment seg = use_grasp(problem, from, std::nullopt, PlaceTarget{place_region(scene, *q, 0.04)},
                                    nlp, termination.deadline);
      result.stats.nlp_solves += seg.nlp_solves;
      result.stats.count(seg);
      result.stats.attempts.push_back({"use_grasp", scene.object.name, x, from.p_WO, *q, -1, -1, seg.cause,
                                       seg.nlp_solves, seconds_since(t0)});
      trace(options_.verbose, t0, "use_grasp",
            "from node " + std::to_string(x) + " to (" + std::to_string(q->x()) + ", " + std::to_string(q->y()) +
                "): " + (seg.success ? "reached" : "failed: " + seg.failure) + " (" +
                std::to_string(seg.nlp_solves) + " NLPs)");
      if (!seg.success) continue;
      if (add_and_check_goal(problem, tree, x, seg, -1, options_, result, t0) || tree[x].discarded) break;
    }
    if (result.solved()) break;
  }
  if (!result.solved()) finish_unsolved(termination, exhausted, false, result);
  result.stats.configurations = tree.size();
  result.stats.refine_s = seconds_since(t0);
  result.stats.total_s = result.stats.refine_s;
  return result;
}

}  // namespace regrasp::detail
