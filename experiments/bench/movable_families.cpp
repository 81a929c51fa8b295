/// \file Scene families with movables (see movable_families.h).
#include "bench/movable_families.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "bench/manifest_lines.h"
#include "bench/movable_reference.h"
#include "bench/rng.h"
#include "bench/scene_emit.h"
#include "core/error.h"

namespace regrasp::bench {
namespace {

namespace fs = std::filesystem;

constexpr double kWall = 0.1;     ///< thickness of the generated walls (m)
/// A plug's play per side in its doorway (m): more than the reference's clearance, less than any agent.
constexpr double kPlugGap = 0.03;

double r3(double v) { return std::round(v * 1000.0) / 1000.0; }

WallBox wall(double x0, double y0, double x1, double y1) {
  return {0.5 * (x0 + x1), 0.5 * (y0 + y1), x1 - x0, y1 - y0};
}

MovableSpec rect_movable(const std::string& name, const std::string& kind, double sx, double sy, double x, double y) {
  return {name, kind, {Part{false, 0.0, 0.0, r3(sx), r3(sy)}}, r3(x), r3(y), 0.2};
}
MovableSpec cylinder(const std::string& name, double radius, double x, double y) {
  return {name, "cylinder", {Part{true, 0.0, 0.0, r3(radius), 0.0}}, r3(x), r3(y), 0.2};
}
/// An L of two boxes in the square of side a: the long leg a x t along the bottom, the short leg up the left.
MovableSpec ell(const std::string& name, double a, double t, double x, double y) {
  a = r3(a), t = r3(t);
  return {name, "ell", {Part{false, 0.0, r3(-(a - t) / 2), a, t}, Part{false, r3(-(a - t) / 2), r3(t / 2), t, r3(a - t)}},
          r3(x), r3(y), 0.2};
}

double half_x(const MovableSpec& m) {
  double h = 0.0;
  for (const Part& p : m.parts) h = std::max(h, std::abs(p.cx) + (p.disc ? p.sx : 0.5 * p.sx));
  return h;
}
double half_y(const MovableSpec& m) {
  double h = 0.0;
  for (const Part& p : m.parts) h = std::max(h, std::abs(p.cy) + (p.disc ? p.sx : 0.5 * p.sy));
  return h;
}

/// Gap between the bounding boxes of two movables (m; <= 0 when they overlap).
double box_gap(const MovableSpec& a, const MovableSpec& b) {
  const double gx = std::abs(a.x - b.x) - half_x(a) - half_x(b), gy = std::abs(a.y - b.y) - half_y(a) - half_y(b);
  return std::max(gx, gy);
}

/// A target object: a square box or a cylinder of size (side or diameter) `s`.
MovableSpec target_of(Rng& rng, double s, double x, double y) {
  s = r3(s);
  return rng.coin() ? rect_movable("target", "box", s, s, x, y) : cylinder("target", 0.5 * s, x, y);
}

double draw_radius(const MovableFamilyOptions& o, Rng& rng) {
  return o.agent_radius ? *o.agent_radius : 0.10 + 0.01 * rng.below(16);
}

/// Mirrors the problem in x and/or y about the bounds' centre, then centres the bounds on the origin.
void mirror_and_centre(MovableProblem& p, bool fx, bool fy) {
  const double cx = 0.5 * (p.bounds[0] + p.bounds[2]), cy = 0.5 * (p.bounds[1] + p.bounds[3]);
  auto mx = [&](double x) { return r3(fx ? cx - (x - cx) - cx : x - cx); };
  auto my = [&](double y) { return r3(fy ? cy - (y - cy) - cy : y - cy); };
  for (WallBox& w : p.walls) w.cx = mx(w.cx), w.cy = my(w.cy);
  auto body = [&](MovableSpec& m) {
    m.x = mx(m.x), m.y = my(m.y);
    for (Part& q : m.parts) q.cx = fx ? -q.cx : q.cx, q.cy = fy ? -q.cy : q.cy;
  };
  body(p.target);
  for (MovableSpec& m : p.movables) body(m);
  p.agent_start = {mx(p.agent_start[0]), my(p.agent_start[1])};
  p.goal_center = {mx(p.goal_center[0]), my(p.goal_center[1])};
  const double w = p.bounds[2] - p.bounds[0], h = p.bounds[3] - p.bounds[1];
  p.bounds = {r3(-0.5 * w), r3(-0.5 * h), r3(0.5 * w), r3(0.5 * h)};
}

/// A point in [x0, x1] x [y0, y1] (rounded to mm).
std::array<double, 2> point_in(Rng& rng, double x0, double y0, double x1, double y1) {
  return {r3(rng.uniform(x0, std::max(x0, x1))), r3(rng.uniform(y0, std::max(y0, y1)))};
}

/// The walls of a thin wall x in [x0, x0 + kWall] over y in [0, h] with a doorway [yc - d/2, yc + d/2].
void door_wall(std::vector<WallBox>& w, double x0, double h, double yc, double d) {
  w.push_back(wall(x0, 0.0, x0 + kWall, yc - 0.5 * d));
  w.push_back(wall(x0, yc + 0.5 * d, x0 + kWall, h));
}

/// A thick wall [x0, x0 + t] x [0, h] with a channel of width d at yc holding a chamber (length
/// lc, recess e per side) in its middle: the walls, and the trapped plug that fills the chamber.
MovableSpec trapped_wall(std::vector<WallBox>& w, double x0, double t, double h, double yc, double d,
                         const std::string& name) {
  constexpr double lc = 0.2, e = 0.05, slack = 0.002;
  const double xm = x0 + 0.5 * t, lo = yc - 0.5 * d, hi = yc + 0.5 * d;
  w.push_back(wall(x0, 0.0, x0 + t, lo - e));
  w.push_back(wall(x0, hi + e, x0 + t, h));
  for (const double y : {lo - e, hi}) {
    w.push_back(wall(x0, y, xm - 0.5 * lc, y + e));
    w.push_back(wall(xm + 0.5 * lc, y, x0 + t, y + e));
  }
  return rect_movable(name, "box", lc - 2 * slack, d + 2 * e - 2 * slack, xm, yc);
}

void place_agent_target(MovableProblem& p, Rng& rng, double x0, double y0, double x1, double y1, double s) {
  const double r = p.agent_radius;
  const double m = std::max(r, 0.5 * s) + 0.12;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    const auto t = point_in(rng, x0 + m, y0 + m, x1 - m, y1 - m);
    const auto a = point_in(rng, x0 + r + 0.12, y0 + r + 0.12, x1 - r - 0.12, y1 - r - 0.12);
    if (std::hypot(t[0] - a[0], t[1] - a[1]) < r + 0.75 * s + 0.08) continue;
    p.target = target_of(rng, s, t[0], t[1]);
    p.agent_start = a;
    return;
  }
  throw InputError(p.family + ": no room for the agent and the target (internal)");
}

/// doorways: rooms in a row along x, each doorway (2r + 0.10..0.16 m) plugged by a bar in it or in
/// front of it on either side; the target starts in the first room, the goal is in the last.
void make_doorways(const MovableFamilyOptions& o, Rng& rng, MovableProblem& p, bool trapped) {
  const double r = p.agent_radius;
  const int k = o.count ? *o.count : rng.between(1, 6);
  const double d = r3(2 * r + rng.uniform(0.10, 0.16));
  const double room_w = r3(std::max(1.4, 4 * r + 1.0)), h = r3(std::max(1.8, d + 4 * r + 1.0));
  const int trap = trapped ? rng.below(k) : -1;
  double x = 0.0;
  std::vector<double> room_x0;
  for (int i = 0; i <= k; ++i) {
    room_x0.push_back(x);
    x += room_w;
    if (i == k) break;
    const double yc = r3(rng.uniform(0.3 + 0.5 * d + 0.05, h - 0.3 - 0.5 * d - 0.05));
    const std::string name = "plug" + std::to_string(i + 1);
    if (i == trap) {
      p.movables.push_back(trapped_wall(p.walls, x, 0.34, h, yc, d, name));
      x += 0.34;
      continue;
    }
    door_wall(p.walls, x, h, yc, d);
    const int where = rng.below(3);  // 0 in the doorway, 1 in front on the left, 2 on the right
    if (where == 0)
      p.movables.push_back(rect_movable(name, "bar", kWall, d - 2 * kPlugGap, x + 0.5 * kWall, yc));
    else
      p.movables.push_back(rect_movable(name, "bar", kWall, d + 0.2, where == 1 ? x - 0.05 - kPlugGap : x + kWall + 0.05 + kPlugGap, yc));
    x += kWall;
  }
  p.bounds = {0.0, 0.0, r3(x), h};
  const double s = r3(rng.uniform(0.5, 0.8) * (d - 0.06));
  // Clear of the first doorway by a plug's depth and an agent, where a plug is pulled out.
  place_agent_target(p, rng, room_x0[0] + 0.15, 0.0, room_x0[0] + room_w - 0.3 - 2 * r - 0.15, h, s);
  p.goal_center = point_in(rng, room_x0[k] + 0.45, 0.45, room_x0[k] + room_w - 0.45, h - 0.45);
  p.params = "doors=" + std::to_string(k) + " doorway=" + emit::num(d) + " room=" + emit::num(room_w) + "x" + emit::num(h);
  p.why = trapped ? "plug" + std::to_string(trap + 1) + " fills a chamber of its channel and is wider than the channel "
                    "on both sides (2 mm play): it cannot leave, and nothing passes it"
                  : "each plug can be carried 2r + 0.3 m into a room at least 4r + 1.0 m wide and D + 4r + 1.0 m "
                    "tall and set down beside its doorway; the target (<= D - 0.06 m) passes every doorway "
                    "(D = 2r + 0.10..0.16 m) with the agent behind it";
}

/// corridor: room A (agent, target) and room B (goal) joined by a corridor of width 2r x 1.25..1.5
/// holding n boxes one behind the other, each as wide as the corridor less 2 kPlugGap.
void make_corridor(const MovableFamilyOptions& o, Rng& rng, MovableProblem& p, bool trapped) {
  const double r = p.agent_radius;
  const int n = o.count ? *o.count : rng.between(1, 6);
  const double wc = r3(std::max(2 * r + 0.06, 2 * r * rng.uniform(1.25, 1.5)));
  const double b = r3(wc - 2 * kPlugGap);
  const double wa = r3(std::max(1.6, b + 4 * r + 1.0));
  const double side = std::ceil(0.5 * n) * (b + 0.1) + 2 * r + 0.4;
  const double h = r3(wc + 2 * side), yc = r3(0.5 * h);
  const int trap = trapped ? rng.below(n) : -1;
  double x = wa + r3(rng.uniform(0.1, 0.3));
  std::vector<std::pair<double, double>> chambers;  // x ranges of trapped chambers
  for (int i = 0; i < n; ++i) {
    const std::string name = "box" + std::to_string(i + 1);
    if (i == trap) {
      std::vector<WallBox> ignored;
      p.movables.push_back(trapped_wall(ignored, x - 0.07, 0.34, h, yc, wc, name));
      chambers.push_back({x + 0.5 * 0.34 - 0.07 - 0.1, x + 0.5 * 0.34 - 0.07 + 0.1});
      x += 0.2 + r3(rng.uniform(0.05, 0.25));
      continue;
    }
    p.movables.push_back(rect_movable(name, "box", b, b, x + 0.5 * b, yc));
    x += b + r3(rng.uniform(0.05, 0.25));
  }
  const double x1 = r3(x + 0.1), wb = r3(std::max(1.4, 4 * r + 0.8));
  // The corridor's walls, split round any chamber (recess 5 cm per side).
  double from = wa;
  for (const auto& [c0, c1] : chambers) {
    p.walls.push_back(wall(from, 0.0, c0, yc - 0.5 * wc));
    p.walls.push_back(wall(from, yc + 0.5 * wc, c0, h));
    p.walls.push_back(wall(c0, 0.0, c1, yc - 0.5 * wc - 0.05));
    p.walls.push_back(wall(c0, yc + 0.5 * wc + 0.05, c1, h));
    from = c1;
  }
  p.walls.push_back(wall(from, 0.0, x1, yc - 0.5 * wc));
  p.walls.push_back(wall(from, yc + 0.5 * wc, x1, h));
  p.bounds = {0.0, 0.0, r3(x1 + wb), h};
  const double s = r3(rng.uniform(0.5, 0.8) * (wc - 0.06));
  place_agent_target(p, rng, 0.0, 0.0, wa - b - 2 * r - 0.3, h, s);  // clear of where boxes come out
  p.goal_center = point_in(rng, x1 + 0.45, 0.45, x1 + wb - 0.45, h - 0.45);
  p.params = "boxes=" + std::to_string(n) + " corridor=" + emit::num(wc) + "x" + emit::num(x1 - wa);
  p.why = trapped ? "box" + std::to_string(trap + 1) + " fills a chamber of the corridor and is wider than the "
                    "corridor on both sides (2 mm play): it cannot leave, and nothing passes it"
                  : "the boxes come out nearest first, each pulled straight back into room A (at least b + 4r + 1.0 m "
                    "deep) and set down beside the mouth (room A has ceil(n/2)(b + 0.1) + 2r + 0.4 m above and below "
                    "the corridor); the target (<= W - 0.06 m) passes the corridor (W >= 2r + 0.06 m) with the agent "
                    "behind it";
}

/// shutin: the agent in a closet with a plugged door, in a corner behind two bars, or behind a
/// lid and a door (the pattern of scenes/test/shut_in.yaml, scaled to the agent).
void make_shutin(Rng& rng, MovableProblem& p) {
  const double r = p.agent_radius;
  const double w = r3(std::max(3.0, 14 * r + 0.2)), h = r3(std::max(2.4, 10 * r));
  p.bounds = {0.0, 0.0, w, h};
  const int kind = rng.below(3);
  double free_x0 = 0.0;
  if (kind == 0) {  // closet
    const double a = r3(2 * r + rng.uniform(0.12, 0.3)), d = r3(2 * r + 0.08);
    const double y0 = r3(0.5 * (a - d));
    if (y0 > 0.0) p.walls.push_back(wall(a, 0.0, a + kWall, y0));
    p.walls.push_back(wall(a, y0 + d, a + kWall, a + kWall));
    p.walls.push_back(wall(0.0, a, a, a + kWall));
    p.movables.push_back(rect_movable("door", "bar", kWall, d - 2 * kPlugGap, a + 0.5 * kWall, y0 + 0.5 * d));
    p.agent_start = {r3(0.5 * a), r3(0.5 * a)};
    free_x0 = a + 0.6;
    p.params = "kind=closet closet=" + emit::num(a) + " door=" + emit::num(d);
    p.why = "the agent pushes the door bar out of its doorway (2r + 0.08 m) into the open room (>= 2r + 0.5 m free "
            "beyond it) and walks out";
  } else if (kind == 1) {  // corner
    const double a = r3(2 * r + rng.uniform(0.1, 0.3));
    p.movables.push_back(rect_movable("lid", "bar", a + 0.09, kWall, 0.01 + 0.5 * (a + 0.09), a + 0.05));
    p.movables.push_back(rect_movable("side", "bar", kWall, a - 0.015, a + 0.05, 0.01 + 0.5 * (a - 0.015)));
    p.agent_start = {r3(0.5 * a), r3(0.5 * a)};
    free_x0 = a + 0.6;
    p.params = "kind=corner corner=" + emit::num(a);
    p.why = "the agent pushes the side bar 2r + 0.2 m outwards into the open room and walks out below the lid";
  } else {  // lid and door, scaled from shut_in.yaml (agent 0.15 m)
    const double k = r / 0.15;
    p.walls.push_back(wall(0.0, 0.95 * k, 0.9 * k, 1.05 * k));        // the shelf above the lid
    p.walls.push_back(wall(1.2 * k, 0.5 * k, 1.3 * k, 1.0 * k));      // the post right of the door
    p.movables.push_back(rect_movable("lid", "bar", 0.9 * k, 0.15 * k, 0.5 * k, 0.7 * k));
    p.movables.push_back(rect_movable("door", "bar", 0.15 * k, 0.9 * k, 1.05 * k, 0.5 * k));
    p.agent_start = {r3(0.3 * k), r3(0.3 * k)};
    free_x0 = 1.5 * k + 0.3;
    p.params = "kind=liddoor scale=" + emit::num(k);
    p.label_by = "reference";
  }
  const double s = r3(rng.uniform(0.15, 0.3));
  const auto t = point_in(rng, free_x0 + 0.3, 0.3 + 0.5 * h, w - 0.3, h - 0.3);
  p.target = target_of(rng, s, t[0], t[1]);
  p.goal_center = point_in(rng, free_x0 + 0.3, 0.3, w - 0.3, 0.5 * h - 0.3);
  p.params += " room=" + emit::num(w) + "x" + emit::num(h);
}

/// A random movable of the clutter family.
MovableSpec random_movable(Rng& rng, const std::string& name) {
  switch (rng.below(4)) {
    case 0: {
      const double len = rng.uniform(0.3, 0.8), t = rng.uniform(0.08, 0.15);
      return rng.coin() ? rect_movable(name, "bar", len, t, 0, 0) : rect_movable(name, "bar", t, len, 0, 0);
    }
    case 1: return rect_movable(name, "box", rng.uniform(0.15, 0.4), rng.uniform(0.15, 0.4), 0, 0);
    case 2: return cylinder(name, rng.uniform(0.08, 0.2), 0, 0);
    default: {
      MovableSpec m = ell(name, rng.uniform(0.3, 0.5), rng.uniform(0.08, 0.12), 0, 0);
      const bool fx = rng.coin(), fy = rng.coin();
      for (Part& q : m.parts) q.cx = fx ? -q.cx : q.cx, q.cy = fy ? -q.cy : q.cy;
      return m;
    }
  }
}

/// Drops `m` at random free places of [x0, x1] x [y0, y1] (4 cm from the movables placed, 5 cm from the
/// target, 3 cm from the agent); false if none after many tries.
bool drop(Rng& rng, MovableProblem& p, MovableSpec m, double x0, double y0, double x1, double y1) {
  for (int attempt = 0; attempt < 400; ++attempt) {
    const auto c = point_in(rng, x0 + half_x(m), y0 + half_y(m), x1 - half_x(m), y1 - half_y(m));
    m.x = c[0], m.y = c[1];
    if (box_gap(m, p.target) < 0.05) continue;
    const double ax = std::max(0.0, std::abs(p.agent_start[0] - m.x) - half_x(m));
    const double ay = std::max(0.0, std::abs(p.agent_start[1] - m.y) - half_y(m));
    if (std::hypot(ax, ay) < p.agent_radius + 0.03) continue;
    if (std::any_of(p.movables.begin(), p.movables.end(), [&](const MovableSpec& o) { return box_gap(m, o) < 0.04; }))
      continue;
    p.movables.push_back(std::move(m));
    return true;
  }
  return false;
}

/// clutter: an open room with 5-20 movables of mixed shapes at random poses; the target on the left,
/// the goal on the right.
void make_clutter(const MovableFamilyOptions& o, Rng& rng, MovableProblem& p) {
  const int n = o.count ? *o.count : rng.between(5, 20);
  const double w = r3(rng.uniform(3.0, 5.0)), h = r3(rng.uniform(2.5, 4.0));
  p.bounds = {0.0, 0.0, w, h};
  const double s = r3(rng.uniform(0.15, 0.35));
  place_agent_target(p, rng, 0.0, 0.0, 0.3 * w, h, s);
  p.goal_center = point_in(rng, 0.75 * w, 0.4, w - 0.4, h - 0.4);
  for (int i = 0; i < n; ++i) drop(rng, p, random_movable(rng, "m" + std::to_string(i + 1)), 0.0, 0.0, w, h);
  p.params = "movables=" + std::to_string(p.movables.size()) + " room=" + emit::num(w) + "x" + emit::num(h);
  p.label_by = "reference";
}

/// nested: two rooms and a plugged doorway; the places beside the doorway where the plug would go
/// hold one or two further movables, which must move before the plug can be set down near.
void make_nested(Rng& rng, MovableProblem& p) {
  const double r = p.agent_radius;
  const double d = r3(2 * r + rng.uniform(0.10, 0.16));
  const double wa = r3(std::max(1.4, 4 * r + 1.0)), wb = r3(std::max(1.2, 4 * r + 0.6));
  const double h = r3(std::max(2.0, d + 4 * r + 1.2)), yc = r3(rng.uniform(0.5 * h - 0.2, 0.5 * h + 0.2));
  door_wall(p.walls, wa, h, yc, d);
  p.movables.push_back(rect_movable("plug", "bar", kWall, d - 2 * kPlugGap, wa + 0.5 * kWall, yc));
  const int n = rng.between(1, 2);
  // Boxes where the plug's nearest parking places are: against the wall beside the doorway.
  const double b = r3(rng.uniform(0.25, 0.4));
  p.movables.push_back(rect_movable("guard1", "box", b, b, wa - 0.5 * b - 0.03, yc + 0.5 * d + 0.5 * b + 0.05));
  if (n == 2) p.movables.push_back(rect_movable("guard2", "box", b, b, wa - 0.5 * b - 0.03, yc - 0.5 * d - 0.5 * b - 0.05));
  p.bounds = {0.0, 0.0, r3(wa + kWall + wb), h};
  const double s = r3(rng.uniform(0.5, 0.8) * (d - 0.06));
  place_agent_target(p, rng, 0.0, 0.0, wa - b - 2 * r - 0.3, h, s);
  p.goal_center = point_in(rng, wa + kWall + 0.45, 0.45, wa + kWall + wb - 0.45, h - 0.45);
  p.params = "guards=" + std::to_string(n) + " doorway=" + emit::num(d) + " guard=" + emit::num(b);
  p.label_by = "reference";
}

std::uint64_t mix(const std::string& family, std::uint64_t seed) {
  std::uint64_t h = 1469598103934665603ull;
  for (char ch : "movables/" + family) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
  SplitMix64 g(h ^ seed);
  return g.next();
}

/// `m`'s shape as the scene contract writes it: a box or cylinder, or a compound of them.
void emit_shape(YAML::Emitter& y, const MovableSpec& m) {
  auto prim = [&](const Part& q) {
    y << YAML::Key << (q.disc ? "cylinder" : "box") << YAML::Value
      << (q.disc ? emit::nums({q.sx, m.height}) : emit::nums({q.sx, q.sy, m.height}));
  };
  y << YAML::Flow << YAML::BeginMap;
  if (m.parts.size() == 1 && m.parts[0].cx == 0.0 && m.parts[0].cy == 0.0) {
    prim(m.parts[0]);
  } else {
    y << YAML::Key << "compound" << YAML::Value << YAML::BeginSeq;
    for (const Part& q : m.parts) {
      y << YAML::BeginMap;
      prim(q);
      y << YAML::Key << "pose" << YAML::Value << emit::nums({q.cx, q.cy}) << YAML::EndMap;
    }
    y << YAML::EndSeq;
  }
  y << YAML::EndMap;
}

void write_text(const fs::path& file, const std::string& text) {
  if (!file.parent_path().empty()) fs::create_directories(file.parent_path());
  std::ofstream f(file, std::ios::binary);
  f << text;
  if (!f) throw InputError(file.string() + ": cannot write; check --out and its permissions");
}

}  // namespace

