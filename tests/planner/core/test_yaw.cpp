// Orientation (DESIGN.md 2b): turned starts, goal yaw and its tolerance, the yaw joint of an agent URDF.
#include <catch2/catch.hpp>

#include <cmath>
#include <regex>

#include <nlohmann/json.hpp>

#include "core/plan.h"
#include "core/scene.h"
#include "input_errors.h"
#include "test_files.h"

using namespace regrasp;
using Catch::Matchers::Contains;

namespace {

/// `file` (a source path) with `from` (a regex) replaced by `to`.
std::string edited(const std::string& file, const std::string& from, const std::string& to) {
  const std::string text = test::read_text(test::source(file));
  const std::string out = std::regex_replace(text, std::regex(from), to);
  REQUIRE(out != text);
  return out;
}

/// The scene turned_bar.yaml edited, written beside a copy of the robots folder layout.
Scene turned_bar(const test::TempDir& dir, const std::string& from, const std::string& to) {
  std::filesystem::create_directories(dir.path() / "robots");
  std::filesystem::copy_file(test::source("robots/disc_agent.urdf"), dir.path() / "robots/disc_agent.urdf",
                             std::filesystem::copy_options::overwrite_existing);
  return load_scene(dir.write("scenes/test/s.yaml", edited("scenes/test/turned_bar.yaml", from, to)));
}

std::string scene_error(const std::string& from, const std::string& to) {
  test::TempDir dir;
  try {
    (void)turned_bar(dir, from, to);
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("scene loaded, expected an InputError");
  return {};
}

std::string urdf_error(const std::string& text) {
  test::TempDir dir;
  const auto file = dir.write("agent.urdf", text);
  try {
    (void)load_agent_urdf(file);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Contains(file.string() + ": "));
    CHECK(msg.find("; ") != std::string::npos);
    return msg;
  }
  FAIL("URDF loaded, expected an InputError");
  return {};
}

std::string yaw_urdf(const std::string& from, const std::string& to) {
  return edited("robots/disc_agent_yaw.urdf", from, to);
}

}  // namespace

TEST_CASE("turned start: the yaw is kept and folded into a world-aligned shape", "[scene][yaw]") {
  const Scene s = load_scene(test::source("scenes/test/turned_bar.yaml"));
  CHECK(s.object.yaw == Approx(0.6));
  CHECK(s.object.start == Vec2(-1.0, 0.5));
  const auto* c = std::get_if<CompoundShape>(&s.object.shape);
  REQUIRE(c);
  REQUIRE(c->parts.size() == 1);
  CHECK(std::holds_alternative<BoxShape>(c->parts[0].shape));
  CHECK(c->parts[0].pose.yaw == Approx(0.6));
  CHECK(c->parts[0].pose.position().norm() == 0.0);
  // The footprint is the turned bar's: its x extent is 0.9 cos 0.6 + 0.1 sin 0.6.
  const Rect box = s.object_center_bounds();
  const double half_x = 0.5 * (0.9 * std::cos(0.6) + 0.1 * std::sin(0.6));
  CHECK(box.lo.x() == Approx(-2.0 + half_x));
  REQUIRE(s.goal_yaw);
  CHECK(s.goal_yaw->yaw == Approx(0.6));
  CHECK(s.goal_yaw->tolerance == Approx(0.2));
  CHECK_FALSE(goal_yaw_unreachable(s));
}

TEST_CASE("turned start: [x, y, 0] is exactly [x, y], a turned cylinder stays a cylinder", "[scene][yaw]") {
  test::TempDir dir;
  const Scene zero = turned_bar(dir, "start: \\[-1.0, 0.5, 0.6\\]", "start: [-1.0, 0.5, 0.0]");
  CHECK(std::holds_alternative<BoxShape>(zero.object.shape));
  CHECK(zero.object.yaw == 0.0);
  const Scene turn = turned_bar(dir, "start: \\[-1.0, 0.5, 0.6\\]", "start: [-1.0, 0.5, 6.283185307179586]");
  CHECK(std::holds_alternative<BoxShape>(turn.object.shape));  // a whole turn
  const Scene cyl = turned_bar(dir, "box: \\[0.9, 0.1, 0.1\\]", "cylinder: [0.1, 0.1]");
  CHECK(std::holds_alternative<CylinderShape>(cyl.object.shape));
  CHECK(cyl.object.yaw == Approx(0.6));
}

