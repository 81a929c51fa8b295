// Parking places off a route, and the order blockers are cleared in (blocker_search.h).
#include "planners/blockers/blocker_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "collision/collision_world.h"
#include "core/scene_check.h"
#include "planners/object_reachability.h"
#include "planners/route_samples.h"

namespace regrasp::blockers_detail {

using detail::movable_index;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

bool BlockerSearch::clear(std::vector<int> pending, const Plan& route, const std::string& moved, int depth,
                          const std::set<std::string>& pinned) {
  bool any = false;
  std::set<int> failed;  // tried since the last blocker moved
  routes_.emplace_back(&route, moved);
  struct Pop {
    std::vector<std::pair<const Plan*, std::string>>& r;
    ~Pop() { r.pop_back(); }
  } pop{routes_};
  while (!pending.empty()) {
    if (termination_.reached(stats_.nlp_solves)) return any;
    std::vector<int> order;
    for (int b : pending)
      if (!failed.count(b)) order.push_back(b);
    if (order.empty()) break;
    if (opt_.grid_reasoning) {
      const std::vector<double> d = agent_reach(scene_, state_.at, state_.p_WA, reach_options());
      std::stable_sort(order.begin(), order.end(), [&](int a, int c) { return d[1 + a] < d[1 + c]; });
      trace("grid", "next blocker " + scene_.movables[static_cast<size_t>(order.front())].name +
                        (std::isfinite(d[1 + order.front()]) ? " (" + std::to_string(d[1 + order.front()]).substr(0, 4) + " m walk)"
                                                             : " (not reached on the grid)"));
    }
    const int b = order.front();
    if (park(b, route, moved, depth, pinned)) {
      pending.erase(std::find(pending.begin(), pending.end(), b));
      failed.clear();
      any = true;
    } else {
      failed.insert(b);
    }
  }
  return any;
}

EscapeOptions BlockerSearch::reach_options() const {
  EscapeOptions o;
  o.cell_m = opt_.reach_cell_m;
  o.clearance_m = opt_.reach_clearance_m;
  return o;
}

bool BlockerSearch::keeps_way(int b, const Vec2& p, const std::string& moved) const {
  Arrangement at = state_.at;
  at.p_WM[static_cast<size_t>(b)] = p;
  const MovableObject& m = scene_.movables[static_cast<size_t>(b)];
  const int target = moved == scene_.object.name ? 0 : 1 + movable_index(scene_, moved);
  const CollisionWorld world = resting_world(scene_, moved, at);
  const Rect half = detail::bounding_box(footprint(m.shape, Pose2{}));
  const double reach = scene_.agent.radius + 0.02;
  bool any = false;
  for (const Vec2& side : {Vec2(half.hi.x() + reach, 0.0), Vec2(half.lo.x() - reach, 0.0), Vec2(0.0, half.hi.y() + reach),
                           Vec2(0.0, half.lo.y() - reach)}) {
    const Vec2 a = p + side;
    if (!scene_.agent_center_bounds().contains(a) || !world.agent_free(a, 0.005)) continue;
    // The carry may end on any free side (the grasp is the planner's): each must lead out.
    if (!std::isfinite(agent_reach(scene_, at, a, reach_options())[static_cast<size_t>(target)])) return false;
    any = true;
  }
  return any;
}

bool BlockerSearch::park(int b, const Plan& route, const std::string& moved, int depth, const std::set<std::string>& pinned) {
  const MovableObject& m = scene_.movables[static_cast<size_t>(b)];
  const std::vector<Vec2> places = parking_places(b, route, moved, pinned);
  if (places.empty()) trace("park", m.name + ": no parking place off the route");
  const double h = 0.5 * opt_.parking_goal_m;
  for (const Vec2& p : places) {
    char line[160];
    std::snprintf(line, sizeof line, "%s from (%.2f, %.2f) to (%.2f, %.2f)", m.name.c_str(),
                  state_.at.p_WM[static_cast<size_t>(b)].x(), state_.at.p_WM[static_cast<size_t>(b)].y(), p.x(), p.y());
    const bool ok = move(m.name, Rect{p - Vec2(h, h), p + Vec2(h, h)}, depth, pinned);
    trace("park", std::string(line) + (ok ? ": moved" : ": failed (" + last_message_ + ")"));
    if (ok) return true;
    if (termination_.reached(stats_.nlp_solves)) break;
  }
  return false;
}

Scene BlockerSearch::swept_scene(const std::string& name, const std::vector<std::pair<const Plan*, std::string>>& routes) const {
  return detail::swept_scene(scene_, name, state_.at, routes, 2.0 * opt_.route_sample_m);
}

std::vector<Vec2> BlockerSearch::parking_places(int b, const Plan& route, const std::string& moved,
                                                const std::set<std::string>& pinned) const {
  const MovableObject& m = scene_.movables[static_cast<size_t>(b)];
  const CollisionWorld resting = resting_world(scene_, m.name, state_.at);
  const Scene walls_scene = subscene(m.name, scene_.goal, true, pinned);  // walls and pinned movables
  const CollisionWorld walls(walls_scene);
  const CollisionWorld keep_out(swept_scene(m.name, {{&route, moved}}));
  // The routes being cleared further up (with grid_reasoning): a place off them comes first, so
  // that a blocker of two routes is not parked on the outer one and moved again.
  std::vector<std::pair<const Plan*, std::string>> outer;
  if (opt_.grid_reasoning)
    for (const auto& r : routes_)
      if (r.first != &route) outer.push_back(r);
  const CollisionWorld keep_out_outer(swept_scene(m.name, outer));
  const double off_route = opt_.parking_clearance_m + std::sqrt(2.0) * 0.5 * opt_.parking_goal_m;
  const Rect bounds = scene_.movable_center_bounds(m).shrunk(0.5 * opt_.parking_goal_m);
  const Vec2 from = state_.at.p_WM[static_cast<size_t>(b)];
  // Grid distance from where b rests, among the walls and the pinned movables only.
  const double step = opt_.parking_step_m;
  ObjectReachability reach(walls, step);
  reach.distances_to(Rect{from - Vec2(step, step), from + Vec2(step, step)});

  // With grid_reasoning also among every movable as it rests: a place b slides to without moving
  // another comes first (a far box of a row is parked on the side the others were cleared to,
  // not behind the boxes still in the row, which would move the parked ones again).
  std::optional<ObjectReachability> among;
  if (opt_.grid_reasoning) {
    among.emplace(resting, step);
    among->distances_to(Rect{from - Vec2(step, step), from + Vec2(step, step)});
  }
  std::vector<std::pair<double, Vec2>> reached, straight, reached_among;
  for (double y = bounds.lo.y(); y <= bounds.hi.y(); y += step)
    for (double x = bounds.lo.x(); x <= bounds.hi.x(); x += step) {
      const Vec2 p(x, y);
      if (!resting.object_free(p, opt_.parking_clearance_m) || !keep_out.object_free(p, off_route)) continue;
      straight.emplace_back((p - from).norm(), p);
      const double d = reach.distance_to_goal(p);
      if (!std::isfinite(d)) continue;
      const double d_among = among ? among->distance_to_goal(p) : kInf;
      (std::isfinite(d_among) ? reached_among : reached).emplace_back(std::isfinite(d_among) ? d_among : d, p);
    }
  auto nearest_first = [](const auto& a, const auto& c) { return a.first < c.first; };
  std::stable_sort(reached_among.begin(), reached_among.end(), nearest_first);
  std::stable_sort(reached.begin(), reached.end(), nearest_first);
  reached.insert(reached.begin(), reached_among.begin(), reached_among.end());
  if (!outer.empty())
    std::stable_partition(reached.begin(), reached.end(),
                          [&](const auto& c) { return keep_out_outer.object_free(c.second, off_route); });
  std::vector<std::pair<double, Vec2>>& free = reached.empty() ? straight : reached;
  if (reached.empty()) std::stable_sort(free.begin(), free.end(), nearest_first);
  std::vector<Vec2> out, cut_off;
  const int examined = opt_.grid_reasoning ? std::max(opt_.parking_examined, opt_.parking_candidates)
                                           : opt_.parking_candidates;
  for (const auto& [d, p] : free) {
    if (static_cast<int>(out.size()) >= opt_.parking_candidates ||
        static_cast<int>(out.size() + cut_off.size()) >= examined)
      break;
    auto apart = [&](const Vec2& q) { return (q - p).norm() >= opt_.parking_spacing_m; };
    if (!std::all_of(out.begin(), out.end(), apart) || !std::all_of(cut_off.begin(), cut_off.end(), apart)) continue;
    (!opt_.grid_reasoning || keeps_way(b, p, moved) ? out : cut_off).push_back(p);
  }
  if (!cut_off.empty())
    trace("grid", m.name + ": " + std::to_string(cut_off.size()) + " parking place(s) cut the agent off from " + moved +
                      (out.empty() ? "; trying them anyway (no other)" : ""));
  if (out.empty()) out = cut_off;  // no proof (a grid), so not a reason to give up
  return out;
}

std::vector<int> BlockerSearch::route_blockers(const std::string& name, const Plan& route, const std::set<std::string>& keep) const {
  std::vector<int> out;
  for (int i : blockers_of(scene_, name, state_.at, route, opt_.contact_margin_m, opt_.route_sample_m,
                           opt_.grid_reasoning))
    if (!keep.count(scene_.movables[static_cast<size_t>(i)].name)) out.push_back(i);
  return out;
}

std::string BlockerSearch::names(const std::vector<int>& indices) const {
  std::string s;
  for (int i : indices) s += (s.empty() ? "" : ", ") + scene_.movables[static_cast<size_t>(i)].name;
  return s.empty() ? "nothing" : s;
}

}  // namespace regrasp::blockers_detail
