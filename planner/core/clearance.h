#pragma once
/// \file The clearance model: the one definition of "feasible" that the regrasp map, the placement
/// choice, the path seeds and the trajectory NLP share (m, distances from static obstacles).
///
/// Two models, chosen at run time (`regrasp plan|map|bench --clearance`, Python `clearance=`):
///
/// comfort (the default, Model::kComfort):
/// - kNarrowM, the smallest clearance anything plans with. The map scores a grasp sample as free
///   (phi, Eq. 2) and an object cell as free only at this clearance; placements, path seeds and the
///   NLP fall back to it where a passage leaves less than kComfortM. A state the map calls feasible
///   is therefore one the refiner can attempt: a detour with less room than kNarrowM per side is
///   infeasible for both. Bounded by the physics replay: it tolerates 5 mm of penetration, of which
///   corner cutting between waypoints takes up to NlpOptions::penetration_tol_m (2.5 mm) and
///   tracking ~2 mm.
/// - kComfortM, the clearance the NLP keeps wherever its seed can: tracking errors stay far from
///   the replay's tolerance (10 mm left one plan of the six scenes x seeds 1-3 at 5.3 mm
///   penetration; 13 mm validated all).
/// Path seeds are searched at kComfortM + 1 cm first, then at kNarrowM on grids refined until
/// they thread the passage (nlp/grid_path.h, seed_path). The agent's way round a resting object is
/// not in the map; a use_grasp that fails for it lowers the map's weights (Algorithm 3's update).
///
/// contact (Model::kContact), as rai and SeGMan plan (rai's collision term is hinge(margin - d) with
/// margin 0; its path finder accepts up to 1e-4 m of penetration; SeGMan keeps no margin): touching
/// is allowed. The optimizer's margins (comfortable and narrow), its placements and picks, and the
/// agent's distance from the resting object in a transit keep -kContactTolM (0.1 mm of penetration,
/// rai's tolerance: without it a 0.400 m agent in a 0.400 m corridor would have to sit on a line of
/// measure zero). Three parts make such a corridor plannable (issue 29: a 0.400 m agent in the
/// 0.400 m one-cell corridors of the rai puzzles a22-4, a23-6, a3-92, a35-2, a5-43, a23-78, p3-maze):
/// - The trajectory NLP's obstacle rows are per side (NlpOptions::sided_hinges): four rows per body
///   and step, each the largest hinge of the contacts facing its side, which hold iff every contact
///   keeps the margin. The comfort model's one row sums the walls' hinges and asks for margin + 0.29
///   band (5.8 mm) from each of two walls: every NLP in such a corridor ended at max_iter or locally
///   infeasible.
/// - The map's object cells keep 0 mm; its agent samples are free down to minus the level's half cell
///   diagonal (MapOptions::relax_agent_by_cell, 35 mm at 0.05 m): an agent that fits with the object
///   anywhere in the cell overlaps the walls by at most that at the cell's centre. At 0 mm the free
///   agent centres are the corridors' centre lines, which no cell centre lies on (a23-78 and p3-maze
///   had no map path). Each level is a necessary condition, tighter when finer: after the first level
///   with a path every finer one down to MapOptions::min_voxel must have one too (else: no path;
///   a19-18 and a31-4 pass at 0.05 m only), and the search uses the first.
/// - Path seeds, only the optimizer's initial guesses, may cut kContactSeedM into a wall (half the
///   finest seed grid's cell, 6.25 mm / 2, rounded up): their grid centres fall off a corridor's
///   centre line, the NLP pulls them back.
/// The physics replay keeps its 5 mm tolerance (sim/replay.h): a touching plan is at 0.1 mm at its
/// waypoints, corner cutting between them is bounded by NlpOptions::penetration_tol_m (2.5 mm) as in
/// the comfort model, and the replay's tracking error (~2 mm) is what the 5 mm were set for.
#include <string>

namespace regrasp::clearance {

inline constexpr double kNarrowM = 0.004;
inline constexpr double kComfortM = 0.013;
/// Contact model: the penetration the planner's checks and the NLP accept (m; rai's path finder's).
inline constexpr double kContactTolM = 1e-4;
/// Contact model: how far a seed path may cut into an obstacle (m; NlpOptions::seed_min_clearance_m
/// = -kContactSeedM).
inline constexpr double kContactSeedM = 0.004;

/// The clearance model of a run (file comment).
enum class Model { kComfort, kContact };

/// "comfort" or "contact".
[[nodiscard]] inline std::string to_string(Model m) { return m == Model::kContact ? "contact" : "comfort"; }
/// The model called `name`; false (and `out` untouched) for another name.
[[nodiscard]] inline bool parse(const std::string& name, Model& out) {
  if (name == "comfort") out = Model::kComfort;
  else if (name == "contact") out = Model::kContact;
  else return false;
  return true;
}

}  // namespace regrasp::clearance
