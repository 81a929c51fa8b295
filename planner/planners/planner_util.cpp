#include "planners/planner_util.h"

#include <algorithm>
#include <cstdio>

#include "core/limits.h"
#include "nlp/turning.h"

namespace regrasp::detail {

Rect goal_target(const Scene& scene) {
  const Vec2 size = scene.goal.size();
  const double m = std::min(0.01, 0.25 * std::min(size.x(), size.y()));
  return scene.goal.shrunk(m);
}

Rect place_region(const Scene& scene, const Vec2& p, double side) {
  const Rect b = scene.object_center_bounds();
  Rect r{p - Vec2(side / 2, side / 2), p + Vec2(side / 2, side / 2)};
  r.lo = r.lo.cwiseMax(b.lo);
  r.hi = r.hi.cwiseMin(b.hi);
  if (r.empty()) r = {p, p};
  return r;
}

Rect area_place_region(const Scene& scene, const RegraspMap& map, int area, const Vec2& p) {
  Rect region = place_region(scene, p, map.grid.voxel);
  if (!map.areas[static_cast<size_t>(area)].goal) return region;
  const Rect goal = goal_target(scene);
  if (!goal.contains(p)) return goal;
  region.lo = region.lo.cwiseMax(goal.lo);
  region.hi = region.hi.cwiseMin(goal.hi);
  return region;
}

bool rests_in_tree(const RegraspMap& map, const SearchTree& tree, const Config& c) {
  const int area = map.area_at(c.p_WO);
  for (int i = 0; i < tree.size(); ++i) {
    if (tree[i].discarded) continue;
    const Config& o = tree[i].config;
    if ((o.p_WO - c.p_WO).norm() < kSameRestM && map.area_at(o.p_WO) == area) return true;
  }
  return false;
}

void trace(bool on, Clock::time_point t0, const std::string& what, const std::string& detail) {
  if (on) std::fprintf(stderr, "[%8.3f s] %-10s %s\n", seconds_since(t0), what.c_str(), detail.c_str());
}

namespace {
void set_solved(Plan plan, PlanResult& result) {
  result.status = PlanStatus::kSolved;
  result.plan = std::move(plan);
  result.stats.regrasps = result.plan.regrasps();
  result.message = "solved";
}
}  // namespace

NlpOptions careful(NlpOptions options) {
  options.penetration_tol_m = std::min(options.penetration_tol_m, 0.001);
  options.restarts = std::max(options.restarts, 3);
  return options;
}

Completion complete(const Problem& problem, SearchTree& tree, int node, const std::vector<Phase>& last,
                    const PlannerOptions& options, PlanResult& result, Clock::time_point t0) {
  Plan plan = tree.plan_to(node, last);
  if (options.validate) {
    PlanCheck check = options.validate(*problem.scene, plan);
    for (int n = 0; !check.accepted && !check.timed_out && n < options.max_slow_downs; ++n) {
      if (check.phase < 0 || check.phase >= static_cast<int>(plan.phases.size())) break;
      Plan slower = slowed(plan, static_cast<std::size_t>(check.phase), options.slow_down_factor);
      if (slower.duration() - slower.phases.front().path.front().t > limits::kMaxPlanDuration) break;
      char slower_by[32];
      std::snprintf(slower_by, sizeof slower_by, "%gx slower", options.slow_down_factor);
      trace(options.verbose, t0, "validate",
            "phase " + std::to_string(check.phase) + " rejected (" + check.reason + "); replayed " + slower_by);
      check = options.validate(*problem.scene, slower);
      plan = std::move(slower);
    }
    if (check.timed_out) {  // the time limit came first: nothing learnt about the plan
      ++result.stats.failures[static_cast<size_t>(FailureCause::kDeadline)];
      result.stats.attempts.push_back({"validate", problem.scene->object.name, node, tree[node].config.p_WO,
                                       tree[node].config.p_WO, -1, -1, FailureCause::kDeadline, 0, seconds_since(t0)});
      trace(options.verbose, t0, "validate", check.reason);
      return {false, -1};
    }
    if (!check.accepted) {
      ++result.stats.failures[static_cast<size_t>(FailureCause::kReplayRejected)];
      const int blamed = tree.node_of_phase(node, check.phase);
      result.stats.attempts.push_back({"validate", problem.scene->object.name, blamed, tree[node].config.p_WO,
                                       tree[node].config.p_WO, -1, -1, FailureCause::kReplayRejected, 0,
                                       seconds_since(t0)});
      tree.discard(blamed);
      trace(options.verbose, t0, "validate",
            "plan rejected in phase " + std::to_string(check.phase) + ": " + check.reason +
                (blamed > 0 ? "; node " + std::to_string(blamed) + " and what follows it discarded" : ""));
      return {false, blamed > 0 ? blamed : -1};
    }
  }
  set_solved(std::move(plan), result);
  return {true, -1};
}

namespace {

/// Counts a call to the goal from tree node `node` that started at t_call: NLP solves, failure cause,
/// the attempt (`call`), and its trace line.
void count_goal_call(const char* call, const Problem& problem, const SearchTree& tree, int node, const Segment& seg,
                     Clock::time_point t_call, const PlannerOptions& options, PlanResult& result,
                     Clock::time_point t0) {
  result.stats.nlp_solves += seg.nlp_solves;
  result.stats.count(seg);
  result.stats.attempts.push_back({call, problem.scene->object.name, node, tree[node].config.p_WO,
                                   problem.scene->goal.center(), -1, -1, seg.cause, seg.nlp_solves,
                                   seconds_since(t0)});
  char line[200];
  std::snprintf(line, sizeof line, "from node %d: %s (%d NLPs, %.3f s)%s%s", node, seg.success ? "solved" : "failed",
                seg.nlp_solves, seconds_since(t_call), seg.success ? "" : ": ", seg.failure.c_str());
  trace(options.verbose, t0, call, line);
}

}  // namespace

Completion try_lgp(const Problem& problem, SearchTree& tree, int node, const LgpOptions& lgp,
                   const Termination& termination, const PlannerOptions& options, PlanResult& result,
                   Clock::time_point t0) {
  if (tree[node].lgp_tried) return {};
  tree[node].lgp_tried = true;
  const auto t_call = Clock::now();
  const Segment seg = solve_lgp(problem, tree[node].config, goal_target(*problem.scene), lgp,
                                termination.deadline);
  count_goal_call("solve_lgp", problem, tree, node, seg, t_call, options, result, t0);
  if (!seg.success) return {};
  return complete(problem, tree, node, seg.phases, options, result, t0);
}

Completion try_turning(const Problem& problem, SearchTree& tree, int node, const NlpOptions& nlp,
                       const Termination& termination, const PlannerOptions& options, PlanResult& result,
                       Clock::time_point t0, int max_nlp_solves) {
  if (!problem.scene->agent.yaw || tree[node].turning_tried || termination.reached(result.stats.nlp_solves)) return {};
  tree[node].turning_tried = true;
  const auto t_call = Clock::now();
  const Segment seg = turning_use_grasp(problem, tree[node].config, std::nullopt, {goal_target(*problem.scene)}, nlp,
                                        termination.deadline, max_nlp_solves);
  count_goal_call("turning", problem, tree, node, seg, t_call, options, result, t0);
  if (!seg.success) return {};
  return add_and_check_goal(problem, tree, node, seg, -1, options, result, t0);
}

bool decided_by_turning(const Problem& problem, const NlpOptions& nlp, const Termination& termination,
                        const PlannerOptions& options, PlanResult& result, Clock::time_point t0) {
  const Scene& scene = *problem.scene;
  if (!scene.agent.yaw || !goal_yaw_unreachable(scene)) return false;
  SearchTree tree({scene.agent_start, scene.object.start});
  const bool solved =
      static_cast<bool>(try_turning(problem, tree, 0, nlp, termination, options, result, t0, kStartTurnNlpSolves));
  if (!solved && !termination.reached(result.stats.nlp_solves)) return false;  // solve_then_turn goes on
  if (!solved) {
    result.status = PlanStatus::kTimeout;
    char line[240];
    std::snprintf(line, sizeof line,
                  "the goal's yaw %.4f rad (tolerance %.4f) needs a turn from the start yaw %.4f rad, and the "
                  "time limit came during the turning search from the start",
                  scene.goal_yaw->yaw, scene.goal_yaw->tolerance, scene.object.yaw);
    result.message = line;
  }
  result.stats.configurations = tree.size();
  result.stats.total_s = seconds_since(t0);
  result.stats.refine_s = result.stats.total_s - result.stats.map_s;
  return true;
}

Completion add_and_check_goal(const Problem& problem, SearchTree& tree, int parent, const Segment& segment,
                              int tag, const PlannerOptions& options, PlanResult& result, Clock::time_point t0) {
  const int child = tree.add(parent, segment);
  tree[child].tag = tag;
  if (!problem.scene->goal.contains(tree[child].config.p_WO)) return {};
  return complete(problem, tree, child, {}, options, result, t0);
}

bool decided_before_search(const Problem& problem, PlanResult& result) {
  if (const auto why = goal_yaw_unreachable(*problem.scene)) {
    result.status = PlanStatus::kInfeasible;
    result.message = *why;
    return true;
  }
  if (!problem.scene->goal.contains(problem.scene->object.start)) return false;
  result.status = PlanStatus::kSolved;
  result.message = "the object starts inside the goal: nothing to do";
  return true;
}

void finish_unsolved(const Termination& termination, bool exhausted, bool no_map_path, PlanResult& result,
                     bool turning_agent) {
  if (!exhausted && termination.reached(result.stats.nlp_solves)) {
    result.status = PlanStatus::kTimeout;
    result.message = "time limit (or NLP budget) reached before a solution was found";
  } else if (no_map_path && turning_agent) {
    result.status = PlanStatus::kExhausted;
    result.message = "the regrasp map (the object at its start yaw) has no start-to-goal path, and neither "
                     "solve_lgp, the turning search (one grasp per transfer) nor the SE(2) map's refinement "
                     "found a plan; for an agent that turns this is no proof of infeasibility";
  } else if (no_map_path) {
    result.status = PlanStatus::kInfeasible;
    result.message = "the regrasp map has no start-to-goal path at its finest voxel, and no configuration "
                     "reached the goal by solve_lgp";
  } else {
    result.status = PlanStatus::kExhausted;
    result.message = "search space exhausted: no configuration left to expand";
  }
}

}  // namespace regrasp::detail