TEST_CASE("turned start: compounds turn their parts about the object origin", "[scene][yaw]") {
  const CompoundShape ell{{CompoundPart{BoxShape{Vec3(0.4, 0.1, 0.1)}, Pose2{0.2, 0.0, 0.0}},
                           CompoundPart{CylinderShape{0.05, 0.1}, Pose2{0.0, 0.3, 0.0}}}};
  const auto turned_ell = std::get<CompoundShape>(turned(ell, M_PI / 2));
  CHECK(turned_ell.parts[0].pose.x == Approx(0.0).margin(1e-12));
  CHECK(turned_ell.parts[0].pose.y == Approx(0.2));
  CHECK(turned_ell.parts[0].pose.yaw == Approx(M_PI / 2));
  CHECK(turned_ell.parts[1].pose.x == Approx(-0.3));
  MeshShape mesh;
  mesh.parts = {{Vec3(1.0, 0.0, 0.0), Vec3(0.0, 0.0, 1.0)}};
  const auto turned_mesh = std::get<MeshShape>(turned(mesh, M_PI));
  CHECK(turned_mesh.parts[0][0].x() == Approx(-1.0));
  CHECK(turned_mesh.parts[0][1].z() == 1.0);
  CHECK(angle_between(3.0, -3.0) == Approx(2 * M_PI - 6.0));
}

TEST_CASE("goal yaw: the default tolerance, and an unmet yaw names the turn", "[scene][yaw]") {
  const Scene s = load_scene(test::source("scenes/test/turned_bar_goal_turned.yaml"));
  REQUIRE(s.goal_yaw);
  CHECK(s.goal_yaw->yaw == 0.0);
  CHECK(s.goal_yaw->tolerance == kDefaultYawToleranceRad);
  const auto why = goal_yaw_unreachable(s);
  REQUIRE(why);
  CHECK_THAT(*why, Contains("a turn of -0.6000 rad"));
  CHECK_THAT(*why, Contains("cannot turn what it carries"));
  // Within the tolerance: reachable. No goal yaw: any orientation counts.
  Scene met = s;
  met.goal_yaw->tolerance = 0.6;
  CHECK_FALSE(goal_yaw_unreachable(met));
  met.goal_yaw.reset();
  CHECK_FALSE(goal_yaw_unreachable(met));
  CHECK_FALSE(load_scene(test::source("scenes/test/basic.yaml")).goal_yaw);
}

TEST_CASE("goal yaw: the target's, not a moved blocker's", "[scene][yaw]") {
  Scene s = load_scene(test::source("scenes/test/turned_bar_goal_turned.yaml"));
  MovableObject bar = s.object;
  bar.name = "bar";
  bar.start = Vec2(1.5, -1.0);
  s.movables.push_back(bar);
  Arrangement at = s.start_arrangement();
  CHECK(single_object_scene(s, s.object.name, at).goal_yaw);
  CHECK_FALSE(single_object_scene(s, "bar", at).goal_yaw);
}

