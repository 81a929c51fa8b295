// Reading the agent chain from its URDF (parsed by core/urdf_file.h).
#include "urdf_agent.h"

#include <cmath>
#include <functional>

#include "core/error.h"
#include "core/urdf_file.h"

namespace regrasp::sim {
namespace {

Vec3 to_vec(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

bool is_identity(const urdf::Rotation& r) {
  double roll = 0, pitch = 0, yaw = 0;
  r.getRPY(roll, pitch, yaw);
  return std::abs(roll) < 1e-9 && std::abs(pitch) < 1e-9 && std::abs(yaw) < 1e-9;
}

/// One collision element: a cylinder (any agent) or a box (below a yaw joint), upright.
AgentChain::Part read_part(const urdf::Collision& c, const std::string& where, bool turns,
                           const std::function<void(const std::string&)>& fail) {
  AgentChain::Part part;
  double roll = 0, pitch = 0, yaw = 0;
  c.origin.rotation.getRPY(roll, pitch, yaw);
  if (std::abs(roll) > 1e-9 || std::abs(pitch) > 1e-9)
    fail(where + ": collision origin rpy must be 0 0 YAW (the geometry stands upright)");
  part.p_LP = to_vec(c.origin.position);
  part.yaw = yaw;
  if (const auto cyl = std::dynamic_pointer_cast<urdf::Cylinder>(c.geometry)) {
    if (!(cyl->radius > 0) || !(cyl->length > 0)) fail(where + ": cylinder radius and length must be > 0");
    part.shape = CylinderShape{cyl->radius, cyl->length};
  } else if (const auto box = std::dynamic_pointer_cast<urdf::Box>(c.geometry); box && turns) {
    if (!(box->dim.x > 0 && box->dim.y > 0 && box->dim.z > 0)) fail(where + ": box sizes must be > 0");
    part.shape = BoxShape{Vec3(box->dim.x, box->dim.y, box->dim.z)};
  } else {
    fail(where + (turns ? ": the collision geometry must be a <box> or a <cylinder>"
                        : ": the collision geometry must be a <cylinder> (the agent is a disc)"));
  }
  if (!turns && std::abs(yaw) > 1e-9) fail(where + ": collision origin rpy must be 0 0 0 (the cylinder axis is z)");
  return part;
}

}  // namespace

Vec3 AgentChain::link_origin_at_zero(int i) const {
  Vec3 p{0, 0, 0};
  for (int k = 0; k <= i; ++k) p += links[static_cast<std::size_t>(k)].p_PJ;
  return p;
}

Vec3 AgentChain::collider_at_zero() const { return link_origin_at_zero(collider_link) + p_LK; }

namespace {

/// The chain of a parsed URDF; `file` names it in messages.
AgentChain chain_from_model(const urdf::ModelInterfaceSharedPtr& model, const std::string& file) {
  auto fail = [&](const std::string& what) { throw InputError(file + ": " + what); };

  AgentChain chain;
  chain.name = model->getName();
  urdf::LinkConstSharedPtr link = model->getRoot();
  while (!link->child_joints.empty()) {
    if (link->child_joints.size() != 1)
      fail("link '" + link->name + "': has " + std::to_string(link->child_joints.size()) +
           " child joints; the agent must be a serial chain (one child per link)");
    const urdf::Joint& joint = *link->child_joints.front();
    const std::string where = "joint '" + joint.name + "'";
    const bool revolute = joint.type == urdf::Joint::REVOLUTE || joint.type == urdf::Joint::CONTINUOUS;
    if (joint.type != urdf::Joint::PRISMATIC && joint.type != urdf::Joint::FIXED && !revolute)
      fail(where + ": only prismatic, fixed and one revolute or continuous (yaw) joint are supported");
    if (!is_identity(joint.parent_to_joint_origin_transform.rotation))
      fail(where + ": origin rpy must be 0 0 0 (rotated joint frames are not supported)");
    const auto child = model->getLink(joint.child_link_name);
    if (!child) fail(where + ": child link '" + joint.child_link_name + "' not found");

    ChainLink cl;
    cl.name = child->name;
    cl.joint = joint.name;
    cl.prismatic = joint.type == urdf::Joint::PRISMATIC;
    cl.revolute = revolute;
    cl.continuous = joint.type == urdf::Joint::CONTINUOUS;
    cl.p_PJ = to_vec(joint.parent_to_joint_origin_transform.position);
    if (revolute) {
      cl.axis = to_vec(joint.axis);
      if (cl.axis.norm() < 1e-12 || std::abs(cl.axis.normalized().z() - 1) > 1e-9)
        fail(where + ": a revolute or continuous joint must turn about 0 0 1 (the agent's yaw)");
      cl.axis.normalize();
      if (chain.y_link < 0 || chain.yaw_link >= 0)
        fail(where + ": the yaw joint must come after the prismatic joints x and y, and only once");
      if (!joint.limits) fail(where + ": needs <limit effort velocity> (and lower upper unless continuous)");
      cl.lower = cl.continuous ? 0.0 : joint.limits->lower;
      cl.upper = cl.continuous ? 0.0 : joint.limits->upper;
      cl.effort = joint.limits->effort;
      cl.velocity = joint.limits->velocity;
      if (!cl.continuous && !(cl.lower <= 0.0 && 0.0 <= cl.upper && cl.lower < cl.upper))
        fail(where + ": limit lower must be <= 0 <= upper, lower < upper (rad); the yaw starts at 0");
      if (!(cl.effort > 0)) fail(where + ": limit effort must be > 0 (N m); the replay drives the joint with it");
      if (!(cl.velocity > 0)) fail(where + ": limit velocity must be > 0 (rad/s)");
      chain.yaw_link = static_cast<int>(chain.links.size());
    } else if (cl.prismatic) {
      cl.axis = to_vec(joint.axis);
      if (cl.axis.norm() < 1e-12) fail(where + ": axis must be non-zero");
      cl.axis.normalize();
      if (!joint.limits) fail(where + ": needs <limit lower upper effort velocity>");
      cl.lower = joint.limits->lower;
      cl.upper = joint.limits->upper;
      cl.effort = joint.limits->effort;
      cl.velocity = joint.limits->velocity;
      if (!(cl.lower < cl.upper)) fail(where + ": limit lower must be < upper");
      if (!(cl.effort > 0)) fail(where + ": limit effort must be > 0 (N); the replay drives the joint with it");
      if (!(cl.velocity > 0)) fail(where + ": limit velocity must be > 0 (m/s)");
      const int index = static_cast<int>(chain.links.size());
      if (std::abs(cl.axis.x() - 1) < 1e-9 && chain.x_link < 0 && chain.y_link < 0) {
        chain.x_link = index;
      } else if (std::abs(cl.axis.y() - 1) < 1e-9 && chain.x_link >= 0 && chain.y_link < 0) {
        chain.y_link = index;
      } else {
        fail(where + ": axis " + std::to_string(cl.axis.x()) + " " + std::to_string(cl.axis.y()) + " " +
             std::to_string(cl.axis.z()) + " unexpected; the agent needs a prismatic joint along 1 0 0, " +
             "then one along 0 1 0, and no other prismatic joint");
      }
      if (chain.yaw_link >= 0) fail(where + ": a prismatic joint below the yaw joint; chain x -> y -> yaw");
    }
    if (chain.yaw_link >= 0 && (std::abs(cl.p_PJ.x()) > 1e-9 || std::abs(cl.p_PJ.y()) > 1e-9))
      fail(where + ": origin x, y must be 0 from the yaw joint on (the agent disc turns about its centre)");
    const std::string lwhere = "link '" + child->name + "'";
    if (!child->inertial || !(child->inertial->mass > 0))
      fail(lwhere + ": needs an <inertial> with mass > 0 (kg) for the physics replay");
    if (!is_identity(child->inertial->origin.rotation))
      fail(lwhere + ": inertial origin rpy must be 0 0 0");
    cl.mass = child->inertial->mass;
    cl.inertia = {child->inertial->ixx, child->inertial->iyy, child->inertial->izz};
    if (!(cl.inertia.minCoeff() > 0)) fail(lwhere + ": inertia ixx, iyy, izz must be > 0 (kg m^2)");
    cl.p_LC = to_vec(child->inertial->origin.position);

    if (child->collision) {
      if (chain.collider_link >= 0)
        fail(lwhere + ": a second link with a collision element; exactly one link holds the agent's geometry");
      if (child->collision_array.size() > 1 && chain.yaw_link < 0)
        fail(lwhere + ": exactly one <collision> element expected (several need a yaw joint above them)");
      chain.collider_link = static_cast<int>(chain.links.size());
      for (const auto& c : child->collision_array.empty() ? std::vector<urdf::CollisionSharedPtr>{child->collision}
                                                          : child->collision_array)
        chain.parts.push_back(read_part(*c, lwhere, chain.yaw_link >= 0, fail));
      chain.p_LK = chain.parts.front().p_LP;
      chain.length = height(chain.parts.front().shape);
      const bool disc = chain.parts.size() == 1 && std::holds_alternative<CylinderShape>(chain.parts[0].shape) &&
                        std::abs(chain.p_LK.x()) <= 1e-9 && std::abs(chain.p_LK.y()) <= 1e-9;
      if (disc) chain.radius = std::get<CylinderShape>(chain.parts[0].shape).radius;
    }
    chain.links.push_back(cl);
    link = child;
  }
  if (chain.x_link < 0 || chain.y_link < 0)
    fail("the agent needs two prismatic joints, along 1 0 0 then along 0 1 0");
  if (chain.collider_link < chain.y_link)
    fail("no cylinder collision on or below the link moved by the y joint; the agent disc must move in x and y");
  if (chain.yaw_link >= 0 && chain.collider_link < chain.yaw_link)
    fail("no collision on or below the link moved by the yaw joint; the agent's geometry must turn with it");
  if (chain.yaw_link < 0 && (std::abs(chain.p_LK.x()) > 1e-9 || std::abs(chain.p_LK.y()) > 1e-9))
    fail("the cylinder's collision origin is offset in x or y; centre it on the joints");
  return chain;
}

}  // namespace

AgentChain read_agent_chain(const std::filesystem::path& urdf) {
  return chain_from_model(parse_urdf_file(urdf), urdf.string());
}

AgentChain read_agent_chain(const AgentModel& agent) {
  if (agent.urdf_text.empty()) return read_agent_chain(agent.urdf);
  return chain_from_model(parse_urdf_text(agent.urdf_text, agent.urdf.string()), agent.urdf.string());
}

}  // namespace regrasp::sim
