// RMP, RMPfix and RMPfree: Algorithm 3 of the paper, the refinement of regrasp plans.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <utility>

#include "core/error.h"
#include "map/graph_search.h"
#include "map/regrasp_plans.h"
#include "planners/final_turn.h"
#include "planners/planner_util.h"
#include "planners/planners_impl.h"
#include "planners/regrasp_walks.h"
#include "planners/se2_refine.h"
#include "planners/shortcut.h"

namespace regrasp::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kFailurePenalty = 0.25;  ///< select_node score per failed attempt (map distance units)
/// shorten() may start shortcuts for max(kMinShortcutS, search time, kShortcutPerRegraspS x the
/// plan's regrasps) (s): a long plan's shortcuts are long transfers whose NLPs and replays take
/// seconds each (27 regrasps: ~3 s per attempt, ~2.6 s per replay).
constexpr double kMinShortcutS = 3.0;
constexpr double kShortcutPerRegraspS = 0.5;

/// Map nodes of the area holding the object of `config` (area_near(), as the map places the start),
/// by goal distance (finite only). With `walks`, also the states the map misses because it scores
/// grasps at cell centres: for a grasp pickable() where the object really rests but not in its
/// area, the nearest-to-goal node of that grasp in the areas of the 8 cells around (the object is
/// less than a voxel from them), after all of the area's own states (the map's belief first: on
/// slot_dev_006 a neighbour's state ranked first cost four failed use_grasps).
std::vector<int> states_of(const RegraspMap& map, const MapState& state, const Config& config,
                           const RegraspWalks* walks = nullptr) {
  std::vector<int> out, extra;  // the area's own states first, the neighbours' after them
  const int area = map.area_near(config.p_WO);
  auto finite = [&](int n) { return n >= 0 && std::isfinite(state.distance[static_cast<size_t>(n)]); };
  for (int k = 0; k < map.grasps(); ++k) {
    const int n = area >= 0 ? map.node_of(area, k) : -1;
    if (finite(n)) {
      out.push_back(n);
      continue;
    }
    if (walks == nullptr || !walks->pickable(config.p_WO, k)) continue;
    int best = -1;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int a = map.area_at(config.p_WO + map.grid.voxel * Vec2(di, dj));
        const int m = a >= 0 ? map.node_of(a, k) : -1;
        if (finite(m) && (best < 0 || state.distance[static_cast<size_t>(m)] < state.distance[static_cast<size_t>(best)]))
          best = m;
      }
    if (best >= 0) extra.push_back(best);
  }
  auto by_distance = [&](int a, int b) { return state.distance[a] < state.distance[b]; };
  std::stable_sort(out.begin(), out.end(), by_distance);
  std::stable_sort(extra.begin(), extra.end(), by_distance);
  out.insert(out.end(), extra.begin(), extra.end());
  return out;
}

/// Goal distance of the best map state of `config` (states_of().front()), infinite if none.
double distance_of(const RegraspMap& map, const MapState& state, const Config& config) {
  const auto s = states_of(map, state, config);
  return s.empty() ? kInf : state.distance[static_cast<size_t>(s.front())];
}

/// select_node of Algorithm 3: the configuration of `tree` (not exhausted) whose best map state is
/// closest to the goal, ties to the one expanded least; -1 if none. Unexpanded configurations
/// without a finite state may still reach the goal by solve_lgp alone: they stay eligible (score
/// 1e6) until it was tried. With `penalty`, each failed attempt from a configuration, and each
/// success that brought the object no closer to the goal (TreeNode::stalls), adds kFailurePenalty,
/// so that a configuration whose every next step fails (or leads nowhere) yields to the others
/// instead of draining the time limit (the map's own update only penalises the states it was asked
/// about).
int select_node(const RegraspMap& map, const MapState& state, const SearchTree& tree, bool penalty) {
  int x = -1;
  double best = kInf;
  for (int i = 0; i < tree.size(); ++i) {
    if (tree[i].exhausted) continue;
    const double d = distance_of(map, state, tree[i].config);
    const double p = penalty ? kFailurePenalty * (tree[i].failures + tree[i].stalls) : 0.0;
    const double score = (std::isfinite(d) ? d : (tree[i].lgp_tried ? kInf : 1e6)) + p;
    if (score < best || (score == best && x >= 0 && tree[i].expansions < tree[x].expansions)) {
      best = score;
      x = i;
    }
  }
  return x;
}