TEST_CASE("goal yaw and turned starts: bad input names the key and the fix", "[scene][yaw][errors]") {
  CHECK_THAT(scene_error(", yaw: 0.6, yaw_tolerance: 0.2", ", yaw_tolerance: 0.2"),
             Contains("goal.yaw_tolerance: found a yaw tolerance but no goal yaw"));
  CHECK_THAT(scene_error("yaw_tolerance: 0.2", "yaw_tolerance: 4.0"), Contains("goal.yaw_tolerance: found '4.0'"));
  CHECK_THAT(scene_error("yaw_tolerance: 0.2", "yaw_tolerance: -0.1"), Contains("outside [0, pi] rad"));
  CHECK_THAT(scene_error("yaw: 0.6,", "yaw: 90,"), Contains("goal.yaw: found '90', outside"));
  CHECK_THAT(scene_error("yaw: 0.6,", "yaw: [0.6],"), Contains("goal.yaw: found a list of 1, expected a number"));
  CHECK_THAT(scene_error("start: \\[-1.0, 0.5, 0.6\\]", "start: [-1.0, 0.5, 0.6, 1.0]"),
             Contains("object.start: found a list of 4, expected a list of 2 or 3 numbers"));
  CHECK_THAT(scene_error("start: \\[-1.0, 0.5, 0.6\\]", "start: [-1.0, 0.5, 45]"),
             Contains("object.start[2]: found '45', outside"));
  CHECK_THAT(scene_error("goal: \\{", "goal: {yaw_tolerence: 1, "), Contains("did you mean 'yaw_tolerance'"));
  // Turned into a wall: the start check sees the turned footprint (0.9 m bar at 1.3 rad reaches y 1.0).
  CHECK_THAT(scene_error("start: \\[-1.0, 0.5, 0.6\\]", "start: [-0.3, 0.5, 0.3]"),
             Contains("object.start"));
}

TEST_CASE("disc_agent_yaw.urdf: the yaw joint, its limits and velocity", "[urdf][yaw]") {
  const AgentModel a = load_agent_urdf(test::source("robots/disc_agent_yaw.urdf"));
  REQUIRE(a.yaw);
  CHECK(a.yaw->name == "yaw");
  CHECK_FALSE(a.yaw->continuous);
  CHECK(a.yaw->lower == Approx(-3.14159));
  CHECK(a.yaw->upper == Approx(3.14159));
  CHECK(a.yaw->max_velocity == Approx(2.0));
  CHECK(a.yaw->max_effort == Approx(50.0));
  CHECK(a.radius == Approx(0.15));
  CHECK(a.max_velocity == Approx(2.0));  // of x and y
  CHECK(a.mass == Approx(2.0));
  CHECK_FALSE(load_agent_urdf(test::source("robots/disc_agent.urdf")).yaw);
  test::TempDir dir;
  const AgentModel c = load_agent_urdf(dir.write(
      "c.urdf", yaw_urdf("type=\"revolute\">", "type=\"continuous\">")));
  REQUIRE(c.yaw);
  CHECK(c.yaw->continuous);
  CHECK(std::isinf(c.yaw->upper));
}

TEST_CASE("yaw joint: every wrong chain is an error naming the joint and the fix", "[urdf][yaw][errors]") {
  CHECK_THAT(urdf_error(yaw_urdf("<axis xyz=\"0 0 1\"/>", "<axis xyz=\"1 0 0\"/>")),
             Contains("joint 'yaw' is revolute about (1 0 0) in the world; a revolute or continuous joint is the "
                      "agent's yaw, after the prismatic x and y: use <axis xyz=\"0 0 1\"/>"));
  // Order: the yaw hung between x and y.
  std::string swapped = yaw_urdf("<parent link=\"slider_x\"/><child link=\"slider_y\"/>",
                                 "<parent link=\"slider_yy\"/><child link=\"agent\"/>");
  swapped = std::regex_replace(swapped, std::regex("<parent link=\"slider_y\"/><child link=\"agent\"/>"),
                               "<parent link=\"slider_x\"/><child link=\"slider_yy\"/>");
  swapped = std::regex_replace(swapped, std::regex("<link name=\"slider_y\">"), "<link name=\"slider_yy\">");
  CHECK_THAT(urdf_error(swapped), Contains("joint 'y' (y) is not the child of joint 'x' (x)"));
  CHECK_THAT(urdf_error(yaw_urdf("name=\"yaw\" type=\"revolute\"", "name=\"yaw\" type=\"planar\"")),
             Contains("joint 'yaw' is planar"));
  CHECK_THAT(urdf_error(yaw_urdf("lower=\"-3.14159\" upper=\"3.14159\"", "lower=\"0.5\" upper=\"3.14159\"")),
             Contains("do not contain 0"));
  CHECK_THAT(urdf_error(yaw_urdf("effort=\"50\" velocity=\"2.0\"", "effort=\"50\" velocity=\"0\"")),
             Contains("velocity limit 0 is outside"));
  // The disc below y but not below the yaw: its link is the yaw joint's parent.
  const std::string above = std::regex_replace(
      yaw_urdf("<collision><geometry><cylinder radius=\"0.15\" length=\"0.2\"/></geometry></collision>", ""),
      std::regex("(<link name=\"slider_y\">)"),
      "$1<collision><geometry><cylinder radius=\"0.15\" length=\"0.2\"/></geometry></collision>");
  CHECK_THAT(urdf_error(above), Contains("is not moved by the yaw joint 'yaw'"));
  CHECK_THAT(urdf_error(yaw_urdf("<parent link=\"slider_y\"/><child link=\"agent\"/>",
                                 "<parent link=\"slider_y\"/><child link=\"agent\"/><origin xyz=\"0.1 0 0\"/>")),
             Contains("joint 'yaw' has an origin offset"));
}

