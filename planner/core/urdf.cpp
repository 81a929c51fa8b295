// Loading the disc agent from its URDF (urdfdom). urdfdom reports problems through console_bridge and
// returns null; we capture its messages and turn every problem into one precise InputError.
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/format.h"
#include "core/limits.h"
#include "core/scene.h"
#include "core/urdf_file.h"

namespace regrasp {
namespace {

/// Collects urdfdom's error and warning messages instead of printing them.
class CaptureHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN && messages.size() < 3) messages.push_back(text);
  }
  std::vector<std::string> messages;
};

/// Parses URDF text, returning null on failure with urdfdom's own messages in `messages`.
/// The offset of the first byte of `text` that is not part of well-formed UTF-8 (RFC 3629: no overlong
/// forms, no surrogates, at most U+10FFFF), or npos. TinyXML 2.6 (under urdfdom) steps over a UTF-8
/// lead byte by the length it announces, so a truncated sequence at the end of the text made it read
/// past the terminating NUL (a heap overflow found by fuzz_urdf): such text never reaches it.
std::size_t invalid_utf8_at(const std::string& text) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = byte(i);
    std::size_t n = 0;                   // continuation bytes
    unsigned char lo = 0x80, hi = 0xBF;  // range of the first continuation byte
    if (c < 0x80) n = 0;
    else if (c >= 0xC2 && c <= 0xDF) n = 1;
    else if (c == 0xE0) n = 2, lo = 0xA0;
    else if (c >= 0xE1 && c <= 0xEF) n = 2, hi = c == 0xED ? 0x9F : 0xBF;
    else if (c == 0xF0) n = 3, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF4) n = 3, hi = c == 0xF4 ? 0x8F : 0xBF;
    else return i;
    if (i + n >= text.size()) return i;  // a sequence cut off by the end of the text
    for (std::size_t k = 1; k <= n; ++k) {
      const unsigned char b = byte(i + k);
      if (b < (k == 1 ? lo : 0x80) || b > (k == 1 ? hi : 0xBF)) return i;
    }
    i += n + 1;
  }
  return std::string::npos;
}

urdf::ModelInterfaceSharedPtr parse_quietly(const std::string& xml, std::vector<std::string>& messages) {
  static std::mutex mutex;  // console_bridge's output handler is process-global
  const std::lock_guard<std::mutex> lock(mutex);
  CaptureHandler handler;
  console_bridge::useOutputHandler(&handler);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    handler.messages.push_back(e.what());
    model.reset();
  }
  console_bridge::restorePreviousOutputHandler();
  messages = handler.messages;
  return model;
}

using detail::fmt;

// Ranges of the agent's physical parameters (the physics replay drives the joints with them).
constexpr double kMinVelocity = 1e-3;   // m/s: slower agents give plans longer than the replay takes
constexpr double kMaxVelocity = 1e3;    // m/s
constexpr double kMaxEffort = 1e9;      // N
constexpr double kMaxAgentMass = 1e6;   // kg

std::string fmt(const urdf::Vector3& v) { return fmt(v.x) + " " + fmt(v.y) + " " + fmt(v.z); }

/// Rotation from the root link frame to the frame of `joint` (composing the joint origins upwards).
urdf::Rotation root_to_joint_rotation(const urdf::ModelInterface& model, const urdf::Joint& joint) {
  urdf::Rotation r = joint.parent_to_joint_origin_transform.rotation;
  std::string link = joint.parent_link_name;
  for (int guard = 0; guard < 1000; ++guard) {
    const auto l = model.getLink(link);
    if (!l || !l->parent_joint) break;
    r = l->parent_joint->parent_to_joint_origin_transform.rotation * r;
    link = l->parent_joint->parent_link_name;
  }
  return r;
}

/// True iff `link` lies below `joint` in the kinematic tree (so the joint moves it).
bool moved_by(const urdf::ModelInterface& model, const std::string& link, const urdf::Joint& joint) {
  std::string name = link;
  for (int guard = 0; guard < 1000; ++guard) {
    const auto l = model.getLink(name);
    if (!l || !l->parent_joint) return false;
    if (l->parent_joint->name == joint.name) return true;
    name = l->parent_joint->parent_link_name;
  }
  return false;
}

