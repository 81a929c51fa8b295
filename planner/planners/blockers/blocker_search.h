#pragma once
/// \file The blocker search's internals (planners/blockers.h has the contract): one BlockerSearch per
/// plan_with_blockers() call, its methods in the files of this folder, one per step:
///   blockers.cpp (planners/)  the entry and the result;
///   subproblems.cpp           the single-object solves and the recursion move() over blockers;
///   namo_moves.cpp            the NAMO search's skeletons (planners/namo/) carried out;
///   escape_moves.cpp          the agent's way out when movables shut it in (planners/escape.h);
///   parking.cpp               parking places off a route and the order blockers are cleared in.
/// Not part of the library's interface: include it only from these files.
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "planners/blockers.h"
#include "planners/escape.h"
#include "planners/namo/grid_model.h"
#include "planners/namo/namo_search.h"
#include "planners/planner_util.h"
#include "planners/route_samples.h"

namespace regrasp::blockers_detail {

using detail::Clock;

/// Where `name` (the target or a movable) rests in `at`.
Vec2& place_of(const Scene& scene, Arrangement& at, const std::string& name);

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
                const Termination& termination, const BlockerOptions& blockers);

  BlockerPlanResult run();

 private:

  // subproblems.cpp
  /// The single-object scene of moving `name` into `goal` from the current state; `relaxed`: the
  /// movables not in `pinned` removed (static obstacles and pinned movables stay).
  Scene subscene(const std::string& name, const Rect& goal, bool relaxed, const std::set<std::string>& pinned) const;
  double remaining_s() const;
  /// One single-object solve of `sub` for at most `budget_s` and `max_nlp_solves` NLP solves.
  PlanResult solve(const Scene& sub, double budget_s, int max_nlp_solves = 1 << 30);
  void trace(const std::string& what, const std::string& detail) const;
  /// Appends `plan` of moving `name` (times from 0, from the current agent position) to the state.
  void commit(const std::string& name, const Plan& plan);
  /// Moves `name` into `goal`, first clearing its blockers up to `depth` levels; `pinned` movables
  /// (those being moved further up) stay put. On success the state has the moves appended.
  bool move(const std::string& name, const Rect& goal, int depth, const std::set<std::string>& pinned);
  /// The rounds of move() once `name`'s relaxed `route` is blocked by `blockers`: clear them
  /// (clear()), then `name` among the movables as they now rest; a round that fails works on the
  /// blockers of the relaxed route from where the agent is now (max_rounds). True iff moved.
  bool clearing_rounds(const std::string& name, const Rect& goal, int depth, const std::set<std::string>& pinned,
                       std::vector<int> blockers, Plan route, double budget);

  // namo_moves.cpp
  /// The NAMO search (namo_search.h) on the grid model of `route`, the target's relaxed plan: its
  /// skeleton's moves, each one solve of the movable into its parking square among the movables as
  /// they rest (resting_try_nlp_solves); a move that fails is avoided, its movable pinned when the
  /// target's relaxed route can go round it, and the search runs again from where everything rests
  /// (namo_replans times). Then the target among the movables (a short try
  /// but in the last round), else its relaxed route from here: one that touches no movable is
  /// committed, one that does is the next round's route (max_rounds). True iff the target is moved;
  /// `route` is then the last relaxed route it worked on (the rule stack's, if it goes on).
  bool namo(const std::string& name, const Rect& goal, Plan& route, double budget);
  /// The NAMO grid model's options, from the blocker search's (the same grid, clearances and places).
  namo::GridModelOptions grid_model_options() const;
  /// Traces a skeleton's moves (or why there is none) with -v.
  void trace_skeleton(const namo::Skeleton& sk) const;
  static std::set<std::string> with(std::set<std::string> s, const std::string& name);
  static std::string names_of(const std::set<std::string>& s);

  // escape_moves.cpp
  /// If the agent is shut in away from `name` by movables (escape.h), carries them along a way out,
  /// each move one use_grasp at the search's grasp, replayed once by PlannerOptions::validate (a
  /// rejected move fails; it is not slowed down and replayed again as complete() does). A movable
  /// ends up to kEscapePlaceM off the search's place; the moves after it are carried as found, and a
  /// search from where everything rests confirms the way out at the end. A move that fails is avoided
  /// by a new search from there (at most kEscapeReplans times). A way out of one move as long as a
  /// move goes (EscapeMove::unstopped: nothing stops that movable) is left to parking, which puts it
  /// off the route. True iff the agent got out; if not, the state is as before.
  bool escape(const std::string& name, const std::set<std::string>& pinned);
  /// One move of a way out; false if its NLP or its validation fails.
  bool carry(const EscapeMove& move);

  // parking.cpp
  /// Parks every one of `blockers` off `route` (of `moved`); one that fails is retried after the
  /// others moved (a search over orders). With grid_reasoning the next one tried is the one the
  /// agent reaches first on its grid (escape.h agent_reach; unreached ones last), so that boxes in a
  /// row come out nearest first. True iff at least one moved.
  bool clear(std::vector<int> pending, const Plan& route, const std::string& moved, int depth,
             const std::set<std::string>& pinned);
  EscapeOptions reach_options() const;
  /// With grid_reasoning: whether the agent, next to movable `b` resting at `p` (where a carry
  /// would leave it), still reaches `moved` on the grid (agent_reach) from each of the four sides
  /// where it is free. A place none of whose sides has a free agent position cuts it off.
  bool keeps_way(int b, const Vec2& p, const std::string& moved) const;
  /// Moves movable `b` to one of its parking places off `route`, nearest first.
  bool park(int b, const Plan& route, const std::string& moved, int depth, const std::set<std::string>& pinned);
  Scene swept_scene(const std::string& name, const std::vector<std::pair<const Plan*, std::string>>& routes) const;
  /// Candidate centres for movable `b`: free of the walls and every other movable where it rests by
  /// parking_clearance_m, and as far from `route`'s swept footprint (agent disc, `moved` when held)
  /// plus half the parking square; nearest to `b` first along the grid (ObjectReachability's
  /// distance over the centres where `b` fits among the walls and the `pinned` movables, from where
  /// it rests: a place behind a movable that must stay is out of reach, one behind a movable that
  /// may be moved first is not), parking_spacing_m apart. If that reaches no candidate (a passage
  /// narrower than the grid resolves), by straight-line distance instead.
  std::vector<Vec2> parking_places(int b, const Plan& route, const std::string& moved,
                                   const std::set<std::string>& pinned) const;
  std::vector<int> route_blockers(const std::string& name, const Plan& route, const std::set<std::string>& keep) const;
  std::string names(const std::vector<int>& indices) const;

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

}  // namespace regrasp::blockers_detail
