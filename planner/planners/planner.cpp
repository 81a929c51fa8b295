#include "planners/planner.h"

#include "core/error.h"
#include "planners/planners_impl.h"

namespace regrasp {

std::string to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved: return "solved";
    case PlanStatus::kTimeout: return "timeout";
    case PlanStatus::kInfeasible: return "infeasible";
    case PlanStatus::kExhausted: return "exhausted";
    default: return "error";
  }
}

Termination Termination::after(double seconds) {
  Termination t;
  t.deadline = std::chrono::steady_clock::now() +
               std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
  return t;
}

const std::vector<std::string>& planner_methods() {
  static const std::vector<std::string> methods{"rmp", "rmpfix", "rmpfree", "rnd", "rndh"};
  return methods;
}

std::unique_ptr<Planner> make_planner(const std::string& method, const PlannerOptions& options) {
  using detail::RmpPlanner;
  if (method == "rmp") return std::make_unique<RmpPlanner>(RmpPlanner::Variant::kRmp, options);
  if (method == "rmpfix") return std::make_unique<RmpPlanner>(RmpPlanner::Variant::kFix, options);
  if (method == "rmpfree") return std::make_unique<RmpPlanner>(RmpPlanner::Variant::kFree, options);
  if (method == "rnd") return std::make_unique<detail::RandomPlacementPlanner>(false, options);
  if (method == "rndh") return std::make_unique<detail::RandomPlacementPlanner>(true, options);
  throw InputError("--method: unknown method '" + method + "'; expected one of rmp, rmpfix, rmpfree, rnd, rndh");
}

}  // namespace regrasp
