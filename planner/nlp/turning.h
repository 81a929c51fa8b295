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

/// use_grasp for an agent with a yaw joint (Scene::agent.yaw) that turns the object in its transfer:
/// grasps as use_grasp (the anchored one, or up to 4 free touching grasps by pick clearance), the
/// transit seed of use_grasp, the transfer from turning_seed(), then the trajectory NLP in yaw mode
/// and the densified check of the turning plan. The object's final yaw meets Scene::goal_yaw when
/// `place.region` is the scene's goal and it has one. Segment::end carries the yaws. Throws
/// InputError for an agent without a yaw joint.
[[nodiscard]] Segment turning_use_grasp(const Problem& problem, const Config& from, std::optional<Vec2> anchor_p_OA,
                                        const PlaceTarget& place, const NlpOptions& options, Deadline deadline);

}  // namespace regrasp
