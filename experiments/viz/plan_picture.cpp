#include "viz/plan_picture.h"

#include <cstdio>

#include "viz/canvas.h"

namespace regrasp::viz {

void write_plan_picture(const Scene& scene, const Plan& plan, const std::filesystem::path& path,
                        int width_px) {
  Canvas cv(scene_view(scene), width_px, path);
  draw_scene(cv, scene, false, false);
  const Color agent{0.85, 0.65, 0.0};
  const auto object_at = [&](const Vec2& p, Color fill) {
    cv.fill_footprint(footprint(scene.object.shape, {p.x(), p.y(), 0.0}), fill);
  };
  // The object at its start, faint.
  object_at(scene.object.start, {0.15, 0.35, 0.85, 0.35});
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
      object_at(obj.front(), {c.r, c.g, c.b, 0.45});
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
  // Final object position, solid.
  for (auto it = plan.phases.rbegin(); it != plan.phases.rend(); ++it) {
    if (it->kind == PhaseKind::kTransfer && !it->path.empty()) {
      const auto& w = it->path.back();
      object_at(Vec2(w.x, w.y) - it->grasp.value_or(Vec2::Zero()), {0.15, 0.35, 0.85});
      break;
    }
  }
  cv.fill_disc(scene.agent_start, scene.agent.radius, {1.0, 0.82, 0.10, 0.8});
  cv.stroke_disc(scene.agent_start, scene.agent.radius, {0.45, 0.35, 0.0}, 0.006);
  cv.text(scene_view(scene).lo + Vec2(0.02, 0.02),
          scene.name + ": " + std::to_string(plan.regrasps()) + " regrasp(s); numbers = grasp order",
          {0.1, 0.1, 0.1}, 14);
  cv.save();
}

}  // namespace regrasp::viz
