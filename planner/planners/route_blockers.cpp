// blockers_of (blockers.h): the movables a route touches, sampled along the agent's waypoints.
#include <algorithm>
#include <set>
#include <utility>

#include "collision/collision_world.h"
#include "planners/blockers.h"
#include "planners/route_samples.h"

namespace regrasp {

using detail::along_route;
using detail::movable_index;

std::vector<int> blockers_of(const Scene& scene, const std::string& moved, const Arrangement& at, const Plan& plan,
                             double margin_m, double sample_m, bool skip_start_touch) {
  const CollisionWorld world = resting_world(scene, moved, at);
  const auto& obstacles = world.scene().obstacles;
  std::vector<int> out;
  // Movables the agent touches (not penetrating) at every sample since the route's start: the one
  // it has just put down, which it walks away from.
  std::set<int> touching;
  bool first = true;
  auto note = [&](const std::vector<Contact>& contacts, bool agent) {
    std::set<int> now;
    for (const Contact& c : contacts) {
      if (c.obstacle < 0) continue;
      const int i = movable_index(scene, obstacles[static_cast<size_t>(c.obstacle)].movable);
      if (i < 0) continue;
      if (skip_start_touch && agent && c.distance >= 0.0 && (first || touching.count(i))) {
        now.insert(i);
        continue;
      }
      if (std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
    }
    if (agent) touching = std::move(now);
  };
  along_route(plan, moved, sample_m, [&](const Vec2& p_WA, bool held, const Vec2& grasp) {
    note(world.agent_contacts(p_WA, margin_m), true);
    if (held) note(world.object_contacts(p_WA - grasp, margin_m), false);
    first = false;
  });
  return out;
}

}  // namespace regrasp
