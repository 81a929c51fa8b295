#pragma once
/// \file The planner-independent reference of the orientation families (issue 30 item 5): an
/// exact-geometry flood over a grid of (x, y, yaw) of the agent disc holding a rectangular bar at one
/// of a few fixed grasps, against axis-aligned wall boxes. It uses neither the regrasp map nor the
/// collision library: its own 2-D geometry (separating axes for the turned bar, point-to-box
/// distance for the disc).
///
/// What a way found proves (a continuous motion, not only a grid path): the agent disc walks from its
/// start to the grasp (nodes of a 2 cm grid, each edge covered because both ends are at least half the
/// edge's length clear of every wall and of the bar), closes the last 2 cm along the bar's normal,
/// then carries the bar with that grasp fixed (0 regrasps) along grid edges of 2 cm or one yaw bin
/// about the agent's centre (the yaw joint), each edge covered because both its ends keep every wall
/// farther than half the farthest point's travel (walls grown by that margin), until the bar's centre
/// (and yaw, if the goal fixes one) is in the goal. Finding none proves nothing (the grid, the fixed
/// grasps and the margins are conservative): such a candidate is undecided.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "bench/scene_families.h"

namespace regrasp::bench {

/// One part of a carried body, in the body's frame (m): a rectangle of half sides hx, hy about (cx, cy),
/// or a disc of radius hx about (cx, cy) when `disc`.
struct BodyPart final {
  double cx = 0.0, cy = 0.0, hx = 0.0, hy = 0.0;
  bool disc = false;
};

/// A reference query: the bar, the agent, the walls and the goal (m, rad, world frame).
struct OrientationQuery final {
  std::array<double, 4> bounds{};   ///< xmin ymin xmax ymax: the bodies stay inside
  std::vector<WallBox> walls;
  double agent_radius = 0.15;
  std::array<double, 2> agent_start{};
  double bar_length = 1.0, bar_width = 0.1;  ///< sides along the bar's own x and y
  std::array<double, 3> bar_start{};         ///< x, y, yaw (of the body frame when `body` is given)
  /// The carried body's parts; empty: the bar (bar_length x bar_width about the origin). With parts,
  /// the grasps are the middle and quarter points of every rectangle side and 8 points round every
  /// disc (those whose agent disc overlaps the body dropped), and the goal holds the body frame's origin.
  std::vector<BodyPart> body;
  std::array<double, 4> goal{};              ///< centre x, y and sides sx, sy (the bar's centre inside)
  std::optional<double> goal_yaw;            ///< rad; with goal_yaw_tolerance
  double goal_yaw_tolerance = 0.1;
  bool allow_turn = true;   ///< false: the carried bar keeps its start yaw (a 2-DoF agent)
};

/// Options of the flood.
struct OrientationReferenceOptions final {
  double step = 0.02;   ///< grid step of x and y (m), (0, 0.1]
  int yaw_bins = 144;   ///< bins over the full turn (2.5 deg at 144), >= 4
};

/// What the reference found.
struct OrientationReferenceResult final {
  bool found = false;
  std::string grasp;      ///< the grasp of the way found, e.g. "side+ 0.25L"
  int yaw_steps = 0;      ///< yaw-bin edges along the way found (0: carried unturned)
  long expanded = 0;      ///< nodes expanded over all grasps
  std::string why;        ///< one line
};

/// Searches grasps (the bar: the middle and quarter points of both long sides, both ends; a body: see
/// OrientationQuery::body) in order until one carries the body into the goal. Deterministic.
[[nodiscard]] OrientationReferenceResult orientation_reference(const OrientationQuery& q,
                                                               const OrientationReferenceOptions& o = {});

}  // namespace regrasp::bench
