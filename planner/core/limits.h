#pragma once
/// \file The ranges every loaded input must lie in (scene YAML, URDF, mesh, plan JSON). Values outside
/// are rejected at load with an InputError naming the file and key, so that no later stage (grids,
/// casts to int, replay loops) sees a number it cannot handle.
#include <cstddef>

namespace regrasp::limits {

/// |x|, |y| of every position, pose, bound, grasp and waypoint (m). A scene 20 km across is far
/// beyond any grid the map or the ESDF can hold, and 1e4 keeps every cell index inside int.
inline constexpr double kMaxCoordinate = 1e4;
/// |yaw| of an obstacle pose (rad): two turns. Larger values are most likely degrees.
inline constexpr double kMaxYaw = 4.0 * 3.14159265358979323846;
/// Largest length of a shape (box size, cylinder radius and height, mesh extent, goal size) (m).
/// Besides this absolute limit, shapes must not exceed twice the larger side of the scene bounds.
inline constexpr double kMaxLength = 2.0 * kMaxCoordinate;
/// Object mass (kg).
inline constexpr double kMaxMass = 1e4;
/// Mesh scale (metres per file unit).
inline constexpr double kMaxMeshScale = 1e4;
/// Scene name: characters [a-z0-9_-], at most this many.
inline constexpr std::size_t kMaxNameLength = 128;
/// Static obstacles per scene.
inline constexpr std::size_t kMaxObstacles = 100000;
/// |t| of a plan waypoint (s).
inline constexpr double kMaxTime = 1e9;
/// Longest plan (last waypoint time minus the first) the replay accepts (s): 240,000 physics steps
/// of 1/240 s, about a minute of replay. RMP's plan of Maze3 (10 phases) lasts 31 s, Tunnel 19 s.
inline constexpr double kMaxPlanDuration = 1000.0;
/// Counts in a plan file (nlp_solves, regrasps).
inline constexpr long long kMaxCount = 1000000000;

}  // namespace regrasp::limits
