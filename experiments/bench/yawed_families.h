#pragma once
/// \file The generality families at random yaw (issue 30 item 5, last part): the maze, staircase,
/// serpentine and slot problems of scene_families.h with the yaw disc agent, the object started at a
/// random yaw (FamilyOptions::yaw "random") and a goal yaw drawn uniformly in [-pi, pi) with the
/// tolerance kYawedGoalTolerance. Sizes are capped (YawedCaps) so that the reference flood
/// (orientation_reference.h, over x, y and yaw with the object's own shape) decides a candidate in
/// seconds. Labelled only by that reference: a way found is a proof (feasible); none found proves
/// nothing (it carries with one grasp, no regrasp), so such a candidate is undecided and skipped.
/// Written as orientation sets (orientation_families.h: MANIFEST columns, 2-DoF twins).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bench/orientation_reference.h"
#include "bench/scene_families.h"

namespace regrasp::bench {

/// yawed-maze, yawed-staircase, yawed-serpentine, yawed-slot (the order of `--family yawed`).
[[nodiscard]] const std::vector<std::string>& yawed_family_names();
/// True iff `family` is one of yawed_family_names().
[[nodiscard]] bool is_yawed_family(const std::string& family);

/// The goal's yaw tolerance of the yawed families (rad): 0.2 rad = 11.5 deg, the example of issue 30
/// (8 reference yaw bins of 2.5 deg each side). Chosen, not tuned on any set.
inline constexpr double kYawedGoalTolerance = 0.2;

/// The size caps of the yawed variant (drawn uniformly in these ranges; the axis-aligned families
/// draw maze sizes up to 40 and 32 corners). Set on the first 15-19 dev candidates of each family:
/// the reference decided each in <= 11 s (maze N = 25, 5.4 M nodes, 83 MB) at load 4-5; a 40-cell maze
/// of 0.75 m cells would need 1500 x 1500 x 144 flags (324 MB) per grasp.
struct YawedCaps final {
  int maze_size_max = 25;         ///< maze cells per side, [7, max]
  int staircase_corners_max = 16;  ///< staircase corners, [1, max]
  int serpentine_corners_max = 16; ///< serpentine corners, [2, max]
  int serpentine_run_max = 12;     ///< serpentine long runs, [3, max]
  int slot_walls_max = 4;         ///< slot dividing walls, [1, max]
};

/// One yawed problem with its label.
struct YawedProblem final {
  FamilyProblem problem;       ///< the scene (yaw agent, turned start, goal yaw)
  bool feasible = false;       ///< the reference found a way (else undecided)
  bool needs_turn = false;     ///< the goal yaw is more than the tolerance from the start yaw
  std::string reference;       ///< the reference's one line
  std::string turn_why;        ///< why it needs a turn (empty if not)
};

/// The problem of yawed `family` for `seed` (agent radius drawn unless given), labelled by the reference.
/// InputError on an unknown family or a radius outside [0.1, 0.25] m.
[[nodiscard]] YawedProblem make_yawed_problem(const std::string& family, std::optional<double> agent_radius,
                                              std::uint64_t seed, const YawedCaps& caps = {});

/// The reference query of a generality problem: its walls (boxes and mesh walls), bounds, agent, the
/// object as body parts (box, stick: a rectangle; cylinder: a disc; ell: its two boxes), its start
/// pose and the goal (with its yaw, if any).
[[nodiscard]] OrientationQuery family_query(const FamilyProblem& p);

}  // namespace regrasp::bench
