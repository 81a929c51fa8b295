// The agent of a rai `.g` world (rai_scene_reader.h): the gripper frame as a disc URDF built in
// memory, with a yaw joint after x and y for joint:transXYPhi (robots/disc_agent_yaw.urdf's chain).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/format.h"
#include "core/limits.h"
#include "core/rai_scene_reader.h"

namespace regrasp::rai {

namespace {

using detail::fmt;

/// Text of a number for the URDF (round trip exact).
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

const std::string kSliderInertial =
    "    <inertial><mass value=\"0.5\"/><inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" "
    "izz=\"0.001\"/></inertial>\n";

/// One <collision> element of the agent link for `part` (a box or a cylinder at its pose in the agent
/// frame, world axes), resting on the floor when the link's origin is at half the agent's height `H`.
std::string collision_xml(const CompoundPart& part, double H) {
  const Shape shape = part_shape(part);
  const double h = height(shape);
  const bool centred = part.pose.x == 0.0 && part.pose.y == 0.0 && part.pose.yaw == 0.0 && h == H;
  const std::string origin = centred ? std::string()  // the disc's element, as robots/disc_agent.urdf writes it
                                     : "<origin xyz=\"" + num(part.pose.x) + " " + num(part.pose.y) + " " +
                                           num(0.5 * (h - H)) + "\" rpy=\"0 0 " + num(part.pose.yaw) + "\"/>";
  std::string geometry;
  if (const auto* box = std::get_if<BoxShape>(&shape))
    geometry = "<box size=\"" + num(box->size.x()) + " " + num(box->size.y()) + " " + num(box->size.z()) + "\"/>";
  else
    geometry = "<cylinder radius=\"" + num(std::get<CylinderShape>(shape).radius) + "\" length=\"" + num(h) + "\"/>";
  return "    <collision>" + origin + "<geometry>" + geometry + "</geometry></collision>\n";
}

/// The agent's URDF, as robots/disc_agent.urdf: collision `parts` (the disc: one cylinder centred), its
/// link origin at half their height, centre limits (m); with `yaw`, as robots/disc_agent_yaw.urdf (or
/// robots/pusher_yaw.urdf for a box): a link slider_y and the joint `yaw` (about z, effort 50 N m,
/// velocity 2 rad/s) between y and the agent link, revolute within the range or continuous.
std::string agent_urdf(const std::string& name, const CompoundShape& parts, const Rect& limits,
                       const std::optional<YawRange>& yaw) {
  const double r = circumradius(Shape{parts}), h = height(Shape{parts});
  const std::string inertia = num(1.0 * (3 * r * r + h * h) / 12.0), izz = num(0.5 * r * r);
  auto joint = [](const char* j, const char* parent, const char* child, const char* origin, const char* axis, double lo,
                  double hi) {
    return std::string("  <joint name=\"") + j + "\" type=\"prismatic\">\n    <parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/>" + origin + "\n    <axis xyz=\"" + axis + "\"/><limit lower=\"" +
           num(lo) + "\" upper=\"" + num(hi) + "\" effort=\"100\" velocity=\"2.0\"/>\n  </joint>\n";
  };
  const std::string origin = "<origin xyz=\"0 0 " + num(0.5 * h) + "\"/>";
  std::string yaw_joint;
  if (yaw) {
    const std::string range = yaw->continuous ? "" : "lower=\"" + num(yaw->lower) + "\" upper=\"" + num(yaw->upper) + "\" ";
    yaw_joint = std::string("  <joint name=\"yaw\" type=\"") + (yaw->continuous ? "continuous" : "revolute") +
                "\">\n    <parent link=\"slider_y\"/><child link=\"agent\"/>\n    <axis xyz=\"0 0 1\"/><limit " + range +
                "effort=\"50\" velocity=\"2.0\"/>\n  </joint>\n";
  }
  std::string collisions;
  for (const CompoundPart& part : parts.parts) collisions += collision_xml(part, h);
  return "<?xml version=\"1.0\"?>\n<!-- Built in memory from a rai .g gripper frame" +
         std::string(yaw ? " (joint:transXYPhi)" : "") + ". -->\n<robot name=\"" + name +
         "\">\n  <link name=\"world\"/>\n  <link name=\"slider_x\">\n" + kSliderInertial + "  </link>\n" +
         (yaw ? "  <link name=\"slider_y\">\n" + kSliderInertial + "  </link>\n" : std::string()) +
         "  <link name=\"agent\">\n    <inertial><mass value=\"1.0\"/><inertia ixx=\"" + inertia +
         "\" ixy=\"0\" ixz=\"0\" iyy=\"" + inertia + "\" iyz=\"0\" izz=\"" + izz + "\"/></inertial>\n" + collisions +
         "  </link>\n" + joint("x", "world", "slider_x", origin.c_str(), "1 0 0", limits.lo.x(), limits.hi.x()) +
         joint("y", "slider_x", yaw ? "slider_y" : "agent", "", "0 1 0", limits.lo.y(), limits.hi.y()) + yaw_joint +
         "</robot>\n";
}

bool is_agent_joint(const std::string& joint) { return joint == "transXY" || joint == "transXYPhi"; }

}  // namespace

/// The agent: the one gripper frame, a cylinder on a transXY joint, or on a transXYPhi joint (it also
/// turns) a cylinder, a box or several shapes moving with it, as a URDF built in memory.
void RaiScene::read_agent(Scene& s) {
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const Frame& f = frames_[i];
    if (is_agent_joint(f.joint) && !f.roles.count("gripper"))
      fail(f, "joint", "a " + f.joint + " joint on a frame that is not the agent",
           "give it logical:{ gripper } or remove the joint");
    if (!f.roles.count("gripper")) continue;
    if (agent_ >= 0)
      fail(f, "logical", "a second gripper (the first is '" + frames_[static_cast<std::size_t>(agent_)].name() + "')",
           "keep one agent");
    agent_ = static_cast<int>(i);
  }
  if (agent_ < 0) fail_file("gripper", "no frame has logical:{ gripper }", "mark the agent's frame so");
  const Frame& f = frames_[static_cast<std::size_t>(agent_)];
  if (!is_agent_joint(f.joint))
    fail(f, "joint", "the agent needs joint:transXY",
         "add joint:transXY (it translates in x, y) or joint:transXYPhi (it translates and turns)");
  const CompoundShape parts = agent_parts(f);
  const Pose2 base = f.parent >= 0 ? planar(frames_[static_cast<std::size_t>(f.parent)]) : Pose2{};
  if (std::abs(std::remainder(base.yaw, 2.0 * M_PI)) > 1e-9)
    fail(frames_[static_cast<std::size_t>(f.parent)], "", "the agent's joint frame is turned about z",
         "keep the " + f.joint + " joint's parent aligned with the world (its axes are the agent's x and y)");
  const AgentLimits lim = agent_limits(f, s.bounds, base.position());
  const std::string where = f.item->file.string() + ":" + std::to_string(f.item->line) + ": " + f.name();
  try {
    s.agent = load_agent_urdf_text(agent_urdf(f.name(), parts, lim.centre, lim.yaw), file_);
  } catch (const InputError& e) {
    throw InputError(where + ": the agent built from this frame is not valid (" + e.what() +
                     "); fix its size and limits");
  }
  check_nested_joints(agent_, "the agent");
  for (int i : owned_by(agent_)) used_.insert(i);
  s.agent_start = planar(f).position();
}

