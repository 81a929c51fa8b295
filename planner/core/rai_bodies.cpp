// The movables and static obstacles of a rai `.g` world (rai_scene_reader.h).
#include <cmath>

#include "core/limits.h"
#include "core/rai_scene_reader.h"

namespace regrasp::rai {

/// A movable: the shapes of its frame and of the frames below it, about its frame origin.
MovableObject RaiScene::movable(int m) const {
  const Frame& f = frames_[static_cast<std::size_t>(m)];
  const Pose2 X_WM = planar(f);
  check_nested_joints(m, "the movable");
  CompoundShape parts;
  for (int i : owned_by(m)) {
    const Frame& p = frames_[static_cast<std::size_t>(i)];
    if (!p.shape || !p.collides) continue;
    const auto* box = std::get_if<BoxShape>(&*p.shape);
    const Pose2 X_WP = planar(p);
    CompoundPart part;
    if (box) part.shape = *box;
    else part.shape = std::get<CylinderShape>(*p.shape);
    part.pose = {X_WP.x - X_WM.x, X_WP.y - X_WM.y, std::remainder(X_WP.yaw, 2.0 * M_PI)};
    parts.parts.push_back(part);
    if (parts.parts.size() > limits::kMaxCompoundParts)
      fail(f, "", "more than " + std::to_string(limits::kMaxCompoundParts) + " colliding shapes move with the movable",
           "merge them into fewer, larger boxes");
  }
  if (parts.parts.empty())
    fail(f, "", "the movable has no colliding shape", "give it (or a frame below it) a shape, a size and contact:1");
  MovableObject out;
  out.name = f.name();
  out.start = X_WM.position();
  // A frame turned by its Q starts turned (the parts above are already in world axes, as turned() has them).
  const double yaw = std::remainder(X_WM.yaw, 2.0 * M_PI);
  out.yaw = std::abs(yaw) < 1e-12 ? 0.0 : yaw;
  const CompoundPart& only = parts.parts.front();
  const bool plain = parts.parts.size() == 1 && only.pose.position().norm() < 1e-12 &&
                     (std::abs(only.pose.yaw) < 1e-12 || std::holds_alternative<CylinderShape>(only.shape));
  if (plain) out.shape = part_shape(only);
  else out.shape = parts;
  return out;
}

/// Movables: frames with joint:rigid and the object role; the one named obj (or the only one) is the target.
void RaiScene::read_movables(Scene& s) {
  std::vector<int> all;
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const Frame& f = frames_[i];
    // 23-lgp-benchmarks (fol/pnp-byTouch.fol): an object is a rigid frame resting on a place.
    const bool on_place = lgp_dialect_ && f.parent >= 0 && frames_[static_cast<std::size_t>(f.parent)].roles.count("is_place");
    if (f.joint == "rigid" && (f.roles.count("object") || on_place)) all.push_back(static_cast<int>(i));
  }
  if (all.empty())
    fail_file("object", "no movable (a frame with joint:rigid and logical:{ object })", "mark the target object so");
  if (!terms_.empty()) {  // the first goal's object is the target
    const Term& t = terms_.front();
    for (int m : all)
      if (frames_[static_cast<std::size_t>(m)].name() == t.object) target_ = unique(t.object, "object of a goal");
    if (target_ < 0)
      throw InputError(lgp_file_.string() + ":" + std::to_string(t.line) + ": terminal: (" + t.predicate + " " +
                       t.place + " " + t.object + "): '" + t.object + "' is not a movable of " + file_.string() +
                       "; name a frame with joint:rigid on a place (or logical:{ is_object })");
  }
  for (int m : all)
    if (target_ < 0 && frames_[static_cast<std::size_t>(m)].name() == "obj") target_ = unique("obj", "target object");
  if (target_ < 0 && all.size() == 1) target_ = all.front();
  if (target_ < 0)
    fail_file("obj", "no movable is named 'obj' (the target) among " + std::to_string(all.size()) + " movables",
              "name the target object's frame obj");
  if (all.size() - 1 > limits::kMaxMovables)
    fail(frames_[static_cast<std::size_t>(all.back())], "",
         "more movables than the limit " + std::to_string(limits::kMaxMovables),
         "fix some of them (remove joint:rigid)");
  s.object = movable(target_);
  all_movables_ = all;
  for (int m : all) {
    for (int i : owned_by(m)) used_.insert(i);
    if (m == target_) continue;
    movables_.push_back(m);
    s.movables.push_back(movable(m));
  }
}

/// Every other colliding shape: a static obstacle named by its frame.
void RaiScene::read_obstacles(Scene& s) {
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const Frame& f = frames_[i];
    if (used_.count(static_cast<int>(i)) || !f.shape || !f.collides || f.roles.count("table")) continue;
    obstacles_.push_back(static_cast<int>(i));
    s.obstacles.push_back(Obstacle{*f.shape, planar(f), f.name(), ""});
  }
}

}  // namespace regrasp::rai
