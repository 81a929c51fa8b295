#pragma once
/// \file Collision-free grid paths (A*) used to initialise the trajectory NLPs. Internal to
/// regrasp::nlp.
#include <functional>
#include <optional>
#include <vector>

#include "nlp/lgp.h"

namespace regrasp::nlp {

/// Free-space test of a point (m, world frame). Called lazily, at most once per grid cell.
using FreeFn = std::function<bool(const Vec2&)>;

inline constexpr double kMaxGridPathCells = 2e7;

/// Shortest 8-connected grid path over cells of size `cell` (m) inside `box`, from `start` to `goal`,
/// through cells whose centre is free, shortened by line-of-sight over the free cells. The endpoints
/// are exact even if they are not free themselves (each is joined to the nearest free cell within two
/// cells). Empty if there is no path, more than `max_expansions` cells were expanded or the grid would
/// have more than kMaxGridPathCells cells.
[[nodiscard]] std::vector<Vec2> grid_path(const Rect& box, double cell, const Vec2& start,
                                          const Vec2& goal, const FreeFn& free,
                                          int max_expansions = 200000);

/// Polyline length (m).
[[nodiscard]] double path_length(const std::vector<Vec2>& path);
/// `n + 1` points evenly spaced by arc length along `path` (both ends included); n >= 1.
[[nodiscard]] std::vector<Vec2> resample(const std::vector<Vec2>& path, int n);

/// Agent centre free: `clearance` (m) from obstacles and from the object resting at p_WO. The ESDF
/// decides far from obstacles; Bullet decides near them.
[[nodiscard]] FreeFn agent_free_fn(const Problem& problem, const Vec2& p_WO, double clearance);
/// Object centre free while carried with grasp p_OA: the object and the agent at p_WO + p_OA keep
/// `clearance` (m) from obstacles, and the agent centre stays in its bounds.
[[nodiscard]] FreeFn carried_free_fn(const Problem& problem, const Vec2& p_OA, double clearance);

}  // namespace regrasp::nlp
