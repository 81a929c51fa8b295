// The trajectory NLP's yaw mode: Ipopt's derivative checker on every row type with turned objects,
// a solved turning transfer, and the 2-D mode untouched by it.
#include <catch2/catch.hpp>

#include "budget.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/plan.h"
#include "nlp/phases.h"
#include "nlp/trajectory_nlp.h"
#include "nlp/turning.h"
#include "scenes.h"
#include "../../sim/box_agent_plan.h"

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

/// Ipopt's derivative checker at the guess `v` (no iterations): no errors.
void check_derivatives(const Problem& pb, const nlp::SkeletonSpec& spec, const nlp::TrajectoryValues& v,
                       const std::string& name) {
  const auto file = std::filesystem::temp_directory_path() / name;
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
  check_derivatives(pb, spec, v, "regrasp_nlp_deriv_yaw.txt");
}

/// f(t) > 0 at t = 0 and decreasing along t: the first t >= 0 (steps of 5 mm, then bisection) with f(t) <= 0.
template <class F>
double first_below(F f) {
  double lo = 0.0, hi = 0.005;
  for (; f(hi) > 0.0; hi += 0.005) {
    lo = hi;
    REQUIRE(hi < 3.0);
  }
  for (int i = 0; i < 60; ++i) ((f(0.5 * (lo + hi)) > 0.0) ? lo : hi) = 0.5 * (lo + hi);
  return hi;
}

TEST_CASE("yaw NLP of a box agent: derivative checker on its body's rows (walls, resting object, touch)",
          "[nlp][derivatives][yaw][body]") {
  // The open scene with the pusher (robots/pusher_yaw.urdf, a 0.15 x 0.5 m box on the yaw joint).
  Scene sc = test::open_scene();
  sc.agent = load_agent_urdf(std::string(REGRASP_SOURCE_DIR) + "/robots/pusher_yaw.urdf");
  REQUIRE_FALSE(sc.agent.round());
  const auto l = test::finish(std::move(sc));
  const Problem pb = l.problem();
  const CollisionWorld& w = *l.world;
  const Pose2 rest{0.0, 0.0, 0.0};
  auto body_at = [](const Vec2& p, double psi) { return Pose2{p.x(), p.y(), psi}; };
  // Transit: the turned pusher 1.5 cm from the post at (-0.6, -0.5), then 1.5 and 1 cm from the stick,
  // then touching it (0.5 mm) from below, turned off its face's normal so that no face lies flush.
  auto gap_from = [&](Vec2 from, Vec2 dir, double psi, double gap, bool object) {
    const double t = first_below([&](double u) {
      const Pose2 X = body_at(from + u * dir, psi);
      return (object ? w.agent_object(X, rest).distance : w.agent_nearest(X).distance) - gap;
    });
    return from + t * dir;
  };
  const Vec2 a1 = gap_from({-1.2, -0.5}, {1.0, 0.0}, 0.3, 0.015, false);
  const Vec2 a2 = gap_from({-0.3, -0.6}, {0.5, 1.0}, 1.2, 0.015, true);
  const Vec2 a3 = gap_from({0.1, -0.6}, {0.0, 1.0}, 1.5, 0.01, true);
  const double psi_pick = M_PI / 2 + 0.06;
  const Vec2 a4 = gap_from({0.05, -0.6}, {0.0, 1.0}, psi_pick, 0.0005, true);
  REQUIRE(w.agent_nearest(body_at(a1, 0.3)).distance == Approx(0.015).margin(1e-6));
  REQUIRE(w.agent_nearest(body_at(a2, 1.2)).distance > 0.03);  // only the stick is near
  nlp::SkeletonSpec spec;
  spec.p_WA0 = {-1.4, -1.4};
  spec.p_WO0 = rest.position();
  spec.psi0 = 0.2;
  spec.steps = {4, 5};
  spec.anchors = {std::nullopt};
  spec.place_regions = {pb.scene->goal};
  spec.place_yaws = {{}};
  spec.max_step = 0.3;
  spec.object_midpoints = true;
  nlp::TrajectoryValues v;
  v.agent = {a1, a2, a3, a4};
  v.yaws = {0.3, 1.2, 1.5, psi_pick};
  // Transfer: the pusher and the stick turn together; at the last steps the pusher's corner 1-2 cm
  // from the second post at (0.3, -0.9) while it turns.
  const Vec2 g = a4 - rest.position();
  const std::vector<double> turns{0.05, 0.15, 0.3, 0.45, 0.45};
  for (size_t i = 0; i < turns.size(); ++i) {
    const double psi = psi_pick + turns[i];
    const Vec2 p = i < 3 ? Vec2(0.05 * i, -0.1 - 0.1 * i) : gap_from({0.3 - 0.5, -0.6}, {1.0, 0.0}, psi, i == 3 ? 0.02 : 0.012, false);
    v.agent.push_back(p);
    v.yaws.push_back(psi);
  }
  REQUIRE(w.agent_nearest(body_at(v.agent[8], v.yaws[8])).distance == Approx(0.012).margin(1e-6));
  v.grasps = {g + Vec2(0.001, -0.0005)};
  v.places = {Vec2(1.3, 1.3)};
  v.place_yaws = {0.45};
  check_derivatives(pb, spec, v, "regrasp_nlp_deriv_yaw_body.txt");
}

