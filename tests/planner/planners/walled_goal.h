#pragma once
// Cage-Small with its goal walled in by four boxes (the goal itself stays free): no transport path
// exists. Shared by the time-limit test (generous margins) and bench_planners (the tight figures).
#include <filesystem>

#include "core/scene.h"

namespace regrasp::test {

inline Scene walled_goal_scene() {
  Scene s = load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes" / "cage_small.yaml");
  const Vec2 c = s.goal.center();
  const double h = 0.45;
  s.obstacles.push_back({BoxShape{{2 * h + 0.1, 0.1, 0.3}}, {c.x(), c.y() + h, 0}});
  s.obstacles.push_back({BoxShape{{2 * h + 0.1, 0.1, 0.3}}, {c.x(), c.y() - h, 0}});
  s.obstacles.push_back({BoxShape{{0.1, 2 * h + 0.1, 0.3}}, {c.x() + h, c.y(), 0}});
  s.obstacles.push_back({BoxShape{{0.1, 2 * h + 0.1, 0.3}}, {c.x() - h, c.y(), 0}});
  return s;
}

}  // namespace regrasp::test
