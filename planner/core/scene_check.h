#pragma once
/// \file The consistency checks every loaded scene passes, whatever its file format (internal to
/// regrasp::core: scene.cpp for YAML, rai_g.cpp for rai `.g` files).
#include <functional>
#include <string>

#include "core/scene.h"

namespace regrasp::detail {

/// Where the pieces of a scene come from, for error messages. Keys are those of the YAML contract
/// (DESIGN.md section 2): `bounds`, `agent_start`, `object.shape`, `object.start`, `goal`,
/// `goal.center`, `goal.size`, `goals[i]`, `goals[i].center`, `goals[i].size`, `obstacles[i]`, `movables[i].name`, `movables[i].shape`,
/// `movables[i].start`.
struct SceneSource final {
  /// Message prefix locating `key` in the file, e.g. "scene.yaml:7: object.start" or
  /// "p1.g:12: obj1 (movables[0].start)".
  std::function<std::string(const std::string& key)> at;
  /// How a message's fix names `key`, e.g. "object.start" or "the Q of frame 'obj1'".
  std::function<std::string(const std::string& key)> name;
};

/// Axis-aligned bounding box of a footprint (m).
[[nodiscard]] Rect bounding_box(const Footprint& f);
/// The intersection of two rectangles (empty if they are apart).
[[nodiscard]] Rect intersect(const Rect& a, const Rect& b);
/// "(x, y)" and "[xlo, xhi] x [ylo, yhi]" for messages.
[[nodiscard]] std::string fmt(const Vec2& p);
[[nodiscard]] std::string fmt(const Rect& r);

/// Names of movables: [A-Za-z0-9_.-]+, at most limits::kMaxNameLength characters.
[[nodiscard]] bool valid_movable_name(const std::string& name);

/// Checks that everything starts inside the bounds and free of collisions: the agent, the target
/// object and every movable inside its centre rectangle, the goal inside the bounds and reachable by
/// the target's centre, no two of agent, target, movables and static obstacles overlapping (touching
/// is allowed), movable names valid and distinct. Throws InputError "<at(key)>: <what>; <fix>".
void check_scene(const Scene& scene, const SceneSource& source);

/// With Scene::goals: the first goal's object becomes Scene::object (swapped with it in place if it
/// was among Scene::movables) and Scene::goal its region. Without goals: nothing.
void make_first_goal_the_target(Scene& scene);

}  // namespace regrasp::detail
