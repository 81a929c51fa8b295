// Cross-check (issue 6): on the named scenes, the planner's plan and perturbed versions of it are judged
// twice, by an independent geometric check (CollisionWorld, densified paths, planar footprints) and by
// the physics replay. Wherever the geometry is clear-cut the two must agree; a disagreement is a bug in
// one of them.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "budget.h"
#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "core/scene.h"
#include "planners/planner.h"
#include "sim/replay.h"

using namespace regrasp;

namespace {

/// What the plan does geometrically (m): worst penetrations along densified paths (5 mm steps).
struct GeoVerdict {
  double penetration = 0.0;  ///< agent or carried object into a static obstacle
  double pushing = 0.0;      ///< agent into the resting object during a transit
  double touch = 0.0;        ///< largest agent-object distance at a grasp
  double grasp_offset = 0.0; ///< largest |start - grasp - resting object| at a grasp
  double bounds = 0.0;       ///< agent or object centre outside its centre bounds
  double goal_margin = 0.0;  ///< signed depth of the final object centre inside the goal (< 0 outside)
};

double outside(const Rect& r, const Vec2& p) {
  return std::hypot(std::max({r.lo.x() - p.x(), p.x() - r.hi.x(), 0.0}),
                    std::max({r.lo.y() - p.y(), p.y() - r.hi.y(), 0.0}));
}

GeoVerdict geometric_check(const Scene& scene, const CollisionWorld& world, const Plan& plan) {
  GeoVerdict g;
  Vec2 rest = scene.object.start;
  const Rect agent_box = scene.agent_center_bounds(), object_box = scene.object_center_bounds();
  for (const Phase& ph : plan.phases) {
    const bool carry = ph.kind == PhaseKind::kTransfer;
    const Vec2 p0{ph.path.front().x, ph.path.front().y};
    if (carry) {
      g.touch = std::max(g.touch, world.agent_object(p0, rest).distance);
      g.grasp_offset = std::max(g.grasp_offset, (p0 - *ph.grasp - rest).norm());
    }
    auto visit = [&](const Vec2& p_WA) {
      g.penetration = std::max(g.penetration, -world.agent_nearest(p_WA, 0.05).distance);
      g.bounds = std::max(g.bounds, outside(agent_box, p_WA));
      if (carry) {
        const Vec2 p_WO = p_WA - *ph.grasp;
        g.penetration = std::max(g.penetration, -world.object_nearest(p_WO, 0.05).distance);
        g.bounds = std::max(g.bounds, outside(object_box, p_WO));
      } else {
        g.pushing = std::max(g.pushing, -world.agent_object(p_WA, rest).distance);
      }
    };
    visit(p0);
    for (std::size_t i = 1; i < ph.path.size(); ++i) {
      const Vec2 a{ph.path[i - 1].x, ph.path[i - 1].y}, b{ph.path[i].x, ph.path[i].y};
      const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.005)));
      for (int k = 1; k <= n; ++k) visit(a + (b - a) * (static_cast<double>(k) / n));
    }
    if (carry) rest = Vec2(ph.path.back().x, ph.path.back().y) - *ph.grasp;
  }
  const Rect& goal = scene.goal;
  g.goal_margin = std::min({rest.x() - goal.lo.x(), goal.hi.x() - rest.x(), rest.y() - goal.lo.y(),
                            goal.hi.y() - rest.y()});
  return g;
}

/// Clear-cut geometric judgements: 2 mm (penetration) or more within the replay's tolerances, or 1 cm beyond them.
bool clearly_valid(const GeoVerdict& g) {
  return g.penetration < 0.003 && g.pushing < 0.001 && g.touch < 0.003 && g.grasp_offset < 0.005 &&
         g.bounds == 0.0 && g.goal_margin > 0.005;
}
bool clearly_invalid(const GeoVerdict& g) {
  return g.penetration > 0.01 || g.pushing > 0.01 || g.touch > 0.015 || g.bounds > 0.015 || g.goal_margin < -0.01;
}

/// Lateral bump of `amplitude` (m) on every transit and transfer path, zero at the phase ends.
Plan bumped(const Plan& plan, double amplitude) {
  Plan out = plan;
  for (Phase& ph : out.phases) {
    const double t0 = ph.path.front().t, t1 = ph.path.back().t;
    const Vec2 d = Vec2(ph.path.back().x - ph.path.front().x, ph.path.back().y - ph.path.front().y);
    if (t1 <= t0 || d.norm() < 1e-6) continue;
    const Vec2 side = Vec2(-d.y(), d.x()).normalized();
    for (Waypoint& w : ph.path) {
      const double s = std::sin(std::numbers::pi * (w.t - t0) / (t1 - t0));
      w.x += amplitude * s * side.x();
      w.y += amplitude * s * side.y();
    }
  }
  return out;
}

/// The plan without its last transfer's second half and without anything after it: an early release.
Plan released_early(const Plan& plan) {
  Plan out = plan;
  for (std::size_t k = out.phases.size(); k-- > 0;) {
    if (out.phases[k].kind != PhaseKind::kTransfer) continue;
    out.phases.resize(k + 1);
    auto& path = out.phases[k].path;
    path.resize(std::max<std::size_t>(2, path.size() / 2));
    break;
  }
  return out;
}

}  // namespace

TEST_CASE("the geometric check and the physics replay agree on planned and perturbed plans", "[sim][cross]") {
  int clear_cases = 0, clear_failures = 0;
  for (const char* name : {"cage_small", "cage", "tunnel", "maze1", "maze2", "maze3"}) {
    const Scene scene = load_scene(std::string(REGRASP_SOURCE_DIR) + "/scenes/" + name + ".yaml");
    const CollisionWorld world(scene);
    const Esdf esdf(scene, 0.02);
    const Problem problem{&scene, &world, &esdf};
    PlannerOptions options;
    options.seed = 1;
    Termination until;  // no NLP budget: the wall deadline is only the safety net of budget.h
    until.deadline = test::safety_deadline();
    const PlanResult result = make_planner("rmp", options)->solve(problem, until);
    INFO("scene " << name << ": " << result.message);
    REQUIRE(result.solved());  // all six, so that the totals below cover 24 cases
    const std::pair<const char*, Plan> cases[] = {{"as planned", result.plan},
                                                  {"bumped 0.25 m", bumped(result.plan, 0.25)},
                                                  {"bumped 0.04 m", bumped(result.plan, 0.04)},
                                                  {"released early", released_early(result.plan)}};
    for (const auto& [label, plan] : cases) {
      const GeoVerdict g = geometric_check(scene, world, plan);
      const sim::Verdict v = sim::replay(scene, plan);
      INFO(label << ": geometry pen " << g.penetration << " push " << g.pushing << " touch " << g.touch
                 << " offset " << g.grasp_offset << " bounds " << g.bounds << " goal margin " << g.goal_margin
                 << "\n" << sim::describe(v));
      if (&plan == &cases[0].second) {
        // The optimizer's own tolerances: 4 mm between waypoints (LgpOptions), touch within 2 mm.
        CHECK(g.penetration <= 0.004);
        CHECK(g.touch <= 0.0025);
        CHECK(v.validated);
      }
      if (clearly_valid(g)) {
        ++clear_cases;
        CHECK(v.validated);
      } else if (clearly_invalid(g)) {
        ++clear_cases;
        ++clear_failures;
        CHECK_FALSE(v.validated);
      }
    }
  }
  // The perturbations must produce clear-cut failures, or the test proves nothing.
  CHECK(clear_failures >= 3);
  CHECK(clear_cases >= 9);
}