/// The agent's colliding shapes: for joint:transXY its own cylinder (a disc); for transXYPhi its
/// shape and those of the frames that move with it (ssBox or cylinder each: a pusher, a hand), about its
/// frame in world axes (the URDF's yaw 0 is the agent's yaw in its Q, as limits are relative to it).
CompoundShape RaiScene::agent_parts(const Frame& f) const {
  const auto* cyl = f.shape ? std::get_if<CylinderShape>(&*f.shape) : nullptr;
  if (f.joint != "transXYPhi") {
    if (!cyl || !f.collides)
      fail(f, f.shape ? "shape" : "", "the agent must be a colliding cylinder",
           "write shape:ssCylinder, size:[h r c], contact:1 (a box or several shapes need joint:transXYPhi)");
    for (int i : owned_by(agent_)) {
      const Frame& p = frames_[static_cast<std::size_t>(i)];
      if (i != agent_ && p.shape && p.collides)
        fail(p, "shape", "a colliding shape attached to the agent (a joint:transXY agent is one disc)",
             "remove it or its contact, or give the agent joint:transXYPhi (it turns, made of boxes and cylinders)");
    }
    return CompoundShape{{CompoundPart{*cyl, Pose2{}}}};
  }
  const Pose2 X_WA = planar(f);
  CompoundShape parts;
  for (int i : owned_by(agent_)) {
    const Frame& p = frames_[static_cast<std::size_t>(i)];
    if (!p.shape || !p.collides) continue;
    const auto* box = std::get_if<BoxShape>(&*p.shape);  // read_shape() makes boxes and cylinders only
    const Pose2 X_WP = planar(p);
    CompoundPart part;
    if (box) part.shape = *box;
    else part.shape = std::get<CylinderShape>(*p.shape);
    part.pose = {X_WP.x - X_WA.x, X_WP.y - X_WA.y, box ? std::remainder(X_WP.yaw, 2.0 * M_PI) : 0.0};
    if (std::abs(part.pose.yaw) < 1e-12) part.pose.yaw = 0.0;
    parts.parts.push_back(part);
    if (parts.parts.size() > limits::kMaxCompoundParts)
      fail(f, "", "more than " + std::to_string(limits::kMaxCompoundParts) + " colliding shapes move with the agent",
           "merge them into fewer, larger boxes");
  }
  if (parts.parts.empty())
    fail(f, f.shape ? "contact" : "shape", "the agent has no colliding shape",
         "give it (or a frame below it) shape:ssBox or shape:ssCylinder, a size and contact:1");
  return parts;
}

