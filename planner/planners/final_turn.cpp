/// \file The search without the goal's yaw, then a turn into it (see final_turn.h).
#include "planners/final_turn.h"

#include <cstdio>

#include "core/carried_pose.h"
#include "nlp/turning.h"

namespace regrasp::detail {
namespace {

/// Configurations of the relaxed plan a turn into the goal's yaw is tried from: its end and before
/// its last 5 transfers. Orientation dev set: from the end or before the last transfer the turn failed
/// on yawed-serpentine_dev_006 (the goal in a corridor the L cannot turn in).
constexpr std::size_t kFinalTurnCuts = 6;

}  // namespace

Config config_after(const Scene& scene, const Plan& plan, std::size_t phases, Config start) {
  Config c = start;
  for (std::size_t i = 0; i < phases && i < plan.phases.size(); ++i) {
    const Phase& ph = plan.phases[i];
    if (ph.path.empty()) continue;
    const Waypoint& w = ph.path.back();
    if (ph.kind == PhaseKind::kTransfer && (ph.object.empty() || ph.object == scene.object.name)) {
      const Pose2 p = carried_pose(ph, c.theta_O, w);
      c.p_WO = p.position();
      c.theta_O = p.yaw;
    }
    c.p_WA = {w.x, w.y};
    c.psi_A = w.yaw;
  }
  return c;
}

PlanResult solve_then_turn(Planner& planner, const Problem& problem, const Termination& termination,
                           const NlpOptions& nlp, const PlannerOptions& options, PlanResult before,
                           Clock::time_point t0) {
  const Scene& scene = *problem.scene;
  Scene relaxed = scene;
  relaxed.goal_yaw.reset();
  Problem towards = problem;
  towards.scene = &relaxed;
  const double offset_s = seconds_since(t0);
  PlanResult result = planner.solve(towards, termination);
  // The counts of the turn from the start come first, the relaxed search's times after them.
  for (RefinementAttempt& a : result.stats.attempts) a.time_s += offset_s;
  result.stats.attempts.insert(result.stats.attempts.begin(), before.stats.attempts.begin(),
                               before.stats.attempts.end());
  result.stats.nlp_solves += before.stats.nlp_solves;
  for (std::size_t i = 0; i < result.stats.failures.size(); ++i) result.stats.failures[i] += before.stats.failures[i];
  const auto finish = [&](PlanResult& r) {
    r.stats.total_s = seconds_since(t0);
    r.stats.refine_s = r.stats.total_s - r.stats.map_s;
    return std::move(r);
  };
  if (!result.solved()) {
    if (result.status == PlanStatus::kInfeasible) result.status = PlanStatus::kExhausted;
    result.message = "without the goal's yaw: " + result.message;
    return finish(result);
  }
  // Not solved until a turn into the goal's yaw is validated: the relaxed plan alone misses it.
  const Plan reached = std::move(result.plan);
  result.plan = {};
  result.status = PlanStatus::kExhausted;
  result.stats.regrasps = 0;
  const Config start{scene.agent_start, scene.object.start};
  // Cut points: the plan's end, then before the transit to each transfer of the target, the last first.
  std::vector<std::size_t> cuts = {reached.phases.size()};
  for (std::size_t i = reached.phases.size(); i-- > 0 && cuts.size() < kFinalTurnCuts;)
    if (reached.phases[i].kind == PhaseKind::kTransfer &&
        (reached.phases[i].object.empty() || reached.phases[i].object == scene.object.name)) {
      const std::size_t cut = i > 0 && reached.phases[i - 1].kind == PhaseKind::kTransit ? i - 1 : i;
      if (cut > 0) cuts.push_back(cut);
    }
  double reached_yaw = 0.0;
  for (const std::size_t cut : cuts) {
    if (termination.reached(result.stats.nlp_solves)) break;
    const Config from = config_after(scene, reached, cut, start);
    if (cut == reached.phases.size()) reached_yaw = scene.object.yaw + from.theta_O;
    const auto t_call = Clock::now();
    const Segment seg = turning_use_grasp(problem, from, std::nullopt, {goal_target(scene)}, nlp, termination.deadline);
    result.stats.nlp_solves += seg.nlp_solves;
    result.stats.count(seg);
    result.stats.attempts.push_back({"turning", scene.object.name, -1, from.p_WO, scene.goal.center(), -1, -1,
                                     seg.cause, seg.nlp_solves, seconds_since(t0)});
    char line[240];
    std::snprintf(line, sizeof line, "into the goal's yaw after phase %zu of %zu: %s (%d NLPs, %.3f s)%s%s", cut,
                  reached.phases.size(), seg.success ? "solved" : "failed", seg.nlp_solves, seconds_since(t_call),
                  seg.success ? "" : ": ", seg.failure.c_str());
    trace(options.verbose, t0, "turning", line);
    if (!seg.success) continue;
    SearchTree tree(start);
    Segment prefix;
    prefix.success = true;
    prefix.phases.assign(reached.phases.begin(), reached.phases.begin() + static_cast<std::ptrdiff_t>(cut));
    prefix.end = from;
    const int node = tree.add(0, prefix);
    if (complete(problem, tree, node, seg.phases, options, result, t0)) return finish(result);
  }
  if (!result.solved()) {
    result.status = termination.reached(result.stats.nlp_solves) ? PlanStatus::kTimeout : PlanStatus::kExhausted;
    char line[300];
    std::snprintf(line, sizeof line,
                  "the search without the goal's yaw reached the goal at yaw %.4f rad; no turning pick/place "
                  "from there or from before its last transfers met the goal's yaw %.4f rad (tolerance %.4f)",
                  reached_yaw, scene.goal_yaw->yaw, scene.goal_yaw->tolerance);
    result.message = line;
  }
  return finish(result);
}

}  // namespace regrasp::detail
