#include "planners/search_tree.h"

#include <algorithm>

namespace regrasp {

Plan SearchTree::plan_to(int node, const std::vector<Phase>& last, double hold_s) const {
  std::vector<const std::vector<Phase>*> segments;
  if (!last.empty()) segments.push_back(&last);
  for (int n = node; n > 0; n = nodes_[static_cast<size_t>(n)].parent)
    segments.push_back(&nodes_[static_cast<size_t>(n)].phases);
  std::reverse(segments.begin(), segments.end());
  Plan plan;
  double offset = 0.0;
  for (const auto* segment : segments) {
    double end = offset;
    for (Phase phase : *segment) {
      for (auto& w : phase.path) {
        w.t += offset;
        end = std::max(end, w.t);
      }
      plan.phases.push_back(std::move(phase));
    }
    offset = end + hold_s;
  }
  return plan;
}

int SearchTree::node_of_phase(int node, int phase) const {
  std::vector<int> chain;  // root's child .. node
  for (int n = node; n > 0; n = nodes_[static_cast<size_t>(n)].parent) chain.push_back(n);
  std::reverse(chain.begin(), chain.end());
  int first = 0;  // index of the segment's first phase in the plan
  for (int n : chain) {
    const int count = static_cast<int>(nodes_[static_cast<size_t>(n)].phases.size());
    if (phase >= first && phase < first + count) return n;
    first += count;
  }
  return -1;
}

void SearchTree::discard(int node) {
  if (node <= 0 || node >= size()) return;  // the root is where the problem starts: never discarded
  ++nodes_[static_cast<size_t>(nodes_[static_cast<size_t>(node)].parent)].failures;
  // Children come after their parents: one pass marks the whole subtree.
  for (size_t i = static_cast<size_t>(node); i < nodes_.size(); ++i) {
    TreeNode& n = nodes_[i];
    if (static_cast<int>(i) != node && !nodes_[static_cast<size_t>(n.parent)].discarded) continue;
    n.discarded = n.exhausted = n.lgp_tried = true;
  }
}

}  // namespace regrasp
