#pragma once
/// \file One interface for every planner (OMPL style): solve(problem, termination) returns a status
/// value, never throws for an unsolved problem. Planners: RMP (the paper's Algorithm 3), RMPfix,
/// RMPfree, and the baselines RND and RNDh.
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/plan.h"
#include "map/graph_search.h"
#include "map/grasps.h"
#include "map/regrasp_map.h"
#include "nlp/lgp.h"

namespace regrasp {

/// How a solve ended. kInfeasible: the regrasp map has no start-to-goal path even at its finest
/// voxel (a proof at that resolution); kExhausted: the search ran out of configurations to expand
/// (an incomplete planner's give-up, not a proof); kTimeout: the time limit or NLP budget came first.
enum class PlanStatus { kSolved, kTimeout, kInfeasible, kExhausted, kError };
[[nodiscard]] std::string to_string(PlanStatus status);

/// When a planner must stop: a wall-clock deadline, an optional budget of NLP solves, and an optional
/// cancel flag that another thread may set (e.g. on Ctrl-C in the Python module).
struct Termination final {
  Deadline deadline = Deadline::max();
  int max_nlp_solves = 1 << 30;
  /// Not owned; must outlive the solve. Once it reads true, the planner stops between two refinement
  /// steps (an NLP solve or a map build under way finishes first) with status kTimeout.
  const std::atomic<bool>* cancel = nullptr;
  /// A termination `seconds` (> 0) from now.
  [[nodiscard]] static Termination after(double seconds);
  /// True iff `cancel` is set and reads true.
  [[nodiscard]] bool cancelled() const { return cancel != nullptr && cancel->load(std::memory_order_relaxed); }
  [[nodiscard]] bool reached(int nlp_solves) const {
    return nlp_solves >= max_nlp_solves || std::chrono::steady_clock::now() >= deadline || cancelled();
  }
};

/// One refinement call of a search, as `regrasp plan -v` traces it, for viewers (`regrasp view`): a
/// use_grasp or solve_lgp call, or a completed plan the validation rejected (call "validate").
struct RefinementAttempt final {
  std::string call;              ///< use_grasp | solve_lgp | validate | turning | se2_pair (se2_refine.h)
  std::string object;            ///< the movable moved (Scene::object.name of the problem solved)
  int node = -1;                 ///< search tree node the call started from
  Vec2 from{0.0, 0.0};           ///< object centre where the call started (m)
  Vec2 to{0.0, 0.0};             ///< place region centre (use_grasp), goal centre (solve_lgp) (m)
  int area = -1;                 ///< map area of the target state (RMP family), -1 otherwise
  int grasp = -1;                ///< anchor index of the target state (RMP family), -1 otherwise
  FailureCause cause = FailureCause::kNone;  ///< kNone: the call succeeded
  int nlp_solves = 0;            ///< Ipopt solves of the call
  double time_s = 0.0;           ///< when the call ended, since the solve began (s)
};

/// Counters and wall times (s) of one solve.
struct PlanStats final {
  double total_s = 0.0;
  double map_s = 0.0;        ///< regrasp map construction, grasp generation included (RMP family)
  double refine_s = 0.0;     ///< everything after the map
  int nlp_solves = 0;
  int regrasps = 0;          ///< of the returned plan
  int nodes_expanded = 0;    ///< configurations selected from the queue
  int configurations = 0;    ///< configurations reached (queue size at the end, start included)
  int min_regrasps = -1;     ///< the map's fewest regrasps (RMP family), -1 otherwise
  /// Regrasps of the plan the search found, before shorten() (PlannerAdditions::shortcut); -1 if
  /// it did not run. `regrasps` is the returned plan's.
  int regrasps_before_shortcut = -1;
  double shortcut_s = 0.0;   ///< time spent in shorten() (part of refine_s)
  /// Failed use_grasp and solve_lgp calls, indexed by FailureCause (index 0, kNone, stays 0).
  std::array<int, kFailureCauses> failures{};
  /// Counts a finished call: nothing if it succeeded, else one failure of its cause.
  void count(const Segment& segment) {
    if (!segment.success) ++failures[static_cast<size_t>(segment.cause)];
  }
  /// Every refinement call in order (successes too), with where it went and why it failed.
  std::vector<RefinementAttempt> attempts;
};

struct PlanResult final {
  PlanStatus status = PlanStatus::kError;
  Plan plan;             ///< phases from the start; empty if not solved (or already at the goal)
  PlanStats stats;
  std::string message;   ///< one line: why it stopped
  [[nodiscard]] bool solved() const { return status == PlanStatus::kSolved; }
};

/// NLP options of the planners: the optimizer keeps clearance::kComfortM = 13 mm from static
/// obstacles where its seed can (NlpOptions' own default is 10 mm), clearance::kNarrowM in narrow
/// passages. Between waypoints a carried box can cut a box corner by up to ~2.5 mm and the replay
/// tracks within ~2-4 mm, so 10 mm left some plans at 5.3 mm in the replay against its 5 mm
/// tolerance (Maze3, seed 3); 13 mm validated all 18 runs of the six scenes x seeds 1-3.
[[nodiscard]] inline NlpOptions planner_nlp_defaults() {
  NlpOptions o;
  o.margin_m = clearance::kComfortM;
  return o;
}

/// solve_lgp options of the planners: skeletons of one pick/place pair towards the goal (LgpOptions'
/// own default is 2). The map (RMP) or the sampled placements (RND, RNDh) supply the regrasps.
/// Measured on the six named scenes, seeds 1-3, 60 s (issue 13): at depth 2 RMP ran 1.4-2x the NLP
/// solves and one more regrasp on Maze1 and Maze2 for no solve gained; RND solved every run at
/// either depth, with ~1.7x the NLP solves on Cage, Tunnel and Maze2; RNDh, which times out on
/// Cage, Tunnel and Maze3 at either depth, solved 3 of 6 of their seed 2-3 runs at both depths,
/// with up to twice the NLP solves and more regrasps at depth 2.
[[nodiscard]] inline LgpOptions planner_lgp_defaults() {
  LgpOptions o;
  o.nlp = planner_nlp_defaults();
  o.max_depth = 1;
  return o;
}

/// The planners' mechanisms beyond the paper. Each is an option so that a comparison can switch it
/// off; default_additions() gives each method's set, paper_additions() none. The variants share
/// RMP's additions except where one would undo what defines the variant (default_additions()).
struct PlannerAdditions final {
  /// RMP family: solve_lgp from the start runs before the map is built, for at most
  /// PlannerOptions::root_lgp_nlp_solves NLP solves: a problem that needs no regrasp (Cage-Small) is solved
  /// without paying for the map. Off: the map first, as Algorithm 3 (the map is its input).
  bool premap_lgp = true;
  /// RMP family: use_grasp is attempted at most once per (configuration, map state); a configuration
  /// with nothing left to attempt is exhausted. Off (the paper): next() may return a connection
  /// already attempted. Either way the n-th repeat of a use_grasp with the same inputs
  /// (configuration, area, grasp; RMPfree: configuration and area) runs with NLP seed seed + n: a
  /// fresh sample, as the paper's randomised solver would draw (with the same seed a repeat would
  /// fail exactly as before). With the tried set RMP never repeats one, and a use_grasp that ends
  /// where a configuration of the search tree already is (FailureCause::kNoProgress) counts as a
  /// failed one instead of adding that configuration again.
  bool tried_set = true;
  /// RMP family: select_node adds 0.25 (map distance units) per failed use_grasp from a
  /// configuration and per successful one whose configuration is no closer to the goal by the map,
  /// so that one whose every next step fails or leads nowhere yields to the others. Off (the
  /// paper): the configuration whose map states are closest to the goal, by distance alone.
  bool failure_penalty = true;
  /// RMP, RMPfree: after a failed use_grasp, update() lowers the source state (the target's grasp in
  /// the object's current area: the pick may be what failed) as well as the target. Off (the
  /// paper's update(M, u, a, succ)): the target only. RMPfix updates nothing.
  bool lower_source = true;
  /// RMP family: every regrasp edge weighs MapOptions::regrasp_weight (default 1.0) more than Eq. 4,
  /// so that shortest paths do not regrasp where transport would do. Off: Eq. 4 as printed
  /// (regrasp_weight 0).
  bool regrasp_edge_cost = true;
  /// Every planner: the NLPs keep NlpOptions::margin_m of PlannerOptions::nlp and ::lgp.nlp
  /// (planner_nlp_defaults(): clearance::kComfortM, 13 mm) from static obstacles. Off: at most
  /// NlpOptions' own default (10 mm; the paper states none).
  bool comfort_margin = true;
  /// RMP, RMPfix: the agent's walk round the resting object, which the map does not model
  /// (regrasp_walks.h). A map state is attempted only if the agent may walk to its grasp, and a
  /// regrasp is placed where use_grasp's transit seed from the old grasp to the new one exists; in
  /// RMP a regrasp that no cell of its area allows is removed from the map (block_edges), in RMPfix
  /// (fixed map) the state is skipped. Off: the map's states and placements as they are (the paper).
  /// RMPfree attempts no grasp: nothing to walk to.
  bool agent_reach = true;
  /// Every planner: PlannerOptions::validate (when set) checks each plan the search completes, and
  /// a rejection is a failed step the search goes on from (see there). Off: the first plan the
  /// optimizer solves is returned, whatever the replay then says (the paper).
  bool search_replay = true;
  /// RMP family, opt-in (`+finer-map`): MapOptions::finer_while_fewer: after the first map level
  /// with a path, finer levels while they need fewer regrasps. Off (default and the paper): Algorithm
  /// 1 stops at the first level with a path. On the generality dev set it shortened 4 plans to within
  /// min_regrasps + 2 but lost one run to the time limit and raised the median time from 2.0 to 3.0 s.
  bool finer_map = false;
  /// RMP family: once a plan is found, shorten() carries the object on with one grasp (the step's
  /// own or another anchor) to a later rest of the plan where a flood of object positions says it
  /// can, re-solves the steps after it, and keeps the shorter plan if the validation accepts it
  /// (planners/shortcut.h). Shortcuts start for as long as the search took (at least 3 s, and
  /// 0.5 s per regrasp of the plan), may run as long again, and never past the time limit. Off (the
  /// paper): the first validated plan as it is.
  bool shortcut = true;
  /// RMP: once the search runs dry (every configuration exhausted, solve_lgp tried everywhere),
  /// it goes on as RMPfree would: use_grasp without the grasp pose constraint (the optimizer
  /// chooses the grasp), placed at the area's central cell, from every configuration not discarded.
  /// The map's 24 anchors may miss the only grasps that fit a corridor barely wider than the agent.
  /// Off (the paper): the search ends exhausted.
  bool free_fallback = true;
  /// Every planner: NlpOptions::seed_fallback of PlannerOptions::nlp and ::lgp.nlp: a trajectory NLP
  /// that ends without converging returns its seed when the seed satisfies every constraint (Ipopt
  /// left a feasible seed and did not come back within max_iter: generality dev maze 14, a timeout
  /// with 24 such NLPs, solved in 1.6 s). Off (the paper): such a solve fails.
  bool seed_fallback = true;
  /// RMP family: solve_lgp (MBTS towards the goal) runs from a selected configuration only where the
  /// map says one pick/place may finish: some grasp of the object's area there has a path to the
  /// goal without a regrasp (rmp.cpp lgp_promising; off the map, always). Once the search runs dry
  /// it is run from every configuration it skipped. Off (the paper: "for the selected configuration
  /// we first try to solve the initial LGP problem"): from every selected configuration.
  bool lgp_gate = true;
};

/// Every addition off: the paper's mechanisms only.
[[nodiscard]] PlannerAdditions paper_additions();
/// The additions of a base method (planner_methods()). rmp: all. rmpfix: all but tried_set,
/// failure_penalty and lower_source: those are failure feedback, and RMPfix is defined by having
/// none (a fixed map, the next action chosen by adjacency and the initial distances; the paper
/// explains its slowness by its retrying the same connections). rmpfree: all but agent_reach (no
/// grasp to walk to); its defining change, no grasp pose constraint and a placement that reads no
/// grasp score, is not an option. rnd, rndh: comfort_margin only (the others are RMP-family
/// mechanisms). Throws InputError for another name.
[[nodiscard]] PlannerAdditions default_additions(const std::string& base_method);

/// A method with option sets, `BASE[+SET]...`: BASE one of planner_methods(); each SET is `paper`
/// (every addition off), NAME (on) or `no-NAME` (off) with NAME one of addition_names(), applied
/// left to right over the base's additions, or `contact`: the contact clearance model
/// (core/clearance.h; PlannerOptions::clearance). E.g. rmp+no-premap, rmp+paper, rmpfix+tried,
/// rmp+contact.
struct MethodSpec final {
  std::string name;  ///< the text parsed, e.g. "rmp+no-premap"
  std::string base;  ///< e.g. "rmp"
  std::vector<std::pair<std::string, bool>> sets;  ///< (addition name, "paper", "contact" or "strict", on)
};
/// Parses a method name. Throws InputError naming an unknown base or option, or one that does not
/// apply to the base, with the valid ones.
[[nodiscard]] MethodSpec parse_method(const std::string& text);
/// The option names of PlannerAdditions in method names, one per field: premap, tried, penalty,
/// lower-source, regrasp-cost, comfort, agent-reach, search-replay, finer-map, shortcut,
/// free-fallback, seed-fallback, lgp-gate (`regrasp plan --help` says what each does).
[[nodiscard]] const std::vector<std::string>& addition_names();
/// One line on what addition `name` does, the methods it applies to and those that have it off by
/// default (for --help); throws InputError for an unknown name.
[[nodiscard]] std::string addition_summary(const std::string& name);
/// kContact iff the spec has the set `contact` (make_planner() then plans under that model).
[[nodiscard]] clearance::Model clearance_model(const MethodSpec& spec);
/// True iff the spec has the set `strict`: its plans are replayed strictly (the held object keeps its
/// floor contact and friction, sim::PhysicsParams::strict_hold), by the search and by the judge. The
/// planner itself is unchanged; the caller that replays reads this.
[[nodiscard]] bool strict_replay(const MethodSpec& spec);
/// `additions` with the spec's sets applied in order (`contact` and `strict` are not additions: skipped).
[[nodiscard]] PlannerAdditions apply_sets(const MethodSpec& spec, PlannerAdditions additions);

/// One use_grasp step of the RMP family, reported to PlannerOptions::on_use_grasp after the map's
/// update (tests, tools).
struct UseGraspStep final {
  int node = -1;                    ///< search tree node (configuration) the attempt starts from
  int target = -1;                  ///< map node (area, grasp) attempted
  int source = -1;                  ///< map node (object's current area, target's grasp); -1 if none
  std::optional<Vec2> anchor_p_OA;  ///< the grasp pose constraint given to use_grasp (none: RMPfree)
  Vec2 placement{0.0, 0.0};         ///< map placement the place region is centred on (m)
  Rect region;                      ///< the place region given to use_grasp (m)
  NlpOptions nlp;                   ///< options of the call (seed and margins as used)
  bool success = false;
  const RegraspMap* map = nullptr;
  MapState before;                  ///< the map state before update()
  const MapState* after = nullptr;  ///< the map state after update() (valid during the call only)
};

/// Options shared by all planners. Field comments give units; defaults are the tuned values.
struct PlannerOptions final {
  std::uint64_t seed = 1;
  LgpOptions lgp = planner_lgp_defaults();  ///< solve_lgp towards the goal (depth, NLP options)
  NlpOptions nlp = planner_nlp_defaults();  ///< use_grasp subproblems
  GraspOptions grasps;           ///< RMP family: anchors
  MapOptions map;                ///< RMP family: Algorithm 1 and 2
  double esdf_voxel_m = 0.02;    ///< ESDF for the NLP initialisation (m)
  /// RND / RNDh: placements sampled per expansion (RNDh ranks them and tries the best); 0 disables
  /// intermediate placements altogether (the LGP alone from the start).
  int rnd_samples = 1;
  int rndh_candidates = 40;      ///< RNDh: samples drawn, filtered and ranked per expansion
  /// RMP family, with PlannerAdditions::premap_lgp: the NLP-solve budget of the solve_lgp from the
  /// start before the map is built (LgpOptions::max_nlp_solves); 0 builds the map first. 4, set on the
  /// generality dev set (2026-12-25): 87 of its 100 first solve_lgp calls end by themselves after
  /// exactly 4 NLPs, one took 5 (now cut at 4); the six scenes were only checked (Cage-Small's succeeds
  /// with 2). A budget in NLPs, not the 0.5 s it was, so that a busy machine plans the same (at load 9,
  /// 15 dev calls had hit 0.5 s after 1-5 NLPs, mostly inside seed-path searches of the large mazes).
  int root_lgp_nlp_solves = 4;
  /// Mechanisms beyond the paper; empty: default_additions() of the method.
  std::optional<PlannerAdditions> additions;
  /// RMP family: called after every use_grasp and update (null: not called). Must not throw.
  std::function<void(const UseGraspStep&)> on_use_grasp;
  /// Every planner: checks each plan the search completes before returning it (null: none). A
  /// rejected phase is first slowed down (slowed(), x slow_down_factor, at most max_slow_downs times
  /// per plan, while the plan stays within kMaxPlanDuration): the replay's tracking error grows with
  /// speed. A plan still rejected is a refinement failure (FailureCause::kReplayRejected) of the search
  /// step that made the rejected phase: that configuration and everything reached from it are
  /// discarded, the RMP family lowers the map state the step was attempting (Algorithm 3's update),
  /// and the search goes on. `regrasp plan` passes the physics replay; its final check stays the
  /// replay of the whole scene.
  PlanValidator validate;
  int max_slow_downs = 2;
  double slow_down_factor = 2.0;
  bool verbose = false;          ///< one line per NLP attempt on stderr (what, where, result, time)
  /// The clearance model (core/clearance.h). kComfort: the margins as set in `nlp`, `lgp.nlp` and
  /// `map`. kContact: resolve_options() sets them to touching (apply_clearance()).
  clearance::Model clearance = clearance::Model::kComfort;
};

/// `options` under the contact model when `model` is kContact (core/clearance.h): the map's
/// feasibility clearance 0; margin_m, min_margin_m and object_clearance_m of both NLP option sets
/// -clearance::kContactTolM; their seed paths' floor -clearance::kContactSeedM. kComfort: unchanged.
void apply_clearance(clearance::Model model, PlannerOptions& options);

/// `options` as the planners of `base_method` run them: additions filled in (default_additions()),
/// comfort_margin folded into the NLP margins, the clearance model applied (apply_clearance()),
/// validate cleared without search_replay. Idempotent.
[[nodiscard]] PlannerOptions resolve_options(const std::string& base_method, PlannerOptions options);

/// A planner. solve() may be called several times; each call is independent and deterministic for
/// a given seed (up to the deadline). Not thread-safe (Ipopt).
class Planner {
 public:
  virtual ~Planner() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  [[nodiscard]] virtual PlanResult solve(const Problem& problem, const Termination& termination) = 0;
};

/// The planner for a method name: rmp, rmpfix, rmpfree, rnd, rndh, optionally with option sets
/// (parse_method()); name() returns it as given. Throws InputError otherwise.
[[nodiscard]] std::unique_ptr<Planner> make_planner(const std::string& method, const PlannerOptions& options);
/// The base method names.
[[nodiscard]] const std::vector<std::string>& planner_methods();

}  // namespace regrasp