const std::vector<std::string>& movable_family_names() {
  static const std::vector<std::string> f{"doorways", "corridor", "shutin", "clutter", "nested"};
  return f;
}

bool is_movable_family(const std::string& family) {
  const auto& f = movable_family_names();
  return std::find(f.begin(), f.end(), family) != f.end();
}

void check_movable_options(const MovableFamilyOptions& o) {
  if (!is_movable_family(o.family))
    throw InputError("--family: unknown movables family `" + o.family +
                     "`; use doorways, corridor, shutin, clutter, nested or movables (all five)");
  if (o.agent_radius && !(*o.agent_radius >= 0.1 && *o.agent_radius <= 0.25))
    throw InputError("--agent-radius " + emit::num(*o.agent_radius) + ": must be in [0.1, 0.25] m");
  if (o.count) {
    const bool few = o.family == "doorways" || o.family == "corridor";
    const int lo = few ? 1 : 5, hi = few ? 6 : 20;
    if (o.family != "clutter" && !few)
      throw InputError("--movables: applies to doorways, corridor and clutter, not " + o.family + "; drop it");
    if (*o.count < lo || *o.count > hi)
      throw InputError("--movables " + std::to_string(*o.count) + ": must be in [" + std::to_string(lo) + ", " +
                       std::to_string(hi) + "] for " + o.family);
  }
  if (o.infeasible && o.family != "doorways" && o.family != "corridor")
    throw InputError("--infeasible: applies to doorways and corridor (a trapped plug), not " + o.family + "; drop it");
}

