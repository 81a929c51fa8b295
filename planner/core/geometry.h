#pragma once
/// \file Planar geometry value types. Lengths in metres, angles in radians, world frame W has z up and
/// the floor at z = 0. Positions are 2-D (x, y); every body rests on the floor.
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace regrasp {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

/// Axis-aligned rectangle [lo, hi] in the plane (m).
struct Rect final {
  Vec2 lo{0.0, 0.0};
  Vec2 hi{0.0, 0.0};
  [[nodiscard]] bool contains(const Vec2& p) const {
    return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y();
  }
  [[nodiscard]] Vec2 center() const { return 0.5 * (lo + hi); }
  [[nodiscard]] Vec2 size() const { return hi - lo; }
  /// The rectangle shrunk by `margin` on every side (may become empty: lo > hi).
  [[nodiscard]] Rect shrunk(double margin) const {
    return {lo + Vec2(margin, margin), hi - Vec2(margin, margin)};
  }
  [[nodiscard]] bool empty() const { return lo.x() > hi.x() || lo.y() > hi.y(); }
};

/// Pose in the plane: position (m) and yaw about z (rad).
struct Pose2 final {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  [[nodiscard]] Vec2 position() const { return {x, y}; }
};

/// Box with full extents (m) along its own x, y, z axes; rests on the floor (z from 0 to size.z).
struct BoxShape final {
  Vec3 size{0.0, 0.0, 0.0};
};
/// Vertical cylinder (m), axis along z, resting on the floor.
struct CylinderShape final {
  double radius = 0.0;
  double height = 0.0;
};
/// Triangle mesh, already loaded and scaled to metres, vertices in the shape frame (x, y centred by the
/// file's author; the mesh is shifted so that its lowest vertex lies on the floor). `parts` are convex
/// pieces (one per mesh of the file); the collision world uses the convex hull of each part.
struct MeshShape final {
  std::filesystem::path file;   ///< resolved path of the mesh file
  double scale = 1.0;           ///< factor from file units to metres
  std::vector<std::vector<Vec3>> parts;  ///< vertices per part (m), each part non-empty
};
/// One part of a compound shape: a box or a cylinder at a pose in the compound's frame.
struct CompoundPart final {
  std::variant<BoxShape, CylinderShape> shape;
  Pose2 pose;  ///< X_CP: the part's pose in the compound frame C (m, rad)
};
/// Rigidly joined boxes and cylinders (e.g. an L of three boxes), each resting on the floor. The
/// footprint is the union of the parts' footprints; the compound's origin is its reference point (the
/// object "centre" of a scene), which need not lie inside a part.
struct CompoundShape final {
  std::vector<CompoundPart> parts;  ///< at least one
};
using Shape = std::variant<BoxShape, CylinderShape, MeshShape, CompoundShape>;

/// The part's shape as a Shape (a box or a cylinder).
[[nodiscard]] Shape part_shape(const CompoundPart& part);
/// Pose composition X_AC = X_AB * X_BC (planar: rotate X_BC's position by X_AB's yaw, then shift).
[[nodiscard]] Pose2 compose(const Pose2& X_AB, const Pose2& X_BC);

/// `shape` turned by `yaw` (rad) about its origin, as a shape in a frame aligned with the world: a box
/// becomes a compound of that one box at the yaw, a compound's parts and a mesh's vertices turn, a
/// cylinder stays as it is. The shape itself when |yaw| is a whole number of turns (within 1e-12 rad),
/// so an unturned object keeps its exact type. How a scene's object turned at its start is held
/// (MovableObject::shape) while the agent cannot turn it.
[[nodiscard]] Shape turned(const Shape& shape, double yaw);
/// |a - b| wrapped into [0, pi] (rad): how far apart two orientations are.
[[nodiscard]] double angle_between(double a, double b);

/// 2-D footprint of a shape: the union of convex polygons (counter-clockwise vertices, m) and discs.
/// Exact for boxes, cylinders and compounds; the convex hull of each part's projection for meshes.
struct Footprint final {
  std::vector<std::vector<Vec2>> polygons;
  std::vector<std::pair<Vec2, double>> discs;  ///< (centre, radius)
};

/// Footprint of `shape` placed at `pose` in the world.
[[nodiscard]] Footprint footprint(const Shape& shape, const Pose2& pose);
/// Height of a shape (m): its extent along z.
[[nodiscard]] double height(const Shape& shape);
/// Radius of the smallest disc about the shape's origin that contains its footprint (m).
[[nodiscard]] double circumradius(const Shape& shape);
/// Radius of the largest disc about the shape's origin inside its footprint (m), 0 if none.
[[nodiscard]] double inradius(const Shape& shape);
/// True iff the interiors of two footprints overlap by more than `tolerance` (m): exact 2-D test
/// (separating axes for polygons, closest points for discs). Touching is not overlapping.
[[nodiscard]] bool overlaps(const Footprint& a, const Footprint& b, double tolerance = 1e-9);
/// Signed distance (m) between two footprints: the smallest over their pieces' pairs (polygon, disc) of
/// the pair's distance when apart (exact), or minus its penetration depth when they overlap (exact for
/// two convex polygons, by separating axes, and for discs; a disc whose centre is inside a polygon
/// counts its depth plus its radius). 0 when they touch.
[[nodiscard]] double separation(const Footprint& a, const Footprint& b);
/// Signed distance (m) from point p to a footprint: negative inside.
[[nodiscard]] double signed_distance(const Footprint& f, const Vec2& p);
/// Short human-readable description, e.g. "box 0.90 x 0.10 x 0.10 m".
[[nodiscard]] std::string describe(const Shape& shape);

}  // namespace regrasp