TEST_CASE("yaw NLP of the pusher: through the doorway turned, its body clear at every step at its yaw",
          "[nlp][yaw][body]") {
  // scenes/test/pusher_doorway.yaml: the 0.5 m wide pusher passes the 0.3 m doorway only turned by
  // about pi/2. Seeded by keyframes (turn, pass, come under the box, push it into the goal), the NLP
  // must keep the body's own shape clear at its yaw: with the body held at yaw 0 (a disc's rows) no
  // doorway step is feasible.
  const auto l = test::finish(load_scene(std::string(REGRASP_SOURCE_DIR) + "/scenes/test/pusher_doorway.yaml"));
  const Problem pb = l.problem();
  const CollisionWorld& w = *l.world;
  const double q = M_PI / 2;
  const NlpOptions options;
  const double L = max_step(pb, options), Y = nlp::max_yaw_step(pb, L);
  struct Key { double x, y, yaw; };
  // Straight pieces between keyframes, each step at most 0.6 of the step rule and of the turn per step.
  auto through = [&](const std::vector<Key>& keys) {
    std::vector<Key> out;
    for (size_t k = 0; k + 1 < keys.size(); ++k) {
      const Key &a = keys[k], &b = keys[k + 1];
      const int n = std::max(2, static_cast<int>(std::ceil(std::max(std::hypot(b.x - a.x, b.y - a.y) / (0.6 * L),
                                                                     std::abs(b.yaw - a.yaw) / (0.6 * Y)))));
      for (int i = 1; i <= n; ++i) {
        const double t = static_cast<double>(i) / n;
        out.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.yaw + t * (b.yaw - a.yaw)});
      }
    }
    return out;
  };
  const Vec2 rest = pb.scene->object.start;  // (0.9, -0.5)
  // The grasp: the pusher below the box, its front face flush 1 mm from the box's bottom face.
  const Vec2 grasp = Vec2(0.0, -0.4) + first_below([&](double u) {
                       const Vec2 p = rest + Vec2(0.0, -0.4 + u);
                       return w.agent_object(Pose2{p.x(), p.y(), q}, Pose2{rest.x(), rest.y(), 0.0}).distance - 0.001;
                     }) * Vec2(0.0, 1.0);
  // Turn in place at the start, pass the doorway, come under the box, touch it.
  std::vector<Key> transit = through({{-0.8, 0.0, 0.0}, {-0.8, 0.0, q}, {-0.45, 0.0, q}, {0.5, 0.0, q},
                                      {0.45, -0.73, q}, {0.9, -0.73, q},
                                      {rest.x() + grasp.x(), rest.y() + grasp.y(), q}});
  transit.push_back(transit.back());  // the zero-velocity hold at the pick
  std::vector<Key> transfer = through({transit.back(), {0.9, 0.5 + grasp.y(), q}});
  transfer.push_back(transfer.back());
  nlp::SkeletonSpec spec;
  spec.p_WA0 = pb.scene->agent_start;
  spec.p_WO0 = rest;
  spec.psi0 = 0.0;
  spec.steps = {static_cast<int>(transit.size()), static_cast<int>(transfer.size())};
  spec.anchors = {std::nullopt};
  spec.place_regions = {pb.scene->goal};
  spec.place_yaws = {{}};
  spec.max_step = L;
  nlp::TrajectoryValues v;
  for (const auto& ks : {transit, transfer})
    for (const Key& k : ks) {
      v.agent.emplace_back(k.x, k.y);
      v.yaws.push_back(k.yaw);
    }
  v.grasps = {grasp};
  v.places = {Vec2(0.9, 0.5)};
  v.place_yaws = {0.0};
  const auto log = std::filesystem::temp_directory_path() / "regrasp_nlp_pusher_doorway.txt";
  nlp::SolveDebug dbg;
  dbg.output_file = log.string();
  const nlp::TrajectoryResult r = nlp::solve_trajectory(pb, spec, v, options, test::safety_deadline(), dbg);
  const std::string out = read_all(log);
  INFO(r.status << "\n" << out.substr(out.size() > 5000 ? out.size() - 5000 : 0));
  REQUIRE(r.feasible);
  // Bullet at each step's pose: the body keeps the margin (Ipopt's tolerance aside) at its own yaw,
  // and it passed the doorway (x = 0) turned.
  bool passed = false;
  for (size_t i = 0; i < r.values.agent.size(); ++i) {
    const Vec2 p = r.values.agent[i];
    const double d = w.agent_nearest(Pose2{p.x(), p.y(), r.values.yaws[i]}).distance;
    CHECK(d >= options.margin_m - 1e-3);
    if (std::abs(p.x()) < 0.05) {
      passed = true;
      CHECK(std::abs(std::remainder(r.values.yaws[i], M_PI)) > 1.0);  // across the doorway only turned
    }
  }
  CHECK(passed);
  CHECK(pb.scene->goal.contains(r.values.places[0]));
  // The densified check of its phases: the body at the interpolated yaws, clear.
  const std::vector<Phase> phases = nlp::to_phases(spec, r.values, options);
  CHECK(nlp::check_phases(pb, phases, rest, pb.scene->goal, options).empty());
  // The plan for `regrasp replay` (README: the NLP's own solution, replayed in physics).
  PlanFile plan;
  plan.scene = std::string(REGRASP_SOURCE_DIR) + "/scenes/test/pusher_doorway.yaml";
  plan.scene_name = pb.scene->name;
  plan.method = "nlp-test";
  plan.solved = true;
  plan.status = "solved";
  plan.plan.phases = phases;
  plan.plan.with_yaw = true;
  write_plan_file(plan, std::filesystem::temp_directory_path() / "regrasp_pusher_doorway_nlp.json");
}

