#pragma once
/// \file The reader of a rai `.g` world (core/rai_g.h has the mapping to a Scene), shared by its
/// parts: frames, attributes, shapes and poses (rai_frames.cpp), the agent (rai_agent.cpp), movables
/// and obstacles (rai_bodies.cpp), goals and the `.lgp` terminal (rai_goals.cpp); rai_scene.cpp
/// runs them in order. Internal to load_rai_scene(): use that.
#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/rai_g.h"
#include "core/scene.h"
#include "core/scene_check.h"

namespace regrasp::rai {

/// A rigid transformation in 3-D: position (m) and unit quaternion.
struct Transform final {
  Vec3 p{0.0, 0.0, 0.0};
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Transform operator*(const Transform& b) const { return {p + q * b.p, (q * b.q).normalized()}; }
};

/// One frame of the world with what the scene needs of it.
struct Frame final {
  const Item* item = nullptr;
  std::map<std::string, const Item*> attrs;
  int parent = -1;
  std::string joint;  ///< "", "rigid", "transXY" or "transXYPhi"
  std::set<std::string> roles;
  bool collides = false;  ///< contact non-zero
  std::optional<Shape> shape;
  Transform X;         ///< pose in the world
  int pose_state = 0;  ///< 0 not computed, 1 computing (cycle guard), 2 done

  [[nodiscard]] const std::string& name() const { return item->key; }
  [[nodiscard]] const Item* attr(const std::string& key) const {
    const auto it = attrs.find(key);
    return it == attrs.end() ? nullptr : it->second;
  }
};

/// The yaw joint of a joint:transXYPhi agent: continuous (no `limits`), or revolute within
/// [lower, upper] (rad, relative to the agent's start yaw, so lower <= 0 <= upper).
struct YawRange final {
  bool continuous = true;
  double lower = 0.0, upper = 0.0;
};

/// Reads one world: frames, poses, roles, and the scene made of them. Methods throw InputError.
class RaiScene final {
 public:
  explicit RaiScene(const std::filesystem::path& file) : file_(file) {}

  /// The scene of the file: frames, attributes and poses read, then agent, movables, goals, obstacles.
  Scene build();

 private:
  [[noreturn]] void fail(const Frame& f, const std::string& key, const std::string& what,
                         const std::string& fix) const {
    const Item* at = key.empty() ? nullptr : f.attr(key);
    const Item& it = at ? *at : *f.item;
    throw InputError(it.file.string() + ":" + std::to_string(it.line) + ": " + f.name() +
                     (key.empty() ? "" : "." + key) + ": " + what + "; " + fix);
  }
  [[noreturn]] void fail_file(const std::string& key, const std::string& what, const std::string& fix) const {
    throw InputError(file_.string() + ": " + key + ": " + what + "; " + fix);
  }

  /// Frames from the top-level items; anything else at the top level is unsupported.
  void collect();
  /// The frame called `name`, which must be the only one of that name (`role` says why it matters).
  int unique(const std::string& name, const std::string& role) const;
  /// The attributes of a frame: known keys only, each once, with values of the right kind.
  void read_attributes(Frame& f);
  /// The size list of a frame: `count` numbers, the first `positive` of them > 0, all finite, small.
  std::vector<double> sizes(const Frame& f, std::size_t count, std::size_t positive, const std::string& expect) const;
  /// The planar shape of a frame (none without a shape key, or for a picture-only camera or marker).
  std::optional<Shape> read_shape(const Frame& f) const;
  Transform transform_of(const Frame& f, const std::string& key) const;
  Transform transform_numbers(const Frame& f, const std::string& key, const std::vector<double>& n) const;
  Transform transform_text(const Frame& f, const std::string& key, const std::string& text) const;
  /// The pose of frame i in the world: its parents' first (without recursion: chains may be long).
  const Transform& world(int i);
  /// owner_[i]: the nearest frame at or above frame i that has a joint (the body i moves with), -1 if
  /// none. Runs after world(), so the parent chains are free of cycles.
  void find_owners();
  /// The frames that move with frame `body` (itself included).
  std::vector<int> owned_by(int body) const;
  /// A joint below the agent or a movable is not supported (they are single rigid bodies).
  void check_nested_joints(int body, const std::string& what) const;
  /// The planar pose of a frame that may only turn about z.
  Pose2 planar(const Frame& f) const;

  /// The agent centre's rectangle in the world (m) and, for joint:transXYPhi, its yaw joint.
  struct AgentLimits final {
    Rect centre;
    std::optional<YawRange> yaw;  ///< none for joint:transXY
  };
  /// The gripper frame `f`'s `limits` (rai_g.h; without them `bounds`, and a continuous yaw), its
  /// joint's parent frame at `base` (m, aligned with the world).
  AgentLimits agent_limits(const Frame& f, const Rect& bounds, const Vec2& base) const;
  /// The agent frame `f`'s colliding shapes about its frame, world axes (rai_agent.cpp).
  CompoundShape agent_parts(const Frame& f) const;

  Rect floor_bounds();
  void read_terminal();
  void read_agent(Scene& s);
  void read_movables(Scene& s);
  MovableObject movable(int m) const;
  void read_goal(Scene& s);
  void read_goals(Scene& s);
  void read_obstacles(Scene& s);
  detail::SceneSource source() const;

  std::filesystem::path file_;
  std::vector<Item> items_;
  std::vector<Frame> frames_;
  std::map<std::string, int> index_;           ///< the first frame of each name
  std::map<std::string, std::size_t> second_;  ///< the second frame of a name given twice
  int agent_ = -1, target_ = -1, goal_ = -1, floor_ = -1;
  bool lgp_dialect_ = false;  ///< some frame has an is_* role (23-lgp-benchmarks)
  /// The terms of the `.lgp` beside the file (empty without one): predicate, place, object, line.
  struct Term final {
    std::string predicate, place, object;
    int line = 0;
  };
  std::vector<Term> terms_;
  std::filesystem::path lgp_file_;
  std::vector<int> goal_frames_;  ///< the place or pose frame of each of Scene::goals
  std::vector<int> all_movables_;  ///< the target's frame and those of Scene::movables
  std::vector<int> movables_;   ///< frames of Scene::movables, in order
  std::vector<int> obstacles_;  ///< frames of Scene::obstacles, in order
  std::vector<int> owner_;      ///< see find_owners()
  std::set<int> used_;          ///< frames already part of the agent, a movable, the floor
};

}  // namespace regrasp::rai
