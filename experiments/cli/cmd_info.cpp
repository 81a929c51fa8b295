// `regrasp info SCENE` and `regrasp render SCENE -o FILE.(png|svg)`.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <iomanip>
#include <map>
#include <memory>
#include <string>

#include "cli/commands.h"
#include "core/scene.h"
#include "viz/canvas.h"

namespace regrasp::cli {
namespace {

/// printf-style formatting of one or two numbers.
std::string fmt(const char* format, double a, double b = 0.0) {
  char buf[128];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}
std::string point(const Vec2& p) { return fmt("(%.3f, %.3f)", p.x(), p.y()); }
std::string rect(const Rect& r) {
  return fmt("x [%.3f, %.3f]", r.lo.x(), r.hi.x()) + fmt(" y [%.3f, %.3f]", r.lo.y(), r.hi.y()) +
         fmt("  (%.3f x %.3f m)", r.size().x(), r.size().y());
}
const char* kind(const Shape& s) {
  if (std::holds_alternative<BoxShape>(s)) return "box";
  if (std::holds_alternative<CylinderShape>(s)) return "cylinder";
  return std::holds_alternative<CompoundShape>(s) ? "compound" : "mesh";
}

/// The parts of a compound shape, one line each (nothing for other shapes).
void print_parts(const Shape& shape, std::ostream& out) {
  if (const auto* c = std::get_if<CompoundShape>(&shape))
    for (const auto& part : c->parts)
      out << "    part       " << describe(part_shape(part)) << " at " << point(part.pose.position())
          << fmt(", yaw %.3f rad", part.pose.yaw) << "\n";
}

/// ", yaw Y rad (turned)" for a movable that starts turned, nothing otherwise.
std::string start_yaw(const MovableObject& m) {
  return m.yaw == 0.0 ? "" : fmt(", yaw %.3f rad (%.1f deg)", m.yaw, m.yaw * 180.0 / M_PI);
}

/// The yaw joint's line of the agent, empty for a 2-DoF agent.
std::string yaw_joint(const AgentModel& a) {
  if (!a.yaw) return "";
  const YawJoint& y = *a.yaw;
  const std::string joint =
      "  yaw joint    '" + y.name + "' " +
      (y.continuous ? std::string("continuous") : fmt("revolute [%.3f, %.3f] rad", y.lower, y.upper)) +
      fmt(", v_max %.2f rad/s, effort %.0f N m", y.max_velocity, y.max_effort);
  if (!a.round())
    return joint +
           "\n               turns its body: collision-checked, drawn, mapped and replayed at its yaw (`regrasp map`,\n"
           "               `replay`, `view`, `render`); not planned for yet (`regrasp plan` exits 2 for it)\n";
  return joint +
         "\n               plans as the 2-DoF disc (yaw held at its start); where that finds no plan, or the goal's\n"
         "               yaw needs a turn, the planners try turning pick/places (RMP from the start, RND and RNDh\n"
         "               from every configuration they expand; traced \"turning\"); where those find none, RMP\n"
         "               runs Algorithm 3 over the SE(2) map (`regrasp map` shows it; traced \"se2_map\")\n";
}

/// The movables beside the target, one line each.
void print_movables(const Scene& s, std::ostream& out) {
  if (s.movables.empty()) return;
  out << "movables       " << s.movables.size() << " besides the object (blockers: plan moves those in the "
      << "object's way, plan --fixed-movables and map keep them fixed)\n";
  for (const auto& m : s.movables) {
    out << "  '" << m.name << "'" << std::string(m.name.size() < 10 ? 10 - m.name.size() : 1, ' ') << describe(m.shape)
        << " at " << point(m.start) << start_yaw(m) << "\n";
    print_parts(m.shape, out);
  }
}

/// The summary printed by `regrasp info`.
void print_summary(const Scene& s, std::ostream& out) {
  const AgentModel& a = s.agent;
  out << "scene          " << s.name << "  (" << s.file.string() << ")\n"
      << "bounds         " << rect(s.bounds) << "\n"
      << "agent          "
      << (a.round() ? "disc r " + fmt("%.3f m, height %.3f m", a.radius, a.height)
                    : describe(*a.body) + fmt(" (circumradius %.3f m)", a.radius))
      << fmt(", mass %.2f kg, v_max %.2f m/s", a.mass, a.max_velocity) << fmt(", effort %.0f N", a.max_effort)
      << "\n"
      << "  URDF         " << a.urdf.string() << "  (robot '" << a.name << "'"
      << (a.urdf_text.empty() ? "" : a.round() ? ", a disc built in memory from the .g file"
                                                : ", built in memory from the .g file") << ")\n"
      << "  joint limits " << rect(a.joint_limits) << "\n";
  if (a.body) print_parts(*a.body, out);
  out << yaw_joint(a)
      << "  start        " << point(s.agent_start) << "\n"
      << "  centre stays " << rect(s.agent_center_bounds()) << "\n"
      << "object         " << describe(s.object.shape) << fmt(", mass %.2f kg", s.object.mass)
      << (s.object.name == "object" ? "" : "  ('" + s.object.name + "')") << "\n"
      << "  start        " << point(s.object.start) << start_yaw(s.object) << "\n"
      << "  centre stays " << rect(s.object_center_bounds()) << "\n";
  print_parts(s.object.shape, out);
  out << "goal           centre " << point(s.goal.center())
      << fmt(", size %.3f x %.3f m", s.goal.size().x(), s.goal.size().y())
      << (s.goal_yaw ? fmt(", yaw %.3f rad within %.3f rad", s.goal_yaw->yaw, s.goal_yaw->tolerance)
                     : std::string(", any yaw"))
      << (s.goals.empty() ? "" : " (the first of the goals, '" + s.object.name + "')") << "\n";
  if (const auto why = goal_yaw_unreachable(s)) {
    if (s.agent.yaw)  // every method turns from the start (planner_util.h decided_by_turning)
      out << "  turn needed  the goal's yaw is beyond the tolerance of the start yaw: plan tries one turning "
             "pick/place from the start (every method), on a scene without movables besides the target\n";
    else
      out << "  out of reach " << *why << "\n";
  }
  if (!s.goals.empty()) {
    out << "goals          " << s.goals.size() << " (each object's centre must end in its rectangle; planned in an order the search chooses)\n";
    for (const Goal& g : s.goals)
      out << "  " << std::left << std::setw(10) << ("'" + g.object + "'") << std::right << "centre " << point(g.region.center())
          << fmt(", size %.3f x %.3f m", g.region.size().x(), g.region.size().y()) << "\n";
  }
  print_movables(s, out);
  std::map<std::string, int> counts{{"box", 0}, {"cylinder", 0}, {"mesh", 0}, {"compound", 0}};
  for (const auto& o : s.obstacles) ++counts[kind(o.shape)];
  out << "obstacles      " << s.obstacles.size() << " (" << counts["box"] << " box, " << counts["cylinder"]
      << " cylinder, " << counts["mesh"] << " mesh"
      << (counts["compound"] ? ", " + std::to_string(counts["compound"]) + " compound" : "") << ")\n";
  for (const auto& o : s.obstacles)
    if (std::holds_alternative<MeshShape>(o.shape))
      out << "  " << describe(o.shape) << " at " << point(o.pose.position()) << fmt(", yaw %.3f rad", o.pose.yaw)
          << "\n";
}

}  // namespace

void add_info_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "info",
      "Load and validate a scene, then print a summary: name, bounds, the agent (radius, joint limits and\n"
      "URDF), the object (shape, start), the other movables, the goal (every goal), the obstacles by shape, and the\n"
      "rectangles the agent and object centres must stay in. Exit 0 if the scene is valid, 2 (with the\n"
      "reason) if not.");
  auto scene = std::make_shared<std::string>();
  cmd->add_option("SCENE", *scene, "scene file (YAML, DESIGN.md section 2, or a rai .g file)")->required();
  cmd->callback([scene, &exit_code] {
    print_summary(load_scene(*scene), std::cout);
    exit_code = 0;
  });
}

void add_render_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "render",
      "Draw a scene to scale: bounds (black outline), walls and obstacles (brown), the object at its start\n"
      "(blue), the other movables at their starts (grey, named), the agent disc at its start (yellow), the\n"
      "goal rectangle (red), with the scene name and a scale bar.\n"
      "Example: regrasp render scenes/tunnel.yaml -o tunnel.png");
  auto scene = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto width = std::make_shared<int>(800);
  cmd->add_option("SCENE", *scene, "scene file (YAML, DESIGN.md section 2, or a rai .g file)")->required();
  cmd->add_option("-o,--output", *out, "picture to write; the extension picks the format: .png or .svg")
      ->required();
  cmd->add_option("--width", *width, "picture width in pixels (the height follows the scene's aspect)")
      ->check(CLI::Range(64, 8192))
      ->capture_default_str();
  cmd->callback([scene, out, width, &exit_code] {
    const Scene s = load_scene(*scene);
    viz::Canvas canvas(viz::scene_view(s), *width, *out);
    viz::draw_scene(canvas, s);
    canvas.save();
    std::cout << "wrote " << *out << "\n";
    exit_code = 0;
  });
}

}  // namespace regrasp::cli