bool near(const urdf::Vector3& a, double x, double y, double z) {
  return std::abs(a.x - x) < 1e-6 && std::abs(a.y - y) < 1e-6 && std::abs(a.z - z) < 1e-6;
}

const char* joint_type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

const char* geometry_name(int type) {
  switch (type) {
    case urdf::Geometry::SPHERE: return "sphere";
    case urdf::Geometry::BOX: return "box";
    case urdf::Geometry::CYLINDER: return "cylinder";
    case urdf::Geometry::MESH: return "mesh";
    default: return "unknown";
  }
}

using Fail = std::function<void(const std::string& what, const std::string& fix)>;

/// Checks the velocity and effort limits of joint `j` (which has a <limit>); units name them in messages.
void check_motor_limits(const urdf::Joint& j, const std::string& velocity_unit, const std::string& effort_unit,
                        const Fail& fail) {
  if (!(j.limits->velocity >= kMinVelocity && j.limits->velocity <= kMaxVelocity))
    fail("joint '" + j.name + "' velocity limit " + fmt(j.limits->velocity) + " is outside [" + fmt(kMinVelocity) +
             ", " + fmt(kMaxVelocity) + "] " + velocity_unit,
         "set <limit velocity=...> in that range (" + velocity_unit + ")");
  if (!(j.limits->effort > 0 && j.limits->effort <= kMaxEffort))
    fail("joint '" + j.name + "' effort limit " + fmt(j.limits->effort) + " is outside (0, " + fmt(kMaxEffort) +
             "] " + effort_unit,
         "set <limit effort=...> in that range (" + effort_unit + ")");
}

/// The link a joint hangs from, through fixed joints upwards: the joint whose child it is, or null.
const urdf::Joint* moving_parent(const urdf::ModelInterface& model, const urdf::Joint& joint) {
  std::string link = joint.parent_link_name;
  for (int guard = 0; guard < 1000; ++guard) {
    const auto l = model.getLink(link);
    if (!l || !l->parent_joint) return nullptr;
    if (l->parent_joint->type != urdf::Joint::FIXED) return l->parent_joint.get();
    link = l->parent_joint->parent_link_name;
  }
  return nullptr;
}

/// Checks the chain x -> y -> yaw of an agent with a yaw joint: each joint the child of the one before
/// (fixed joints between them allowed).
void check_yaw_chain(const urdf::ModelInterface& model, const urdf::Joint& jx, const urdf::Joint& jy,
                     const urdf::Joint& jyaw, const Fail& fail) {
  const std::string chain = "chain the joints x (prismatic, axis 1 0 0) -> y (prismatic, axis 0 1 0) -> yaw "
                            "(revolute or continuous, axis 0 0 1), each the child of the one before";
  if (moving_parent(model, jx) != nullptr)
    fail("joint '" + jx.name + "' (x) hangs below joint '" + moving_parent(model, jx)->name + "'",
         chain + ": x comes first, below the root link");
  if (moving_parent(model, jy) != &jx)
    fail("joint '" + jy.name + "' (y) is not the child of joint '" + jx.name + "' (x)", chain);
  if (moving_parent(model, jyaw) != &jy)
    fail("joint '" + jyaw.name + "' (yaw) is not the child of joint '" + jy.name + "' (y)", chain);
}

