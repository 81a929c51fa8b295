#pragma once
/// \file The clearance model: the one definition of "feasible" that the regrasp map, the placement
/// choice, the path seeds and the trajectory NLP share (m, distances from static obstacles).
///
/// - kNarrowM, the smallest clearance anything plans with. The map scores a grasp sample as free
///   (phi, Eq. 2) and an object cell as free only at this clearance; placements, path seeds and the
///   NLP fall back to it where a passage leaves less than kComfortM. A state the map calls feasible
///   is therefore one the refiner can attempt: a detour with less room than kNarrowM per side is
///   infeasible for both. Bounded by the physics replay: it tolerates 5 mm of penetration, of which
///   corner cutting between waypoints takes up to NlpOptions::penetration_tol_m (2.5 mm) and
///   tracking ~2 mm.
/// - kComfortM, the clearance the NLP keeps wherever its seed path can: tracking errors stay far from
///   the replay's tolerance (10 mm left one plan of the six scenes x seeds 1-3 at 5.3 mm
///   penetration; 13 mm validated all).
/// Path seeds are searched at kComfortM + 1 cm first, then at kNarrowM on grids refined until
/// they thread the passage (nlp/grid_path.h, seed_path). The agent's way round a resting object is
/// not in the map; a use_grasp that fails for it lowers the map's weights (Algorithm 3's update).
namespace regrasp::clearance {

inline constexpr double kNarrowM = 0.004;
inline constexpr double kComfortM = 0.013;

}  // namespace regrasp::clearance
