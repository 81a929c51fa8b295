// Several targets: each planned in turn among the others (goals.h).
#include "planners/goals.h"

#include <algorithm>
#include <map>

#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "planners/object_reachability.h"
#include "planners/planner_util.h"

namespace regrasp {
namespace {

using detail::Clock;
using detail::seconds_since;

constexpr double kReachCellM = 0.05;  ///< grid of goal_parts()' distances (m), the map's first voxel

/// Where each movable (by name) rests.
using Places = std::map<std::string, Vec2>;

Places places_of(const Scene& scene, const Arrangement& at) {
  Places p{{scene.object.name, at.p_WO}};
  for (std::size_t i = 0; i < scene.movables.size(); ++i) p[scene.movables[i].name] = at.p_WM[i];
  return p;
}

Arrangement arrangement_of(const Scene& scene, const Places& p) {
  Arrangement a;
  a.p_WO = p.at(scene.object.name);
  for (const auto& m : scene.movables) a.p_WM.push_back(p.at(m.name));
  return a;
}

/// The one-target scene of moving `target` into `region`, every other movable a movable resting
/// where `p` puts it (those in `fixed`: static obstacles there), the agent at p_WA.
Scene target_scene(const Scene& scene, const std::string& target, const Rect& region, const Places& p,
                   const Vec2& p_WA, const std::vector<std::string>& fixed) {
  Scene s = scene;
  s.goals.clear();
  s.movables.clear();
  s.agent_start = p_WA;
  s.goal = region;
  std::vector<MovableObject> all{scene.object};
  all.insert(all.end(), scene.movables.begin(), scene.movables.end());
  for (MovableObject m : all) {
    m.start = p.at(m.name);
    if (m.name == target) s.object = m;
    else if (std::find(fixed.begin(), fixed.end(), m.name) != fixed.end())
      s.obstacles.push_back(Obstacle{m.shape, Pose2{m.start.x(), m.start.y(), 0.0}, m.name});
    else s.movables.push_back(m);
  }
  return s;
}

/// Where to aim target `t` at a goal that other targets still have to reach too (`shared`): its far
/// quarter, then its far half, its near half, the whole goal, far and near by the object's grid
/// distance round the static obstacles from where it rests, so that a shared goal fills from its far
/// end (the planners place at the part's cell nearest the object). Not shared: the goal alone.
std::vector<Rect> goal_parts(const Scene& sub, const Rect& region, bool shared) {
  if (!shared) return {region};
  const bool along_x = region.size().x() >= region.size().y();
  // The slice [f0, f1] (fractions of the long side from its low end).
  auto slice = [&](double f0, double f1) {
    Rect r = region;
    const int k = along_x ? 0 : 1;
    r.lo[k] = region.lo[k] + f0 * region.size()[k];
    r.hi[k] = region.lo[k] + f1 * region.size()[k];
    return r;
  };
  Scene alone = sub;
  alone.movables.clear();
  alone.obstacles.erase(std::remove_if(alone.obstacles.begin(), alone.obstacles.end(),
                                       [](const Obstacle& o) { return !o.movable.empty(); }),
                        alone.obstacles.end());
  const CollisionWorld world(alone);
  ObjectReachability reach(world, kReachCellM);
  const Vec2 at = sub.object.start;
  reach.distances_to(Rect{at - Vec2(kReachCellM, kReachCellM), at + Vec2(kReachCellM, kReachCellM)});
  const bool high_far = reach.distance_to_goal(slice(0.5, 1.0).center()) >= reach.distance_to_goal(slice(0.0, 0.5).center());
  if (high_far) return {slice(0.75, 1.0), slice(0.5, 1.0), slice(0.0, 0.5), region};
  return {slice(0.0, 0.25), slice(0.0, 0.5), slice(0.5, 1.0), region};
}

bool overlap(const Rect& a, const Rect& b) {
  return a.lo.x() < b.hi.x() && b.lo.x() < a.hi.x() && a.lo.y() < b.hi.y() && b.lo.y() < a.hi.y();
}

void add_stats(PlanStats& into, const PlanStats& s) {
  into.map_s += s.map_s;
  into.nlp_solves += s.nlp_solves;
  into.nodes_expanded += s.nodes_expanded;
  into.configurations += s.configurations;
  if (into.min_regrasps < 0) into.min_regrasps = s.min_regrasps;
  for (std::size_t i = 0; i < into.failures.size(); ++i) into.failures[i] += s.failures[i];
}

/// One order tried from the start (the file comment of goals.h). Returns true iff every goal is met.
struct OrderRun final {
  Plan plan;
  Places at;
  Vec2 p_WA{0.0, 0.0};
  std::vector<std::string> planned, moved;
  PlanResult last;          ///< the last target's result (the failure, when failed)
  std::string failed;       ///< the target that failed, empty if none
};

}  // namespace

std::vector<std::string> unmet_goals(const Scene& scene, const Arrangement& at) {
  const Places p = places_of(scene, at);
  std::vector<std::string> out;
  for (const Goal& g : scene.targets())
    if (!g.region.contains(p.at(g.object))) out.push_back(g.object);
  return out;
}

GoalsPlanResult plan_goals(const Scene& scene, const std::string& method, const PlannerOptions& options,
                           const Termination& termination, const BlockerOptions& blockers, const GoalsOptions& goals) {
  const std::vector<Goal> targets = scene.targets();
  GoalsPlanResult out;
  if (targets.size() == 1) {
    BlockerPlanResult r = plan_with_blockers(scene, method, options, termination, blockers);
    out.result = std::move(r.result);
    out.moved = std::move(r.moved);
    out.final_arrangement = std::move(r.final_arrangement);
    out.order = {scene.object.name};
    out.orders_tried = 1;
    out.solves = r.solves;
    return out;
  }
  const auto t0 = Clock::now();
  std::map<std::string, Rect> region;
  std::vector<std::string> order;
  for (const Goal& g : targets) {
    region[g.object] = g.region;
    order.push_back(g.object);
  }
  PlanStats stats;
  std::vector<std::vector<std::string>> tried;
  OrderRun run;
  bool solved = false;
  for (int k = 0; k < std::max(1, goals.max_orders) && !termination.reached(stats.nlp_solves); ++k) {
    if (std::find(tried.begin(), tried.end(), order) != tried.end()) break;  // nothing new to try
    tried.push_back(order);
    ++out.orders_tried;
    run = OrderRun{};
    run.at = places_of(scene, scene.start_arrangement());
    run.p_WA = scene.agent_start;
    std::vector<std::string> queue = order;
    int replacements = 0;
    for (std::size_t q = 0; q < queue.size() && run.failed.empty(); ++q) {
      const std::string t = queue[q];
      if (region.at(t).contains(run.at.at(t))) continue;  // already in its goal
      // The targets in their goals stay there as obstacles, and a goal that targets still to come
      // share is aimed at in parts (goal_parts()); if all that fails, the whole goal with the
      // placed targets movable too (re-placed after).
      std::vector<std::string> placed;
      bool shared = false;
      for (const auto& [u, box] : region) {
        if (u == t) continue;
        if (box.contains(run.at.at(u))) placed.push_back(u);
        else if (overlap(box, region.at(t))) shared = true;
      }
      const double left = std::chrono::duration<double>(termination.deadline - Clock::now()).count();
      const double budget = std::max(left / static_cast<double>(queue.size() - q), 1e-3);
      const Scene first = target_scene(scene, t, region.at(t), run.at, run.p_WA, placed);
      std::vector<std::pair<Rect, bool>> attempts;  // (goal, placed targets fixed)
      for (const Rect& part : goal_parts(first, region.at(t), shared)) attempts.emplace_back(part, true);
      if (!placed.empty() || attempts.size() > 1) attempts.emplace_back(region.at(t), false);
      Scene sub;
      BlockerPlanResult r;
      const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(budget));
      for (std::size_t i = 0; i < attempts.size(); ++i) {
        const auto& [goal, fixed] = attempts[i];
        sub = target_scene(scene, t, goal, run.at, run.p_WA, fixed ? placed : std::vector<std::string>{});
        const double rest = std::chrono::duration<double>(until - Clock::now()).count();
        Termination share = termination;
        share.deadline = std::min(termination.deadline,
                                  Termination::after(std::max(i + 1 == attempts.size() ? rest : 0.5 * rest, 1e-3)).deadline);
        r = plan_with_blockers(sub, method, options, share, blockers);
        add_stats(stats, r.result.stats);
        out.solves += r.solves;
        if (r.result.solved()) break;
      }
      run.last = r.result;
      if (!r.result.solved()) {
        run.failed = t;
        break;
      }
      // Append the target's plan (times from 0) after what is planned so far.
      append_phases(run.plan, r.result.plan.phases, t);
      if (!run.plan.phases.empty()) {
        const Waypoint& w = run.plan.phases.back().path.back();
        run.p_WA = Vec2(w.x, w.y);
      }
      for (const auto& [u, at] : places_of(sub, r.final_arrangement)) run.at[u] = at;
      run.planned.push_back(t);
      run.moved.insert(run.moved.end(), r.moved.begin(), r.moved.end());
      // Targets placed before and moved out of their goals since (as blockers) are placed again.
      for (const std::string& u : run.planned)
        if (!region.at(u).contains(run.at.at(u)) &&
            std::find(queue.begin() + static_cast<std::ptrdiff_t>(q) + 1, queue.end(), u) == queue.end()) {
          if (replacements >= goals.max_replacements) {
            run.failed = u;
            run.last.status = PlanStatus::kExhausted;
            run.last.message = "'" + u + "' was moved out of its goal again after " + std::to_string(replacements) +
                               " re-placements";
            break;
          }
          ++replacements;
          queue.push_back(u);
        }
    }
    if (run.failed.empty()) {
      solved = true;
      break;
    }
    // The next order plans the target that failed first.
    std::vector<std::string> next{run.failed};
    for (const auto& t : order)
      if (t != run.failed) next.push_back(t);
    order = next;
  }
  PlanResult& r = out.result;
  r.stats = stats;
  r.stats.total_s = seconds_since(t0);
  r.stats.refine_s = r.stats.total_s - r.stats.map_s;
  out.final_arrangement = arrangement_of(scene, solved ? run.at : places_of(scene, scene.start_arrangement()));
  if (solved) {
    r.status = PlanStatus::kSolved;
    r.plan = run.plan;
    r.stats.regrasps = r.plan.regrasps();
    r.message = "solved " + std::to_string(targets.size()) + " goals (order " + std::to_string(out.orders_tried) + ")";
    out.order = run.planned;
    out.moved = run.moved;
  } else {
    r.status = termination.reached(stats.nlp_solves) && run.last.status != PlanStatus::kInfeasible
                   ? PlanStatus::kTimeout
                   : run.last.status;
    if (r.status == PlanStatus::kSolved || r.status == PlanStatus::kError) r.status = PlanStatus::kExhausted;
    r.message = "no order of the " + std::to_string(targets.size()) + " goals found (" +
                std::to_string(out.orders_tried) + " tried); last: '" + run.failed + "': " + run.last.message;
  }
  return out;
}

GoalsPlanResult plan_scene(const Scene& scene, const std::string& method, const PlannerOptions& options,
                           const Termination& termination, const BlockerOptions& blockers, bool fixed_movables) {
  if (!scene.movables.empty() && !fixed_movables) return plan_goals(scene, method, options, termination, blockers);
  const Scene alone = movables_as_obstacles(scene);
  const CollisionWorld world(alone);
  const Esdf esdf(alone, options.esdf_voxel_m);
  GoalsPlanResult out;
  out.result = make_planner(method, options)->solve(Problem{&alone, &world, &esdf}, termination);
  return out;
}

}  // namespace regrasp