/// get_state and next of Algorithm 3: for the map states of a configuration (`states`, best
/// first), next_node() of the first (if `use_next`; RMPfix has no path to follow) or else the
/// first of its one_regrasp_candidates() that `eligible` accepts, trying the states in turn; -1 if
/// none is.
template <typename Eligible>
int next_state(const RegraspMap& map, const MapState& state, const std::vector<int>& states, bool use_next,
               const Eligible& eligible) {
  for (int from : states) {
    const int n = use_next ? next_node(map, state, from) : -1;
    if (n >= 0 && eligible(n)) return n;
    for (int c : one_regrasp_candidates(map, state, from))
      if (eligible(c)) return c;
  }
  return -1;
}

/// True iff some map state of `config`'s area finishes without a regrasp (regrasp_free_to_goal).
bool lgp_promising(const RegraspMap& map, const std::vector<char>& finish, const Config& config) {
  const int area = map.area_near(config.p_WO);
  if (area < 0) return true;  // off the map: the map has no opinion
  for (int k = 0; k < map.grasps(); ++k) {
    const int n = map.node_of(area, k);
    if (n >= 0 && finish[static_cast<size_t>(n)]) return true;
  }
  return false;
}

}  // namespace

namespace {
const char* base_name(RmpPlanner::Variant variant) {
  switch (variant) {
    case RmpPlanner::Variant::kFix: return "rmpfix";
    case RmpPlanner::Variant::kFree: return "rmpfree";
    default: return "rmp";
  }
}
}  // namespace

RmpPlanner::RmpPlanner(Variant variant, const PlannerOptions& options, std::string name)
    : variant_(variant),
      options_(resolve_options(base_name(variant), options)),
      name_(name.empty() ? base_name(variant) : std::move(name)) {}

namespace {

/// Algorithm 1 for the planner: anchors, then maps from coarse to fine until a start-to-goal path
/// exists. Empty, with `result` a timeout, if the time limit ran out while the map was built.
std::optional<RegraspPlans> build_map(const Problem& problem, const PlannerOptions& options,
                                      const Termination& termination, PlanResult& result, Clock::time_point t0) {
  const auto t_map = Clock::now();
  const PlannerAdditions& additions = *options.additions;
  GraspOptions grasp_options = options.grasps;
  grasp_options.seed = options.seed;
  grasp_options.deadline = std::min(grasp_options.deadline, termination.deadline);
  MapOptions map_options = options.map;
  map_options.deadline = std::min(map_options.deadline, termination.deadline);
  if (!additions.regrasp_edge_cost) map_options.regrasp_weight = 0.0;
  map_options.finer_while_fewer = additions.finer_map;
  try {
    RegraspPlans plans = find_regrasp_plans(*problem.world, grasp_options, map_options);
    result.stats.map_s = seconds_since(t_map);
    result.stats.min_regrasps = plans.min_regrasps;
    trace(options.verbose, t0, "map", "voxel " + std::to_string(plans.map.grid.voxel) + " m, " +
                                          std::to_string(plans.map.areas.size()) + " areas, min_regrasps " +
                                          std::to_string(plans.min_regrasps));
    return plans;
  } catch (const TimeLimitReached& e) {  // the time limit ran out while the map was built
    result.status = PlanStatus::kTimeout;
    result.message = std::string("time limit reached while building the regrasp map: ") + e.what();
    result.stats.map_s = result.stats.total_s = seconds_since(t0);
    return std::nullopt;
  }
}

/// The -v line of one use_grasp attempt from tree node `x` to map node `target`, placed at p.
void trace_attempt(Clock::time_point t0, const RegraspMap& map, const MapState& state, int x, int target,
                   const Vec2& p, const Segment& seg, double seconds) {
  const MapNode& tn = map.nodes[static_cast<size_t>(target)];
  char line[240], rest[96];
  std::snprintf(line, sizeof line,
                "from node %d to (area %d, grasp %d) at (%.3f, %.3f), map distance %.3f: %s (%d NLPs, %.3f s)", x,
                tn.area, tn.grasp, p.x(), p.y(), state.distance[static_cast<size_t>(target)],
                seg.success ? "reached" : "failed", seg.nlp_solves, seconds);
  if (seg.success)
    std::snprintf(rest, sizeof rest, "; object at (%.3f, %.3f), area %d", seg.end.p_WO.x(), seg.end.p_WO.y(),
                  map.area_at(seg.end.p_WO));
  trace(true, t0, "use_grasp", std::string(line) + (seg.success ? std::string(rest) : ": " + seg.failure));
}

/// The refinement loop of Algorithm 3 over the map RmpPlanner::solve built: select_node, solve_lgp
/// where the map says one pick/place may finish, get_state and next, use_grasp, update. Fills the
/// planner's result (solved, plan, stats) as it goes.
class Refinement final {
 public:
  Refinement(RmpPlanner::Variant variant, const PlannerOptions& options, const Problem& problem,
             const Termination& termination, const NlpOptions& nlp, const LgpOptions& lgp, RegraspPlans& plans,
             SearchTree& tree, PlanResult& result, Clock::time_point t0)
      : variant_(variant), options_(options), additions_(*options.additions), problem_(problem),
        termination_(termination), nlp_(nlp), lgp_(lgp), map_(plans.map), state_(plans.state), tree_(tree),
        result_(result), t0_(t0), goal_(goal_target(*problem.scene)), walks_(problem, plans.map, nlp),
        finish_(regrasp_free_to_goal(plans.map)), free_grasps_(variant == RmpPlanner::Variant::kFree) {}

