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
/// Mesh file size (bytes), checked before assimp reads it: a binary STL of 64 MiB holds 1.4 million
/// triangles, far more detail than a planar footprint needs.
inline constexpr unsigned long long kMaxMeshFileBytes = 64ull << 20;
/// Parts (meshes) of one mesh file. Each part is a convex piece of the footprint, a Bullet hull and an
/// ESDF piece; the grasp NLPs of an object of 100 parts take ~20 s, as many as 6,000 Ipopt iterations.
inline constexpr std::size_t kMaxMeshParts = 256;
/// Distinct vertices of one mesh file, over all parts (the physics replay puts every vertex of a part
/// into its Bullet hull).
inline constexpr std::size_t kMaxMeshVertices = 100000;
/// Corners of a mesh's footprint, summed over its parts (each part's outline is the convex hull of its
/// projection). The feasibility scores of the map visit every corner per cell: an outline of 50,000
/// corners took 26 s of scores.
inline constexpr std::size_t kMaxMeshCorners = 4096;
/// Scene name: characters [a-z0-9_-], at most this many.
inline constexpr std::size_t kMaxNameLength = 128;
/// Movables per scene besides the target object (Scene::movables).
inline constexpr std::size_t kMaxMovables = 64;
/// Parts of one compound shape (each is a convex piece for the collision world and the ESDF).
inline constexpr std::size_t kMaxCompoundParts = 256;
/// Static obstacles per scene.
inline constexpr std::size_t kMaxObstacles = 100000;
/// |t| of a plan waypoint (s).
inline constexpr double kMaxTime = 1e9;
/// Longest plan (last waypoint time minus the first) the replay accepts (s): 864,000 physics steps
/// of 1/240 s, about 16 s of replay (83,000 steps take 1.5 s). RMP's plan of Maze3 (10 phases) lasts
/// 31 s, Tunnel 19 s; a one-grasp transfer of 100 m through a 40 x 40 maze's narrow corridors, at
/// their quarter speed, 1,100 s (1000 s, the bound before, refused it).
inline constexpr double kMaxPlanDuration = 3600.0;
/// Longest wall-clock limit of a command (s), about 116 days: longer limits (`--time-limit 1e308`) are
/// cut to this one, since converting them to clock ticks would overflow.
inline constexpr double kMaxTimeLimit = 1e7;
/// Counts in a plan file (nlp_solves, regrasps).
inline constexpr long long kMaxCount = 1000000000;

}  // namespace regrasp::limits
