#pragma once
/// \file A manipulation plan and its JSON file (DESIGN.md section 3, PLAN.json).
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/geometry.h"

namespace regrasp {

struct Scene;

/// Agent centre at time t (s), position (m), and the agent's yaw (rad) where it has a yaw joint.
struct Waypoint final {
  double t = 0.0;
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;  ///< the yaw joint's value (rad); 0 for an agent without one (Plan::with_yaw false)
};

enum class PhaseKind { kTransit, kTransfer };

/// The fallbacks that made a phase, a bit set (Phase::fallbacks): mechanisms that change what the
/// planner returns beyond the converged NLP of the method's own step. PLAN.json lists them per phase
/// (`fallbacks`, left out when none) and `regrasp plan` counts them: never silent.
enum PhaseFallback : unsigned {
  /// NlpOptions::seed_fallback: the NLP did not converge and its feasible starting guess was returned.
  kFallbackSeed = 1u,
  /// Ipopt stopped at its acceptable level (acceptable_tol 1e-2 on optimality; the constraints still
  /// hold to 1e-4).
  kFallbackAcceptable = 2u,
  /// A window of a long NLP (NlpOptions::long_nlp_steps) did not converge and its feasible iterate
  /// was kept (a less smooth piece).
  kFallbackUnconvergedWindow = 4u,
  /// PlannerAdditions::free_fallback: RMP's free-grasp use_grasp after its anchored search ran dry.
  kFallbackFreeGrasp = 8u,
};
/// The PLAN.json names of the bits set in `fallbacks`, in bit order: seed, acceptable,
/// unconverged-window, free-grasp.
[[nodiscard]] std::vector<std::string> fallback_names(unsigned fallbacks);

/// One phase of a plan. In a transit phase the agent moves alone and the object rests. In a transfer
/// phase the object follows the agent rigidly: object centre = agent centre - grasp.
struct Phase final {
  Phase() = default;
  Phase(PhaseKind kind_, std::optional<Vec2> grasp_, std::vector<Waypoint> path_, std::string object_ = {})
      : kind(kind_), grasp(std::move(grasp_)), path(std::move(path_)), object(std::move(object_)) {}
  PhaseKind kind = PhaseKind::kTransit;
  std::optional<Vec2> grasp;   ///< p_OA: agent centre in the object frame (m); set iff transfer
  std::vector<Waypoint> path;  ///< at least one waypoint, times strictly increasing across the plan
  /// Name of the movable carried in a transfer phase (Scene::object or one of Scene::movables); empty:
  /// the target, as in plan files written before scenes had several movables. Empty in a transit.
  std::string object;
  /// PhaseFallback bits: the fallbacks that made this phase (0: none). Not part of Plan equality.
  unsigned fallbacks = 0;
};

/// A plan: consecutive phases; the first starts at the agent start, each phase starts where the
/// previous one ended.
struct Plan final {
  std::vector<Phase> phases;
  /// The waypoints carry the agent's yaw: PLAN.json writes them [t, x, y, yaw] (an agent with a yaw
  /// joint, AgentModel::yaw); else [t, x, y] and every yaw is 0.
  bool with_yaw = false;
  [[nodiscard]] int regrasps() const;  ///< number of transfer phases minus one (0 if none)
  /// Per fallback name (fallback_names()), the phases it made; names of no phase are left out.
  [[nodiscard]] std::map<std::string, int> fallback_counts() const;
  [[nodiscard]] double duration() const;
};

/// What a PlanValidator says of a plan.
struct PlanCheck final {
  bool accepted = true;
  int phase = -1;       ///< the first rejected phase (index into Plan::phases), -1 if accepted
  std::string reason;   ///< one line, empty if accepted
  bool timed_out = false;  ///< the check ran out of time before a verdict (not accepted, no phase blamed)
};
/// A check of a whole plan in a scene, e.g. the physics replay (sim::plan_validator()). The planners
/// take one in PlannerOptions::validate; they sit below sim, so the caller supplies it. Must not
/// throw for a well-formed plan.
using PlanValidator = std::function<PlanCheck(const Scene&, const Plan&)>;

/// The pause between two plans joined end to end (s): the agent holds still between them.
inline constexpr double kPlanPauseS = 0.05;

/// Appends `phases` (times from 0) to `plan`, shifted to start kPlanPauseS after its last waypoint
/// (at 0 if `plan` is empty); a transfer phase without an object name gets `object`.
void append_phases(Plan& plan, std::vector<Phase> phases, const std::string& object);

/// Exact equality of with_yaw, every phase (kind, grasp, object) and waypoint.
[[nodiscard]] bool operator==(const Plan& a, const Plan& b);

/// `plan` with phase `phase` executed `factor` (>= 1) times slower: the same waypoints, the time
/// between consecutive waypoints of that phase multiplied by `factor`, every later waypoint shifted
/// by the time added. A slower phase asks less of the agent's effort-limited motors, so it is
/// tracked more closely (sim/replay.h). Throws InputError for a phase out of range or factor < 1.
[[nodiscard]] Plan slowed(const Plan& plan, std::size_t phase, double factor);

/// One refinement call of the search as PLAN.json records it (optional extension `attempts`), so that
/// `regrasp view PLAN.json` lists the attempts of a failed or slow run: the planner's RefinementAttempt
/// (planners/planner.h) with its cause by name.
struct PlanAttempt final {
  std::string call;            ///< use_grasp | solve_lgp | validate
  std::string object;          ///< the movable moved
  int node = -1;               ///< search tree node the call started from
  Vec2 from{0.0, 0.0};         ///< object centre where the call started (m)
  Vec2 to{0.0, 0.0};           ///< place region centre (use_grasp), goal centre (solve_lgp) (m)
  int area = -1;               ///< map area of the target state (RMP family), -1 otherwise
  int grasp = -1;              ///< anchor index of the target state (RMP family), -1 otherwise
  std::string cause = "none";  ///< FailureCause name (nlp/lgp.h); "none": the call succeeded
  int nlp_solves = 0;          ///< Ipopt solves of the call
  double time_s = 0.0;         ///< when the call ended, since the solve began (s)
  friend bool operator==(const PlanAttempt&, const PlanAttempt&) = default;
};

/// PLAN.json's `attempts` list: one {call, object, node, from: [x, y], to: [x, y], area, grasp, cause,
/// nlp_solves, time_s} per attempt, in order (the viewer reads the same list).
[[nodiscard]] nlohmann::json attempts_json(const std::vector<PlanAttempt>& attempts);

/// Everything in PLAN.json. Fields as in DESIGN.md section 3; extra fields are optional extensions.
struct PlanFile final {
  std::string scene;                ///< scene path as given on the command line
  std::string scene_name;           ///< Scene::name, so a replay can refuse a plan for another scene
  std::string method;
  std::uint64_t seed = 0;
  bool solved = false;
  /// null when not replayed. The judge's verdict: `regrasp plan` replays the returned plan afresh,
  /// in a new physics world, after the search has finished (never the verdict the search used).
  std::optional<bool> validated;
  /// Optional extension: the verdict of the search's own replay of this very plan
  /// (PlannerOptions::validate), to compare with the judge's `validated`; they should never differ.
  /// Left out when the search did not replay the returned plan (replay off, or a plan put together
  /// from several searches, e.g. with blockers).
  std::optional<bool> search_validated;
  std::string status;               ///< solved | timeout | infeasible | error
  double time_s = 0.0;              ///< total wall time
  double map_time_s = 0.0;
  double refine_time_s = 0.0;
  int nlp_solves = 0;
  int regrasps = 0;
  /// Optional extension: failed refinement calls by cause (FailureCause names, plus replay_rejected
  /// when the physics replay rejected the plan); causes that never occurred are left out.
  std::map<std::string, int> failures;
  /// Optional extension: the movables besides the target that the planner kept fixed as obstacles
  /// where they start (it planned no motion of them); left out when empty.
  std::vector<std::string> fixed_movables;
  /// Optional extension: the regrasps of the plan the search found before the planner shortened it
  /// (RMP's shortcut addition); left out when no shortening ran.
  std::optional<int> regrasps_before_shortcut;
  /// Optional extension: with several goals (Scene::goals), the objects that must end in theirs, in
  /// the scene's order; left out with one goal.
  std::vector<std::string> goals;
  /// Optional extension: every refinement call of the search, in order (successes too); left out
  /// when the planner made none (e.g. the object started in the goal).
  std::vector<PlanAttempt> attempts;
  Plan plan;
};

[[nodiscard]] nlohmann::json to_json(const PlanFile& file);
/// Parses PLAN.json. Throws InputError naming `source` and the field on malformed or truncated input.
[[nodiscard]] PlanFile plan_from_json(const nlohmann::json& j, const std::string& source);
/// Parses the text of PLAN.json (as read_plan_file does). Throws InputError naming `source` and the
/// field on malformed JSON, numbers beyond double range, and fields of the wrong type or out of range.
[[nodiscard]] PlanFile parse_plan_text(const std::string& text, const std::string& source);
void write_plan_file(const PlanFile& file, const std::filesystem::path& path);
[[nodiscard]] PlanFile read_plan_file(const std::filesystem::path& path);

/// Checks that `file` (read from `plan_source`) is a plan for `scene` (loaded from `scene_source`):
/// the same scene name (if the plan names one), a first phase with a waypoint (none in a solved plan:
/// the object started in the goal), that waypoint at the scene's agent start (within 1 mm), every
/// transfer's object and every fixed_movables name one of the scene's movables, and yaw waypoints only
/// for an agent with a yaw joint, within its limits (3-number plans replay on any agent, a yaw joint
/// held at 0). Throws
/// InputError naming both, as `regrasp replay` says it.
void check_plan_for_scene(const PlanFile& file, const std::string& plan_source, const Scene& scene,
                          const std::string& scene_source);

}  // namespace regrasp