MovableProblem make_movable_problem(const MovableFamilyOptions& o, std::uint64_t seed) {
  check_movable_options(o);
  Rng rng(mix(o.family, seed));
  MovableProblem p;
  p.family = o.family;
  p.seed = seed;
  p.agent_radius = r3(draw_radius(o, rng));
  p.label_by = "construction";
  const bool trapped = o.infeasible ? *o.infeasible : rng.below(5) == 0;
  if (o.family == "doorways") make_doorways(o, rng, p, trapped);
  else if (o.family == "corridor") make_corridor(o, rng, p, trapped);
  else if (o.family == "shutin") make_shutin(rng, p);
  else if (o.family == "clutter") make_clutter(o, rng, p);
  else make_nested(rng, p);
  p.feasible = !(trapped && (o.family == "doorways" || o.family == "corridor"));
  p.params = "agent_radius=" + emit::num(p.agent_radius) + " " + p.params;
  mirror_and_centre(p, rng.coin(), rng.coin());
  if (p.label_by == "reference") {
    const ReferenceResult ref = reference_feasible(p);
    p.feasible = ref.feasible;
    p.why = "reference: " + ref.why;
  }
  return p;
}

fs::path write_movable_problem(const MovableProblem& p, const std::string& name, const fs::path& out,
                               const std::string& comment) {
  const std::string robot = agent_urdf_name(p.agent_radius);
  write_text(out / robot, agent_urdf(p.agent_radius, kAgentJointLimit));
  using emit::nums;
  const std::string more = p.family + " seed " + std::to_string(p.seed) + ": " + p.params + "\n" +
                           (p.feasible ? "feasible" : "INFEASIBLE") + " by " + p.label_by + ": " + p.why + "\n";
  YAML::Emitter y;
  emit::begin_scene(y, {comment, more, name, {p.bounds[0], p.bounds[1], p.bounds[2], p.bounds[3]}, robot,
                        {p.agent_start[0], p.agent_start[1]}});
  y << YAML::Key << "object" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value
    << "target" << YAML::Key << "shape" << YAML::Value;
  emit_shape(y, p.target);
  y << YAML::Key << "start" << YAML::Value << nums({p.target.x, p.target.y}) << YAML::EndMap;
  y << YAML::Key << "goal" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "center" << YAML::Value
    << nums({p.goal_center[0], p.goal_center[1]}) << YAML::Key << "size" << YAML::Value
    << nums({p.goal_size, p.goal_size}) << YAML::EndMap;
  // A room without walls of its own (only the bounds) writes `obstacles: []`.
  const bool walls = std::any_of(p.walls.begin(), p.walls.end(), [](const WallBox& w) { return w.sx > 1e-6 && w.sy > 1e-6; });
  y << YAML::Key << "obstacles" << YAML::Value;
  if (!walls) y << YAML::Flow;
  y << YAML::BeginSeq;
  for (const WallBox& w : p.walls)
    if (w.sx > 1e-6 && w.sy > 1e-6) emit::wall(y, w.sx, w.sy, "0.4", w.cx, w.cy);
  y << YAML::EndSeq;
  y << YAML::Key << "movables" << YAML::Value << YAML::BeginSeq;
  for (const MovableSpec& m : p.movables) {
    y << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value << m.name << YAML::Key << "shape"
      << YAML::Value;
    emit_shape(y, m);
    y << YAML::Key << "start" << YAML::Value << nums({m.x, m.y}) << YAML::EndMap << YAML::Comment(m.kind);
  }
  y << YAML::EndSeq;
  const fs::path file = out / (name + ".yaml");
  write_text(file, emit::end_scene(y));
  return file;
}

