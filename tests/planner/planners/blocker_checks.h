#pragma once
// Checks the blocker tests share (Catch2).
#include <catch2/catch.hpp>

#include "core/scene.h"
#include "planners/blockers.h"
#include "sim/replay.h"

namespace regrasp::test {

/// The target of `b` ends in the scene's goal and its plan validates in a fresh physics replay.
inline void check_at_goal_and_validated(const Scene& scene, const BlockerPlanResult& b) {
  CHECK(scene.goal.contains(b.final_arrangement.p_WO));
  const sim::Verdict v = sim::replay(scene, b.result.plan);
  INFO(sim::describe(v));
  CHECK(v.validated);
}

}  // namespace regrasp::test
