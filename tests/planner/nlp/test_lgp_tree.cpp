// solve_lgp as a multi-bound tree search: a problem that needs two pick/place pairs.
#include <catch2/catch.hpp>

#include "budget.h"

#include <chrono>
#include <algorithm>

#include "nlp/phases.h"
#include "scenes.h"
#include "segment_check.h"

namespace regrasp {
namespace {

using Clock = std::chrono::steady_clock;

/// A 4 x 4 m arena with two dead-end pockets, each 0.40 m wide for a 0.3 m box and the 0.3 m agent:
/// the box starts at the back of the left pocket (open to +x), the goal is the back of the right
/// pocket (open to -x). At the start only a grasp from +x is free, in the goal only one from -x:
/// one pick/place pair cannot do it; two (pull it out, walk round, push it in) can.
Scene two_pockets_scene() {
  Scene s = test::open_scene();
  s.name = "two_pockets";
  s.obstacles.clear();
  s.object.shape = BoxShape{{0.3, 0.3, 0.1}};
  s.agent_start = {0.0, -1.5};
  auto pocket = [&s](double back_x, double y, double open_dir) {
    const double half = 0.20, depth = 0.55, t = 0.1;  // inner half width, inner depth, wall thickness
    const double mid_x = back_x + open_dir * depth / 2;
    s.obstacles.push_back({BoxShape{{t, 2 * half + 2 * t, 0.3}}, Pose2{back_x - open_dir * t / 2, y, 0.0}});
    s.obstacles.push_back({BoxShape{{depth, t, 0.3}}, Pose2{mid_x, y + half + t / 2, 0.0}});
    s.obstacles.push_back({BoxShape{{depth, t, 0.3}}, Pose2{mid_x, y - half - t / 2, 0.0}});
  };
  pocket(-1.6, -0.8, +1.0);  // left pocket, back wall at x = -1.6
  pocket(1.6, 0.8, -1.0);    // right pocket, back wall at x = 1.6
  s.object.start = {-1.6 + 0.15 + 0.03, -0.8};
  s.goal = {{1.6 - 0.15 - 0.08, 0.75}, {1.6 - 0.15 - 0.02, 0.85}};
  return s;
}

/// The number of transfer phases (pick/place pairs) of a segment.
int transfers(const Segment& seg) {
  return static_cast<int>(std::count_if(seg.phases.begin(), seg.phases.end(),
                                        [](const Phase& ph) { return ph.kind == PhaseKind::kTransfer; }));
}

LgpOptions options_with_depth(int depth) {
  LgpOptions o;
  o.nlp.margin_m = clearance::kComfortM;
  o.max_depth = depth;
  return o;
}

}  // namespace

TEST_CASE("solve_lgp tree: the two-pocket scene fails the pose bound at depth 1 and is solved at depth 2",
          "[nlp][lgp][mbts]") {
  const auto l = test::finish(two_pockets_scene());
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  const Segment one = solve_lgp(pb, from, l.scene.goal, options_with_depth(1), test::safety_deadline());
  CHECK_FALSE(one.success);
  CHECK(one.cause == FailureCause::kPoseBound);
  CHECK(one.nlp_solves == 0);  // the pose bound needs no NLP
  const Segment two = solve_lgp(pb, from, l.scene.goal, options_with_depth(2), test::safety_deadline());
  INFO(two.failure);
  test::check_segment(pb, two, from, l.scene.goal);
  CHECK(transfers(two) == 2);
  CHECK(two.phases.size() == 4);
  CHECK(two.nlp_solves >= 2);  // a keyframe bound and a path bound at least
}

TEST_CASE("solve_lgp tree: deterministic for a seed, and a short deadline is honoured", "[nlp][lgp][mbts]") {
  const auto l = test::finish(two_pockets_scene());
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  auto run = [&] {
    return solve_lgp(pb, from, l.scene.goal, options_with_depth(3), test::safety_deadline());
  };
  const Segment a = run(), b = run();
  CHECK(a.nlp_solves == b.nlp_solves);
  test::check_same_phases(a, b);
  // A deadline of 50 ms: the search stops without exception, a deadline failure if it did not finish
  // (how soon after the deadline is bench_nlp's to measure: no wall-time assertion here; a search that
  // ignored the deadline would run for the whole depth-3 tree).
  Segment c;
  REQUIRE_NOTHROW(c = solve_lgp(pb, from, l.scene.goal, options_with_depth(3), Clock::now() + std::chrono::milliseconds(50)));
  if (!c.success) CHECK(c.cause == FailureCause::kDeadline);
}

TEST_CASE("solve_lgp tree: a deep max_depth on an unsolvable problem stays bounded", "[nlp][lgp][mbts]") {
  const auto l = test::finish(test::walled_goal_scene());
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  LgpOptions o;
  o.max_depth = 64;
  // 64 pick/place pairs never finish: the 3 s deadline ends it (a search that ignored it would hang
  // until ctest's timeout; how soon it stops is bench_nlp's to measure, not asserted in wall time).
  Segment seg;
  REQUIRE_NOTHROW(seg = solve_lgp(pb, from, l.scene.goal, o, Clock::now() + std::chrono::seconds(3)));
  CHECK_FALSE(seg.success);
  CHECK(seg.cause == FailureCause::kDeadline);
}

TEST_CASE("solve_lgp tree: invalid sectors are an InputError naming the field", "[nlp][lgp][mbts]") {
  const auto l = test::finish(test::open_scene());
  LgpOptions o;
  o.sectors = 0;
  REQUIRE_THROWS_WITH(solve_lgp(l.problem(), {l.scene.agent_start, l.scene.object.start}, l.scene.goal, o,
                                Clock::now()),
                      Catch::Contains("sectors"));
}

}  // namespace regrasp