/// The yaw joint's limits: position limits containing 0 (its start, where it is held) unless
/// continuous, velocity (rad/s) and effort (N m) in range.
YawJoint read_yaw_joint(const urdf::Joint& j, const Fail& fail) {
  YawJoint yaw;
  yaw.name = j.name;
  yaw.continuous = j.type == urdf::Joint::CONTINUOUS;
  if (!j.limits)
    fail("joint '" + j.name + "' has no <limit>",
         yaw.continuous ? "add <limit effort=... velocity=...> (N m, rad/s)"
                        : "add <limit lower=... upper=... effort=... velocity=...> (rad, N m, rad/s)");
  if (yaw.continuous) {
    yaw.lower = -std::numeric_limits<double>::infinity();
    yaw.upper = std::numeric_limits<double>::infinity();
  } else {
    yaw.lower = j.limits->lower;
    yaw.upper = j.limits->upper;
    if (!std::isfinite(yaw.lower) || !std::isfinite(yaw.upper) || !(yaw.lower < yaw.upper))
      fail("joint '" + j.name + "' limits [" + fmt(yaw.lower) + ", " + fmt(yaw.upper) + "] are empty or not finite",
           "set <limit lower=... upper=...> with lower < upper (rad), or make it type=\"continuous\"");
    if (yaw.lower > 0.0 || yaw.upper < 0.0)
      fail("joint '" + j.name + "' limits [" + fmt(yaw.lower) + ", " + fmt(yaw.upper) + "] rad do not contain 0",
           "the agent starts at yaw 0 and the planners hold it there: set lower <= 0 <= upper");
  }
  check_motor_limits(j, "rad/s", "N m", fail);
  yaw.max_velocity = j.limits->velocity;
  yaw.max_effort = j.limits->effort;
  return yaw;
}

void check_cylinder(const std::string& link, const urdf::Cylinder& cyl, const Fail& fail) {
  if (!(cyl.radius > 0 && cyl.radius <= limits::kMaxLength) || !(cyl.length > 0 && cyl.length <= limits::kMaxLength))
    fail("link '" + link + "' cylinder radius " + fmt(cyl.radius) + " / length " + fmt(cyl.length) +
             " is outside (0, " + fmt(limits::kMaxLength) + "] m",
         "set radius > 0 and length > 0 (m)");
}

/// The collision element's yaw about z (rad); fails if it is tilted (roll or pitch).
double check_upright(const std::string& link, const urdf::Collision& c, const Fail& fail) {
  double roll = 0, pitch = 0, yaw = 0;
  c.origin.rotation.getRPY(roll, pitch, yaw);
  if (std::abs(roll) > 1e-9 || std::abs(pitch) > 1e-9)
    fail("link '" + link + "' collision " + std::string(c.geometry ? geometry_name(c.geometry->type) : "geometry") +
             " is tilted (origin rpy " + fmt(roll + 0.0) + " " + fmt(pitch + 0.0) + " " + fmt(yaw + 0.0) + ")",
         "keep it upright: <origin rpy=\"0 0 YAW\"/> (only a turn about z)");
  return yaw;
}

using Collisions = std::vector<std::pair<std::string, urdf::CollisionSharedPtr>>;

