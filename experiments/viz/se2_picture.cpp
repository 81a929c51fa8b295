/// \file The picture of an SE(2) map's path (see se2_picture.h).
#include "viz/se2_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "viz/canvas.h"

namespace regrasp::viz {
namespace {

/// The object's start shape turned by `turn` (rad) at `p` (m).
Footprint object_at(const Scene& scene, const Pose2& p, double turn) {
  return footprint(turned(scene.object.shape, turn), {p.x, p.y, 0.0});
}

void outline(Canvas& cv, const Footprint& f, Color c, double width_m) {
  for (const auto& polygon : f.polygons) cv.stroke_polygon(polygon, c, width_m);
  for (const auto& [centre, r] : f.discs) cv.stroke_disc(centre, r, c, width_m);
}

}  // namespace

void write_se2_path_picture(const Scene& scene, const Se2Map& map, const std::filesystem::path& file, int width_px) {
  Canvas cv(scene_view(scene), width_px, file);
  const double unit = std::max(scene.bounds.size().x(), scene.bounds.size().y()) / 400.0;
  char caption[256];
  if (map.found())
    std::snprintf(caption, sizeof caption, "%s: SE(2) map path, %zu yaw bins, voxel %.4f m, %d regrasp(s), %d turn(s)",
                  scene.name.c_str(), map.bins.size(), map.voxel(), map.path_count(Se2EdgeKind::regrasp),
                  map.path_count(Se2EdgeKind::turn));
  else
    std::snprintf(caption, sizeof caption, "%s: SE(2) map, %zu yaw bins: no start-to-goal path", scene.name.c_str(),
                  map.bins.size());
  Scene captioned = scene;  // draw_scene writes the scene's name as the caption
  captioned.name = caption;
  draw_scene(cv, captioned, false, false);
  if (map.steps.empty()) {
    cv.save();
    return;
  }
  const double yaw0 = map.start_yaw;
  double span = 0.0;  // the largest turn from the start along the path (rad)
  for (const Se2Step& s : map.steps)
    for (const Pose2& p : s.object) span = std::max(span, std::abs(p.yaw - yaw0));
  auto colour = [&](double yaw, double alpha) {
    Color c = heat(span > 1e-9 ? std::abs(yaw - yaw0) / span : 0.0);
    c.a = alpha;
    return c;
  };
  std::vector<Vec2> route;
  for (const Se2Step& s : map.steps)
    for (const Pose2& p : s.object) route.push_back(p.position());
  cv.polyline(route, {0.2, 0.2, 0.2, 0.6}, 1.2 * unit);
  const Pose2 start = map.steps.front().object.front();
  cv.fill_footprint(object_at(scene, start, 0.0), colour(start.yaw, 0.8));
  for (const Se2Step& s : map.steps) {
    if (s.kind == Se2EdgeKind::regrasp) {
      cv.stroke_disc(s.object.front().position(), 6.0 * unit, {0, 0, 0}, 1.5 * unit);
      continue;
    }
    if (s.kind == Se2EdgeKind::turn) {
      const RegraspMap& m = map.bins[map.nodes[s.from].bin];
      const Vec2 p_WA = s.object.front().position() + m.anchors[s.grasp];
      // The agent where it turns: a disc, or its body at the grasp's yaw in this bin (turning with the object).
      if (m.yaws.empty())
        cv.stroke_disc(p_WA, scene.agent.radius, {0.85, 0.65, 0.0, 0.5}, 0.8 * unit);
      else
        draw_agent(cv, scene.agent, {p_WA.x(), p_WA.y(), m.yaws[s.grasp]}, {0, 0, 0, 0}, {0.85, 0.65, 0.0, 0.7});
    }
    if (s.kind == Se2EdgeKind::transport && !scene.agent.round()) {  // the body where the transport ends
      const RegraspMap& m = map.bins[map.nodes[s.from].bin];
      const Vec2 p_WA = s.object.back().position() + m.anchors[s.grasp];
      draw_agent(cv, scene.agent, {p_WA.x(), p_WA.y(), m.yaws[s.grasp]}, {0, 0, 0, 0}, {0.2, 0.4, 0.85, 0.7});
    }
    for (size_t i = s.kind == Se2EdgeKind::turn ? 1 : s.object.size() - 1; i < s.object.size(); ++i)
      outline(cv, object_at(scene, s.object[i], s.object[i].yaw - yaw0), colour(s.object[i].yaw, 0.9), 0.8 * unit);
  }
  const Pose2 end = map.steps.back().object.back();
  cv.fill_footprint(object_at(scene, end, end.yaw - yaw0), colour(end.yaw, 0.8));
  cv.save();
}

}  // namespace regrasp::viz
