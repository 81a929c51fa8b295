// The blocker search's single-object solves and its recursion over blockers (blocker_search.h).
#include "planners/blockers/blocker_search.h"

#include <algorithm>
#include <chrono>

#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "core/scene_check.h"
#include "planners/escape.h"

namespace regrasp::blockers_detail {

using detail::seconds_since;
using detail::movable_index;

Scene BlockerSearch::subscene(const std::string& name, const Rect& goal, bool relaxed, const std::set<std::string>& pinned) const {
  Scene s = single_object_scene(scene_, name, state_.at);
  s.agent_start = state_.p_WA;
  s.goal = goal;
  if (relaxed)
    s.obstacles.erase(std::remove_if(s.obstacles.begin(), s.obstacles.end(),
                                     [&](const Obstacle& o) { return !o.movable.empty() && !pinned.count(o.movable); }),
                      s.obstacles.end());
  return s;
}

double BlockerSearch::remaining_s() const {
  return std::chrono::duration<double>(termination_.deadline - Clock::now()).count();
}

PlanResult BlockerSearch::solve(const Scene& sub, double budget_s, int max_nlp_solves) {
  Termination t = termination_;
  t.deadline = std::min(termination_.deadline, Termination::after(std::clamp(budget_s, 1e-3, 1e6)).deadline);
  t.max_nlp_solves = std::min(termination_.max_nlp_solves - stats_.nlp_solves, max_nlp_solves);
  ++solves_;
  const CollisionWorld world(sub);
  const Esdf esdf(sub, options_.esdf_voxel_m);
  const Problem problem{&sub, &world, &esdf};
  PlanResult r = make_planner(method_, options_)->solve(problem, t);
  stats_.map_s += r.stats.map_s;
  stats_.nlp_solves += r.stats.nlp_solves;
  stats_.nodes_expanded += r.stats.nodes_expanded;
  stats_.configurations += r.stats.configurations;
  for (size_t c = 0; c < r.stats.failures.size(); ++c) stats_.failures[c] += r.stats.failures[c];
  const double began_s = seconds_since(t0_) - r.stats.total_s;  // the sub-solve's own clock
  for (RefinementAttempt a : r.stats.attempts) {
    a.time_s += began_s;
    stats_.attempts.push_back(std::move(a));
  }
  last_message_ = r.message;
  return r;
}

void BlockerSearch::trace(const std::string& what, const std::string& detail) const {
  detail::trace(options_.verbose, t0_, what, detail);
}

void BlockerSearch::commit(const std::string& name, const Plan& plan) {
  if (plan.phases.empty()) return;
  std::vector<Phase> phases = plan.phases;
  for (Phase& phase : phases) {
    if (phase.kind != PhaseKind::kTransfer) continue;
    phase.object = name;
    const Waypoint& w = phase.path.back();
    place_of(scene_, state_.at, name) = Vec2(w.x, w.y) - *phase.grasp;
  }
  append_phases(state_.plan, std::move(phases), name);
  const Waypoint& last = state_.plan.phases.back().path.back();
  state_.p_WA = Vec2(last.x, last.y);
  if (name != scene_.object.name) state_.moved.push_back(name);
}

bool BlockerSearch::move(const std::string& name, const Rect& goal, int depth, const std::set<std::string>& pinned) {
  const bool target = name == scene_.object.name;
  const double budget = target && depth == opt_.max_depth ? std::max(opt_.subproblem_budget_s, 0.5 * remaining_s())
                                                          : opt_.subproblem_budget_s;
  if (depth > 0 && escape(name, pinned)) {
    // The movables are where the way out left them: the route round them may be all it takes.
    const PlanResult r = solve(subscene(name, goal, false, pinned), std::min(budget, 0.25 * remaining_s()));
    if (r.solved()) {
      commit(name, r.plan);
      return true;
    }
  }
  if (depth <= 0 || scene_.movables.empty()) {
    const PlanResult r = solve(subscene(name, goal, false, pinned), target ? remaining_s() : budget);
    if (r.solved()) commit(name, r.plan);
    return r.solved();
  }
  // A blocker the agent reaches on the grid is first moved among the movables as they rest (its
  // place was chosen within its reach): the relaxed route would run through the blockers parked
  // before it and move them again.
  if (!target && opt_.grid_reasoning) {
    const int i = movable_index(scene_, name);
    const std::vector<double> d = agent_reach(scene_, state_.at, state_.p_WA, reach_options());
    if (std::isfinite(d[static_cast<size_t>(1 + i)])) {
      const PlanResult r = solve(subscene(name, goal, false, pinned), budget, opt_.resting_try_nlp_solves);
      if (r.solved()) {
        commit(name, r.plan);
        return true;
      }
      trace("grid", name + ": reached, but not moved among the movables (" + r.message + ")");
      if (termination_.reached(stats_.nlp_solves)) return false;
    }
  }
  // The easier subproblem: the other movables removed.
  PlanResult relaxed = solve(subscene(name, goal, true, pinned), budget);
  if (target && pinned.empty()) {
    min_regrasps_ = relaxed.stats.min_regrasps;
    target_infeasible_ = relaxed.status == PlanStatus::kInfeasible;
  }
  if (!relaxed.solved()) {
    trace("blockers", name + ": unsolved with the other movables removed (" + relaxed.message + ")");
    // Not a proof for the scene among the movables (the planner is incomplete): the target gets
    // the plain solve among them with the time left, so that no scene fails that it solves.
    if (!target || relaxed.status == PlanStatus::kInfeasible || termination_.reached(stats_.nlp_solves))
      return false;
    const PlanResult r = solve(subscene(name, goal, false, pinned), remaining_s());
    if (r.solved()) commit(name, r.plan);
    return r.solved();
  }
  std::set<std::string> keep = pinned;
  keep.insert(name);
  auto blockers = route_blockers(name, relaxed.plan, keep);
  if (blockers.empty()) {  // the route touches no movable: it is a plan among them
    commit(name, relaxed.plan);
    return true;
  }
  trace("blockers", name + ": route blocked by " + names(blockers));
  if (opt_.namo && target && pinned.empty()) {
    Plan last_route = relaxed.plan;
    const int skipped = namo_skipped_;
    if (namo(name, goal, last_route, budget)) return true;
    if (termination_.reached(stats_.nlp_solves)) return false;
    rule_fallbacks_ += namo_skipped_ == skipped;
    relaxed.plan = std::move(last_route);
    blockers = route_blockers(name, relaxed.plan, keep);
    if (namo_skipped_ == skipped)
      trace("namo", "no skeleton refined: the rule stack goes on from here; route blocked by " + names(blockers));
    if (blockers.empty()) {
      const PlanResult r = solve(subscene(name, goal, false, pinned), remaining_s());
      if (r.solved()) commit(name, r.plan);
      return r.solved();
    }
  }
  return clearing_rounds(name, goal, depth, pinned, std::move(blockers), relaxed.plan, budget);
}

bool BlockerSearch::clearing_rounds(const std::string& name, const Rect& goal, int depth,
                                    const std::set<std::string>& pinned, std::vector<int> blockers, Plan route,
                                    double budget) {
  const bool target = name == scene_.object.name;
  const std::set<std::string> keep = with(pinned, name);
  for (int round = 0; round < opt_.max_rounds && !blockers.empty(); ++round) {
    if (!clear(blockers, route, name, depth - 1, keep)) return false;
    if (termination_.reached(stats_.nlp_solves)) return false;
    // With grid_reasoning the relaxed route again, from where the agent is now: one that touches no
    // movable is a plan among them (cheap; the solve among them fails slowly in clutter).
    std::vector<int> next;
    Plan next_route;
    if (opt_.grid_reasoning) {
      PlanResult again = solve(subscene(name, goal, true, pinned), budget);
      if (again.solved()) {
        next = route_blockers(name, again.plan, keep);
        trace("blockers", name + ": relaxed route from here blocked by " + names(next));
        if (next.empty()) {
          commit(name, again.plan);
          return true;
        }
        next_route = std::move(again.plan);
      }
    }
    // Another round will clear the new route's blockers: the solve among the movables is a short try.
    const bool short_try = !next.empty() && round + 1 < opt_.max_rounds;
    const PlanResult r = solve(subscene(name, goal, false, pinned), target ? remaining_s() : budget,
                               short_try ? opt_.resting_try_nlp_solves : 1 << 30);
    if (r.solved()) {
      commit(name, r.plan);
      return true;
    }
    if (!next.empty()) {
      blockers = std::move(next);
      route = std::move(next_route);
    } else {
      blockers = route_blockers(name, route, keep);
    }
    trace("blockers", name + ": still unsolved (" + r.message + "); route now blocked by " + names(blockers));
  }
  return false;
}

}  // namespace regrasp::blockers_detail