/// The collision geometry of an agent with the yaw joint `jyaw`: every <collision> on its child link, a
/// box or a cylinder each, upright, at any x, y offset and yaw. One cylinder centred on the axis is the
/// yaw disc (AgentModel::body none); anything else becomes AgentModel::body, a box (one box centred and
/// unturned) or a compound, with `radius` its circumradius.
void read_yaw_body(const urdf::ModelInterface& model, const Collisions& collisions, const urdf::Joint& jyaw,
                   AgentModel& agent, const Fail& fail) {
  const std::string child = jyaw.child_link_name;
  CompoundShape body;
  for (const auto& [link, c] : collisions) {
    if (link != child)
      fail("link '" + link + "' has a <collision>, but the agent's collision geometry must be on the yaw joint '" +
               jyaw.name + "''s child link '" + child + "'" +
               (moved_by(model, link, jyaw) ? "" : " (it is not moved by the yaw joint '" + jyaw.name + "')"),
           "move every <collision> element to link '" + child + "' (origins give the parts' x, y offsets and yaw)");
    if (!c->geometry || (c->geometry->type != urdf::Geometry::BOX && c->geometry->type != urdf::Geometry::CYLINDER))
      fail("link '" + link + "' has a " + std::string(c->geometry ? geometry_name(c->geometry->type) : "missing") +
               " collision geometry",
           "use <box size=.../> or <cylinder radius=... length=.../> (an agent below a yaw joint is a box, a "
           "cylinder, or several of them)");
    const double yaw = check_upright(link, *c, fail);
    const auto& o = c->origin.position;
    if (!(std::abs(o.x) <= limits::kMaxLength && std::abs(o.y) <= limits::kMaxLength))
      fail("link '" + link + "' collision origin (" + fmt(o) + ") is farther than " + fmt(limits::kMaxLength) +
               " m from the yaw axis",
           "set the collision origin's x and y within that (m)");
    CompoundPart part;
    part.pose = Pose2{o.x, o.y, yaw};
    if (c->geometry->type == urdf::Geometry::BOX) {
      const auto& b = static_cast<const urdf::Box&>(*c->geometry).dim;
      if (!(b.x > 0 && b.y > 0 && b.z > 0 && b.x <= limits::kMaxLength && b.y <= limits::kMaxLength &&
            b.z <= limits::kMaxLength))
        fail("link '" + link + "' box size " + fmt(b) + " is outside (0, " + fmt(limits::kMaxLength) + "] m",
             "set <box size=\"SX SY SZ\"/> with every size > 0 (m)");
      part.shape = BoxShape{Vec3(b.x, b.y, b.z)};
    } else {
      const auto& cyl = static_cast<const urdf::Cylinder&>(*c->geometry);
      check_cylinder(link, cyl, fail);
      part.shape = CylinderShape{cyl.radius, cyl.length};
    }
    body.parts.push_back(part);
  }
  const CompoundPart& first = body.parts.front();
  const bool centred = first.pose.x == 0.0 && first.pose.y == 0.0;
  if (body.parts.size() == 1 && centred && std::holds_alternative<CylinderShape>(first.shape)) {
    const auto& cyl = std::get<CylinderShape>(first.shape);
    agent.radius = cyl.radius;  // the yaw disc: exactly the 2-DoF disc's model
    agent.height = cyl.height;
    return;
  }
  if (body.parts.size() == 1 && centred && first.pose.yaw == 0.0)
    agent.body = part_shape(first);
  else
    agent.body = body;
  agent.radius = circumradius(*agent.body);
  agent.height = height(*agent.body);
}

}  // namespace

urdf::ModelInterfaceSharedPtr parse_urdf_file(const std::filesystem::path& urdf_path) {
  const std::string f = urdf_path.string();
  auto fail = [&](const std::string& what, const std::string& fix) -> void {
    throw InputError(f + ": " + what + "; " + fix);
  };
  std::error_code ec;
  if (!std::filesystem::exists(urdf_path, ec))
    fail("URDF file not found", "check the path (relative paths are relative to the scene file)");
  if (std::filesystem::is_directory(urdf_path, ec)) fail("is a directory, not a URDF file", "name the .urdf file");
  std::ifstream in(urdf_path, std::ios::binary);
  if (!in) fail("cannot read the URDF file", "check its permissions");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_urdf_text(buffer.str(), f);
}

urdf::ModelInterfaceSharedPtr parse_urdf_text(const std::string& xml, const std::string& source) {
  auto fail = [&](const std::string& what, const std::string& fix) -> void {
    throw InputError(source + ": " + what + "; " + fix);
  };
  if (xml.find_first_not_of(" \t\r\n") == std::string::npos)
    fail("URDF file is empty", "write a <robot> with two prismatic joints (x, y) and a cylinder collision link");

  if (const std::size_t at = invalid_utf8_at(xml); at != std::string::npos)
    fail("not UTF-8 text (byte " + std::to_string(at) + " is not part of a well-formed UTF-8 character)",
         "save the URDF as UTF-8 (plain ASCII is UTF-8)");
  std::vector<std::string> messages;
  auto model = parse_quietly(xml, messages);
  if (!model || !model->getRoot()) {
    std::string why;
    for (const auto& m : messages) why += (why.empty() ? "" : " / ") + m;
    if (why.empty()) why = "no reason given";
    fail("not a valid URDF (urdfdom: " + why + ")",
         "fix the XML so that it is a <robot> with links and joints (see robots/disc_agent.urdf)");
  }
  return model;
}

