#pragma once
/// \file The obstacle hinge rows of the trajectory NLPs (internal to regrasp::nlp): which contacts
/// enter a hinge, and the 2-D mode's rows, summed or one per side (NlpOptions::sided_hinges).
#include <array>
#include <vector>

#include <Eigen/Dense>

#include "collision/collision_world.h"

namespace regrasp::nlp {

/// The contacts that enter an obstacle hinge of cutoff `cutoff` (m): those nearer than it, nearest
/// first, one per surface: a contact whose normal agrees within tnlp::kSameSurface with a nearer
/// contact's (kept or not) is left out.
[[nodiscard]] std::vector<Contact> hinge_contacts(std::vector<Contact> contacts, double cutoff);

/// Obstacle rows per body and step: one, or one per side with NlpOptions::sided_hinges.
constexpr int kMaxSides = 4;

/// One obstacle hinge row's value, its gradient w.r.t. the body's position and its Gauss-Newton Hessian.
struct Hinge {
  double h = 0.0;
  Vec2 dh{0.0, 0.0};
  Eigen::Matrix2d gn = Eigen::Matrix2d::Zero();
};
using Hinges = std::array<Hinge, kMaxSides>;

/// Weight of a contact with unit normal n in the hinge row of side j (+x, +y, -x, -y): 1 within 45
/// degrees of the side's direction, cos^2(2 (angle - 45 degrees)) beyond, 0 from 90 degrees (C1).
/// Every normal has weight 1 in some side and two opposite normals never share a side. A degenerate
/// normal (deep inside, |n| < 0.5) counts fully everywhere.
[[nodiscard]] double side_weight(const Vec2& n, int j);

/// Sum of (c - d_i)^2 over the contacts within the cutoff c, its gradient and Gauss-Newton Hessian.
/// One surface counts once: of contacts whose normals agree within ~8 degrees (a wall built from
/// abutting or overlapping boxes, such as a maze wall meeting the boundary), only the nearest
/// enters the sum. Counted twice, such a joint demanded sqrt 2 times the band where the map and the
/// checks, which use the minimum distance, see the margin kept: the seeds of tight maze corridors
/// started infeasible at every joint. Between two different walls (a corridor, a corner) the sum
/// still asks for m + 0.29 (c - m) from each, room that the replay's tracking error uses: a 4-norm
/// (close to the maximum) there let the maze sets' r2_12 and r3_13 carry the object 5.1-5.4 mm into
/// a wall in the replay, even when used only at the narrow-passage margin. With sides = 4 (the
/// contact model, NlpOptions::sided_hinges) the row of side j is the largest
/// side_weight(normal_i, j) (c - d_i)^2 (the weight's gradient dropped: it is 0 on a flat wall). Every contact has weight 1 in some side, so
/// the four rows hold iff every d_i >= m: the minimum-distance constraint itself, with no room
/// asked beyond the margin between two walls (a corridor, a corner) nor at the corner of the next
/// box of a wall (summed, it asked 4 mm more of a 0.400 m agent in a 0.400 m corridor of 0.4 m
/// blocks); continuous, its gradient jumps where two contacts swap.
/// `sides` is 1 (row [0] only) or kMaxSides; the other rows stay zero.
[[nodiscard]] Hinges obstacle_hinges(std::vector<Contact> contacts, double cutoff, int sides);

}  // namespace regrasp::nlp