std::vector<MovableEntry> generate_movable_set(const fs::path& out, const std::vector<std::string>& families,
                                               const std::string& set, int count, const MovableFamilyOptions& options,
                                               const std::function<void(const std::string&)>& log) {
  if (count < 1) throw InputError("--count " + std::to_string(count) + ": must be >= 1 problem per family");
  const SeedRange range = seed_range(set);
  for (const auto& f : families) {
    MovableFamilyOptions fo = options;
    fo.family = f;
    check_movable_options(fo);
  }
  fs::create_directories(out);
  for (const auto& e : fs::directory_iterator(out))
    for (const auto& f : families)
      if (e.path().filename().string().rfind(f + "_" + set + "_", 0) == 0 && e.path().extension() == ".yaml")
        fs::remove(e.path());
  std::vector<MovableEntry> entries;
  for (const auto& f : families) {
    MovableFamilyOptions fo = options;
    fo.family = f;
    int kept = 0;
    for (std::uint64_t seed = range.first; kept < count; ++seed) {
      if (seed - range.first >= static_cast<std::uint64_t>(50 * count + 100))
        throw InputError(f + ": only " + std::to_string(kept) + " decided problems after " +
                         std::to_string(seed - range.first) + " candidates; change the family options");
      const MovableProblem p = make_movable_problem(fo, seed);
      const bool undecided = p.label_by == "reference" && !p.feasible;
      if (log) log(f + " seed " + std::to_string(seed) + ": " + (undecided ? "undecided, skipped" : p.feasible ? "feasible" : "infeasible") + " (" + p.params + "; " + p.why + ")");
      if (undecided) continue;
      char name[64];
      std::snprintf(name, sizeof name, "%s_%s_%03d", f.c_str(), set.c_str(), kept + 1);
      write_movable_problem(p, name, out,
                            std::string(name) + ": movables " + set + " problem of `regrasp scenes --family " + f +
                                " --set " + set + "`.");
      entries.push_back({name, f, p.feasible, static_cast<int>(p.movables.size()), seed, p.label_by, p.params});
      ++kept;
    }
  }
  std::vector<std::string> others;  // lines of families not generated now
  if (std::ifstream old(out / "MANIFEST"); old)
    for (std::string line; std::getline(old, line);) {
      std::istringstream ls(line);
      std::string n, f;
      if (line.empty() || line[0] == '#' || !(ls >> n >> f)) continue;
      if (std::find(families.begin(), families.end(), f) == families.end() && n.find("_" + set + "_") != std::string::npos)
        others.push_back(line);
    }
  std::ostringstream m;
  m << "# Movables " << set << " set of `regrasp scenes --set " << set << "`: candidate seeds " << range.first << ".."
    << range.last << " per family, in order; label feasible|infeasible, by construction or by the reference search "
    << "(experiments/bench/movable_reference.h; a candidate it cannot decide is skipped).\n"
    << kMovableManifestColumns << "\n";
  for (const auto& line : others) m << line << "\n";
  for (const auto& e : entries)
    m << e.name << " " << e.family << " " << (e.feasible ? "feasible" : "infeasible") << " " << e.movables << " "
      << e.seed << " " << e.label_by << " " << e.params << "\n";
  write_text(out / "MANIFEST", m.str());
  return entries;
}

std::vector<MovableEntry> read_movable_manifest(const fs::path& file) {
  std::vector<MovableEntry> out;
  for_each_manifest_line(file, "generate it with `regrasp scenes`", [&](std::istringstream& ls, const std::string& where) {
    MovableEntry e;
    std::string label;
    if (!(ls >> e.name >> e.family >> label >> e.movables >> e.seed >> e.label_by) ||
        (label != "feasible" && label != "infeasible"))
      throw InputError(where + ": expected `" + std::string(kMovableManifestColumns + 2) +
                       "` with label feasible or infeasible");
    e.feasible = label == "feasible";
    std::getline(ls >> std::ws, e.params);
    out.push_back(std::move(e));
  });
  return out;
}

}  // namespace regrasp::bench