  /// Runs until a plan is accepted, nothing is left to expand or the time limit; true iff the
  /// search ended exhausted.
  bool run() {
    while (!termination_.reached(result_.stats.nlp_solves)) {
      const int x = select_node(map_, state_, tree_, additions_.failure_penalty);
      if (x < 0 ? dry() : !expand(x)) break;
    }
    return exhausted_;
  }

 private:
  bool fix() const { return variant_ == RmpPlanner::Variant::kFix; }

  /// The informed search ran dry: solve_lgp wherever the map had skipped it, then (free_fallback)
  /// free grasps from every configuration not discarded. True iff the search is over.
  bool dry() {
    for (int i = 0; i < tree_.size() && !result_.solved() && !termination_.reached(result_.stats.nlp_solves); ++i)
      rejected(try_lgp(problem_, tree_, i, lgp_, termination_, options_, result_, t0_));
    if (result_.solved()) return true;
    if (additions_.free_fallback && !free_grasps_ && !fix()) {
      // Every anchored attempt is spent: let the optimizer choose the grasp (as RMPfree), the map
      // states and their updates kept.
      free_grasps_ = true;
      tried_.clear();
      for (int i = 0; i < tree_.size(); ++i) tree_[i].exhausted = tree_[i].discarded;
      trace(options_.verbose, t0_, "search", "anchored attempts exhausted: free grasps from here on");
      return false;
    }
    exhausted_ = true;
    return true;
  }

  /// One expansion of tree node x; false once the search is over (a plan accepted, or the time limit).
  bool expand(int x) {
    ++result_.stats.nodes_expanded;
    ++tree_[x].expansions;
    // solve_lgp towards the goal: where the map says one pick/place may finish (lgp_gate), or from
    // every selected configuration (the paper).
    if (!additions_.lgp_gate || lgp_promising(map_, finish_, tree_[x].config)) {
      const Completion c = try_lgp(problem_, tree_, x, lgp_, termination_, options_, result_, t0_);
      if (c) return false;
      rejected(c);
      if (tree_[x].discarded) return true;
    }
    if (termination_.reached(result_.stats.nlp_solves)) return false;
    // get_state and next: the state within one regrasp with the lowest path cost.
    const auto states =
        states_of(map_, state_, tree_[x].config, additions_.agent_reach && !free_grasps_ ? &walks_ : nullptr);
    const int target = next_state(map_, state_, states, !fix(), [&](int n) { return eligible(x, n); });
    if (target < 0) {
      tree_[x].exhausted = true;
      return true;
    }
    tried_.insert({x, target});
    const auto p = placement(x, target);
    return !p || attempt(x, target, *p);
  }

  /// Where use_grasp places the object for map node `target`: in the target's area where the next
  /// grasp on the shortest path is feasible as well (RMPfree, free grasps: the area's central cell,
  /// no grasp score read). Empty if the agent can walk round the object to that next grasp nowhere
  /// in the area: then the map's regrasp edge is wrong and is removed with its twins in the
  /// neighbouring areas (RMPfix, whose map stays as it is, skips the state instead).
  std::optional<Vec2> placement(int x, int target) {
    const MapNode& tn = map_.nodes[static_cast<size_t>(target)];
    int next_grasp = tn.grasp;
    if (variant_ != RmpPlanner::Variant::kFree) {
      const auto path = path_to_goal(map_, state_, target);
      if (path.size() >= 2 && map_.nodes[static_cast<size_t>(path[1])].area == tn.area)
        next_grasp = map_.nodes[static_cast<size_t>(path[1])].grasp;
    }
    const Rect* in_goal = map_.areas[static_cast<size_t>(tn.area)].goal ? &goal_ : nullptr;
    if (free_grasps_) return map_.central_placement(tn.area, in_goal);
    if (!additions_.agent_reach || next_grasp == tn.grasp) return map_.placement(tn.area, tn.grasp, next_grasp, in_goal);
    const auto q = walks_.placement(tn.area, tn.grasp, next_grasp, in_goal, true, termination_.deadline);
    if (q) return q;
    if (fix()) {
      unwalkable_.insert(target);
    } else {
      const int blocked = walks_.refute(state_, tn.area, tn.grasp, next_grasp, termination_.deadline);
      tried_.erase({x, target});
      trace(options_.verbose, t0_, "regrasp",
            "area " + std::to_string(tn.area) + ": the agent cannot walk from grasp " + std::to_string(tn.grasp) +
                " to " + std::to_string(next_grasp) + " round the object; " + std::to_string(blocked) +
                " regrasp edges removed");
    }
    return std::nullopt;
  }