/// The gripper's `limits` (rai_g.h): the centre's rectangle in the world, and for transXYPhi the yaw
/// range made relative to the start yaw (the URDF's yaw 0 is the agent's yaw in its Q).
RaiScene::AgentLimits RaiScene::agent_limits(const Frame& f, const Rect& bounds, const Vec2& base) const {
  const bool turns = f.joint == "transXYPhi";
  AgentLimits out{bounds, turns ? std::optional<YawRange>(YawRange{}) : std::nullopt};
  const Item* l = f.attr("limits");
  if (!l) return out;  // the bounds limit the centre; a turning agent's yaw is then continuous
  const std::string order = lgp_dialect_ ? (turns ? "xlo ylo philo xhi yhi phihi" : "xlo ylo xhi yhi")
                                         : (turns ? "xlo xhi ylo yhi philo phihi" : "xlo xhi ylo yhi");
  const std::string units = turns ? ", m and rad, relative to the joint's parent frame)" : ", m, relative to the joint's parent frame)";
  const std::string example = lgp_dialect_ ? (turns ? "[-4 -4 -3.14 4 4 3.14]" : "[-4 -4 4 4]")
                                           : (turns ? "[-4 4 -4 4 -3.14 3.14]" : "[-4 4 -4 4]");
  const std::size_t n = turns ? 6 : 4;
  const auto& v = l->value.numbers;
  if (l->value.kind != Value::Kind::kNumbers || v.size() != n ||
      std::any_of(v.begin(), v.end(), [](double x) { return std::abs(x) > limits::kMaxCoordinate; }))
    fail(f, "limits", "found " + rai::describe(l->value) + ", expected " + std::to_string(n) + " numbers",
         "write limits:" + example + " (" + order + units);
  // rai's older files write [xlo xhi ylo yhi (philo phihi)]; 23-lgp-benchmarks [xlo ylo (philo) xhi yhi (phihi)].
  const std::size_t h = n / 2;  // the first upper limit in the 23-lgp-benchmarks order
  const Vec2 lo = lgp_dialect_ ? Vec2(v[0], v[1]) : Vec2(v[0], v[2]);
  const Vec2 hi = lgp_dialect_ ? Vec2(v[h], v[h + 1]) : Vec2(v[1], v[3]);
  if (!(lo.x() < hi.x()) || !(lo.y() < hi.y()))
    fail(f, "limits", "found " + rai::describe(l->value) + ", an empty range of the agent's centre",
         "write limits:[" + order + "] with lo < hi (m, relative to the joint's parent frame)");
  out.centre = {base + lo, base + hi};
  if (!turns) return out;
  const double philo = lgp_dialect_ ? v[2] : v[4], phihi = v[5];
  if (!(philo < phihi))
    fail(f, "limits", "found " + rai::describe(l->value) + ", an empty range of the agent's yaw (philo " + fmt(philo) +
             " >= phihi " + fmt(phihi) + ")",
         "write limits:[" + order + "] with philo < phihi (rad)");
  // The start yaw as the turn (of the whole turns it could be) that lies within the limits.
  const double q = std::remainder(planar(f).yaw, 2.0 * M_PI);
  double start = q;
  for (const double turn : {0.0, 2.0 * M_PI, -2.0 * M_PI})
    if (q + turn >= philo && q + turn <= phihi) {
      start = q + turn;
      break;
    }
  if (!(start >= philo && start <= phihi))
    fail(f, "limits",
         "the agent's start yaw " + fmt(q) + " rad (its Q) is outside its yaw limits [" + fmt(philo) + ", " +
             fmt(phihi) + "]",
         "widen philo..phihi to contain the start yaw, or turn the agent's Q into them");
  out.yaw = YawRange{false, philo - start, phihi - start};
  return out;
}

}  // namespace regrasp::rai
