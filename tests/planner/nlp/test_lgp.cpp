// use_grasp and solve_lgp: solutions checked independently along the densified path.
#include <catch2/catch.hpp>

#include "budget.h"

#include <chrono>
#include <cmath>

#include "core/error.h"
#include "nlp/phases.h"
#include "scenes.h"
#include "segment_check.h"

namespace regrasp {
using Clock = std::chrono::steady_clock;

TEST_CASE("use_grasp: the anchored pick lands on the anchor within tolerance", "[nlp][use_grasp]") {
  const auto l = test::finish(test::open_scene());
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  NlpOptions opt;
  for (double angle : {-M_PI / 2, 0.0, 2.5}) {
    const Vec2 anchor = nlp::touch_grasp(pb, angle, 0.001);
    const PlaceTarget place{{{-1.2, 0.8}, {-0.8, 1.2}}};
    const Segment seg = use_grasp(pb, from, anchor, place, opt, test::safety_deadline());
    INFO("angle " << angle << ": " << seg.failure);
    test::check_segment(pb, seg, from, place.region);
    REQUIRE(seg.phases.size() == 2);
    CHECK((*seg.phases[1].grasp - anchor).norm() <= opt.anchor_tol_m + 1e-4);
    CHECK(seg.nlp_solves >= 1);
  }
}

TEST_CASE("use_grasp: free grasp (RMPfree) reaches a region behind the wall", "[nlp][use_grasp]") {
  const auto l = test::finish(test::open_scene());
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  const Segment seg = use_grasp(pb, from, std::nullopt, PlaceTarget{l.scene.goal}, NlpOptions{},
                                test::safety_deadline());
  INFO(seg.failure);
  test::check_segment(pb, seg, from, l.scene.goal);
}

TEST_CASE("use_grasp: chained from the end of a previous segment (a regrasp)", "[nlp][use_grasp]") {
  const auto l = test::finish(test::open_scene());
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  const PlaceTarget mid{{{-0.9, 0.6}, {-0.5, 1.0}}};
  const Segment a = use_grasp(pb, from, nlp::touch_grasp(pb, -M_PI / 2, 0.001), mid, NlpOptions{},
                              test::safety_deadline());
  INFO(a.failure);
  test::check_segment(pb, a, from, mid.region);
  // Start touching the placed object, regrasp on its other side and carry it to the goal.
  const Segment b = use_grasp(pb, a.end, nlp::touch_grasp(pb, M_PI, 0.001), PlaceTarget{l.scene.goal},
                              NlpOptions{}, test::safety_deadline());
  INFO(b.failure);
  test::check_segment(pb, b, a.end, l.scene.goal);
}

TEST_CASE("use_grasp: a transit of ~8 m around a maze (more steps than the step rule's 60)", "[nlp][use_grasp]") {
  // r3_15: the agent starts in the top room, the object rests at the dead end of the left corridor;
  // the approach winds around the whole maze, which needs ~120 steps of at most max_step.
  const auto l = test::load_named("maze_sets/r3/r3_15.yaml");
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  const PlaceTarget place{{{-1.80, -1.45}, {-1.70, -1.35}}};
  const NlpOptions opt;
  const Segment seg = use_grasp(pb, from, std::nullopt, place, opt, test::safety_deadline());
  INFO(seg.failure);
  test::check_segment(pb, seg, from, place.region);
  REQUIRE(seg.phases.front().kind == PhaseKind::kTransit);
  const auto& transit = seg.phases.front().path;
  double length = 0.0, longest = 0.0;
  for (size_t i = 1; i < transit.size(); ++i) {
    const double step = std::hypot(transit[i].x - transit[i - 1].x, transit[i].y - transit[i - 1].y);
    length += step;
    longest = std::max(longest, step);
  }
  CHECK(length > 6.0);
  CHECK(static_cast<int>(transit.size()) > 60);  // the old cap on steps per phase
  CHECK(longest <= max_step(pb, opt) + 1e-6);     // the step rule holds along the whole transit
}

namespace {
/// A corridor 0.6 m wide and 5 m long (walls y = +-0.3 .. +-0.4), the 0.15 m agent at x = -1.5, a
/// 0.3 m box resting in the middle: the 0.3 m left beside the box are less than the agent's 0.3 m
/// diameter plus clearance, so the agent cannot pass it.
Scene corridor_scene(double length = 5.0) {
  Scene s = test::open_scene();
  s.name = "corridor";
  s.bounds = {{-0.5 * length, -0.5}, {0.5 * length, 0.5}};
  s.agent.joint_limits = {{-0.5 * length, -0.5}, {0.5 * length, 0.5}};  // the URDF's are +-3 m
  s.agent_start = {-1.5, 0.0};
  s.object.shape = BoxShape{{0.3, 0.3, 0.1}};
  s.object.start = {0.0, 0.0};
  s.goal = {{0.5 * length - 0.4, -0.1}, {0.5 * length - 0.2, 0.1}};
  s.obstacles = {{BoxShape{{length, 0.1, 0.3}}, Pose2{0.0, 0.35, 0.0}},
                 {BoxShape{{length, 0.1, 0.3}}, Pose2{0.0, -0.35, 0.0}}};
  return s;
}
}  // namespace

TEST_CASE("reachable_grasps and transit_seed_exists: a box filling a corridor hides its far side",
          "[nlp][reach]") {
  const auto l = test::finish(corridor_scene());
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  const Vec2 near_side = nlp::touch_grasp(pb, M_PI, 0.001), far_side = nlp::touch_grasp(pb, 0.0, 0.001);
  const NlpOptions opt = [] { NlpOptions o; o.margin_m = clearance::kComfortM; return o; }();
  const Rect everywhere = l.scene.agent_center_bounds();
  CHECK(reachable_grasps(pb, from, {near_side, far_side}, opt, everywhere, 0.05, 1 << 20) ==
        std::vector<bool>{true, false});
  CHECK(transit_seed_exists(pb, from, near_side, opt, everywhere));
  CHECK_FALSE(transit_seed_exists(pb, from, far_side, opt, everywhere));
  // From the other end it is the other way round; a window round the far side still finds it.
  const Config behind{{1.5, 0.0}, l.scene.object.start};
  CHECK(reachable_grasps(pb, behind, {near_side, far_side}, opt, everywhere, 0.05, 1 << 20) ==
        std::vector<bool>{false, true});
  const Rect window{{0.2, -0.5}, {2.5, 0.5}};
  CHECK_FALSE(transit_seed_exists(pb, behind, near_side, opt, window));
  CHECK(transit_seed_exists(pb, behind, far_side, opt, window));
}

TEST_CASE("anchored_grasp: an anchor off a tight corridor's centre line moves within its ball to a free pick",
          "[nlp][anchor]") {
  // Inner half width 0.17 m for a 0.15 m agent: its centre may stray 2 cm from the centre line.
  Scene s = corridor_scene();
  s.object.shape = BoxShape{{0.1, 0.1, 0.1}};
  s.obstacles = {{BoxShape{{5.0, 0.1, 0.3}}, Pose2{0.0, 0.22, 0.0}}, {BoxShape{{5.0, 0.1, 0.3}}, Pose2{0.0, -0.22, 0.0}}};
  const auto l = test::finish(s);
  const Problem pb = l.problem();
  const NlpOptions opt = [] { NlpOptions o; o.margin_m = clearance::kComfortM; return o; }();
  const Vec2 p_WO = l.scene.object.start;
  const Vec2 anchor = nlp::touch_grasp(pb, M_PI - std::atan2(0.03, 0.2), 0.001);  // 3 cm off: collides
  REQUIRE_FALSE(nlp::agent_ok(pb, p_WO + anchor, opt.min_margin_m));
  const Vec2 g = anchored_grasp(pb, p_WO, anchor, opt);
  CHECK((g - anchor).norm() <= 0.9 * opt.anchor_tol_m + 1e-9);
  CHECK(nlp::agent_ok(pb, p_WO + g, opt.min_margin_m));
  CHECK(std::abs(signed_distance(footprint(l.scene.object.shape, Pose2{}), g) - l.scene.agent.radius) < 2e-3);
  // With room to spare the anchor's own direction is kept.
  const Vec2 open = nlp::touch_grasp(pb, M_PI, 0.001);
  CHECK((anchored_grasp(pb, p_WO, open, opt) - open).norm() < 1e-6);
}

TEST_CASE("phase_speed: full speed at the comfortable margin, slower in narrow passages", "[nlp][timing]") {
  const NlpOptions o;
  CHECK(nlp::phase_speed(clearance::kComfortM, o) == o.max_speed_mps);
  CHECK(nlp::phase_speed(0.05, o) == o.max_speed_mps);
  CHECK(nlp::phase_speed(clearance::kNarrowM, o) < 0.35 * o.max_speed_mps);
  CHECK(nlp::phase_speed(0.0, o) == 0.25 * o.max_speed_mps);
  CHECK(nlp::phase_speed(0.008, o) > nlp::phase_speed(0.006, o));
}

TEST_CASE("to_phases: a narrow margin at a phase's end pose and hold does not slow the phase down",
          "[nlp][timing]") {
  // One pick/place pair, 10 steps per phase, 5 cm steps along x.
  nlp::SkeletonSpec spec;
  spec.p_WA0 = {0.0, 0.0};
  spec.steps = {10, 10};
  nlp::TrajectoryValues v;
  for (int s = 1; s <= 20; ++s) {  // each phase's last step repeats the one before (the hold)
    const int moves = std::min(s, 9) + (s > 10 ? std::min(s, 19) - 10 : 0);
    v.agent.push_back({0.05 * moves, 0.0});
  }
  v.grasps = {Vec2(0.1, 0.0)};
  v.places = {Vec2(0.5, 0.0)};
  NlpOptions o;
  o.margin_m = clearance::kComfortM;
  const auto duration = [&](const std::vector<double>& margins) {
    spec.step_margins = margins;
    const auto phases = nlp::to_phases(spec, v, o);
    return phases[0].path.back().t - phases[0].path.front().t;
  };
  std::vector<double> comfort(20, clearance::kComfortM);
  std::vector<double> pose = comfort, moving = comfort;
  pose[8] = pose[9] = clearance::kNarrowM;  // the transit's hold and pick
  moving[4] = clearance::kNarrowM;          // a step on the way
  CHECK(duration(pose) == Approx(duration(comfort)));
  CHECK(duration(moving) > 2.0 * duration(comfort));
}

TEST_CASE("use_grasp: a transfer of 28 m, more steps than the old bound of 200 per phase",
          "[nlp][use_grasp]") {
  Scene s = corridor_scene(30.0);
  s.agent_start = {-14.0, 0.0};
  s.object.start = {-13.5, 0.0};
  const auto l = test::finish(s);
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  NlpOptions opt;
  opt.margin_m = clearance::kComfortM;
  const Segment seg = use_grasp(pb, from, nlp::touch_grasp(pb, M_PI, 0.001), PlaceTarget{l.scene.goal}, opt,
                                test::safety_deadline());
  INFO(seg.failure);
  test::check_segment(pb, seg, from, l.scene.goal);
  REQUIRE(seg.phases.size() == 2);
  CHECK(seg.phases.back().path.size() > 200);
}

TEST_CASE("use_grasp: deterministic for a seed", "[nlp][use_grasp]") {
  const auto l = test::finish(test::open_scene());
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  auto run = [&] {
    return use_grasp(pb, from, std::nullopt, PlaceTarget{l.scene.goal}, NlpOptions{},
                     test::safety_deadline());
  };
  const Segment a = run(), b = run();
  test::check_same_phases(a, b);
}

TEST_CASE("solve_lgp solves the open scene in one pick/place pair", "[nlp][lgp]") {
  const auto l = test::finish(test::open_scene());
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  const Segment seg = solve_lgp(pb, from, l.scene.goal, LgpOptions{}, test::safety_deadline());
  INFO(seg.failure);
  test::check_segment(pb, seg, from, l.scene.goal);
  CHECK(seg.phases.size() == 2);
}

TEST_CASE("solve_lgp solves Cage-Small from the start", "[nlp][lgp][cage_small]") {
  const auto l = test::load_named("cage_small.yaml");
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  const Segment seg = solve_lgp(pb, from, l.scene.goal, LgpOptions{}, test::safety_deadline());
  INFO(seg.failure);
  test::check_segment(pb, seg, from, l.scene.goal);
}

TEST_CASE("solve_lgp: a walled-off goal fails by its search, not its time limit, without exception", "[nlp][lgp]") {
  const auto l = test::finish(test::walled_goal_scene());
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  // The infeasibility is found in about 0.5 s of CPU; the deadline is only the safety net, so that a
  // loaded machine or the sanitizers cannot turn it into a deadline failure (the deadline's tightness
  // is bench_nlp's to measure; a search that ignored it would hang until ctest's timeout).
  Segment seg;
  REQUIRE_NOTHROW(seg = solve_lgp(pb, from, l.scene.goal, LgpOptions{}, test::safety_deadline()));
  CHECK_FALSE(seg.success);
  INFO(seg.failure);
  CHECK(seg.failure.find("path bound") != std::string::npos);  // pose and keyframe bounds pass
}

TEST_CASE("a passed deadline returns failure at once", "[nlp][lgp]") {
  const auto l = test::finish(test::open_scene());
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  const auto past = Clock::now();
  const Segment a = solve_lgp(pb, from, l.scene.goal, LgpOptions{}, past);
  const Segment b = use_grasp(pb, from, std::nullopt, PlaceTarget{l.scene.goal}, NlpOptions{}, past);
  CHECK_FALSE(a.success);
  CHECK_FALSE(b.success);
  CHECK(a.nlp_solves == 0);
  CHECK(b.nlp_solves == 0);
}

TEST_CASE("nlp: invalid options are InputErrors naming the field", "[nlp]") {
  const auto l = test::finish(test::open_scene());
  const Problem pb = l.problem();
  NlpOptions opt;
  opt.steps_per_phase = 1;
  const Config from{l.scene.agent_start, l.scene.object.start};
  REQUIRE_THROWS_WITH(use_grasp(pb, from, std::nullopt, PlaceTarget{l.scene.goal}, opt, Clock::now()),
                      Catch::Contains("steps_per_phase"));
  REQUIRE_THROWS_AS(use_grasp(Problem{}, from, std::nullopt, PlaceTarget{l.scene.goal}, NlpOptions{}, Clock::now()),
                    InputError);
}

TEST_CASE("use_grasp and solve_lgp say which step failed", "[nlp][use_grasp]") {
  const auto deadline = [] { return test::safety_deadline(); };
  SECTION("a place region inside the wall: no placement") {
    const auto l = test::finish(test::open_scene());
    const Config from{l.scene.agent_start, l.scene.object.start};
    const Segment seg = use_grasp(l.problem(), from, nlp::touch_grasp(l.problem(), M_PI, 0.001),
                                  PlaceTarget{{{0.78, 0.1}, {0.82, 0.3}}}, NlpOptions{}, deadline());
    CHECK(!seg.success);
    CHECK(seg.cause == FailureCause::kNoPlacement);
    CHECK(seg.nlp_solves == 0);
  }
  SECTION("a walled-off goal: free placements inside, no seed path to them") {
    const auto l = test::finish(test::walled_goal_scene());
    const Config from{l.scene.agent_start, l.scene.object.start};
    const Segment seg = use_grasp(l.problem(), from, nlp::touch_grasp(l.problem(), M_PI, 0.001),
                                  PlaceTarget{l.scene.goal}, NlpOptions{}, deadline());
    CHECK(!seg.success);
    CHECK(seg.cause == FailureCause::kNoPathSeed);
    CHECK(std::string(to_string(seg.cause)) == "no_path_seed");
  }
  SECTION("a passed deadline") {
    const auto l = test::finish(test::open_scene());
    const Segment seg = solve_lgp(l.problem(), {l.scene.agent_start, l.scene.object.start}, l.scene.goal,
                                  LgpOptions{}, Clock::now() - std::chrono::seconds(1));
    CHECK(seg.cause == FailureCause::kDeadline);
  }
  SECTION("success has no cause") {
    const auto l = test::finish(test::open_scene());
    const Segment seg = use_grasp(l.problem(), {l.scene.agent_start, l.scene.object.start}, std::nullopt,
                                  PlaceTarget{l.scene.goal}, NlpOptions{}, deadline());
    REQUIRE(seg.success);
    CHECK(seg.cause == FailureCause::kNone);
  }
}

}  // namespace regrasp
