#pragma once
// A scene with the collision world and ESDF the planners need, for the planner tests.
#include <filesystem>
#include <string>

#include "budget.h"
#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "core/scene.h"
#include "planners/planner.h"

namespace regrasp::test {

/// scenes/NAME.yaml of the source tree.
inline std::filesystem::path scene_path(const std::string& name) {
  return std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes" / (name + ".yaml");
}

struct Fixture {
  explicit Fixture(const Scene& s) : scene(s), world(scene), esdf(scene, 0.02) {}
  /// scenes/NAME.yaml
  explicit Fixture(const std::string& name) : Fixture(load_scene(scene_path(name))) {}
  Scene scene;
  CollisionWorld world;
  Esdf esdf;
  [[nodiscard]] Problem problem() const { return {&scene, &world, &esdf}; }
};

/// A Termination a test's verdict may rely on: at most `max_nlp_solves` NLP solves; the wall deadline
/// is only the safety net of budget.h.
inline Termination budget(int max_nlp_solves = 1 << 30) {
  Termination t;
  t.deadline = safety_deadline();
  t.max_nlp_solves = max_nlp_solves;
  return t;
}

}  // namespace regrasp::test
