// The NAMO search's grid abstraction of a Scene (grid_model.h).
#include "planners/namo/grid_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "collision/collision_world.h"
#include "core/scene_check.h"
#include "planners/blockers.h"
#include "planners/escape.h"
#include "planners/object_reachability.h"
#include "planners/route_samples.h"

namespace regrasp::namo {
namespace {

std::vector<long long> places_key(const State& s) {
  std::vector<long long> k;
  for (const Vec2& p : s.p_WM) {
    k.push_back(std::llround(p.x() * 1000.0));
    k.push_back(std::llround(p.y() * 1000.0));
  }
  return k;
}

/// The plan from its first transfer on (the walk to it dropped).
Plan without_first_walk(const Plan& plan) {
  Plan out;
  bool started = false;
  for (const Phase& ph : plan.phases) {
    started = started || ph.kind == PhaseKind::kTransfer;
    if (started) out.phases.push_back(ph);
  }
  return out;
}

}  // namespace

GridModel::GridModel(const Scene& scene, const Arrangement& at, const Plan& route, std::set<int> fixed,
                     const GridModelOptions& options)
    : scene_(scene), p_WO_(at.p_WO), route_(without_first_walk(route)), fixed_(std::move(fixed)), opt_(options) {}

GridModel::~GridModel() = default;

Arrangement GridModel::arrangement(const State& s) const { return Arrangement{p_WO_, s.p_WM}; }

std::vector<Vec2> GridModel::grasps(int i) const {
  const MovableObject& m = scene_.movables[static_cast<size_t>(i)];
  const Rect box = detail::bounding_box(footprint(m.shape, Pose2{}));
  const double reach = scene_.agent.radius + opt_.clearance_m;
  auto cells = [&](double d) { return std::ceil(d / opt_.cell_m) * opt_.cell_m; };
  return {Vec2(cells(box.hi.x() + reach), 0.0), Vec2(-cells(reach - box.lo.x()), 0.0), Vec2(0.0, cells(box.hi.y() + reach)),
          Vec2(0.0, -cells(reach - box.lo.y()))};
}

Facts GridModel::facts(const State& s) {
  Facts f;
  const Arrangement at = arrangement(s);
  f.blocking = blockers_of(scene_, scene_.object.name, at, route_, opt_.contact_margin_m, opt_.route_sample_m);
  std::sort(f.blocking.begin(), f.blocking.end());
  std::vector<Vec2> points;
  for (size_t i = 0; i < scene_.movables.size(); ++i)
    for (const Vec2& g : grasps(static_cast<int>(i))) points.push_back(s.p_WM[i] + g);
  EscapeOptions eo;
  eo.cell_m = opt_.cell_m;
  eo.clearance_m = opt_.clearance_m;
  std::vector<std::uint8_t> in;
  const std::vector<double> reach = agent_reach(scene_, at, s.p_WA, eo, points, in);
  f.target_reached = std::isfinite(reach[0]);
  for (size_t i = 0; i < scene_.movables.size(); ++i) {
    if (fixed_.count(static_cast<int>(i)) || !std::isfinite(reach[1 + i])) continue;
    if (std::any_of(in.begin() + static_cast<long>(4 * i), in.begin() + static_cast<long>(4 * i + 4),
                    [](std::uint8_t b) { return b != 0; }))
      f.movers.push_back(static_cast<int>(i));
  }
  in_region_[places_key(s)] = std::move(in);
  return f;
}

std::vector<Move> GridModel::moves(const State& s, int movable) {
  const auto region = in_region_.find(places_key(s));
  if (region == in_region_.end()) return {};
  const MovableObject& m = scene_.movables[static_cast<size_t>(movable)];
  const Arrangement at = arrangement(s);
  const CollisionWorld world = resting_world(scene_, m.name, at);
  auto& keep_out = keep_out_[movable];
  if (!keep_out)
    keep_out = std::make_unique<CollisionWorld>(
        detail::swept_scene(scene_, m.name, at, {{&route_, scene_.object.name}}, 2.0 * opt_.route_sample_m));
  const Rect bounds = scene_.movable_center_bounds(m);
  const Rect agent_box = scene_.agent_center_bounds();
  const double cell = opt_.cell_m;
  const Vec2 from = s.p_WM[static_cast<size_t>(movable)];
  const std::vector<Vec2> gs = grasps(movable);
  // Where the movable keeps clearance on the grid (one query per point), then per grasp the agent too.
  std::map<std::pair<long long, long long>, bool> object_free, agent_free;
  auto lattice = [&](const Vec2& p) {
    return std::make_pair(std::llround((p.x() - bounds.lo.x()) / cell), std::llround((p.y() - bounds.lo.y()) / cell));
  };
  auto memo = [](auto& table, const auto& key, auto query) {
    const auto it = table.find(key);
    if (it != table.end()) return it->second;
    return table[key] = query();
  };
  // Best carry per grid point.
  std::map<int, Move> best;
  for (size_t k = 0; k < gs.size(); ++k) {
    if (!region->second[4 * static_cast<size_t>(movable) + k]) continue;
    const Vec2 g = gs[k];
    ObjectReachability carry(bounds, cell, [&](const Vec2& p) {
      const Vec2 a = p + g;
      return agent_box.contains(a) &&
             memo(object_free, lattice(p), [&] { return world.object_free(p, opt_.clearance_m); }) &&
             memo(agent_free, lattice(a), [&] { return world.agent_free(a, opt_.clearance_m); });
    });
    if (carry.component(from) < 0) continue;
    carry.distances_to(Rect{from - Vec2(1.01 * cell, 1.01 * cell), from + Vec2(1.01 * cell, 1.01 * cell)});
    for (int idx = 0; idx < carry.points(); ++idx) {
      if (!carry.free_at(idx)) continue;
      const Vec2 p = carry.point(idx);
      const double d = carry.distance_to_goal(p);
      if (!std::isfinite(d) || d <= 0.0) continue;
      auto [it, fresh] = best.emplace(idx, Move{movable, p, p + g, d});
      if (!fresh && d < it->second.cost_m) it->second = Move{movable, p, p + g, d};
    }
  }
  std::vector<Move> candidates;
  for (const auto& [idx, mv] : best) candidates.push_back(mv);
  std::stable_sort(candidates.begin(), candidates.end(), [](const Move& a, const Move& b) { return a.cost_m < b.cost_m; });
  std::vector<Move> out;
  const double spacing = opt_.place_spacing_m;
  for (const Move& c : candidates) {
    if (static_cast<int>(out.size()) >= opt_.max_places) break;
    auto near = [&](const Vec2& q, double r) { return (q - c.to).norm() < r; };
    if (std::any_of(out.begin(), out.end(), [&](const Move& o) { return near(o.to, spacing); })) continue;
    if (std::any_of(avoided_.begin(), avoided_.end(),
                    [&](const auto& a) { return a.first == movable && near(a.second, 0.5 * spacing); }))
      continue;
    if (!world.object_free(c.to, opt_.parking_clearance_m) || !keep_out->object_free(c.to, opt_.off_route_m)) continue;
    out.push_back(c);
  }
  return out;
}

}  // namespace regrasp::namo
