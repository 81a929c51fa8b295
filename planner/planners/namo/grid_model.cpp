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
  const int nx = std::max(1, static_cast<int>(std::floor(bounds.size().x() / cell)) + 1);
  const int ny = std::max(1, static_cast<int>(std::floor(bounds.size().y() / cell)) + 1);
  const size_t n = static_cast<size_t>(nx) * static_cast<size_t>(ny);
  auto point = [&](size_t c) -> Vec2 { return bounds.lo + cell * Vec2(static_cast<double>(c % nx), static_cast<double>(c / nx)); };
  // Queried once per grid point (object) and per point and grasp (agent), only where the flood gets.
  std::vector<std::int8_t> object_free(n, -1), agent_free(4 * n, -1);
  auto carry_free = [&](size_t c, size_t k) {
    std::int8_t& o = object_free[c];
    if (o < 0) o = world.object_free(point(c), opt_.clearance_m);
    if (!o) return false;
    std::int8_t& a = agent_free[k * n + c];
    if (a < 0) {
      const Vec2 p = point(c) + gs[k];
      a = agent_box.contains(p) && world.agent_free(p, opt_.clearance_m);
    }
    return a != 0;
  };
  // Breadth-first over (grid point, grasp) from the point nearest `from` at each grasp in the
  // agent's region: the carries in order of grid distance, stopped at max_places places.
  std::vector<int> steps(4 * n, -1);
  std::vector<size_t> queue;
  const double fi = (from.x() - bounds.lo.x()) / cell, fj = (from.y() - bounds.lo.y()) / cell;
  for (size_t k = 0; k < gs.size(); ++k) {
    if (!region->second[4 * static_cast<size_t>(movable) + k]) continue;
    long best = -1;
    double best_d = 1e18;
    for (int j = static_cast<int>(std::lround(fj)) - 2; j <= static_cast<int>(std::lround(fj)) + 2; ++j)
      for (int i = static_cast<int>(std::lround(fi)) - 2; i <= static_cast<int>(std::lround(fi)) + 2; ++i) {
        if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
        const size_t c = static_cast<size_t>(j) * nx + static_cast<size_t>(i);
        const double d = (i - fi) * (i - fi) + (j - fj) * (j - fj);
        if (d < best_d && carry_free(c, k)) best = static_cast<long>(c), best_d = d;
      }
    if (best < 0) continue;
    steps[k * n + static_cast<size_t>(best)] = 0;
    queue.push_back(k * n + static_cast<size_t>(best));
  }
  std::vector<Move> out;
  const double spacing = opt_.place_spacing_m;
  for (size_t q = 0; q < queue.size() && static_cast<int>(out.size()) < opt_.max_places; ++q) {
    const size_t k = queue[q] / n, c = queue[q] % n;
    const int i = static_cast<int>(c % nx), j = static_cast<int>(c / nx);
    const int nb[4][2] = {{i + 1, j}, {i - 1, j}, {i, j + 1}, {i, j - 1}};
    for (const auto& v : nb) {
      if (v[0] < 0 || v[1] < 0 || v[0] >= nx || v[1] >= ny) continue;
      const size_t d = static_cast<size_t>(v[1]) * nx + static_cast<size_t>(v[0]);
      if (steps[k * n + d] >= 0 || !carry_free(d, k)) continue;
      steps[k * n + d] = steps[queue[q]] + 1;
      queue.push_back(k * n + d);
    }
    if (steps[queue[q]] == 0) continue;
    const Vec2 p = point(c);
    auto near = [&](const Vec2& o, double r) { return (o - p).norm() < r; };
    if (std::any_of(out.begin(), out.end(), [&](const Move& o) { return near(o.to, spacing); })) continue;
    if (std::any_of(avoided_.begin(), avoided_.end(),
                    [&](const auto& a) { return a.first == movable && near(a.second, 0.5 * spacing); }))
      continue;
    if (!world.object_free(p, opt_.parking_clearance_m) || !keep_out->object_free(p, opt_.off_route_m)) continue;
    out.push_back(Move{movable, p, p + gs[k], steps[queue[q]] * cell});
  }
  return out;
}

}  // namespace regrasp::namo