TEST_CASE("PLAN.json: [t, x, y, yaw] waypoints round-trip, and mixed forms and yaws beyond the joint are refused",
          "[plan][yaw]") {
  PlanFile f;
  f.scene = "scenes/test/yaw_agent.yaml";
  f.scene_name = "yaw_agent";
  f.plan.with_yaw = true;
  f.plan.phases.push_back(Phase(PhaseKind::kTransit, std::nullopt, {{0.0, -0.6, -0.6, 0.0}, {1.0, -0.4, -0.6, 0.25}}));
  const nlohmann::json j = to_json(f);
  CHECK(j.at("phases")[0].at("path")[1].size() == 4);
  const PlanFile g = plan_from_json(j, "p.json");
  CHECK(g.plan.with_yaw);
  CHECK(g.plan == f.plan);
  PlanFile flat = f;
  flat.plan.with_yaw = false;
  CHECK(to_json(flat).at("phases")[0].at("path")[1].size() == 3);
  CHECK_FALSE(plan_from_json(to_json(flat), "p.json").plan.with_yaw);
  nlohmann::json mixed = j;
  mixed["phases"][0]["path"][1] = {1.0, -0.4, -0.6};
  CHECK_THROWS_WITH(plan_from_json(mixed, "p.json"),
                    Contains("phases[0].path[1]") && Contains("give every waypoint the same form"));
  const Scene yaw_scene = load_scene(test::source("scenes/test/yaw_agent.yaml"));
  CHECK_NOTHROW(check_plan_for_scene(g, "p.json", yaw_scene, "yaw_agent.yaml"));
  PlanFile far = g;
  far.plan.phases[0].path[1].yaw = 4.0;  // beyond the joint's +-3.14159
  CHECK_THROWS_WITH(check_plan_for_scene(far, "p.json", yaw_scene, "yaw_agent.yaml"),
                    Contains("phases[0].path[1][3]: yaw 4.0000 rad is outside the yaw joint 'yaw' limits"));
  Scene disc = yaw_scene;
  disc.agent.yaw.reset();
  CHECK_THROWS_WITH(check_plan_for_scene(g, "p.json", disc, "basic.yaml"), Contains("has no yaw joint"));
  CHECK_NOTHROW(check_plan_for_scene(plan_from_json(to_json(flat), "p.json"), "p.json", disc, "basic.yaml"));
}

