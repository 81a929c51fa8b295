#pragma once
/// \file The PLAN.json record of a solve (core/plan.h's PlanFile from a planner's PlanResult), as
/// `regrasp plan -o` writes it and the Python module's plan() returns it.
#include <cstdint>
#include <string>

#include "core/plan.h"
#include "core/scene.h"
#include "planners/planner.h"

namespace regrasp {

/// PlanFile of `result` for `scene` (loaded from `scene_path`, as given), planned by `method` with
/// `seed`: status, counters, times (time_s = the solve's total_s; a caller that also replays sets it
/// again), the non-zero failure counts by cause, and the plan, each transfer naming the object it
/// carries (the target where the planner left it unnamed). `validated` stays null.
[[nodiscard]] PlanFile plan_record(const PlanResult& result, const std::string& scene_path, const Scene& scene,
                                   const std::string& method, std::uint64_t seed);

}  // namespace regrasp
