#include "viz/plan_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "viz/canvas.h"

namespace regrasp::viz {

void write_plan_picture(const Scene& scene, const Plan& plan, const std::filesystem::path& path,
                        int width_px) {
  Canvas cv(scene_view(scene), width_px, path);
  draw_scene(cv, scene, false, false);
  const Color agent{0.85, 0.65, 0.0};
  // The object a transfer carries (PLAN.json's `object`; none named: the target), at centre p.
  const auto shape_of = [&](const Phase& ph) -> const Shape& {
    const MovableObject* m = ph.object.empty() ? nullptr : scene.find_movable(ph.object);
    return m ? m->shape : scene.object.shape;
  };
  const auto object_at = [&](const Shape& shape, const Pose2& X, Color fill) {
    cv.fill_footprint(footprint(shape, X), fill);
  };
  // The object at its start, faint.
  object_at(scene.object.shape, {scene.object.start.x(), scene.object.start.y(), 0.0}, {0.15, 0.35, 0.85, 0.35});
  // Each carried object's yaw relative to its shape, as the transfers so far left it (rad).
  std::map<std::string, double> yaw_of;
  const auto name_of = [&](const Phase& ph) { return ph.object.empty() ? scene.object.name : ph.object; };
  // Where each carried object ends, with its shape: the last transfer of each wins.
  std::map<std::string, std::pair<const Shape*, Pose2>> last;
  int transfer = 0;
  for (const Phase& ph : plan.phases) {
    std::vector<Vec2> pts;
    for (const auto& w : ph.path) pts.emplace_back(w.x, w.y);
    if (ph.kind == PhaseKind::kTransit) {
      // Dashed agent path.
      cairo_t* cr = cv.context();
      const double dash[] = {6.0, 4.0};
      cairo_set_dash(cr, dash, 2, 0);
      cv.polyline(pts, {agent.r, agent.g, agent.b, 0.9}, 0.012);
      cairo_set_dash(cr, nullptr, 0, 0);
      continue;
    }
    if (ph.path.empty()) continue;
    const Color c = palette(transfer);
    double& yaw = yaw_of[name_of(ph)];
    std::vector<Vec2> obj;
    for (const auto& w : ph.path) obj.push_back(carried_pose(ph, yaw, w).position());
    // Object at the pick (translucent), its path, and the agent holding it at the pick.
    object_at(shape_of(ph), carried_pose(ph, yaw, ph.path.front()), {c.r, c.g, c.b, 0.45});
    if (scene.agent.round()) {
      cv.fill_disc(pts.front(), scene.agent.radius, {c.r, c.g, c.b, 0.25});
      cv.stroke_disc(pts.front(), scene.agent.radius, c, 0.008);
    } else {  // a box or several-shape agent, at its yaw of the pick
      draw_agent(cv, scene.agent, Pose2{pts.front().x(), pts.front().y(), ph.path.front().yaw},
                 {c.r, c.g, c.b, 0.25}, c);
    }
    cv.polyline(obj, c, 0.02);
    char label[32];
    std::snprintf(label, sizeof label, "%d", transfer + 1);
    cv.text(obj.front() + Vec2(0.03, 0.03), label, {0, 0, 0}, 16);
    const Pose2 end = carried_pose(ph, yaw, ph.path.back());
    last[name_of(ph)] = {&shape_of(ph), end};
    yaw = end.yaw;
    ++transfer;
  }
  // Where each carried object ends, solid: the target blue, a moved blocker dark grey.
  for (const auto& [name, drawn] : last)
    object_at(*drawn.first, drawn.second,
              name == scene.object.name ? Color{0.15, 0.35, 0.85} : Color{0.30, 0.32, 0.36, 0.85});
  draw_agent(cv, scene.agent, Pose2{scene.agent_start.x(), scene.agent_start.y(), 0.0}, {1.0, 0.82, 0.10, 0.8},
             {0.45, 0.35, 0.0});
  cv.text(scene_view(scene).lo + Vec2(0.02, 0.02),
          scene.name + ": " + std::to_string(plan.regrasps()) + " regrasp(s); numbers = grasp order",
          {0.1, 0.1, 0.1}, 14);
  cv.save();
}

}  // namespace regrasp::viz
