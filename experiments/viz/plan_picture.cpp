#include "viz/plan_picture.h"

#include <algorithm>
#include <cstdio>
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
  const auto object_at = [&](const Shape& shape, const Vec2& p, Color fill) {
    cv.fill_footprint(footprint(shape, {p.x(), p.y(), 0.0}), fill);
  };
  // The object at its start, faint.
  object_at(scene.object.shape, scene.object.start, {0.15, 0.35, 0.85, 0.35});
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
    const Color c = palette(transfer);
    const Vec2 g = ph.grasp.value_or(Vec2::Zero());
    std::vector<Vec2> obj;
    for (const auto& p : pts) obj.push_back(p - g);
    // Object at the pick (translucent), its path, and the agent holding it at the pick.
    if (!obj.empty()) {
      object_at(shape_of(ph), obj.front(), {c.r, c.g, c.b, 0.45});
      cv.fill_disc(pts.front(), scene.agent.radius, {c.r, c.g, c.b, 0.25});
      cv.stroke_disc(pts.front(), scene.agent.radius, c, 0.008);
    }
    cv.polyline(obj, c, 0.02);
    if (!obj.empty()) {
      char label[32];
      std::snprintf(label, sizeof label, "%d", transfer + 1);
      cv.text(obj.front() + Vec2(0.03, 0.03), label, {0, 0, 0}, 16);
    }
    ++transfer;
  }
  // Where each carried object ends, solid: the target blue, a moved blocker dark grey.
  std::vector<std::string> drawn;
  for (auto it = plan.phases.rbegin(); it != plan.phases.rend(); ++it) {
    if (it->kind != PhaseKind::kTransfer || it->path.empty()) continue;
    const std::string name = it->object.empty() ? scene.object.name : it->object;
    if (std::find(drawn.begin(), drawn.end(), name) != drawn.end()) continue;
    drawn.push_back(name);
    const auto& w = it->path.back();
    const bool target = name == scene.object.name;
    object_at(shape_of(*it), Vec2(w.x, w.y) - it->grasp.value_or(Vec2::Zero()),
              target ? Color{0.15, 0.35, 0.85} : Color{0.30, 0.32, 0.36, 0.85});
  }
  cv.fill_disc(scene.agent_start, scene.agent.radius, {1.0, 0.82, 0.10, 0.8});
  cv.stroke_disc(scene.agent_start, scene.agent.radius, {0.45, 0.35, 0.0}, 0.006);
  cv.text(scene_view(scene).lo + Vec2(0.02, 0.02),
          scene.name + ": " + std::to_string(plan.regrasps()) + " regrasp(s); numbers = grasp order",
          {0.1, 0.1, 0.1}, 14);
  cv.save();
}

}  // namespace regrasp::viz
