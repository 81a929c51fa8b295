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

/// Search limits of grid_path().
struct GridSearchOptions final {
  int max_expansions = 200000;    ///< cells expanded at most (the search gives up beyond)
  double heuristic_weight = 1.0;  ///< A* heuristic inflation (>= 1; 1 = shortest grid path)
  double snap_radius_m = 0.1;     ///< endpoints join the nearest free cell within this (m; >= 2 cells)
  Deadline deadline = Deadline::max();  ///< the search gives up (empty path) once this has passed
};

/// Shortest 8-connected grid path over cells of size `cell` (m) inside `box`, from `start` to `goal`,
/// through cells whose centre is free, shortened by line-of-sight over the free cells. The endpoints
/// are exact even if they are not free themselves (each is joined to the nearest free cell within
/// options.snap_radius_m). Empty if there is no path or more than `max_expansions` cells were
/// expanded. Memory grows with the cells touched, not with the grid: fine grids are fine.
[[nodiscard]] std::vector<Vec2> grid_path(const Rect& box, double cell, const Vec2& start,
                                          const Vec2& goal, const FreeFn& free,
                                          const GridSearchOptions& options = {});

/// A path seed that threads narrow passages: grid_path() on `cell` at `clearance`, at `comfort`, then
/// at `min_clearance` (clearance >= comfort >= min_clearance); if all fail and a relaxed coarse search
/// says a passage may exist, on grids of cell / 2, cell / 4, ... down to `min_cell` at
/// `min_clearance`. `free_at(c)` is the free test at clearance c (m; may be asked for a negative c:
/// penetration up to -c allowed). Empty if none. `narrow`, if given, is set iff the path was found
/// only below `comfort`.
[[nodiscard]] std::vector<Vec2> seed_path(const Rect& box, double cell, const Vec2& start,
                                          const Vec2& goal, const std::function<FreeFn(double)>& free_at,
                                          double clearance, double comfort, double min_clearance,
                                          double min_cell, Deadline deadline = Deadline::max(),
                                          bool* narrow = nullptr);

/// Result of reachable().
struct Reach final {
  std::vector<bool> reached;  ///< per target: its cell (or an 8-neighbour) was reached
  bool complete = true;       ///< the flood ran out of cells: an unreached target is unreachable
};

/// Which `targets` (m) can be reached from `start`: an 8-connected flood fill over the cells of size
/// `cell` inside `box` whose centre is `free`, from the cell of `start` (or a free 8-neighbour), until
/// every target is reached, `max_cells` cells were visited or the deadline passed (then
/// complete = false). With a free test relaxed by cell / sqrt 2 (distances are 1-Lipschitz), a
/// target left unreached by a complete flood cannot be reached at the unrelaxed clearance.
[[nodiscard]] Reach reachable(const Rect& box, double cell, const Vec2& start, const std::vector<Vec2>& targets,
                              const FreeFn& free, int max_cells, Deadline deadline = Deadline::max());

/// Polyline length (m).
[[nodiscard]] double path_length(const std::vector<Vec2>& path);
/// `n + 1` points evenly spaced by arc length along `path` (both ends included); n >= 1.
[[nodiscard]] std::vector<Vec2> resample(const std::vector<Vec2>& path, int n);

/// Agent centre free: `clearance` (m) from obstacles and from the object resting at p_WO. The ESDF
/// decides far from obstacles; Bullet decides near them.
/// `yaw` (rad): the resting object turned by it (relative to Scene::object.shape).
[[nodiscard]] FreeFn agent_free_fn(const Problem& problem, const Vec2& p_WO, double clearance, double yaw = 0.0);
/// Object centre free while carried with grasp p_OA: the object and the agent at p_WO + p_OA keep
/// `clearance` (m) from obstacles, and the agent centre stays in its bounds. `yaw` (rad): the object
/// turned by it (relative to Scene::object.shape), p_OA then in world axes; the ESDF pre-filter of
/// the object is its bounding circle, exact for every yaw; Bullet decides the rest.
[[nodiscard]] FreeFn carried_free_fn(const Problem& problem, const Vec2& p_OA, double clearance, double yaw = 0.0);

}  // namespace regrasp::nlp