namespace {

/// The agent model of a parsed URDF; `urdf_path` names it in messages.
AgentModel agent_from_model(const urdf::ModelInterfaceSharedPtr& model, const std::filesystem::path& urdf_path) {
  const std::string f = urdf_path.string();
  auto fail = [&](const std::string& what, const std::string& fix) -> void {
    throw InputError(f + ": " + what + "; " + fix);
  };

  AgentModel agent;
  agent.urdf = urdf_path;
  agent.name = model->getName();

  // Joints: exactly two prismatic ones along world x and y, optionally one revolute or continuous
  // joint about z below both (the yaw, DESIGN.md 2b); fixed joints are allowed, nothing else.
  const urdf::Joint* jx = nullptr;
  const urdf::Joint* jy = nullptr;
  const urdf::Joint* jyaw = nullptr;
  int prismatic = 0;
  for (const auto& [name, joint] : model->joints_) {
    if (joint->type == urdf::Joint::FIXED) continue;
    const urdf::Vector3 axis = root_to_joint_rotation(*model, *joint) * joint->axis;
    const double n = std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
    const urdf::Vector3 a(axis.x / n, axis.y / n, axis.z / n);
    const auto& o = joint->parent_to_joint_origin_transform.position;
    const bool offset = std::abs(o.x) > 1e-9 || std::abs(o.y) > 1e-9;
    if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS) {
      if (jyaw)
        fail("joints '" + jyaw->name + "' and '" + name + "' both turn the agent",
             "keep one revolute or continuous joint, the yaw (axis 0 0 1) after x and y");
      if (!(n > 0) || !near(a, 0, 0, 1))
        fail("joint '" + name + "' is " + joint_type_name(joint->type) + " about (" +
                 (n > 0 ? fmt(a) : std::string("0 0 0")) + ") in the world",
             "a revolute or continuous joint is the agent's yaw, after the prismatic x and y: use "
             "<axis xyz=\"0 0 1\"/> (it turns the agent about the vertical)");
      if (offset)
        fail("joint '" + name + "' has an origin offset (" + fmt(o) + ") in x or y",
             "set the yaw joint origin's x and y to 0 so that the agent turns about its centre");
      jyaw = joint.get();
      continue;
    }
    if (joint->type != urdf::Joint::PRISMATIC)
      fail("joint '" + name + "' is " + joint_type_name(joint->type),
           "the agent may only have two prismatic joints (x, y), then optionally one revolute or continuous "
           "joint (yaw, axis 0 0 1), and fixed joints");
    ++prismatic;
    const bool along_x = near(a, 1, 0, 0);
    if (!along_x && !near(a, 0, 1, 0))
      fail("prismatic joint '" + name + "' moves along (" + fmt(a) + ") in the world",
           "use <axis xyz=\"1 0 0\"/> for one joint and <axis xyz=\"0 1 0\"/> for the other");
    const urdf::Joint*& slot = along_x ? jx : jy;
    if (slot)
      fail("joints '" + slot->name + "' and '" + name + "' both move along " + (along_x ? "x" : "y"),
           "one prismatic joint must move along x (1 0 0) and the other along y (0 1 0)");
    slot = joint.get();
    if (offset)
      fail("joint '" + name + "' has an origin offset (" + fmt(o) + ") in x or y",
           "set the joint origin's x and y to 0 so that the joint values are the agent centre");
  }
  if (prismatic != 2)
    fail("found " + std::to_string(prismatic) + " prismatic joint(s), need exactly 2",
         "give the agent two prismatic joints, one with axis 1 0 0 and one with axis 0 1 0");
  if (jyaw) check_yaw_chain(*model, *jx, *jy, *jyaw, fail);

