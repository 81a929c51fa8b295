#pragma once
/// \file One interface for every planner (OMPL style): solve(problem, termination) returns a status
/// value, never throws for an unsolved problem. Planners: RMP (the paper's Algorithm 3), RMPfix,
/// RMPfree, and the baselines RND and RNDh.
#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/plan.h"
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
  [[nodiscard]] bool reached(int nlp_solves) const {
    return nlp_solves >= max_nlp_solves || std::chrono::steady_clock::now() >= deadline ||
           (cancel != nullptr && cancel->load(std::memory_order_relaxed));
  }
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
  /// Failed use_grasp and solve_lgp calls, indexed by FailureCause (index 0, kNone, stays 0).
  std::array<int, kFailureCauses> failures{};
  /// Counts a finished call: nothing if it succeeded, else one failure of its cause.
  void count(const Segment& segment) {
    if (!segment.success) ++failures[static_cast<size_t>(segment.cause)];
  }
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
/// own default is 2). The map (RMP) or the sampled placements (RND, RNDh) supply the regrasps; a
/// second pair mostly spends the time of failing two-pair NLPs where no short regrasp exists.
[[nodiscard]] inline LgpOptions planner_lgp_defaults() {
  LgpOptions o;
  o.nlp = planner_nlp_defaults();
  o.max_depth = 1;
  return o;
}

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
  /// RMP family: solve_lgp from the start runs before the map is built, bounded by this (s); 0 builds
  /// the map first.
  double root_lgp_budget_s = 0.5;
  /// RMP family: the agent's walk round the resting object, which the map does not model
  /// (regrasp_walks.h). A map state is attempted only if the agent may walk to its grasp, and a
  /// regrasp is placed where use_grasp's transit seed from the old grasp to the new one exists; a
  /// regrasp that no cell of its area allows is removed from the map (block_edges). Off: the map's
  /// states and placements as they are (the paper).
  bool agent_reach = true;
  bool verbose = false;          ///< one line per NLP attempt on stderr (what, where, result, time)
};

/// A planner. solve() may be called several times; each call is independent and deterministic for
/// a given seed (up to the deadline). Not thread-safe (Ipopt).
class Planner {
 public:
  virtual ~Planner() = default;
  [[nodiscard]] virtual std::string name() const = 0;
  [[nodiscard]] virtual PlanResult solve(const Problem& problem, const Termination& termination) = 0;
};

/// The planner for a method name: rmp, rmpfix, rmpfree, rnd, rndh. Throws InputError otherwise.
[[nodiscard]] std::unique_ptr<Planner> make_planner(const std::string& method, const PlannerOptions& options);
/// The accepted method names.
[[nodiscard]] const std::vector<std::string>& planner_methods();

}  // namespace regrasp