TEST_CASE("transit seed of a box agent: A* over (cell, yaw) turns the pusher through the doorway, and the NLP "
          "takes it", "[nlp][yaw][body][seed]") {
  const auto l = test::finish(load_scene(std::string(REGRASP_SOURCE_DIR) + "/scenes/test/pusher_doorway.yaml"));
  const Problem pb = l.problem();
  const CollisionWorld& w = *l.world;
  const NlpOptions options;
  const Vec2 rest = pb.scene->object.start;
  const Config from{pb.scene->agent_start, rest, 0.0, 0.0};
  // The pick: the pusher flush 1 mm below the box, facing +y.
  const double q = M_PI / 2;
  const Vec2 pick = rest + Vec2(0.0, -0.4) + first_below([&](double u) {
                      const Vec2 p = rest + Vec2(0.0, -0.4 + u);
                      return w.agent_object(Pose2{p.x(), p.y(), q}, Pose2{rest.x(), rest.y(), 0.0}).distance - 0.001;
                    }) * Vec2(0.0, 1.0);
  const double clearance = nlp::seed_clearances(options).min_clearance;
  const auto seed = body_transit_seed(pb, from, pick, q, clearance, TurnSeedOptions{}, test::safety_deadline());
  REQUIRE(seed);
  REQUIRE(seed->agent.size() == seed->yaw.size());
  CHECK(seed->agent.front() == from.p_WA);
  CHECK(seed->agent.back() == pick);
  CHECK(seed->yaw.back() == q);
  // Between the first and the last node (the two exact ends aside) the body keeps the clearance at
  // every 5 mm and 0.01 rad of the straight pieces, from the walls and from the resting box; in the
  // doorway (x = 0) the pusher is turned across it. The A*'s nodes are shortcut to a few pieces.
  CHECK(seed->agent.size() < 20);
  bool passed = false;
  for (size_t i = 1; i + 2 < seed->agent.size(); ++i) {
    const Vec2 a = seed->agent[i], b = seed->agent[i + 1];
    const double ya = seed->yaw[i], yb = seed->yaw[i + 1];
    const int n = std::max(1, static_cast<int>(std::ceil(std::max((b - a).norm() / 0.005, std::abs(yb - ya) / 0.01))));
    for (int k = 0; k <= n; ++k) {
      const double u = static_cast<double>(k) / n;
      const Vec2 p = a + u * (b - a);
      const Pose2 X{p.x(), p.y(), ya + u * (yb - ya)};
      CHECK(w.agent_nearest(X).distance >= clearance - 1e-3);
      CHECK(w.agent_object(X, Pose2{rest.x(), rest.y(), 0.0}).distance >= clearance - 1e-3);
      if (std::abs(X.x) < 0.05) {
        passed = true;
        CHECK(std::abs(std::remainder(X.yaw, M_PI)) > 1.0);
      }
    }
  }
  CHECK(passed);
  // Held at yaw 0 no such path exists: the A* with a joint fixed at 0 finds none.
  Scene fixed = *pb.scene;
  fixed.agent.yaw->continuous = false;
  fixed.agent.yaw->lower = -1e-3;
  fixed.agent.yaw->upper = 1e-3;
  const CollisionWorld fw(fixed);
  const Problem fp{&fixed, &fw, nullptr};
  CHECK_FALSE(body_transit_seed(fp, from, pick, 0.0, clearance, TurnSeedOptions{}, test::safety_deadline()));
  // The seed as the yaw NLP's transit (resampled within the step rules), a straight push as its transfer.
  const double L = max_step(pb, options), Y = nlp::max_yaw_step(pb, L);
  nlp::TrajectoryValues v;
  auto add = [&](const Vec2& a, double ya, const Vec2& b, double yb) {
    const int n = std::max(1, static_cast<int>(std::ceil(std::max((b - a).norm() / (0.6 * L), std::abs(yb - ya) / (0.6 * Y)))));
    for (int i = 1; i <= n; ++i) {
      const double u = static_cast<double>(i) / n;
      v.agent.push_back(a + u * (b - a));
      v.yaws.push_back(ya + u * (yb - ya));
    }
  };
  for (size_t i = 0; i + 1 < seed->agent.size(); ++i) add(seed->agent[i], seed->yaw[i], seed->agent[i + 1], seed->yaw[i + 1]);
  v.agent.push_back(pick);
  v.yaws.push_back(q);
  const int transit_steps = static_cast<int>(v.agent.size());
  const Vec2 grasp = pick - rest, place(0.9, 0.5);
  add(pick, q, place + grasp, q);
  v.agent.push_back(place + grasp);
  v.yaws.push_back(q);
  nlp::SkeletonSpec spec;
  spec.p_WA0 = from.p_WA;
  spec.p_WO0 = rest;
  spec.steps = {transit_steps, static_cast<int>(v.agent.size()) - transit_steps};
  spec.anchors = {std::nullopt};
  spec.place_regions = {pb.scene->goal};
  spec.place_yaws = {{}};
  spec.max_step = L;
  v.grasps = {grasp};
  v.places = {place};
  v.place_yaws = {0.0};
  const nlp::TrajectoryResult r = nlp::solve_trajectory(pb, spec, v, options, test::safety_deadline());
  INFO(r.status << " " << v.agent.size() << " steps");
  REQUIRE(r.feasible);
  CHECK(nlp::check_phases(pb, nlp::to_phases(spec, r.values, options), rest, pb.scene->goal, options).empty());
}

TEST_CASE("densified check of a box agent: its body at the interpolated yaw (the hand-made doorway plan)",
          "[nlp][yaw][body]") {
  // tests/sim/box_agent_plan.h: turned by pi/2 the pusher passes the doorway (validated by the
  // replay); held at yaw 0 its 0.5 m side hits the wall. A check of the body at yaw 0 would refuse both.
  const auto l = test::finish(load_scene(std::string(REGRASP_SOURCE_DIR) + "/scenes/test/pusher_doorway.yaml"));
  const Problem pb = l.problem();
  const NlpOptions options;
  const Vec2 rest = pb.scene->object.start;
  CHECK(nlp::check_phases(pb, test::pusher_doorway_plan(true).phases, rest, pb.scene->goal, options) == "");
  CHECK_THAT(nlp::check_phases(pb, test::pusher_doorway_plan(false).phases, rest, pb.scene->goal, options),
             Catch::Contains("agent penetrates an obstacle"));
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