  /// use_grasp from tree node x to map node `target` (pick with its grasp, place at p), then
  /// update(M, u, a, succ) and the tree. False once a plan is accepted.
  bool attempt(int x, int target, const Vec2& p) {
    const MapNode& tn = map_.nodes[static_cast<size_t>(target)];
    const int from_area = map_.area_near(tree_[x].config.p_WO);
    const Rect region = area_place_region(*problem_.scene, map_, tn.area, p);
    std::optional<Vec2> anchor;
    if (!free_grasps_) anchor = map_.anchors[static_cast<size_t>(tn.grasp)];
    // A repeat of the same inputs draws a fresh NLP seed (PlannerAdditions::tried_set); a second
    // try after the replay refused the first is careful().
    NlpOptions call = refused_.count({x, target}) ? careful(nlp_) : nlp_;
    call.seed += static_cast<std::uint64_t>(calls_[{x, tn.area, anchor ? tn.grasp : -1}]++);
    const auto t_call = Clock::now();
    Segment seg = use_grasp(problem_, tree_[x].config, anchor, PlaceTarget{region}, call, termination_.deadline);
    if (free_grasps_ && variant_ != RmpPlanner::Variant::kFree)  // PlannerAdditions::free_fallback
      for (Phase& ph : seg.phases) ph.fallbacks |= kFallbackFreeGrasp;
    if (seg.success && additions_.tried_set && rests_in_tree(map_, tree_, seg.end)) {
      seg.success = false;
      seg.cause = FailureCause::kNoProgress;
      seg.failure = "the object ends where it already rests in a configuration of the search tree";
    }
    result_.stats.nlp_solves += seg.nlp_solves;
    result_.stats.count(seg);
    result_.stats.attempts.push_back({"use_grasp", problem_.scene->object.name, x, tree_[x].config.p_WO, p, tn.area,
                                      anchor ? tn.grasp : -1, seg.cause, seg.nlp_solves, seconds_since(t0_)});
    if (options_.verbose) trace_attempt(t0_, map_, state_, x, target, p, seg, seconds_since(t_call));
    const int source = from_area >= 0 ? map_.node_of(from_area, tn.grasp) : -1;
    UseGraspStep step;
    if (options_.on_use_grasp) step.before = state_;
    if (!fix()) {
      // update(M, u, a, succ): the attempted connection is the pick of grasp u where the object is
      // now and the transport to area a; a failure lowers the target (and, with lower_source, the
      // source state as well), a success raises the target.
      update(map_, state_, target, seg.success);
      if (additions_.lower_source && !seg.success && source >= 0 && source != target)
        update(map_, state_, source, false);
    }
    if (options_.on_use_grasp) {
      step.node = x;
      step.target = target;
      step.source = source;
      step.anchor_p_OA = anchor;
      step.placement = p;
      step.region = region;
      step.nlp = call;
      step.success = seg.success;
      step.map = &map_;
      step.after = &state_;
      options_.on_use_grasp(step);
    }
    if (!seg.success) {
      ++tree_[x].failures;
      return true;
    }
    const Completion c = add_and_check_goal(problem_, tree_, x, seg, target, options_, result_, t0_);
    if (c) return false;
    rejected(c);
    const int child = tree_.size() - 1;
    if (additions_.failure_penalty && !tree_[child].discarded &&
        distance_of(map_, state_, tree_[child].config) >= distance_of(map_, state_, tree_[x].config))
      ++tree_[x].stalls;
    return true;
  }

  /// A candidate map node n for use_grasp from tree node `node`.
  bool eligible(int node, int n) {
    if ((additions_.tried_set && tried_.count({node, n})) || unwalkable_.count(n)) return false;
    return !additions_.agent_reach || free_grasps_ ||
           walks_.accessible(node, tree_[node].config, map_.nodes[static_cast<size_t>(n)].grasp, termination_.deadline);
  }

