/// \file The SE(2) path as steps the refiner can follow (see se2_map.h se2_steps()).
#include <cmath>

#include "map/graph_search.h"
#include "map/se2/se2_map.h"
#include "map/se2/turn_sweep.h"

namespace regrasp {

std::vector<Se2Step> se2_steps(const Se2Map& map, const Scene& scene) {
  return se2_steps(map, scene, map.path, {scene.object.start.x(), scene.object.start.y(), scene.object.yaw});
}

std::vector<Se2Step> se2_steps(const Se2Map& map, const Scene& scene, const std::vector<int>& path, Pose2 at) {
  std::vector<Se2Step> steps;
  if (path.empty()) return steps;
  const int B = static_cast<int>(map.bins.size());
  const int checks = 4;  // poses shown per turn (a seed: the refiner's NLP decides the motion)
  size_t run = 0;  // first path index of the current run (one bin, one grasp, transport edges)
  for (size_t i = 0; i < path.size(); ++i) {
    const bool last = i + 1 == path.size();
    const int e = last ? -1 : map.edge_between(path[i], path[i + 1]);
    if (!last && map.edges[e].kind == Se2EdgeKind::transport) continue;
    // Close the run path[run..i]: carry the object to where the next step starts.
    const Se2Node& node = map.nodes[path[i]];
    const RegraspMap& m = map.bins[node.bin];
    RegraspLeg leg;
    leg.grasp = node.grasp;
    for (size_t r = run; r <= i; ++r) {
      leg.areas.push_back(map.nodes[path[r]].area);
      leg.nodes.push_back(map.nodes[path[r]].local);
    }
    if (last) {
      leg.place = m.placement(node.area, node.grasp, node.grasp, &scene.goal);
    } else if (map.edges[e].kind == Se2EdgeKind::regrasp) {
      leg.place = m.placement(node.area, node.grasp, map.nodes[path[i + 1]].grasp);
    } else {
      leg.place = m.grid.center(map.edges[e].a == path[i] ? map.edges[e].cell_a : map.edges[e].cell_b);
    }
    Se2Step carry{Se2EdgeKind::transport, path[run], path[i], node.grasp, {}};
    for (const Vec2& p : leg_route(m, leg, at.position())) carry.object.push_back({p.x(), p.y(), at.yaw});
    at = carry.object.back();
    steps.push_back(std::move(carry));
    if (last) break;
    const Se2Node& to = map.nodes[path[i + 1]];
    if (map.edges[e].kind == Se2EdgeKind::regrasp) {
      steps.push_back({Se2EdgeKind::regrasp, path[i], path[i + 1], to.grasp, {at}});
    } else {
      // The agent stays at the pivot; the object turns about it by one bin.
      const int direction = map.edges[e].a == path[i] ? +1 : -1;  // a turn's end a lies in bin b, b in b + 1
      const Vec2 p_WA = at.position() + m.anchors[node.grasp];
      const double turn0 = 2.0 * M_PI * node.bin / B;
      Se2Step turn{Se2EdgeKind::turn, path[i], path[i + 1], node.grasp, {at}};
      for (int j = 1; j <= checks; ++j) {
        const double dt = direction * (2.0 * M_PI / B) * j / checks;
        const Vec2 p = TurnSweep::object_center(p_WA, map.grasps.anchors[node.grasp], turn0 + dt);
        turn.object.push_back({p.x(), p.y(), at.yaw + dt});
      }
      at = turn.object.back();
      steps.push_back(std::move(turn));
    }
    run = i + 1;
  }
  return steps;
}

}  // namespace regrasp