TEST_CASE("a box or several shapes below the yaw joint are the agent's body and a centred cylinder stays the disc",
          "[urdf][yaw][body]") {
  const AgentModel disc = load_agent_urdf(test::source("robots/disc_agent_yaw.urdf"));
  CHECK(disc.round());
  CHECK_FALSE(disc.body);
  const AgentModel pusher = load_agent_urdf(test::source("robots/pusher_yaw.urdf"));
  REQUIRE(pusher.body);
  CHECK_FALSE(pusher.round());
  REQUIRE(std::holds_alternative<BoxShape>(*pusher.body));
  CHECK(std::get<BoxShape>(*pusher.body).size.isApprox(Vec3(0.15, 0.5, 0.2)));
  CHECK(pusher.radius == Approx(0.5 * std::hypot(0.15, 0.5)));  // the circumradius
  CHECK(pusher.height == Approx(0.2));
  REQUIRE(pusher.yaw);
  CHECK(pusher.yaw->continuous);
  const AgentModel hand = load_agent_urdf(test::source("robots/hand_yaw.urdf"));
  const auto* parts = hand.body ? std::get_if<CompoundShape>(&*hand.body) : nullptr;
  REQUIRE(parts);
  REQUIRE(parts->parts.size() == 3);
  CHECK(parts->parts[1].pose.x == Approx(0.08));
  CHECK(parts->parts[1].pose.y == Approx(0.09));
  CHECK(hand.radius == Approx(std::hypot(0.16, 0.11)));  // a fingertip's outer corner
  // One box turned about z, and a cylinder off the axis: compounds (their origins kept).
  test::TempDir dir;
  const AgentModel turned = load_agent_urdf(dir.write(
      "t.urdf", edited("robots/pusher_yaw.urdf", "<collision><geometry>", "<collision><origin rpy=\"0 0 0.5\"/><geometry>")));
  const auto* one = turned.body ? std::get_if<CompoundShape>(&*turned.body) : nullptr;
  REQUIRE(one);
  CHECK(one->parts[0].pose.yaw == Approx(0.5));
  const AgentModel off = load_agent_urdf(dir.write(
      "o.urdf", yaw_urdf("<collision><geometry>", "<collision><origin xyz=\"0.1 0 0\"/><geometry>")));
  REQUIRE(off.body);
  CHECK(off.radius == Approx(0.25));
  // Planning refuses such an agent with the URDF, what is missing and the fix.
  CHECK_NOTHROW(require_round_agent(disc, "regrasp plan"));
  try {
    require_round_agent(pusher, "regrasp plan");
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK_THAT(std::string(e.what()), Contains("pusher_yaw.urdf: robot: the agent's collision geometry is box 0.15 x 0.50") &&
                                          Contains("regrasp plan is not supported for it yet") &&
                                          Contains("plan with a disc agent"));
  }
}

TEST_CASE("an agent body that cannot be modelled: each error names the file, the link and the fix",
          "[urdf][yaw][body][errors]") {
  // A box on a 2-DoF agent: it would need the yaw joint.
  CHECK_THAT(urdf_error(edited("robots/disc_agent.urdf", "<cylinder radius=\"0.15\" length=\"0.2\"/></geometry></collision>",
                               "<box size=\"0.3 0.2 0.2\"/></geometry></collision>")),
             Contains("has a box collision geometry; use <cylinder radius=... length=.../> (the agent is a disc; a box "
                      "needs a yaw joint after x and y)"));
  CHECK_THAT(urdf_error(yaw_urdf("<cylinder radius=\"0.15\" length=\"0.2\"/></geometry></collision>",
                                 "<sphere radius=\"0.15\"/></geometry></collision>")),
             Contains("link 'agent' has a sphere collision geometry; use <box size=.../> or <cylinder"));
  CHECK_THAT(urdf_error(edited("robots/pusher_yaw.urdf", "<collision><geometry>",
                               "<collision><origin rpy=\"0.3 0 0\"/><geometry>")),
             Contains("link 'pusher' collision box is tilted (origin rpy 0.3 0 0); keep it upright"));
  CHECK_THAT(urdf_error(edited("robots/pusher_yaw.urdf", "<collision><geometry><box size=\"0.15 0.5 0.2\"/>",
                               "<collision><geometry><box size=\"0.15 0 0.2\"/>")),
             Contains("link 'pusher' box size 0.15 0 0.2 is outside (0, "));
  // A collision on a link other than the yaw joint's child: the disc above the yaw, a part on slider_y.
  const std::string above = std::regex_replace(
      yaw_urdf("<collision><geometry><cylinder radius=\"0.15\" length=\"0.2\"/></geometry></collision>", ""),
      std::regex("(<link name=\"slider_y\">)"),
      "$1<collision><geometry><cylinder radius=\"0.15\" length=\"0.2\"/></geometry></collision>");
  CHECK_THAT(urdf_error(above), Contains("link 'slider_y' has a <collision>, but the agent's collision geometry must "
                                         "be on the yaw joint 'yaw''s child link 'agent' (it is not moved by the yaw "
                                         "joint 'yaw'); move every <collision> element to link 'agent'"));
}
