#pragma once
/// \file The grid abstraction the NAMO search (namo_search.h) runs on for a Scene: the target's
/// route, the agent's region and the movables' carries, all on one grid.
///
/// - On the route: a movable nearer than contact_margin_m to the target's route (its relaxed plan,
///   without the first walk to the target: the agent is elsewhere by then), sampled every
///   route_sample_m (blockers_of()).
/// - The agent's region: the 4-connected flood of agent centres on the escape search's grid
///   (escape.h agent_reach, cell_m, clearance_m), every movable and the target an obstacle. The
///   target is reached when the region comes next to it; a movable can be taken hold of when one of
///   its four axis grasps (the agent beside the middle of a side of its bounding box) lies in it.
/// - A carry: the movable with the agent at that grasp slides on the same grid (a breadth-first
///   search over grid points and grasps where both keep clearance_m from the walls, the target and
///   the other movables, each point queried only when the search gets there). Its places: reached
///   points that keep parking_clearance_m from them and off_route_m from the route, in order of grid
///   distance, place_spacing_m apart, none within place_spacing_m / 2 of a place avoid()ed for that
///   movable (an NLP move that failed); the search stops at the max_places nearest.
/// Necessary conditions only, up to the grid: a skeleton is what the NLP refinement then tries.
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <vector>

#include "core/plan.h"
#include "core/scene.h"
#include "planners/namo/namo_search.h"

namespace regrasp {
class CollisionWorld;
}

namespace regrasp::namo {

/// Lengths in metres. Defaults: the blocker search's (BlockerOptions), where each was set.
struct GridModelOptions final {
  double cell_m = 0.02;               ///< grid of agent centres and carries (> 0)
  double clearance_m = 0.013;         ///< kept by the agent and a carried movable on the grid (>= 0)
  double parking_clearance_m = 0.08;  ///< a place keeps this from the walls, the target and the movables
  double off_route_m = 0.137;         ///< a place keeps this from the route's swept footprint
  double place_spacing_m = 0.3;       ///< places of one movable in one state at least this apart (> 0)
  int max_places = 6;                 ///< places offered per movable and state, nearest carry first (>= 1)
  double contact_margin_m = 0.02;     ///< nearer than this to the route: on it
  double route_sample_m = 0.02;       ///< spacing of route samples (> 0)
};

class GridModel final : public Model {
 public:
  /// `at`: where the target rests (it does not move in the skeleton); `route`: the target's relaxed
  /// plan; movables in `fixed` (indices) are never moved.
  GridModel(const Scene& scene, const Arrangement& at, const Plan& route, std::set<int> fixed,
            const GridModelOptions& options);
  ~GridModel() override;
  GridModel(const GridModel&) = delete;
  GridModel& operator=(const GridModel&) = delete;
  /// The state of `at` with the agent at `p_WA`.
  [[nodiscard]] static State state_of(const Arrangement& at, const Vec2& p_WA) { return State{at.p_WM, p_WA}; }
  /// No place of `movable` within place_spacing_m / 2 of `place` from now on.
  void avoid(int movable, const Vec2& place) { avoided_.emplace_back(movable, place); }

  [[nodiscard]] Facts facts(const State& s) override;
  [[nodiscard]] std::vector<Move> moves(const State& s, int movable) override;

 private:
  [[nodiscard]] Arrangement arrangement(const State& s) const;
  /// The four axis grasps of movable `i` (agent centre minus the movable's, whole cells).
  [[nodiscard]] std::vector<Vec2> grasps(int i) const;

  const Scene& scene_;
  Vec2 p_WO_;
  Plan route_;  ///< without the first walk
  std::set<int> fixed_;
  GridModelOptions opt_;
  std::vector<std::pair<int, Vec2>> avoided_;
  /// Per state (its places to 1 mm), which grasps (4 per movable) facts() found in the region.
  std::map<std::vector<long long>, std::vector<std::uint8_t>> in_region_;
  /// Per movable, the world whose obstacles are the route's swept footprint (made when first needed).
  std::map<int, std::unique_ptr<CollisionWorld>> keep_out_;
};

}  // namespace regrasp::namo