  auto read_limits = [&](const urdf::Joint& j, double& lo, double& hi) {
    if (!j.limits) fail("joint '" + j.name + "' has no <limit>", "add <limit lower upper effort velocity>");
    lo = j.limits->lower;
    hi = j.limits->upper;
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
      fail("joint '" + j.name + "' limits [" + fmt(lo) + ", " + fmt(hi) + "] are empty or not finite",
           "set <limit lower=... upper=...> with lower < upper (m)");
    check_motor_limits(j, "m/s", "N", fail);
  };
  read_limits(*jx, agent.joint_limits.lo.x(), agent.joint_limits.hi.x());
  read_limits(*jy, agent.joint_limits.lo.y(), agent.joint_limits.hi.y());
  agent.max_velocity = std::min(jx->limits->velocity, jy->limits->velocity);
  agent.max_effort = std::min(jx->limits->effort, jy->limits->effort);
  if (jyaw) agent.yaw = read_yaw_joint(*jyaw, fail);

  // Collision geometry: a 2-DoF agent has exactly one, a cylinder, on a link moved by both joints,
  // centred on them; an agent with a yaw joint has a box, a cylinder or several on its child link.
  std::vector<std::pair<std::string, urdf::CollisionSharedPtr>> collisions;
  for (const auto& [name, link] : model->links_) {
    std::set<const urdf::Collision*> seen;
    for (const auto& c : link->collision_array)
      if (c && seen.insert(c.get()).second) collisions.emplace_back(name, c);
    if (link->collision && seen.insert(link->collision.get()).second) collisions.emplace_back(name, link->collision);
  }
  if (collisions.empty())
    fail("no link has a <collision> geometry",
         "add <collision><geometry><cylinder radius=... length=.../></geometry></collision> to the agent link");
  if (jyaw) {
    read_yaw_body(*model, collisions, *jyaw, agent, fail);
  } else {
    if (collisions.size() > 1)
      fail("found " + std::to_string(collisions.size()) + " <collision> elements",
           "the agent is one disc: keep a single cylinder <collision> on the agent link (a box or several "
           "shapes need a yaw joint after x and y, see robots/pusher_yaw.urdf)");
    const auto& [link_name, collision] = collisions.front();
    if (!collision->geometry || collision->geometry->type != urdf::Geometry::CYLINDER)
      fail("link '" + link_name + "' has a " +
               std::string(collision->geometry ? geometry_name(collision->geometry->type) : "missing") +
               " collision geometry",
           "use <cylinder radius=... length=.../> (the agent is a disc; a box needs a yaw joint after x and y)");
    const auto& cyl = static_cast<const urdf::Cylinder&>(*collision->geometry);
    check_cylinder(link_name, cyl, fail);
    const auto& co = collision->origin.position;
    if (std::abs(co.x) > 1e-9 || std::abs(co.y) > 1e-9)
      fail("link '" + link_name + "' collision origin is offset (" + fmt(co) + ") in x or y",
           "set the collision origin's x and y to 0 (the disc is centred on the joints)");
    check_upright(link_name, *collision, fail);
    if (!moved_by(*model, link_name, *jx) || !moved_by(*model, link_name, *jy))
      fail("link '" + link_name + "' with the cylinder is not moved by both joints '" + jx->name + "' and '" +
               jy->name + "'",
           "make the cylinder link a descendant of both prismatic joints");
    agent.radius = cyl.radius;
    agent.height = cyl.length;
  }

  // Mass of every link moved by a prismatic joint.
  double mass = 0.0;
  for (const auto& [name, link] : model->links_)
    if ((moved_by(*model, name, *jx) || moved_by(*model, name, *jy)) && link->inertial)
      mass += link->inertial->mass;
  if (!(mass > 0 && mass <= kMaxAgentMass))
    fail("the moving links have total mass " + fmt(mass) + " kg, outside (0, " + fmt(kMaxAgentMass) + "]",
         "add <inertial><mass value=.../></inertial> (kg) to them");
  agent.mass = mass;
  return agent;
}

}  // namespace

AgentModel load_agent_urdf(const std::filesystem::path& urdf_path) {
  return agent_from_model(parse_urdf_file(urdf_path), urdf_path);
}

AgentModel load_agent_urdf_text(const std::string& xml, const std::filesystem::path& source) {
  AgentModel agent = agent_from_model(parse_urdf_text(xml, source.string()), source);
  agent.urdf_text = xml;
  return agent;
}

}  // namespace regrasp
