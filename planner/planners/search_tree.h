#pragma once
/// \file The tree of reached configurations shared by every planner: each node is a configuration
/// reached from its parent by a solved segment; a plan is the chain of segments from the root.
#include <utility>
#include <vector>

#include "core/plan.h"
#include "nlp/lgp.h"

namespace regrasp {

struct TreeNode final {
  Config config;
  int parent = -1;               ///< -1 for the root
  std::vector<Phase> phases;     ///< the segment from the parent (times from 0)
  bool lgp_tried = false;        ///< solve_lgp to the goal was run from here
  bool turning_tried = false;    ///< turning_use_grasp to the goal was run from here (yaw agents)
  bool exhausted = false;        ///< nothing left to try from here
  int expansions = 0;
  int failures = 0;               ///< failed use_grasp attempts from here
  int stalls = 0;                 ///< RMP: successful ones whose configuration is no closer to the goal
  int tag = -1;                   ///< the planner's label of the step that made it (RMP: map node)
  bool discarded = false;         ///< a plan through it failed the validation (exhausted too)
};

class SearchTree final {
 public:
  explicit SearchTree(const Config& root) {
    TreeNode node;
    node.config = root;
    nodes_.push_back(std::move(node));
  }
  [[nodiscard]] int add(int parent, const Segment& segment) {
    TreeNode node;
    node.config = segment.end;
    node.parent = parent;
    node.phases = segment.phases;
    nodes_.push_back(std::move(node));
    return static_cast<int>(nodes_.size()) - 1;
  }
  [[nodiscard]] TreeNode& operator[](int i) { return nodes_[static_cast<size_t>(i)]; }
  [[nodiscard]] const TreeNode& operator[](int i) const { return nodes_[static_cast<size_t>(i)]; }
  [[nodiscard]] int size() const { return static_cast<int>(nodes_.size()); }
  /// The plan from the root to `node`, followed by `last` (may be empty): segments joined in time,
  /// each shifted to start `hold_s` after the previous one ended.
  [[nodiscard]] Plan plan_to(int node, const std::vector<Phase>& last, double hold_s = kPlanPauseS) const;
  /// The node whose segment holds phase `phase` of plan_to(node, last): an ancestor of `node` (or
  /// `node`), or -1 if the phase is one of `last`'s (or the root's: none).
  [[nodiscard]] int node_of_phase(int node, int phase) const;
  /// Marks `node` and every node reached from it discarded and exhausted (solve_lgp tried), and
  /// counts one failure at its parent.
  void discard(int node);

 private:
  std::vector<TreeNode> nodes_;
};

}  // namespace regrasp
