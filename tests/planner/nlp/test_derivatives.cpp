// Ipopt's first-order derivative checker on every constraint type of the trajectory NLP.
#include <catch2/catch.hpp>

#include "planner/core/test_files.h"
#include "budget.h"

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "nlp/phases.h"
#include "nlp/trajectory_nlp.h"
#include "scenes.h"

namespace regrasp {
namespace {

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Runs the derivative checker at `guess` and returns Ipopt's output.
std::string check(const Problem& pb, const nlp::SkeletonSpec& spec, const nlp::TrajectoryValues& guess,
                  const std::string& tag) {
  const auto file = regrasp::test::named_temp_dir("nlp_deriv_" + tag) / "ipopt.txt";
  nlp::SolveDebug dbg;
  dbg.derivative_test = true;
  dbg.output_file = file.string();
  dbg.max_iterations = 0;
  NlpOptions opt;
  (void)nlp::solve_trajectory(pb, spec, guess, opt, test::safety_deadline(), dbg);
  return read_all(file);
}

}  // namespace

TEST_CASE("derivative checker: path NLP with two pick/place pairs, anchored grasp", "[nlp][derivatives]") {
  const auto l = test::finish(test::open_scene());
  const Problem pb = l.problem();
  const CollisionWorld& w = *l.world;
  const Vec2 g0 = nlp::touch_grasp(pb, -M_PI / 2, 0.001);   // below the stick
  const Vec2 g1 = nlp::touch_grasp(pb, M_PI / 2, 0.001);    // above it
  const Vec2 P0(0.48, 0.3), P1(1.3, 1.3);
  nlp::SkeletonSpec spec;
  spec.p_WA0 = {-1.4, -1.4};
  spec.p_WO0 = {0.0, 0.0};
  spec.steps = {4, 4, 4, 4};
  spec.anchors = {g0 + Vec2(0.003, -0.002), std::nullopt};
  spec.place_regions = {pb.scene->object_center_bounds(), pb.scene->goal};
  spec.max_step = 0.3;
  spec.object_midpoints = true;
  // Agent positions chosen inside the obstacle band (c = margin + 2 cm) where it matters.
  const Vec2 post(-0.6, -0.5);
  const Vec2 near_post = post + 0.222 * Vec2(-1.0, -0.2).normalized();
  nlp::TrajectoryValues v;
  v.agent = {near_post, Vec2(-0.2, -0.24), Vec2(0.01, -0.205), Vec2(0.0, -0.2)};  // transit 0
  REQUIRE(w.agent_nearest(near_post).distance < 0.03);
  REQUIRE(w.agent_object(Vec2(-0.2, -0.24), Vec2(0, 0)).distance < 0.1);
  const Vec2 q_wall(0.49, 0.2);  // carried object 1 cm from the wall (x = 0.75)
  REQUIRE(w.object_nearest(q_wall).distance < 0.03);
  for (const Vec2& q : {Vec2(0.2, 0.1), q_wall, Vec2(0.481, 0.3), P0}) v.agent.push_back(q + g0);
  v.agent.push_back(Vec2(0.1, 0.25));    // transit 1, around the placed stick
  v.agent.push_back(Vec2(0.2, 0.52));
  v.agent.push_back(Vec2(0.47, 0.5));
  v.agent.push_back(P0 + g1);
  for (const Vec2& q : {Vec2(0.6, 1.15), Vec2(1.0, 1.2), Vec2(1.29, 1.31), P1}) v.agent.push_back(q + g1);
  v.grasps = {g0 + Vec2(0.001, 0.0005), g1};
  v.places = {P0 + Vec2(0.0004, -0.0003), P1};
  const std::string out = check(pb, spec, v, "path");
  INFO(out.substr(0, 4000));
  CHECK(out.find("Starting derivative checker") != std::string::npos);
  CHECK(out.find("No errors detected by derivative checker.") != std::string::npos);
}

TEST_CASE("derivative checker: keyframe NLP", "[nlp][derivatives]") {
  const auto l = test::finish(test::open_scene());
  const Problem pb = l.problem();
  const Vec2 g0 = nlp::touch_grasp(pb, 0.3, 0.001), g1 = nlp::touch_grasp(pb, 2.0, 0.001);
  nlp::SkeletonSpec spec;
  spec.p_WA0 = {-1.4, -1.4};
  spec.p_WO0 = {0.0, 0.0};
  spec.steps = {1, 1, 1, 1};
  spec.anchors = {std::nullopt, g1};
  spec.place_regions = {pb.scene->object_center_bounds(), pb.scene->goal};
  spec.keyframes = true;
  const Vec2 P0(0.45, -0.6), P1(1.3, 1.3);
  nlp::TrajectoryValues v;
  v.agent = {Vec2(0.01, 0.0) + g0, P0 + g0 + Vec2(0.002, 0.001), P0 + g1, P1 + g1};
  v.grasps = {g0, g1 + Vec2(0.002, 0.0)};
  v.places = {P0, P1};
  const std::string out = check(pb, spec, v, "keyframe");
  INFO(out.substr(0, 4000));
  CHECK(out.find("Starting derivative checker") != std::string::npos);
  CHECK(out.find("No errors detected by derivative checker.") != std::string::npos);
}

}  // namespace regrasp
