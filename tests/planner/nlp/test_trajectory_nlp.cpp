// The trajectory NLP's rows against the minimum distance (a wall of abutting boxes counts once),
// window mode (only the window's steps move) and long transfers solved in windows by use_grasp.
#include <catch2/catch.hpp>

#include "budget.h"

#include <chrono>

#include "nlp/phases.h"
#include "nlp/trajectory_nlp.h"
#include "scenes.h"

namespace regrasp {
namespace {

using Clock = std::chrono::steady_clock;

/// 4 x 4 m arena, 0.15 m agent, a 0.2 m box; a wall 2 m long along y = 0 (top face y = 0.05), as
/// one box or as two abutting 1 m boxes that meet at x = 0.
Scene wall_scene(bool split) {
  Scene s = test::open_scene();
  s.object.shape = BoxShape{{0.2, 0.2, 0.1}};
  s.object.start = {0.0, 1.0};
  s.obstacles.clear();
  if (split) {
    s.obstacles.push_back({BoxShape{{1.0, 0.1, 0.3}}, Pose2{-0.5, 0.0, 0.0}});
    s.obstacles.push_back({BoxShape{{1.0, 0.1, 0.3}}, Pose2{0.5, 0.0, 0.0}});
  } else {
    s.obstacles.push_back({BoxShape{{2.0, 0.1, 0.3}}, Pose2{0.0, 0.0, 0.0}});
  }
  return s;
}

/// The largest row violation of a keyframe pick/place skeleton whose pick puts the agent at `pick`
/// with grasp g (the object resting at pick - g) and whose place is at `place`: every row but the
/// obstacle rows holds exactly, so the result measures those.
double pick_violation(const Problem& pb, const Vec2& pick, const Vec2& g, const Vec2& place, const NlpOptions& opt) {
  nlp::SkeletonSpec spec;
  spec.p_WA0 = {-1.0, 1.5};
  spec.p_WO0 = pick - g;
  spec.steps = {1, 1};
  spec.anchors = {std::nullopt};
  spec.keyframes = true;
  spec.place_regions = {Rect{place - Vec2(0.1, 0.1), place + Vec2(0.1, 0.1)}};
  nlp::TrajectoryValues v;
  v.agent = {pick, place + g};
  v.grasps = {g};
  v.places = {place};
  return nlp::max_violation(pb, spec, v, opt);
}

/// A free-grasp transfer skeleton in the open arena from the agent's start to the goal, steps of at
/// most 5 cm, and its grid seed.
struct OpenTransfer {
  nlp::SkeletonSpec spec;
  nlp::TrajectoryValues guess;
};
OpenTransfer open_transfer(const Problem& pb, const Scene& scene, const NlpOptions& opt) {
  OpenTransfer t;
  const Vec2 g = nlp::touch_grasp(pb, -M_PI / 2, 0.5 * opt.touch_max_m);
  t.spec.p_WA0 = scene.agent_start;
  t.spec.p_WO0 = scene.object.start;
  t.spec.anchors = {std::nullopt};
  t.spec.place_regions = {scene.goal};
  t.spec.max_step = 0.05;
  REQUIRE(nlp::initial_guess(pb, t.spec, {g}, {scene.goal.center()}, opt, t.guess, Clock::time_point::max()));
  return t;
}

}  // namespace

TEST_CASE("trajectory NLP: a wall of two abutting boxes keeps the margin as one box does", "[nlp][trajectory]") {
  // The agent 3 mm outside the margin, right over the joint. Counting the joint's two boxes twice
  // would violate the hinge row.
  const NlpOptions opt;
  for (const bool split : {false, true}) {
    const auto l = test::finish(wall_scene(split), false);
    const Problem pb = l.problem();
    const Vec2 g = nlp::touch_grasp(pb, -M_PI / 2, 0.5 * opt.touch_max_m);  // agent below the box
    const Vec2 pick(0.0, 0.05 + pb.scene->agent.radius + opt.margin_m + 0.003);
    REQUIRE(l.world->agent_contacts(pick, opt.margin_m + 0.02).size() == (split ? 2u : 1u));
    const Vec2 place = pick - g + Vec2(0.5, 0.5);
    INFO((split ? "two boxes" : "one box"));
    CHECK(pick_violation(pb, pick, g, place, opt) <= 1e-4);
    // 3 mm inside the margin it is violated either way: the check can fail.
    CHECK(pick_violation(pb, pick - Vec2(0.0, 0.006), g, place, opt) > 1e-4);
  }
}

TEST_CASE("trajectory NLP, contact model: a corridor exactly as wide as the agent holds on its centre line",
          "[nlp][trajectory][contact]") {
  // A 0.30 m corridor of abutting 0.3 m blocks for the 0.15 m agent; the agent on the centre line 4 cm
  // past a joint, where the corners of the blocks behind are 5.2 mm away at 15 degrees from the wall's normal.
  Scene s = test::open_scene();
  s.object.shape = BoxShape{{0.2, 0.2, 0.1}};
  s.obstacles.clear();
  for (int i = -3; i <= 3; ++i)
    for (const double y : {-0.3, 0.3}) s.obstacles.push_back({BoxShape{{0.3, 0.3, 0.3}}, Pose2{0.3 * i, y, 0.0}});
  s.object.start = {0.5, 0.0};
  const auto l = test::finish(s, false);
  const Problem pb = l.problem();
  NlpOptions opt;  // the contact model's (planners' apply_clearance)
  opt.margin_m = opt.min_margin_m = opt.object_clearance_m = -1e-4;
  const Vec2 g = nlp::touch_grasp(pb, M_PI, 0.5 * opt.touch_max_m);  // agent west of the box
  const Vec2 pick(0.19, 0.0);
  REQUIRE(l.world->agent_contacts(pick, opt.margin_m + 0.02).size() == 4u);  // two walls, two corners
  const Vec2 place(-0.3, 0.0);
  opt.sided_hinges = true;
  CHECK(pick_violation(pb, pick, g, place, opt) <= 1e-4);
  // 3 mm into a wall it is violated (the rows' 1e-4 m^2 tolerance is ~2.4 mm at the 2 cm band).
  CHECK(pick_violation(pb, pick + Vec2(0.0, 0.003), g, place, opt) > 1e-4);
  // One summed row (the comfort model's) asks for room from both walls and the corner: violated.
  opt.sided_hinges = false;
  CHECK(pick_violation(pb, pick, g, place, opt) > 1e-4);
}

TEST_CASE("trajectory NLP window mode moves only the window's steps", "[nlp][trajectory]") {
  const auto l = test::finish(test::open_scene());
  const Problem pb = l.problem();
  NlpOptions opt;
  auto [spec, guess] = open_transfer(pb, l.scene, opt);
  const int n = spec.total_steps();
  REQUIRE(n > 40);
  spec.window_first = 11;
  spec.window_last = 30;
  const auto res = nlp::solve_trajectory(pb, spec, guess, opt, test::safety_deadline());
  REQUIRE(res.values.agent.size() == guess.agent.size());
  bool moved_inside = false;
  for (int s = 1; s <= n; ++s) {
    const Vec2 a = res.values.agent[static_cast<size_t>(s - 1)], b = guess.agent[static_cast<size_t>(s - 1)];
    if (s < 11 || s > 30) CHECK((a - b).norm() == 0.0);
    else moved_inside = moved_inside || (a - b).norm() > 1e-6;
  }
  CHECK(moved_inside);
  CHECK(res.values.grasps[0] == guess.grasps[0]);
  CHECK(res.values.places[0] == guess.places[0]);
}

TEST_CASE("trajectory NLP: a solve cut short returns its seed if the seed is feasible (seed_fallback)",
          "[nlp][trajectory]") {
  const auto l = test::finish(test::open_scene());
  const Problem pb = l.problem();
  NlpOptions opt;
  auto [spec, guess] = open_transfer(pb, l.scene, opt);
  REQUIRE(nlp::max_violation(pb, spec, guess, opt) <= 1e-4);  // the grid seed is feasible
  nlp::SolveDebug one;
  one.max_iterations = 1;  // Ipopt stops at max_iter, far from converged
  const auto deadline = test::safety_deadline();
  opt.seed_fallback = false;
  const auto cut = nlp::solve_trajectory(pb, spec, guess, opt, deadline, one);
  CHECK_FALSE(cut.feasible);
  CHECK(cut.status == "max_iter");
  opt.seed_fallback = true;
  const auto seed = nlp::solve_trajectory(pb, spec, guess, opt, deadline, one);
  REQUIRE(seed.feasible);
  CHECK(seed.status == "seed (max_iter)");
  CHECK(seed.fallbacks == kFallbackSeed);  // counted: PLAN.json and `regrasp plan` show it
  CHECK(cut.fallbacks == 0u);
  CHECK(seed.max_violation <= 1e-4);
  REQUIRE(seed.values.agent.size() == guess.agent.size());
  for (size_t s = 0; s < guess.agent.size(); ++s) CHECK(seed.values.agent[s] == guess.agent[s]);
  CHECK(seed.values.places[0] == guess.places[0]);
  // A seed that violates a row is not returned: the agent's first step pushed into the resting object.
  nlp::TrajectoryValues bad = guess;
  bad.agent[0] = l.scene.object.start;
  REQUIRE(nlp::max_violation(pb, spec, bad, opt) > 1e-4);
  CHECK_FALSE(nlp::solve_trajectory(pb, spec, bad, opt, deadline, one).feasible);
}

TEST_CASE("use_grasp solves a transfer longer than long_nlp_steps in windows", "[nlp][trajectory][use_grasp]") {
  const auto l = test::finish(test::open_scene());
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  NlpOptions opt;
  opt.long_nlp_steps = 40;  // the ~100-step transit and transfer are solved 40 steps at a time
  const Vec2 anchor = nlp::touch_grasp(pb, -M_PI / 2, 0.001);
  const PlaceTarget place{l.scene.goal};
  const Segment seg = use_grasp(pb, from, anchor, place, opt, test::safety_deadline());
  INFO(seg.failure);
  REQUIRE(seg.success);
  CHECK(seg.nlp_solves >= 3);  // several windows
  CHECK(place.region.contains(seg.end.p_WO));
  // The joined path keeps clear of the obstacles at every waypoint (the densified check ran too).
  for (const Phase& ph : seg.phases)
    for (const Waypoint& wp : ph.path) CHECK(l.world->agent_nearest(Vec2(wp.x, wp.y), 0.05).distance > 0.0);
}

TEST_CASE("windows keep the pick pose, which may sit below the comfortable margin", "[nlp][trajectory][use_grasp]") {
  // The object rests so that the agent, touching its left face, is 8 mm above the wall: more than
  // the narrow-passage margin, less than the comfortable one. The windows cannot move the grasp, so
  // the pick keeps the narrow margin (it failed every window at 13 mm before).
  Scene s = wall_scene(false);
  s.object.start = {0.0, 0.05 + 0.008 + s.agent.radius};
  const auto l = test::finish(s);
  const Problem pb = l.problem();
  NlpOptions opt;
  opt.margin_m = 0.013;  // the planners' comfortable margin (addition `comfort`)
  opt.long_nlp_steps = 40;
  const Vec2 anchor = nlp::touch_grasp(pb, M_PI, 0.001);
  const Vec2 pick = l.scene.object.start + anchor;
  REQUIRE(l.world->agent_nearest(pick, 0.05).distance == Approx(0.008).margin(0.0015));
  REQUIRE(anchored_grasp(pb, l.scene.object.start, anchor, opt) == anchor);
  const Config from{l.scene.agent_start, l.scene.object.start};
  const Segment seg = use_grasp(pb, from, anchor, PlaceTarget{l.scene.goal}, opt,
                                test::safety_deadline());
  INFO(seg.failure);
  REQUIRE(seg.success);
  CHECK(seg.nlp_solves >= 3);
  CHECK((Vec2(seg.phases[0].path.back().x, seg.phases[0].path.back().y) - pick).norm() < 1e-6);
}

}  // namespace regrasp
