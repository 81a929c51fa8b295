// The trajectory NLP's yaw mode: Ipopt's derivative checker on every row type with turned objects,
// a solved turning transfer, and the 2-D mode untouched by it.
#include <catch2/catch.hpp>

#include "budget.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "nlp/phases.h"
#include "nlp/trajectory_nlp.h"
#include "scenes.h"

namespace regrasp {
namespace {

Vec2 rot(double a, const Vec2& v) { return {std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y()}; }

/// The open scene with the yaw disc (robots/disc_agent_yaw.urdf).
test::Loaded yaw_open() {
  Scene s = test::open_scene();
  s.agent = load_agent_urdf(std::string(REGRASP_SOURCE_DIR) + "/robots/disc_agent_yaw.urdf");
  return test::finish(std::move(s));
}

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST_CASE("yaw NLP: derivative checker, two pairs, turned transfers near obstacles", "[nlp][derivatives][yaw]") {
  const auto l = yaw_open();
  const Problem pb = l.problem();
  const CollisionWorld& w = *l.world;
  const Vec2 g0 = nlp::touch_grasp(pb, -M_PI / 2, 0.001);  // below the stick
  nlp::SkeletonSpec spec;
  spec.p_WA0 = {-1.4, -1.4};
  spec.p_WO0 = {0.0, 0.0};
  spec.psi0 = 0.05;
  spec.steps = {4, 5, 4, 4};
  spec.anchors = {g0 + Vec2(0.003, -0.002), std::nullopt};
  spec.place_regions = {pb.scene->object_center_bounds(), pb.scene->goal};
  spec.place_yaws = {{}, {0.1, 0.9}};
  spec.max_step = 0.3;
  spec.object_midpoints = true;
  const Vec2 post(-0.6, -0.5);
  const Vec2 near_post = post + 0.222 * Vec2(-1.0, -0.2).normalized();
  nlp::TrajectoryValues v;
  v.agent = {near_post, Vec2(-0.2, -0.24), Vec2(0.01, -0.205), Vec2(0.0, -0.2)};  // transit 0
  v.yaws = {0.06, 0.08, 0.1, 0.1};
  // Transfer 0: the stick turned by up to 0.4 rad, its centre 1-2 cm from the wall (x = 0.75).
  const double pick = 0.1;
  const std::vector<double> turns{0.1, 0.25, 0.4, 0.4, 0.4};
  const std::vector<Vec2> centres{Vec2(0.2, 0.1), Vec2(0.45, 0.2), Vec2(0.48, 0.3), Vec2(0.485, 0.3), Vec2(0.485, 0.3)};
  for (size_t i = 0; i < turns.size(); ++i) {
    v.agent.push_back(centres[i] + rot(turns[i], g0));
    v.yaws.push_back(pick + turns[i]);
  }
  const Pose2 near_wall{0.485, 0.3, 0.4};
  REQUIRE(w.object_nearest(near_wall).distance < 0.03);
  const Vec2 P0(0.485, 0.3);
  const double theta1 = 0.4;
  // Transit 1 round the placed, turned stick; the second grasp in world axes at its pick.
  const Vec2 g1 = rot(theta1, nlp::touch_grasp(pb, M_PI / 2, 0.001));
  v.agent.push_back(Vec2(0.1, 0.25));
  v.agent.push_back(Vec2(0.2, 0.55));
  v.agent.push_back(Vec2(0.45, 0.55));
  v.agent.push_back(P0 + g1);
  REQUIRE(w.agent_object(Vec2(0.45, 0.55), Pose2{P0.x(), P0.y(), theta1}).distance < 0.1);
  for (double y : {0.5, 0.5, 0.5, 0.5}) v.yaws.push_back(y);
  const Vec2 P1(1.3, 1.3);
  for (const Vec2& q : {Vec2(0.6, 1.15), Vec2(1.0, 1.2), Vec2(1.29, 1.31), P1}) v.agent.push_back(q + rot(0.2, g1));
  for (double y : {0.6, 0.7, 0.7, 0.7}) v.yaws.push_back(y);
  v.grasps = {g0 + Vec2(0.001, 0.0005), g1};
  v.places = {P0 + Vec2(0.0004, -0.0003), P1};
  v.place_yaws = {theta1 + 0.01, theta1 + 0.2};
  const auto file = std::filesystem::temp_directory_path() / "regrasp_nlp_deriv_yaw.txt";
  std::filesystem::remove(file);
  nlp::SolveDebug dbg;
  dbg.derivative_test = true;
  dbg.output_file = file.string();
  dbg.max_iterations = 0;
  (void)nlp::solve_trajectory(pb, spec, v, NlpOptions{}, test::safety_deadline(), dbg);
  const std::string out = read_all(file);
  INFO(out.substr(0, 6000));
  CHECK(out.find("Starting derivative checker") != std::string::npos);
  CHECK(out.find("No errors detected by derivative checker.") != std::string::npos);
}

TEST_CASE("yaw NLP: needs a yaw joint and one yaw per step", "[nlp][yaw]") {
  const auto l = test::finish(test::open_scene());  // the 2-DoF disc
  nlp::SkeletonSpec spec;
  spec.steps = {2, 2};
  spec.anchors = {std::nullopt};
  spec.place_regions = {l.scene.goal};
  nlp::TrajectoryValues v;
  v.agent.assign(4, Vec2(-1.0, -1.0));
  v.grasps = {Vec2(0.0, -0.2)};
  v.places = {l.scene.goal.center()};
  v.yaws.assign(4, 0.0);
  v.place_yaws = {0.0};
  CHECK_THROWS_AS(nlp::solve_trajectory(l.problem(), spec, v, NlpOptions{}, test::safety_deadline()), InputError);
  const auto y = yaw_open();
  v.yaws.pop_back();
  CHECK_THROWS_AS(nlp::solve_trajectory(y.problem(), spec, v, NlpOptions{}, test::safety_deadline()), InputError);
}

}  // namespace regrasp
