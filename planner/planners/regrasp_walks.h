#pragma once
/// \file The agent's walk round the resting object between two grasps, which the regrasp map does
/// not model (PlannerAdditions::agent_reach). Internal to the planners.
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "map/graph_search.h"
#include "map/regrasp_map.h"
#include "nlp/lgp.h"

namespace regrasp::detail {

/// Side (m) of the square round a resting object inside which a walk round it is searched: the
/// object, the agent on either side, room to step round.
[[nodiscard]] double walk_window(const Scene& scene);

/// True iff use_grasp's transit seed (transit_seed_exists) leads the agent from at.p_WA to the pick
/// at.p_WO + p_OA round the object resting at at.p_WO, inside the walk_window() square round it.
[[nodiscard]] bool walks_nearby(const Problem& problem, const Config& at, const Vec2& p_OA, const NlpOptions& nlp,
                                Deadline deadline);

/// Regrasp walks on one map: where the object may rest so that the agent can walk from the pick
/// point of grasp u to that of grasp v round it. Remembers refuted placements per grasp pair, so
/// that the many small areas of a corridor are refuted without new checks. `problem` and `map` must
/// outlive it.
class RegraspWalks final {
 public:
  RegraspWalks(const Problem& problem, const RegraspMap& map, const NlpOptions& nlp);

  /// True iff use_grasp's transit seed (transit_seed_exists) leads the agent from p + anchor u to
  /// p + anchor v round the object resting at p: inside a square of window() m round p, else (if
  /// `global`) anywhere in the scene. True if u == v.
  [[nodiscard]] bool walkable(const Vec2& p, int u, int v, bool global, Deadline deadline);
  /// A walkable placement in `area` for the regrasp u -> v: the map's placement (RegraspMap::placement
  /// with `goal`) if walkable (globally if `global`), else the best other cell by min(phi_u, phi_v)
  /// walkable within its window, skipping cells near a refuted one; at most 12 checks. Empty if none.
  [[nodiscard]] std::optional<Vec2> placement(int area, int u, int v, const Rect* goal, bool global,
                                              Deadline deadline);
  /// The regrasp u -> v is not walkable in `area`: blocks its edge there and in every area reached from
  /// it through neighbours holding both grasps where placement() (within windows) finds nothing
  /// either (at most 256 areas), then reruns the search once (block_edges). Returns the edges blocked.
  int refute(MapState& state, int area, int u, int v, Deadline deadline);
  /// True unless the agent cannot walk from config.p_WA to the pick of grasp k round the object
  /// resting at config.p_WO. An agent next to the object (within half a window) needs use_grasp's
  /// transit seed (within the window round the object, else anywhere); a farther one only a flood fill
  /// over the scene (reachable_grasps on 5 cm cells, a necessary condition). `node` names the
  /// configuration (a search tree node): answers are cached per (node, k).
  [[nodiscard]] bool accessible(int node, const Config& config, int k, Deadline deadline);
  /// True iff the agent may pick grasp k with the object resting exactly at p_WO: the pick of
  /// anchored_grasp() keeps NlpOptions::min_margin_m and lies in the agent's bounds. The map scores
  /// grasps at cell centres, up to half a voxel from where the object really rests: in a corridor
  /// barely wider than the agent the two answers differ.
  [[nodiscard]] bool pickable(const Vec2& p_WO, int k) const;
  /// Side of the checked square (m): walk_window().
  [[nodiscard]] double window() const { return window_; }

 private:
  /// use_grasp's transit seed from at.p_WA to the pick of anchor k round the object at at.p_WO:
  /// inside the window round the object, else (if `global`) anywhere in the scene.
  [[nodiscard]] bool walk(const Config& at, int k, bool global, Deadline deadline) const;

  const Problem& problem_;
  const RegraspMap& map_;
  NlpOptions nlp_;
  double window_;
  std::map<std::pair<int, int>, std::vector<Vec2>> refuted_;  ///< per (u, v): refuted placements
  std::map<int, std::vector<bool>> flood_;                    ///< per node: reachable_grasps
  std::map<std::pair<int, int>, bool> access_;                ///< per (node, k): accessible()
};

}  // namespace regrasp::detail
