// The NAMO search's skeletons carried out by the blocker search (blocker_search.h, planners/namo/).
#include "planners/blockers/blocker_search.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "planners/namo/grid_model.h"
#include "planners/namo/namo_search.h"

namespace regrasp::blockers_detail {

using detail::movable_index;

namo::GridModelOptions BlockerSearch::grid_model_options() const {
  namo::GridModelOptions go;
  go.cell_m = opt_.reach_cell_m;
  go.clearance_m = opt_.reach_clearance_m;
  go.parking_clearance_m = opt_.parking_clearance_m;
  go.off_route_m = opt_.parking_clearance_m + std::sqrt(2.0) * 0.5 * opt_.parking_goal_m;
  go.place_spacing_m = opt_.parking_spacing_m;
  go.max_places = opt_.namo_places;
  go.contact_margin_m = opt_.contact_margin_m;
  go.route_sample_m = opt_.route_sample_m;
  return go;
}

void BlockerSearch::trace_skeleton(const namo::Skeleton& sk) const {
  std::string line;
  for (const namo::Move& mv : sk.moves) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s%s to (%.2f, %.2f)", line.empty() ? "" : ", ",
                  scene_.movables[static_cast<size_t>(mv.movable)].name.c_str(), mv.to.x(), mv.to.y());
    line += buf;
  }
  trace("namo", sk.found ? std::to_string(sk.moves.size()) + " move(s): " + line + " (" +
                               std::to_string(sk.expansions) + " states, " + std::to_string(sk.generations) +
                               " carries)"
                         : "no skeleton (" + sk.why + ", " + std::to_string(sk.expansions) + " states)");
}

bool BlockerSearch::namo(const std::string& name, const Rect& goal, Plan& route, double budget) {
  const namo::GridModelOptions go = grid_model_options();
  namo::SearchOptions so;
  so.max_expansions = opt_.namo_expansions;
  so.max_generations = opt_.namo_expansions;
  const double h = 0.5 * opt_.parking_goal_m;
  // Movables whose skeleton move failed: pinned, the target's relaxed route goes round them (the
  // movable itself may be what fails, e.g. an L whose NLPs end at max_iter); its place avoided too.
  std::set<std::string> held;
  std::vector<std::pair<int, Vec2>> avoided;
  int replans = 0;
  if (opt_.namo_where_order_matters) {
    namo::GridModel model(scene_, state_.at, route, {}, go);
    const namo::Facts f = model.facts(namo::GridModel::state_of(state_.at, state_.p_WA));
    if (std::includes(f.movers.begin(), f.movers.end(), f.blocking.begin(), f.blocking.end())) {
      trace("namo", "every blocker within the agent's hold on the grid: no order to prove, the rule stack");
      ++namo_skipped_;
      return false;
    }
  }
  for (int round = 0; round < opt_.max_rounds;) {
    std::set<int> fixed;
    for (const std::string& n : held) fixed.insert(movable_index(scene_, n));
    namo::GridModel model(scene_, state_.at, route, fixed, go);
    for (const auto& [m, p] : avoided) model.avoid(m, p);
    ++skeletons_;
    const namo::Skeleton sk = namo::search(model, namo::GridModel::state_of(state_.at, state_.p_WA), so);
    trace_skeleton(sk);
    if (!sk.found) return false;
    const namo::Move* failed = nullptr;
    for (const namo::Move& mv : sk.moves) {
      const std::string& m = scene_.movables[static_cast<size_t>(mv.movable)].name;
      const PlanResult r = solve(subscene(m, Rect{mv.to - Vec2(h, h), mv.to + Vec2(h, h)}, false, {}),
                                 opt_.subproblem_budget_s, opt_.resting_try_nlp_solves);
      if (termination_.reached(stats_.nlp_solves)) return false;
      if (!r.solved()) {
        trace("namo", m + " not moved (" + r.message + "): that place avoided");
        ++skeleton_moves_failed_;
        failed = &mv;
        break;
      }
      commit(m, r.plan);
    }
    if (failed) {
      if (++replans > opt_.namo_replans) return false;
      avoided.emplace_back(failed->movable, failed->to);
      std::set<std::string> around = held;
      around.insert(scene_.movables[static_cast<size_t>(failed->movable)].name);
      PlanResult r = solve(subscene(name, goal, true, around), budget);
      if (r.solved()) {
        held = std::move(around);
        route = std::move(r.plan);
        trace("namo", name + ": relaxed route round " + names_of(held) + " blocked by " +
                          names(route_blockers(name, route, with(held, name))));
      }
      continue;
    }
    ++round;
    const bool last = round == opt_.max_rounds;
    const PlanResult r = solve(subscene(name, goal, false, {}), last ? remaining_s() : budget,
                               last ? 1 << 30 : opt_.resting_try_nlp_solves);
    if (r.solved()) {
      commit(name, r.plan);
      return true;
    }
    if (last || termination_.reached(stats_.nlp_solves)) return false;
    PlanResult again = solve(subscene(name, goal, true, held), budget);
    if (!again.solved()) return false;
    const std::vector<int> next = route_blockers(name, again.plan, with(held, name));
    trace("namo", name + ": relaxed route from here blocked by " + names(next));
    if (next.empty()) {
      commit(name, again.plan);
      return true;
    }
    route = std::move(again.plan);
  }
  return false;
}

std::set<std::string> BlockerSearch::with(std::set<std::string> s, const std::string& name) {
  s.insert(name);
  return s;
}

std::string BlockerSearch::names_of(const std::set<std::string>& s) {
  std::string out;
  for (const std::string& n : s) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace regrasp::blockers_detail
