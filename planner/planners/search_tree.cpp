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

}  // namespace regrasp
