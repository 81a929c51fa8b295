/// \file The generality families at random yaw (see yawed_families.h).
#include "bench/yawed_families.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bench/orientation_families.h"
#include "bench/rng.h"
#include "bench/scene_emit.h"
#include "core/error.h"

namespace regrasp::bench {
namespace {

constexpr double kPi = 3.14159265358979323846;


}  // namespace

const std::vector<std::string>& yawed_family_names() {
  static const std::vector<std::string> f{"yawed-maze", "yawed-staircase", "yawed-serpentine", "yawed-slot"};
  return f;
}

bool is_yawed_family(const std::string& family) {
  const auto& f = yawed_family_names();
  return std::find(f.begin(), f.end(), family) != f.end();
}

OrientationQuery family_query(const FamilyProblem& p) {
  OrientationQuery q;
  q.bounds = p.bounds;
  q.walls = p.walls;
  q.walls.insert(q.walls.end(), p.mesh_walls.begin(), p.mesh_walls.end());
  q.agent_radius = p.agent_radius;
  q.agent_start = p.agent_start;
  q.bar_length = p.object_x, q.bar_width = p.object_y;
  q.bar_start = {p.object_start[0], p.object_start[1], p.object_yaw};
  if (p.shape == "cylinder") {
    q.body = {BodyPart{0.0, 0.0, 0.5 * p.object_x, 0.5 * p.object_x, true}};
  } else if (p.shape == "ell") {  // ell_mesh_obj() scaled by k: boxes 0.6k x 0.1k at (0, -0.25k), 0.1k x 0.5k at (-0.25k, 0.05k)
    const double k = p.object_x / 0.6;
    q.body = {BodyPart{0.0, -0.25 * k, 0.3 * k, 0.05 * k, false}, BodyPart{-0.25 * k, 0.05 * k, 0.05 * k, 0.25 * k, false}};
  } else {
    q.body = {BodyPart{0.0, 0.0, 0.5 * p.object_x, 0.5 * p.object_y, false}};
  }
  q.goal = {p.goal_center[0], p.goal_center[1], p.goal_size, p.goal_size};
  q.goal_yaw = p.goal_yaw;
  q.goal_yaw_tolerance = p.goal_yaw_tolerance;
  return q;
}

YawedProblem make_yawed_problem(const std::string& family, std::optional<double> agent_radius, std::uint64_t seed,
                                const YawedCaps& caps) {
  if (!is_yawed_family(family))
    throw InputError("--family: unknown yawed family `" + family +
                     "`; use yawed-maze, yawed-staircase, yawed-serpentine, yawed-slot or yawed (all four)");
  if (agent_radius && !(*agent_radius >= 0.1 && *agent_radius <= 0.25))
    throw InputError("--agent-radius " + emit::num(*agent_radius) + ": must be in [0.1, 0.25] m");
  const std::string base = family.substr(6);
  Rng rng(family_seed(family, seed));
  FamilyOptions o;
  o.family = base;
  o.agent_radius = agent_radius;
  o.yaw = "random";
  if (base == "maze") {
    o.size = rng.between(7, caps.maze_size_max);
  } else if (base == "staircase") {
    o.corners = rng.between(1, caps.staircase_corners_max);
  } else if (base == "serpentine") {
    o.corners = rng.between(2, caps.serpentine_corners_max);
    o.run = rng.between(3, caps.serpentine_run_max);
  } else {
    o.walls = rng.between(1, caps.slot_walls_max);
  }
  YawedProblem y;
  y.problem = make_problem(o, seed);
  FamilyProblem& p = y.problem;
  p.family = family;
  p.goal_yaw = std::round(rng.uniform(-kPi, kPi) * 1000.0) / 1000.0;
  p.goal_yaw_tolerance = kYawedGoalTolerance;
  p.robot_name = yaw_agent_urdf_name(p.agent_radius);
  p.robot_text = yaw_agent_urdf(p.agent_radius, kAgentJointLimit);
  p.params += " goal_yaw=" + emit::num(*p.goal_yaw) + " yaw_tolerance=" + emit::num(kYawedGoalTolerance);
  const double off = std::abs(std::remainder(*p.goal_yaw - p.object_yaw, 2.0 * kPi));
  y.needs_turn = off > kYawedGoalTolerance;
  if (y.needs_turn)
    y.turn_why = "the goal yaw " + emit::num(*p.goal_yaw) + " rad is " + emit::num(off) + " rad from the start yaw " +
                 emit::num(p.object_yaw) + " rad, more than its tolerance " + emit::num(kYawedGoalTolerance) +
                 " rad; a 2-DoF disc keeps the yaw of what it carries";
  const OrientationReferenceResult ref = orientation_reference(family_query(p));
  y.feasible = ref.found;
  y.reference = ref.why;
  return y;
}

}  // namespace regrasp::bench
