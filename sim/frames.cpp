// Replay frames drawn with the project's cairo canvas.
#include "frames.h"

#include <cstdio>
#include <string>

#include "viz/canvas.h"

namespace regrasp::sim {

namespace {

/// The movables besides the target where the state has them (alpha a): grey, green when held.
void draw_movables(viz::Canvas& cv, const Scene& scene, const FrameState& s, double a) {
  for (std::size_t i = 0; i < scene.movables.size() && i < s.movables.size(); ++i) {
    const bool held = static_cast<int>(i) == s.held_movable;
    cv.fill_footprint(footprint(scene.movables[i].shape, s.movables[i]),
                      held ? viz::Color{0.10, 0.55, 0.25, a} : viz::Color{0.55, 0.58, 0.65, a});
  }
}

/// The agent where the state has it: a disc of `radius`, or its body turned by the state's yaw.
void draw_agent(viz::Canvas& cv, const Scene& scene, double radius, const FrameState& s, viz::Color fill,
                viz::Color edge) {
  AgentModel agent = scene.agent;
  if (agent.round()) agent.radius = radius;
  viz::draw_agent(cv, agent, Pose2{s.p_WA.x(), s.p_WA.y(), s.agent_yaw}, fill, edge);
}

}  // namespace

void write_frame(const Scene& scene, double agent_radius, const FrameState& s, const std::filesystem::path& file,
                 int width_px) {
  viz::Canvas cv(viz::scene_view(scene), width_px, file);
  viz::draw_scene(cv, scene, false, false, false);
  draw_movables(cv, scene, s, 1.0);
  const viz::Color object_colour = s.grasped ? viz::Color{0.10, 0.55, 0.25} : viz::Color{0.15, 0.35, 0.85};
  cv.fill_footprint(footprint(scene.object.shape, s.object), object_colour);
  draw_agent(cv, scene, agent_radius, s, {1.0, 0.82, 0.10, 0.9}, {0.45, 0.35, 0.0});
  // The planned centre as a small cross.
  const double a = 0.25 * agent_radius;
  cv.line(s.target - Vec2(a, 0), s.target + Vec2(a, 0), {0.8, 0.1, 0.1}, 0.006);
  cv.line(s.target - Vec2(0, a), s.target + Vec2(0, a), {0.8, 0.1, 0.1}, 0.006);
  if (s.grasped) cv.line(s.p_WA, s.object.position(), {0.1, 0.4, 0.15}, 0.008);
  char label[128];
  std::snprintf(label, sizeof label, "t = %.2f s (plan %.2f s)  phase %d%s", s.sim_time_s, s.plan_time_s, s.phase,
                s.grasped ? "  grasped" : "");
  const Rect view = viz::scene_view(scene);
  cv.text({view.lo.x() + 0.02 * view.size().x(), view.lo.y() + 0.02 * view.size().y()}, label, {0, 0, 0}, 14);
  cv.save();
}

void write_strobe(const Scene& scene, double agent_radius, const std::vector<FrameState>& states,
                  const std::filesystem::path& file, int width_px) {
  viz::Canvas cv(viz::scene_view(scene), width_px, file);
  viz::draw_scene(cv, scene, false, false, states.empty());
  const std::size_t n = states.size();
  for (std::size_t i = 0; i < n; ++i) {
    const FrameState& s = states[i];
    const double a = n > 1 ? 0.15 + 0.6 * static_cast<double>(i) / static_cast<double>(n - 1) : 0.75;
    draw_movables(cv, scene, s, a);
    const viz::Color object_colour = s.grasped ? viz::Color{0.10, 0.55, 0.25, a} : viz::Color{0.15, 0.35, 0.85, a};
    cv.fill_footprint(footprint(scene.object.shape, s.object), object_colour);
    draw_agent(cv, scene, agent_radius, s, {0, 0, 0, 0}, {0.75, 0.55, 0.0, a});
  }
  std::vector<Vec2> path;
  for (const FrameState& s : states) path.push_back(s.p_WA);
  if (path.size() > 1) cv.polyline(path, {0.45, 0.35, 0.0}, 0.008);
  if (!states.empty()) {
    draw_agent(cv, scene, agent_radius, states.back(), {1.0, 0.82, 0.10, 0.9}, {0.45, 0.35, 0.0});
  }
  cv.save();
}

}  // namespace regrasp::sim
