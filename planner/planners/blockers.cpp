// Planning with blockers: a forward search over single-object subproblems (blockers.h).
#include "planners/blockers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <set>
#include <utility>

#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "core/scene_check.h"
#include "planners/escape.h"
#include "planners/namo/grid_model.h"
#include "planners/namo/namo_search.h"
#include "planners/object_reachability.h"
#include "planners/planner_util.h"
#include "planners/route_samples.h"

namespace regrasp {
namespace {

using detail::Clock;
using detail::seconds_since;
using detail::along_route;
using detail::movable_index;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kHoldS = 0.05;  ///< pause between two solves' plans (s), as SearchTree::plan_to
constexpr double kEscapeSearchS = 10.0;  ///< longest search for the agent's way out (s), all tries
constexpr int kEscapeReplans = 3;        ///< new searches after a move of the way out failed
/// Half the side of the square a movable's centre must end in on a move of the way out (m): the
/// moves open gaps of a few cm, so they must land close to where the search put them.
constexpr double kEscapePlaceM = 0.01;

Vec2& place_of(const Scene& scene, Arrangement& at, const std::string& name) {
  const int i = movable_index(scene, name);
  return i < 0 ? at.p_WO : at.p_WM[static_cast<size_t>(i)];
}

/// The search's state: the plan so far and where everything is at its end.
struct State final {
  Plan plan;
  Arrangement at;
  Vec2 p_WA{0.0, 0.0};
  std::vector<std::string> moved;
};

class BlockerSearch final {
 public:
  BlockerSearch(const Scene& scene, std::string method, const PlannerOptions& options,
                const Termination& termination, const BlockerOptions& blockers)
      : scene_(scene), method_(std::move(method)), options_(options), termination_(termination), opt_(blockers),
        nlp_(resolve_options(parse_method(method_).base, options).nlp) {
    state_.at = scene.start_arrangement();
    state_.p_WA = scene.agent_start;
  }

