// The agent of a rai `.g` world (rai_scene_reader.h): the gripper frame as a disc URDF built in memory.
#include <cmath>
#include <cstdio>

#include "core/limits.h"
#include "core/rai_scene_reader.h"

namespace regrasp::rai {

namespace {

/// Text of a number for the URDF (round trip exact).
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// The disc agent's URDF, as robots/disc_agent.urdf: radius r and height h (m), centre limits (m).
std::string disc_urdf(const std::string& name, double r, double h, const Rect& limits) {
  const std::string inertia = num(1.0 * (3 * r * r + h * h) / 12.0), izz = num(0.5 * r * r);
  auto joint = [](const char* j, const char* parent, const char* child, const char* origin, const char* axis, double lo,
                  double hi) {
    return std::string("  <joint name=\"") + j + "\" type=\"prismatic\">\n    <parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/>" + origin + "\n    <axis xyz=\"" + axis + "\"/><limit lower=\"" +
           num(lo) + "\" upper=\"" + num(hi) + "\" effort=\"100\" velocity=\"2.0\"/>\n  </joint>\n";
  };
  const std::string origin = "<origin xyz=\"0 0 " + num(0.5 * h) + "\"/>";
  return "<?xml version=\"1.0\"?>\n<!-- Built in memory from a rai .g gripper frame. -->\n<robot name=\"" + name +
         "\">\n  <link name=\"world\"/>\n  <link name=\"slider_x\">\n    <inertial><mass value=\"0.5\"/><inertia "
         "ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/></inertial>\n  </link>\n"
         "  <link name=\"agent\">\n    <inertial><mass value=\"1.0\"/><inertia ixx=\"" +
         inertia + "\" ixy=\"0\" ixz=\"0\" iyy=\"" + inertia + "\" iyz=\"0\" izz=\"" + izz + "\"/></inertial>\n" +
         "    <collision><geometry><cylinder radius=\"" + num(r) + "\" length=\"" + num(h) +
         "\"/></geometry></collision>\n  </link>\n" +
         joint("x", "world", "slider_x", origin.c_str(), "1 0 0", limits.lo.x(), limits.hi.x()) +
         joint("y", "slider_x", "agent", "", "0 1 0", limits.lo.y(), limits.hi.y()) + "</robot>\n";
}

}  // namespace

/// The agent: the one gripper frame, a cylinder on a transXY joint, as a disc URDF built in memory.
void RaiScene::read_agent(Scene& s) {
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const Frame& f = frames_[i];
    if (f.joint == "transXY" && !f.roles.count("gripper"))
      fail(f, "joint", "a transXY joint on a frame that is not the agent",
           "give it logical:{ gripper } or remove the joint");
    if (!f.roles.count("gripper")) continue;
    if (agent_ >= 0)
      fail(f, "logical", "a second gripper (the first is '" + frames_[static_cast<std::size_t>(agent_)].name() + "')",
           "keep one agent");
    agent_ = static_cast<int>(i);
  }
  if (agent_ < 0) fail_file("gripper", "no frame has logical:{ gripper }", "mark the agent's frame so");
  const Frame& f = frames_[static_cast<std::size_t>(agent_)];
  if (f.joint != "transXY")
    fail(f, "joint", "the agent needs joint:transXY", "add joint:transXY (it translates in x, y)");
  const auto* cyl = f.shape ? std::get_if<CylinderShape>(&*f.shape) : nullptr;
  if (!cyl || !f.collides)
    fail(f, f.shape ? "shape" : "", "the agent must be a colliding cylinder",
         "write shape:ssCylinder, size:[h r c], contact:1");
  const Pose2 base = f.parent >= 0 ? planar(frames_[static_cast<std::size_t>(f.parent)]) : Pose2{};
  if (std::abs(std::remainder(base.yaw, 2.0 * M_PI)) > 1e-9)
    fail(frames_[static_cast<std::size_t>(f.parent)], "", "the agent's joint frame is turned about z",
         "keep the transXY joint's parent aligned with the world (its axes are the agent's x and y)");
  Rect centre_limits = s.bounds;
  if (const Item* l = f.attr("limits")) {
    const auto& v = l->value.numbers;
    if (l->value.kind != Value::Kind::kNumbers || v.size() != 4 ||
        std::abs(v[0]) > limits::kMaxCoordinate || std::abs(v[1]) > limits::kMaxCoordinate ||
        std::abs(v[2]) > limits::kMaxCoordinate || std::abs(v[3]) > limits::kMaxCoordinate)
      fail(f, "limits", "found " + rai::describe(l->value) + ", expected 4 numbers",
           lgp_dialect_ ? "write limits:[-4 -4 4 4] (xlo ylo xhi yhi, m, relative to the joint's parent frame)"
                        : "write limits:[-4 4 -4 4] (xlo xhi ylo yhi, m, relative to the joint's parent frame)");
    // rai's older files write [xlo xhi ylo yhi]; 23-lgp-benchmarks [xlo ylo xhi yhi] (lower, upper).
    const Vec2 lo = lgp_dialect_ ? Vec2(v[0], v[1]) : Vec2(v[0], v[2]);
    const Vec2 hi = lgp_dialect_ ? Vec2(v[2], v[3]) : Vec2(v[1], v[3]);
    if (!(lo.x() < hi.x()) || !(lo.y() < hi.y()))
      fail(f, "limits", "found " + rai::describe(l->value) + ", an empty range of the agent's centre",
           lgp_dialect_ ? "write limits:[xlo ylo xhi yhi] with lo < hi (m, relative to the joint's parent frame)"
                        : "write limits:[xlo xhi ylo yhi] with lo < hi (m, relative to the joint's parent frame)");
    centre_limits = {base.position() + lo, base.position() + hi};
  }
  const std::string where = f.item->file.string() + ":" + std::to_string(f.item->line) + ": " + f.name();
  try {
    s.agent = load_agent_urdf_text(disc_urdf(f.name(), cyl->radius, cyl->height, centre_limits), file_);
  } catch (const InputError& e) {
    throw InputError(where + ": the agent built from this frame is not valid (" + e.what() +
                     "); fix its size and limits");
  }
  check_nested_joints(agent_, "the agent");
  for (int i : owned_by(agent_)) {
    const Frame& p = frames_[static_cast<std::size_t>(i)];
    if (i != agent_ && p.shape && p.collides)
      fail(p, "shape", "a colliding shape attached to the agent", "the agent is one disc: remove it or its contact");
    used_.insert(i);
  }
  s.agent_start = planar(f).position();
}

}  // namespace regrasp::rai
