#include "planners/planner_util.h"

#include <algorithm>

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

bool try_lgp(const Problem& problem, SearchTree& tree, int node, const LgpOptions& options,
             const Termination& termination, PlanResult& result) {
  if (tree[node].lgp_tried) return false;
  tree[node].lgp_tried = true;
  const Segment seg = solve_lgp(problem, tree[node].config, goal_target(*problem.scene), options,
                                termination.deadline);
  result.stats.nlp_solves += seg.nlp_solves;
  if (!seg.success) return false;
  result.status = PlanStatus::kSolved;
  result.plan = tree.plan_to(node, seg.phases);
  result.stats.regrasps = result.plan.regrasps();
  result.message = "solved";
  return true;
}

bool goal_already_satisfied(const Problem& problem, PlanResult& result) {
  if (!problem.scene->goal.contains(problem.scene->object.start)) return false;
  result.status = PlanStatus::kSolved;
  result.message = "the object starts inside the goal: nothing to do";
  return true;
}

void finish_unsolved(const Termination& termination, bool exhausted, PlanResult& result) {
  if (!exhausted && termination.reached(result.stats.nlp_solves)) {
    result.status = PlanStatus::kTimeout;
    result.message = "time limit (or NLP budget) reached before a solution was found";
  } else {
    result.status = PlanStatus::kInfeasible;
    result.message = "search space exhausted: no configuration left to expand";
  }
}

}  // namespace regrasp::detail
