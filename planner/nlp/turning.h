#pragma once
/// \file Turning what it carries (issue 30, item 3): for an agent with a yaw joint, a pick/place whose
/// transfer turns the object where no unturned seed exists, solved by the trajectory NLP's yaw mode.
/// The seed is small on purpose: one grasp, an A* over (agent cell, yaw bin); the SE(2) regrasp map
/// (map/se2_map.h) is to replace it as the seed source.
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
};

/// Options of turning_seed().
struct TurnSeedOptions final {
  int bins = 72;               ///< yaw resolution: turns are multiples of 2 pi / bins (rad), >= 4
  double cell_m = 0.05;        ///< agent cell size (m)
  int max_expansions = 300000; ///< A* budget per goal turn (nodes)
  /// Shift of the cell grid (cells, each in [0, 0.5]): the grid is centred on the agent's bounds and
  /// moved by this; a passage whose slack is below half a cell can fall between two rows of cells.
  Vec2 shift_cells{0.0, 0.0};
};

/// A transfer seed for grasp p_OA (world axes at the pick) from the object resting at `from` (yaw
/// from.theta_O) to a placement in `region` that turns the carried object: A* (astar.h, as
/// grid_path()) over nodes (agent cell, turn t * 2 pi / bins) whose agent and carried object keep the
/// seed paths' smallest clearance (carried_free_fn: ESDF bounding circle, then Bullet), moving to the
/// 8 neighbour cells or turning in place by one bin (cost: the farthest point's arc), within the yaw
/// joint's limits from from.psi_A. Goal turns, smallest first (+1, -1, +2, ... bins up to half a
/// turn): those where a placement in `region` is free and, if `final_yaw` is set (rad, relative to
/// Scene::object.shape), the object's yaw ends inside it. Empty if none is found by `deadline`.
[[nodiscard]] std::optional<TurnSeed> turning_seed(const Problem& problem, const Config& from, const Vec2& p_OA,
                                                   const Rect& region,
                                                   const std::optional<std::pair<double, double>>& final_yaw,
                                                   const NlpOptions& options, const TurnSeedOptions& seed_options,
                                                   Deadline deadline);

/// The yaw-mode pick/place with grasp p_OA (world axes at the pick) along `seed` (agent centres from
/// the pick, the first, to the place; turns relative to the pick): the transit seed of use_grasp from
/// `from` (round the object at its yaw from.theta_O), the transfer resampled in steps of at most 0.7
/// of the step rule and of max_yaw_step(), the trajectory NLP in yaw mode at NlpOptions::margin_m,
/// then at min_margin_m, and the densified check of the turning plan. The place ends in `region`,
/// with the object's yaw (relative to Scene::object.shape) in `final_yaw` if set (on the branch of the
/// seed's), the grasp within anchor_tol_m of `anchor_p_OA` if set. Segment::end carries the yaws.
/// Throws InputError for an agent without a yaw joint or a seed of fewer than 2 points.
[[nodiscard]] Segment turning_segment(const Problem& problem, const Config& from, const Vec2& p_OA,
                                      const TurnSeed& seed, const Rect& region,
                                      const std::optional<std::pair<double, double>>& final_yaw,
                                      std::optional<Vec2> anchor_p_OA, const NlpOptions& options, Deadline deadline);

/// The range of the object's final yaw relative to Scene::object.shape (rad, lo <= hi) that the goal
/// asks of a place in `region`: Scene::goal_yaw +- its tolerance (less 0.02 rad, at most a quarter of
/// it) minus the start yaw, where `region`
/// lies inside Scene::goal and the goal has a yaw; none otherwise.
[[nodiscard]] std::optional<std::pair<double, double>> goal_yaw_range(const Scene& scene, const Rect& region);

/// use_grasp for an agent with a yaw joint (Scene::agent.yaw) that turns the object in its transfer:
/// grasps as use_grasp (the anchored one, or every free touching grasp of 17 directions, freest pick first), each
/// with turning_seed() and turning_segment(); where no grasp gives a plan, again on seed grids shifted by
/// half a cell (kTurnSeedShifts), so that a passage narrower than the agent plus half a cell is not
/// missed between two rows of cells. The object's final yaw meets goal_yaw_range(). Segment::end carries the yaws. Throws
/// InputError for an agent without a yaw joint.
[[nodiscard]] Segment turning_use_grasp(const Problem& problem, const Config& from, std::optional<Vec2> anchor_p_OA,
                                        const PlaceTarget& place, const NlpOptions& options, Deadline deadline);

}  // namespace regrasp