  BlockerPlanResult run() {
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

 private:
  /// The single-object scene of moving `name` into `goal` from the current state; `relaxed`: the
  /// movables not in `pinned` removed (static obstacles and pinned movables stay).
  Scene subscene(const std::string& name, const Rect& goal, bool relaxed, const std::set<std::string>& pinned) const {
    Scene s = single_object_scene(scene_, name, state_.at);
    s.agent_start = state_.p_WA;
    s.goal = goal;
    if (relaxed)
      s.obstacles.erase(std::remove_if(s.obstacles.begin(), s.obstacles.end(),
                                       [&](const Obstacle& o) { return !o.movable.empty() && !pinned.count(o.movable); }),
                        s.obstacles.end());
    return s;
  }

  double remaining_s() const {
    return std::chrono::duration<double>(termination_.deadline - Clock::now()).count();
  }

  /// One single-object solve of `sub` for at most `budget_s` and `max_nlp_solves` NLP solves.
  PlanResult solve(const Scene& sub, double budget_s, int max_nlp_solves = 1 << 30) {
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

  void trace(const std::string& what, const std::string& detail) const {
    detail::trace(options_.verbose, t0_, what, detail);
  }

  /// Appends `plan` of moving `name` (times from 0, from the current agent position) to the state.
  void commit(const std::string& name, const Plan& plan) {
    if (plan.phases.empty()) return;
    const double offset = state_.plan.phases.empty() ? 0.0 : state_.plan.phases.back().path.back().t + kHoldS;
    for (Phase phase : plan.phases) {
      for (auto& w : phase.path) w.t += offset;
      if (phase.kind == PhaseKind::kTransfer) {
        phase.object = name;
        const Waypoint& w = phase.path.back();
        place_of(scene_, state_.at, name) = Vec2(w.x, w.y) - *phase.grasp;
      }
      state_.plan.phases.push_back(std::move(phase));
    }
    const Waypoint& last = state_.plan.phases.back().path.back();
    state_.p_WA = Vec2(last.x, last.y);
    if (name != scene_.object.name) state_.moved.push_back(name);
  }

  /// Moves `name` into `goal`, first clearing its blockers up to `depth` levels; `pinned` movables
  /// (those being moved further up) stay put. On success the state has the moves appended.
  bool move(const std::string& name, const Rect& goal, int depth, const std::set<std::string>& pinned) {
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
    Plan route = relaxed.plan;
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

  /// The NAMO search (namo_search.h) on the grid model of `route`, the target's relaxed plan: its
  /// skeleton's moves, each one solve of the movable into its parking square among the movables as
  /// they rest (resting_try_nlp_solves); a move that fails is avoided, its movable pinned when the
  /// target's relaxed route can go round it, and the search runs again from where everything rests
  /// (namo_replans times). Then the target among the movables (a short try
  /// but in the last round), else its relaxed route from here: one that touches no movable is
  /// committed, one that does is the next round's route (max_rounds). True iff the target is moved;
  /// `route` is then the last relaxed route it worked on (the rule stack's, if it goes on).
  bool namo(const std::string& name, const Rect& goal, Plan& route, double budget) {
    namo::GridModelOptions go;
    go.cell_m = opt_.reach_cell_m;
    go.clearance_m = opt_.reach_clearance_m;
    go.parking_clearance_m = opt_.parking_clearance_m;
    go.off_route_m = opt_.parking_clearance_m + std::sqrt(2.0) * 0.5 * opt_.parking_goal_m;
    go.place_spacing_m = opt_.parking_spacing_m;
    go.max_places = opt_.namo_places;
    go.contact_margin_m = opt_.contact_margin_m;
    go.route_sample_m = opt_.route_sample_m;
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

  static std::set<std::string> with(std::set<std::string> s, const std::string& name) {
    s.insert(name);
    return s;
  }

  static std::string names_of(const std::set<std::string>& s) {
    std::string out;
    for (const std::string& n : s) out += (out.empty() ? "" : ", ") + n;
    return out;
  }

  /// If the agent is shut in away from `name` by movables (escape.h), carries them along a way out,
  /// each move one use_grasp at the search's grasp, replayed once by PlannerOptions::validate (a
  /// rejected move fails; it is not slowed down and replayed again as complete() does). A movable
  /// ends up to kEscapePlaceM off the search's place; the moves after it are carried as found, and a
  /// search from where everything rests confirms the way out at the end. A move that fails is avoided
  /// by a new search from there (at most kEscapeReplans times). A way out of one move as long as a
  /// move goes (EscapeMove::unstopped: nothing stops that movable) is left to parking, which puts it
  /// off the route. True iff the agent got out; if not, the state is as before.
  bool escape(const std::string& name, const std::set<std::string>& pinned) {
    const Deadline until = std::min(termination_.deadline, Termination::after(kEscapeSearchS).deadline);
    std::set<std::string> fixed = pinned;
    fixed.insert(name);
    EscapeOptions options;
    const State before = state_;
    std::vector<EscapeMove> way, failed;
    size_t next = 0;
    for (int carried = 0; carried <= 2 * options.max_moves;) {
      if (next == way.size()) {
        const EscapePlan found = escape_moves(scene_, state_.at, state_.p_WA, name, fixed, options, until, failed);
        if (!found.shut_in || (found.found && found.moves.empty())) return carried > 0;
        trace("escape", "agent shut in away from " + name + ": " +
                            (found.found ? std::to_string(found.moves.size()) + " move(s)" : "no way out") + " (" +
                            std::to_string(found.expansions) + " states)");
        if (!found.found) break;
        if (carried == 0 && found.moves.size() == 1 && found.moves.front().unstopped) {
          trace("escape", "one move as long as a move goes: left to parking");
          return false;
        }
        way = found.moves;
        next = 0;
        options.shut_in_fraction = std::numeric_limits<double>::infinity();  // once moving, on until out
      }
      if (carry(way[next])) {
        ++next;
        ++carried;
      } else {
        if (static_cast<int>(failed.size()) >= kEscapeReplans) break;
        failed.push_back(way[next]);
        way.clear();
        next = 0;
      }
    }
    state_ = before;
    return false;
  }

  /// One move of a way out; false if its NLP or its validation fails.
  bool carry(const EscapeMove& move) {
    const MovableObject& m = scene_.movables[static_cast<size_t>(move.movable)];
    Scene sub = single_object_scene(scene_, m.name, state_.at);
    sub.agent_start = state_.p_WA;
    const Vec2 h(kEscapePlaceM, kEscapePlaceM);
    sub.goal = Rect{move.to - h, move.to + h};
    const CollisionWorld world(sub);
    const Esdf esdf(sub, options_.esdf_voxel_m);
    const Problem problem{&sub, &world, &esdf};
    const Config from{state_.p_WA, state_.at.p_WM[static_cast<size_t>(move.movable)]};
    Segment seg;
    for (const NlpOptions& nlp : {nlp_, detail::careful(nlp_)}) {
      seg = use_grasp(problem, from, move.p_OA, PlaceTarget{sub.goal}, nlp, termination_.deadline);
      stats_.nlp_solves += seg.nlp_solves;
      stats_.count(seg);
      stats_.attempts.push_back({"use_grasp", m.name, -1, from.p_WO, move.to, -1, -1, seg.cause, seg.nlp_solves,
                                 seconds_since(t0_)});
      if (seg.success) break;
    }
    char line[200];
    std::snprintf(line, sizeof line, "%s from (%.3f, %.3f) to (%.3f, %.3f), grasp (%.3f, %.3f)", m.name.c_str(),
                  from.p_WO.x(), from.p_WO.y(), move.to.x(), move.to.y(), move.p_OA.x(), move.p_OA.y());
    if (!seg.success) {
      trace("escape", std::string(line) + ": failed (" + seg.failure + ")");
      return false;
    }
    const Plan plan{seg.phases};
    if (options_.validate) {
      const PlanCheck check = options_.validate(sub, plan);
      if (!check.accepted) {
        ++stats_.failures[static_cast<size_t>(FailureCause::kReplayRejected)];
        stats_.attempts.push_back({"validate", m.name, -1, from.p_WO, move.to, -1, -1, FailureCause::kReplayRejected,
                                   0, seconds_since(t0_)});
        trace("escape", std::string(line) + ": replay rejected (" + check.reason + ")");
        return false;
      }
    }
    trace("escape", std::string(line) + ": moved");
    commit(m.name, plan);
    return true;
  }

  /// Parks every one of `blockers` off `route` (of `moved`); one that fails is retried after the
  /// others moved (a search over orders). With grid_reasoning the next one tried is the one the
  /// agent reaches first on its grid (escape.h agent_reach; unreached ones last), so that boxes in a
  /// row come out nearest first. True iff at least one moved.
  bool clear(std::vector<int> pending, const Plan& route, const std::string& moved, int depth,
             const std::set<std::string>& pinned) {
    bool any = false;
    std::set<int> failed;  // tried since the last blocker moved
    routes_.emplace_back(&route, moved);
    struct Pop {
      std::vector<std::pair<const Plan*, std::string>>& r;
      ~Pop() { r.pop_back(); }
    } pop{routes_};
    while (!pending.empty()) {
      if (termination_.reached(stats_.nlp_solves)) return any;
      std::vector<int> order;
      for (int b : pending)
        if (!failed.count(b)) order.push_back(b);
      if (order.empty()) break;
      if (opt_.grid_reasoning) {
        const std::vector<double> d = agent_reach(scene_, state_.at, state_.p_WA, reach_options());
        std::stable_sort(order.begin(), order.end(), [&](int a, int c) { return d[1 + a] < d[1 + c]; });
        trace("grid", "next blocker " + scene_.movables[static_cast<size_t>(order.front())].name +
                          (std::isfinite(d[1 + order.front()]) ? " (" + std::to_string(d[1 + order.front()]).substr(0, 4) + " m walk)"
                                                               : " (not reached on the grid)"));
      }
      const int b = order.front();
      if (park(b, route, moved, depth, pinned)) {
        pending.erase(std::find(pending.begin(), pending.end(), b));
        failed.clear();
        any = true;
      } else {
        failed.insert(b);
      }
    }
    return any;
  }

  EscapeOptions reach_options() const {
    EscapeOptions o;
    o.cell_m = opt_.reach_cell_m;
    o.clearance_m = opt_.reach_clearance_m;
    return o;
  }

  /// With grid_reasoning: whether the agent, next to movable `b` resting at `p` (where a carry
  /// would leave it), still reaches `moved` on the grid (agent_reach) from each of the four sides
  /// where it is free. A place none of whose sides has a free agent position cuts it off.
  bool keeps_way(int b, const Vec2& p, const std::string& moved) const {
    Arrangement at = state_.at;
    at.p_WM[static_cast<size_t>(b)] = p;
    const MovableObject& m = scene_.movables[static_cast<size_t>(b)];
    const int target = moved == scene_.object.name ? 0 : 1 + movable_index(scene_, moved);
    const CollisionWorld world = resting_world(scene_, moved, at);
    const Rect half = detail::bounding_box(footprint(m.shape, Pose2{}));
    const double reach = scene_.agent.radius + 0.02;
    bool any = false;
    for (const Vec2& side : {Vec2(half.hi.x() + reach, 0.0), Vec2(half.lo.x() - reach, 0.0), Vec2(0.0, half.hi.y() + reach),
                             Vec2(0.0, half.lo.y() - reach)}) {
      const Vec2 a = p + side;
      if (!scene_.agent_center_bounds().contains(a) || !world.agent_free(a, 0.005)) continue;
      // The carry may end on any free side (the grasp is the planner's): each must lead out.
      if (!std::isfinite(agent_reach(scene_, at, a, reach_options())[static_cast<size_t>(target)])) return false;
      any = true;
    }
    return any;
  }

  /// Moves movable `b` to one of its parking places off `route`, nearest first.
  bool park(int b, const Plan& route, const std::string& moved, int depth, const std::set<std::string>& pinned) {
    const MovableObject& m = scene_.movables[static_cast<size_t>(b)];
    const std::vector<Vec2> places = parking_places(b, route, moved, pinned);
    if (places.empty()) trace("park", m.name + ": no parking place off the route");
    const double h = 0.5 * opt_.parking_goal_m;
    for (const Vec2& p : places) {
      char line[160];
      std::snprintf(line, sizeof line, "%s from (%.2f, %.2f) to (%.2f, %.2f)", m.name.c_str(),
                    state_.at.p_WM[static_cast<size_t>(b)].x(), state_.at.p_WM[static_cast<size_t>(b)].y(), p.x(), p.y());
      const bool ok = move(m.name, Rect{p - Vec2(h, h), p + Vec2(h, h)}, depth, pinned);
      trace("park", std::string(line) + (ok ? ": moved" : ": failed (" + last_message_ + ")"));
      if (ok) return true;
      if (termination_.reached(stats_.nlp_solves)) break;
    }
    return false;
  }

  Scene swept_scene(const std::string& name, const std::vector<std::pair<const Plan*, std::string>>& routes) const {
    return detail::swept_scene(scene_, name, state_.at, routes, 2.0 * opt_.route_sample_m);
  }

  /// Candidate centres for movable `b`: free of the walls and every other movable where it rests by
  /// parking_clearance_m, and as far from `route`'s swept footprint (agent disc, `moved` when held)
  /// plus half the parking square; nearest to `b` first along the grid (ObjectReachability's
  /// distance over the centres where `b` fits among the walls and the `pinned` movables, from where
  /// it rests: a place behind a movable that must stay is out of reach, one behind a movable that
  /// may be moved first is not), parking_spacing_m apart. If that reaches no candidate (a passage
  /// narrower than the grid resolves), by straight-line distance instead.
  std::vector<Vec2> parking_places(int b, const Plan& route, const std::string& moved,
                                   const std::set<std::string>& pinned) const {
    const MovableObject& m = scene_.movables[static_cast<size_t>(b)];
    const CollisionWorld resting = resting_world(scene_, m.name, state_.at);
    const Scene walls_scene = subscene(m.name, scene_.goal, true, pinned);  // walls and pinned movables
    const CollisionWorld walls(walls_scene);
    const CollisionWorld keep_out(swept_scene(m.name, {{&route, moved}}));
    // The routes being cleared further up (with grid_reasoning): a place off them comes first, so
    // that a blocker of two routes is not parked on the outer one and moved again.
    std::vector<std::pair<const Plan*, std::string>> outer;
    if (opt_.grid_reasoning)
      for (const auto& r : routes_)
        if (r.first != &route) outer.push_back(r);
    const CollisionWorld keep_out_outer(swept_scene(m.name, outer));
    const double off_route = opt_.parking_clearance_m + std::sqrt(2.0) * 0.5 * opt_.parking_goal_m;
    const Rect bounds = scene_.movable_center_bounds(m).shrunk(0.5 * opt_.parking_goal_m);
    const Vec2 from = state_.at.p_WM[static_cast<size_t>(b)];
    // Grid distance from where b rests, among the walls and the pinned movables only.
    const double step = opt_.parking_step_m;
    ObjectReachability reach(walls, step);
    reach.distances_to(Rect{from - Vec2(step, step), from + Vec2(step, step)});

    // With grid_reasoning also among every movable as it rests: a place b slides to without moving
    // another comes first (a far box of a row is parked on the side the others were cleared to,
    // not behind the boxes still in the row, which would move the parked ones again).
    std::optional<ObjectReachability> among;
    if (opt_.grid_reasoning) {
      among.emplace(resting, step);
      among->distances_to(Rect{from - Vec2(step, step), from + Vec2(step, step)});
    }
    std::vector<std::pair<double, Vec2>> reached, straight, reached_among;
    for (double y = bounds.lo.y(); y <= bounds.hi.y(); y += step)
      for (double x = bounds.lo.x(); x <= bounds.hi.x(); x += step) {
        const Vec2 p(x, y);
        if (!resting.object_free(p, opt_.parking_clearance_m) || !keep_out.object_free(p, off_route)) continue;
        straight.emplace_back((p - from).norm(), p);
        const double d = reach.distance_to_goal(p);
        if (!std::isfinite(d)) continue;
        const double d_among = among ? among->distance_to_goal(p) : kInf;
        (std::isfinite(d_among) ? reached_among : reached).emplace_back(std::isfinite(d_among) ? d_among : d, p);
      }
    auto nearest_first = [](const auto& a, const auto& c) { return a.first < c.first; };
    std::stable_sort(reached_among.begin(), reached_among.end(), nearest_first);
    std::stable_sort(reached.begin(), reached.end(), nearest_first);
    reached.insert(reached.begin(), reached_among.begin(), reached_among.end());
    if (!outer.empty())
      std::stable_partition(reached.begin(), reached.end(),
                            [&](const auto& c) { return keep_out_outer.object_free(c.second, off_route); });
    std::vector<std::pair<double, Vec2>>& free = reached.empty() ? straight : reached;
    if (reached.empty()) std::stable_sort(free.begin(), free.end(), nearest_first);
    std::vector<Vec2> out, cut_off;
    const int examined = opt_.grid_reasoning ? std::max(opt_.parking_examined, opt_.parking_candidates)
                                             : opt_.parking_candidates;
    for (const auto& [d, p] : free) {
      if (static_cast<int>(out.size()) >= opt_.parking_candidates ||
          static_cast<int>(out.size() + cut_off.size()) >= examined)
        break;
      auto apart = [&](const Vec2& q) { return (q - p).norm() >= opt_.parking_spacing_m; };
      if (!std::all_of(out.begin(), out.end(), apart) || !std::all_of(cut_off.begin(), cut_off.end(), apart)) continue;
      (!opt_.grid_reasoning || keeps_way(b, p, moved) ? out : cut_off).push_back(p);
    }
    if (!cut_off.empty())
      trace("grid", m.name + ": " + std::to_string(cut_off.size()) + " parking place(s) cut the agent off from " + moved +
                        (out.empty() ? "; trying them anyway (no other)" : ""));
    if (out.empty()) out = cut_off;  // no proof (a grid), so not a reason to give up
    return out;
  }

  std::vector<int> route_blockers(const std::string& name, const Plan& route, const std::set<std::string>& keep) const {
    std::vector<int> out;
    for (int i : blockers_of(scene_, name, state_.at, route, opt_.contact_margin_m, opt_.route_sample_m,
                             opt_.grid_reasoning))
      if (!keep.count(scene_.movables[static_cast<size_t>(i)].name)) out.push_back(i);
    return out;
  }

  std::string names(const std::vector<int>& indices) const {
    std::string s;
    for (int i : indices) s += (s.empty() ? "" : ", ") + scene_.movables[static_cast<size_t>(i)].name;
    return s.empty() ? "nothing" : s;
  }

  const Scene& scene_;
  std::string method_;
  PlannerOptions options_;
  Termination termination_;
  BlockerOptions opt_;
  NlpOptions nlp_;  ///< the method's use_grasp options (margins resolved)
  State state_;
  /// The routes clear() is parking blockers off, outermost first, with the object each moves.
  std::vector<std::pair<const Plan*, std::string>> routes_;
  PlanStats stats_;
  int solves_ = 0;
  int skeletons_ = 0;
  int skeleton_moves_failed_ = 0;
  int rule_fallbacks_ = 0;
  int namo_skipped_ = 0;
  int min_regrasps_ = -1;
  bool target_infeasible_ = false;
  std::string last_message_;
  Clock::time_point t0_ = Clock::now();
};

}  // namespace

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
  return BlockerSearch(scene, method, options, termination, blockers).run();
}

}  // namespace regrasp
