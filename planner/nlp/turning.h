#pragma once
/// \file Turning what it carries (issue 30, item 3): for an agent with a yaw joint, a pick/place whose
/// transfer turns the object where no unturned seed exists, solved by the trajectory NLP's yaw mode.
/// The seed here is small on purpose: one grasp, an A* over (agent cell, yaw bin). Where it finds no
/// plan, RMP follows the SE(2) regrasp map (map/se2/se2_map.h) instead: planners/se2_refine.h seeds
/// turning_segment() with the map's object poses, pair by pair.
#include <optional>
#include <vector>

#include "nlp/lgp.h"

namespace regrasp {

/// A transfer seed that turns the carried object once, in place.
struct TurnSeed final {
  std::vector<Vec2> agent;   ///< agent centres from the pick to the place (m), the pick first
  std::vector<double> turn;  ///< per entry of `agent`: the agent's turn since the pick (rad)
  Vec2 place{0.0, 0.0};      ///< the object centre at the place (m)
  double place_turn = 0.0;   ///< the turn at the place (rad): the object ends at its pick yaw + this
  friend bool operator==(const TurnSeed&, const TurnSeed&) = default;
};

/// Options of turning_seed().
struct TurnSeedOptions final {
  int bins = 72;               ///< yaw resolution: turns are multiples of 2 pi / bins (rad), >= 4
  double cell_m = 0.05;        ///< agent cell size (m)
  int max_expansions = 300000; ///< A* budget per goal turn (nodes)
  /// A* budget of one turning_seed() call, all its goal turns together (nodes); turning_use_grasp()
  /// gives its calls kTurnUseGraspExpansions in all. A budget, not a clock: the same seeds on a busy
  /// machine.
  long long max_total_expansions = 600000;
  /// Shift of the cell grid (cells, each in [0, 0.5]): the grid is centred on the agent's bounds and
  /// moved by this; a passage whose slack is below half a cell can fall between two rows of cells.
  Vec2 shift_cells{0.0, 0.0};
  /// Snapped nodes (>= 0): where a cell's centre is not free, its node stands at the first free
  /// point of the offsets +-k / (2 snap_steps) cells along x, then along y (k = 1 .. snap_steps), so
  /// that a passage with less slack than a cell, between two rows, keeps its nodes; 0: centres only.
  int snap_steps = 0;
};

/// TurnSeedOptions::snap_steps of turning_use_grasp()'s last seed grid: free points 1/8 cell
/// (6.25 mm at 5 cm) apart, so that a straight passage of play >= 6.25 mm across (a detour gap of the
/// slot families, 2r + 2c with c >= 1 cm: 2 (c - 4 mm) >= 12 mm after the seed clearance) holds a
/// node in every cell along it. Set from the generator's range, not tuned.
inline constexpr int kTurnSeedSnapSteps = 4;

/// A transfer seed for grasp p_OA (world axes at the pick) from the object resting at `from` (yaw
/// from.theta_O) to a placement in `region` that turns the carried object: A* (astar.h, as
/// grid_path()) over nodes (agent cell, turn t * 2 pi / bins) whose agent and carried object keep the
/// seed paths' smallest clearance (carried_free_fn: ESDF bounding circle, then Bullet), moving to the
/// 8 neighbour cells or turning in place by one bin (cost: the farthest point's arc), within the yaw
/// joint's limits from from.psi_A. Goal turns, smallest first (+1, -1, +2, ... bins up to half a
/// turn): those where a placement in `region` is free and, if `final_yaw` is set (rad, relative to
/// Scene::object.shape), the object's yaw ends inside it. Empty if none is found within the budgets or
/// by `deadline`. `expanded`, if set, grows by the nodes the A* searches expanded.
[[nodiscard]] std::optional<TurnSeed> turning_seed(const Problem& problem, const Config& from, const Vec2& p_OA,
                                                   const Rect& region,
                                                   const std::optional<std::pair<double, double>>& final_yaw,
                                                   const NlpOptions& options, const TurnSeedOptions& seed_options,
                                                   Deadline deadline, long long* expanded = nullptr);

/// A* nodes that one turning_use_grasp() call expands at most over all its grasps and seed grids.
/// Set on the orientation dev set (yawed mazes of 12 m: 4M (cell, bin) nodes, where one call without
/// it ran for the whole 60 s); see the README's "Turning what it carries".
inline constexpr long long kTurnUseGraspExpansions = 3000000;

/// NLP solves that one turning_use_grasp() call runs at most, over all its grasps and seed grids. Set on
/// the orientation dev set: the calls that found a plan used 1-7 (48 of 58 used 1-2); failed calls with
/// 14-16 max_iter solves took the whole 60 s.
inline constexpr int kTurnUseGraspNlpSolves = 10;

/// The longest transfer (waypoint steps) turning_segment() hands to the yaw-mode NLP; a longer seed
/// fails (kNoPathSeed) before any solve. Set on the orientation dev set: the solved turning transfers
/// had 80-653 steps; one of 1332 (a 16 m serpentine) ran one Ipopt solve past the 60 s limit.
inline constexpr int kMaxTurnTransferSteps = 800;

/// The moves turning_segment() gives each segment of `seed` (at most 0.7 of the step rule and of the
/// largest turn per step each): its transfer has max(their sum, NlpOptions::steps_per_phase - 1) + 1
/// steps, which it compares with kMaxTurnTransferSteps; so a caller can split a long seed before the
/// call. One entry per pair of consecutive seed points.
[[nodiscard]] std::vector<int> turning_transfer_moves(const Problem& problem, const TurnSeed& seed,
                                                      const NlpOptions& options);

/// The yaw-mode pick/place with grasp p_OA (world axes at the pick) along `seed` (agent centres from
/// the pick, the first, to the place; turns relative to the pick): the transit seed of use_grasp from
/// `from` (round the object at its yaw from.theta_O), the transfer resampled in steps of at most 0.7
/// of the step rule and of max_yaw_step(), the trajectory NLP in yaw mode at NlpOptions::margin_m,
/// then at min_margin_m, and the densified check of the turning plan. The place ends in `region`,
/// with the object's yaw (relative to Scene::object.shape) in `final_yaw` if set (on the branch of the
/// seed's), the grasp within anchor_tol_m of `anchor_p_OA` if set. Segment::end carries the yaws.
/// A transfer of more than kMaxTurnTransferSteps steps fails before any NLP.
/// Throws InputError for an agent without a yaw joint or a seed of fewer than 2 points.
[[nodiscard]] Segment turning_segment(const Problem& problem, const Config& from, const Vec2& p_OA,
                                      const TurnSeed& seed, const Rect& region,
                                      const std::optional<std::pair<double, double>>& final_yaw,
                                      std::optional<Vec2> anchor_p_OA, const NlpOptions& options, Deadline deadline);

/// The checks along a shortcut piece of body_transit_seed(): every 1 cm and 0.02 rad (the circumradius
/// 0.26 m of robots/pusher_yaw.urdf moves 5 mm per 0.02 rad). Set by judgement, not tuned.
inline constexpr double kBodyShortcutStepM = 0.01;
inline constexpr double kBodyShortcutStepRad = 0.02;

/// A transit path of the agent with its yaw (the seed of a body's transit: issue 30 stage 2).
struct BodyPath final {
  std::vector<Vec2> agent;  ///< agent centres (m), from the start to the end
  std::vector<double> yaw;  ///< per entry of `agent`: the joint's value (rad)
};

/// A transit seed for an agent with a yaw joint whose body is not one disc (AgentModel::body; a disc
/// works too): A* (astar.h) over (agent cell of seed_options.cell_m, yaw in bins of 2 pi /
/// seed_options.bins from from.psi_A, within the joint's limits) whose body keeps `clearance` (m) from
/// the obstacles (CollisionWorld::agent_free(Pose2): exact Bullet distances of the turned pieces) and
/// from the object resting at (from.p_WO, from.theta_O) (agent_object), moving to the 8 neighbour
/// cells (the diagonal only where both side cells are free) or turning in place by one bin (cost: the
/// arc of the body's circumradius, in cells). The nodes are checked, not the moves between them:
/// conservative only up to half a cell or bin, which the trajectory NLP and check_phases() then
/// settle. The path runs from (from.p_WA, from.psi_A) to (to, to_yaw), both exact, through node
/// centres (the nearest free within 2 cells of each end), shortcut greedily to straight pieces
/// (position and yaw linear) that keep the clearance at every kBodyShortcutStepM and
/// kBodyShortcutStepRad; empty if none within seed_options.max_expansions or by `deadline`.
[[nodiscard]] std::optional<BodyPath> body_transit_seed(const Problem& problem, const Config& from, const Vec2& to,
                                                        double to_yaw, double clearance,
                                                        const TurnSeedOptions& seed_options, Deadline deadline);

/// The range of the object's final yaw relative to Scene::object.shape (rad, lo <= hi) that the goal
/// asks of a place in `region`: Scene::goal_yaw +- three quarters of its tolerance, minus the start
/// yaw, where `region` lies inside Scene::goal and the goal has a yaw; none otherwise.
[[nodiscard]] std::optional<std::pair<double, double>> goal_yaw_range(const Scene& scene, const Rect& region);

/// use_grasp for an agent with a yaw joint (Scene::agent.yaw) that turns the object in its transfer:
/// grasps as use_grasp (the anchored one, or every free touching grasp of 17 directions, freest pick first), each
/// with turning_seed() and turning_segment(); where no grasp gives a plan, again on grids shifted by
/// half a cell, then, where no grid gave a seed for any grasp, on the unshifted grid with snapped nodes
/// (kTurnSeedSnapSteps, within the same kTurnUseGraspExpansions), so that a passage narrower than the
/// agent plus half a cell is not missed between two rows of cells; a seed found
/// again for the same grasp is not solved again. The object's final yaw meets goal_yaw_range().
/// Segment::end carries the yaws. Throws
/// InputError for an agent without a yaw joint.
/// At most `max_nlp_solves` NLP solves in all (a grasp's solves are not cut short).
[[nodiscard]] Segment turning_use_grasp(const Problem& problem, const Config& from, std::optional<Vec2> anchor_p_OA,
                                        const PlaceTarget& place, const NlpOptions& options, Deadline deadline,
                                        int max_nlp_solves = kTurnUseGraspNlpSolves);

}  // namespace regrasp