  /// A plan the validation rejected in a segment that use_grasp made: that attempt failed after all;
  /// it may be tried once more, carefully.
  void rejected(const Completion& c) {
    const int n = c.discarded >= 0 ? tree_[c.discarded].tag : -1;
    if (n < 0) return;
    if (!fix()) update(map_, state_, n, false);
    if (refused_.insert({tree_[c.discarded].parent, n}).second) tried_.erase({tree_[c.discarded].parent, n});
  }

  RmpPlanner::Variant variant_;
  const PlannerOptions& options_;
  const PlannerAdditions& additions_;
  const Problem& problem_;
  const Termination& termination_;
  const NlpOptions& nlp_;
  const LgpOptions& lgp_;
  const RegraspMap& map_;
  MapState& state_;
  SearchTree& tree_;
  PlanResult& result_;
  Clock::time_point t0_;
  Rect goal_;
  RegraspWalks walks_;
  std::vector<char> finish_;  ///< per map node: regrasp_free_to_goal
  bool free_grasps_;          ///< RMPfree from the start; RMP once its anchored search ran dry
  bool exhausted_ = false;
  std::set<std::pair<int, int>> tried_;  ///< (tree node, map node) attempted by use_grasp
  std::set<std::pair<int, int>> refused_;  ///< (tree node, map node) whose segment the replay refused
  std::set<int> unwalkable_;  ///< RMPfix: map nodes whose regrasp the agent cannot walk round (fixed map)
  std::map<std::tuple<int, int, int>, int> calls_;  ///< use_grasp calls per input (node, area, grasp or -1)
};

}  // namespace

PlanResult RmpPlanner::solve(const Problem& problem, const Termination& termination) {
  const auto t0 = Clock::now();
  PlanResult result;
  const Scene& scene = *problem.scene;
  NlpOptions nlp = options_.nlp;
  nlp.seed = options_.seed;
  if (decided_by_turning(problem, nlp, termination, options_, result, t0)) return result;
  if (scene.agent.yaw && goal_yaw_unreachable(scene))  // no turn from the start: towards the goal, then turn
    return solve_then_turn(*this, problem, termination, nlp, options_, std::move(result), t0);
  if (decided_before_search(problem, result)) {
    result.stats.total_s = seconds_since(t0);
    return result;
  }
  LgpOptions lgp = options_.lgp;
  lgp.nlp.seed = options_.seed;
  SearchTree tree({scene.agent_start, scene.object.start});
  const PlannerAdditions& additions = *options_.additions;

  // Algorithm 3 starts with solve_lgp(x0). Run it before the map, with a short budget: a problem
  // that needs no regrasp is then solved without paying for the map at all.
  if (additions.premap_lgp && options_.root_lgp_nlp_solves > 0) {
    LgpOptions root = lgp;
    root.max_nlp_solves = options_.root_lgp_nlp_solves;
    if (try_lgp(problem, tree, 0, root, termination, options_, result, t0)) {
      result.stats.configurations = 1;
      result.stats.nodes_expanded = 1;
      result.stats.refine_s = result.stats.total_s = seconds_since(t0);
      return result;
    }
  }
  std::optional<RegraspPlans> plans = build_map(problem, options_, termination, result, t0);
  if (!plans) return result;

  const bool exhausted = Refinement(variant_, options_, problem, termination, nlp, lgp, *plans, tree, result, t0).run();
  // An agent with a yaw joint: the unturned search found nothing, so turn what it carries: the one
  // grasp turn from the start, then Algorithm 3 over the SE(2) map (se2_refine.h).
  if (!result.solved() && scene.agent.yaw && !try_turning(problem, tree, 0, nlp, termination, options_, result, t0))
    (void)try_se2_path(problem, tree, 0, nlp, termination, options_, result, t0);
  if (!result.solved()) {
    finish_unsolved(termination, exhausted, !plans->found(), result, scene.agent.yaw.has_value());
  } else if (additions.shortcut) {
    const auto budget = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(std::max({kMinShortcutS, seconds_since(t0),
                                                kShortcutPerRegraspS * result.plan.regrasps()})));
    shorten(problem, plans->map.anchors, nlp, options_, std::min(termination.deadline, Clock::now() + budget),
            termination, result, t0);
  }
  result.stats.configurations = tree.size();
  result.stats.total_s = seconds_since(t0);
  result.stats.refine_s = result.stats.total_s - result.stats.map_s;
  return result;
}

}  // namespace regrasp::detail
