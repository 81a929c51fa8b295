#pragma once
/// \file The concrete planners (internal; use make_planner()).
#include "planners/planner.h"

namespace regrasp::detail {

/// Algorithm 3. kRmp: grasp pose constraint at each pick, weights updated after every attempt and
/// Dijkstra rerun (replanning). kFix: the map's initial distances only (no update, no replanning):
/// candidates within one regrasp are tried in their initial order. kFree: like kRmp without the
/// grasp pose constraint, placed at the area's central cell (RegraspMap::central_placement: no
/// grasp score read). PlannerOptions::additions switch the mechanisms beyond the paper.
class RmpPlanner final : public Planner {
 public:
  enum class Variant { kRmp, kFix, kFree };
  /// `name`: what name() returns; empty: the variant's base name.
  RmpPlanner(Variant variant, const PlannerOptions& options, std::string name = "");
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] PlanResult solve(const Problem& problem, const Termination& termination) override;

 private:
  Variant variant_;
  PlannerOptions options_;
  std::string name_;
};

/// Forward search over intermediate placements. RND: placements sampled uniformly among the object's
/// collision-free positions (not biased to the goal). RNDh (Levit et al., ICRA 2024): candidates
/// filtered by reachability (the object can be moved there from its current position and the agent
/// can touch it there) and by line-of-sight visibility towards the robot (from where it picks the
/// object: a straight carry) or the goal; ranked by the object's grid distance to the goal around the
/// obstacles (half of the picks one of the best three, half any kept candidate).
class RandomPlacementPlanner final : public Planner {
 public:
  /// `name`: what name() returns; empty: rnd or rndh.
  RandomPlacementPlanner(bool heuristic, const PlannerOptions& options, std::string name = "");
  [[nodiscard]] std::string name() const override { return name_; }
  [[nodiscard]] PlanResult solve(const Problem& problem, const Termination& termination) override;

 private:
  bool heuristic_;
  PlannerOptions options_;
  std::string name_;
};

}  // namespace regrasp::detail
