// Planning with blockers: a forward search over single-object subproblems (blockers.h); the search's
// steps are in blockers/ (blocker_search.h says which file has which).
#include "planners/blockers.h"

#include "core/scene_check.h"
#include "planners/blockers/blocker_search.h"

namespace regrasp {
namespace blockers_detail {

using detail::movable_index;
using detail::seconds_since;

Vec2& place_of(const Scene& scene, Arrangement& at, const std::string& name) {
  const int i = movable_index(scene, name);
  return i < 0 ? at.p_WO : at.p_WM[static_cast<size_t>(i)];
}

BlockerSearch::BlockerSearch(const Scene& scene, std::string method, const PlannerOptions& options,
                             const Termination& termination, const BlockerOptions& blockers)
    : scene_(scene), method_(std::move(method)), options_(options), termination_(termination), opt_(blockers),
      nlp_(resolve_options(parse_method(method_).base, options).nlp) {
  state_.at = scene.start_arrangement();
  state_.p_WA = scene.agent_start;
}

BlockerPlanResult BlockerSearch::run() {
  const auto t0 = Clock::now();
  t0_ = t0;
  BlockerPlanResult out;
  const bool ok = move(scene_.object.name, scene_.goal, opt_.max_depth, {});
  PlanResult& r = out.result;
  r.stats = stats_;
  r.stats.min_regrasps = min_regrasps_;
  if (ok) {
    r.status = PlanStatus::kSolved;
    r.plan = state_.plan;
    r.stats.regrasps = r.plan.regrasps();
    r.message = state_.moved.empty() ? "solved"
                                     : "solved after moving " + std::to_string(state_.moved.size()) + " blocker(s)";
  } else if (termination_.reached(stats_.nlp_solves)) {
    r.status = PlanStatus::kTimeout;
    r.message = "time limit reached while clearing blockers (last solve: " + last_message_ + ")";
  } else {
    r.status = target_infeasible_ ? PlanStatus::kInfeasible : PlanStatus::kExhausted;
    r.message = target_infeasible_ ? "the target's map has no path even with every movable removed: " + last_message_
                                   : "no order of blocker moves found: " + last_message_;
  }
  out.moved = ok ? state_.moved : std::vector<std::string>{};
  out.final_arrangement = ok ? state_.at : scene_.start_arrangement();
  out.solves = solves_;
  out.skeletons = skeletons_;
  out.skeleton_moves_failed = skeleton_moves_failed_;
  out.rule_fallbacks = rule_fallbacks_;
  out.namo_skipped = namo_skipped_;
  if (ok && rule_fallbacks_ > 0) r.message += " (rule-stack fallback " + std::to_string(rule_fallbacks_) + "x)";
  r.stats.total_s = seconds_since(t0);
  r.stats.refine_s = r.stats.total_s - r.stats.map_s;
  return out;
}

}  // namespace blockers_detail

BlockerPlanResult plan_with_blockers(const Scene& scene, const std::string& method, const PlannerOptions& options,
                                                    const Termination& termination, const BlockerOptions& blockers) {
  (void)parse_method(method);  // an unknown method throws before any work
  if (const auto why = goal_yaw_unreachable(scene)) {  // before any map: no blocker move turns the target
    BlockerPlanResult out;
    out.result.status = PlanStatus::kInfeasible;
    out.result.message = *why;
    out.final_arrangement = scene.start_arrangement();
    return out;
  }
  return blockers_detail::BlockerSearch(scene, method, options, termination, blockers).run();
}

}  // namespace regrasp
