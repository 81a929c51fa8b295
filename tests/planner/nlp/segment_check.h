#pragma once
// Independent checks of NLP-layer results, shared by the nlp tests.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "nlp/lgp.h"

namespace regrasp::test {

/// Independent check of a segment with CollisionWorld queries along the path densified to 1 mm:
/// penetration <= 5 mm, no transit pushing, the pick touches, times increase, speed moderate, the
/// object ends in `goal`.
inline void check_segment(const Problem& pb, const Segment& seg, const Config& from, const Rect& goal) {
  REQUIRE(seg.success);
  REQUIRE(!seg.phases.empty());
  const CollisionWorld& w = *pb.world;
  Vec2 rest = from.p_WO;
  const auto& first = seg.phases.front().path.front();
  CHECK(first.t == 0.0);
  CHECK((Vec2(first.x, first.y) - from.p_WA).norm() < 1e-9);
  double max_pen = 0.0, min_ao = 1e9, max_speed = 0.0, prev_t = -1.0;
  Vec2 prev = from.p_WA;
  for (const Phase& ph : seg.phases) {
    const bool transfer = ph.kind == PhaseKind::kTransfer;
    REQUIRE(transfer == ph.grasp.has_value());
    if (transfer) {  // the pick touches the resting object, the object starts where it rests
      const Vec2 a(ph.path.front().x, ph.path.front().y);
      const double d = w.agent_object(a, rest).distance;
      CHECK(d >= -1e-3);
      CHECK(d <= 5e-3);
      CHECK((a - *ph.grasp - rest).norm() < 1e-3);
    }
    for (const Waypoint& wp : ph.path) {
      CHECK(wp.t > prev_t);
      const Vec2 b(wp.x, wp.y);
      if (prev_t >= 0.0) max_speed = std::max(max_speed, (b - prev).norm() / (wp.t - prev_t));
      const int n = std::max(1, static_cast<int>(std::ceil((b - prev).norm() / 0.001)));
      for (int i = 0; i <= n; ++i) {
        const Vec2 p = prev + (b - prev) * (static_cast<double>(i) / n);
        max_pen = std::max(max_pen, -w.agent_nearest(p, 0.05).distance);
        if (transfer) max_pen = std::max(max_pen, -w.object_nearest(p - *ph.grasp, 0.05).distance);
        else min_ao = std::min(min_ao, w.agent_object(p, rest).distance);
        CHECK(pb.scene->agent_center_bounds().shrunk(-1e-6).contains(p));
      }
      prev = b;
      prev_t = wp.t;
    }
    if (transfer) rest = prev - *ph.grasp;
  }
  CHECK(max_pen <= 0.005);
  CHECK(min_ao >= -0.0005);  // transit never pushes the resting object
  CHECK(max_speed <= 0.5 + 1e-9);
  CHECK(goal.contains(rest));
  CHECK((seg.end.p_WO - rest).norm() < 1e-6);
  CHECK((seg.end.p_WA - prev).norm() < 1e-6);
}


/// The two segments are equal to the bit: same success, phases and waypoints (a determinism check).
inline void check_same_phases(const Segment& a, const Segment& b) {
  REQUIRE(a.success == b.success);
  REQUIRE(a.phases.size() == b.phases.size());
  for (size_t j = 0; j < a.phases.size(); ++j) {
    REQUIRE(a.phases[j].path.size() == b.phases[j].path.size());
    for (size_t i = 0; i < a.phases[j].path.size(); ++i) {
      CHECK(a.phases[j].path[i].x == b.phases[j].path[i].x);
      CHECK(a.phases[j].path[i].y == b.phases[j].path[i].y);
      CHECK(a.phases[j].path[i].t == b.phases[j].path[i].t);
    }
  }
}

}  // namespace regrasp::test
