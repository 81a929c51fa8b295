// Reading YAML scene files (DESIGN.md section 2) with yaml-cpp. Every problem becomes one InputError
// line: "<file>:<line>: <key path>: <what was found>; <what is expected>".
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <sstream>

#include "core/format.h"
#include "core/limits.h"
#include "core/rai_g.h"
#include "core/scene.h"
#include "core/scene_check.h"
#include "core/scene_yaml.h"

namespace regrasp {
namespace {

using detail::fmt;

/// Levenshtein distance, for "did you mean" hints on unknown keys.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
  return s;
}

/// What a node holds, in words, for error messages.
std::string found(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Undefined: return "nothing";
    case YAML::NodeType::Null: return "an empty value";
    case YAML::NodeType::Scalar: {
      std::string s = n.Scalar();
      if (s.size() > 40) s = s.substr(0, 37) + "...";
      return "'" + s + "'";
    }
    case YAML::NodeType::Sequence: return "a list of " + std::to_string(n.size());
    case YAML::NodeType::Map: {
      std::vector<std::string> keys;
      for (const auto& kv : n) keys.push_back(kv.first.IsScalar() ? kv.first.Scalar() : "(" + found(kv.first) + ")");
      return "a map with keys {" + join(keys) + "}";
    }
  }
  return "something else";
}

/// Reads one scene file; knows the file name for messages. Methods throw InputError.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& path, const std::string& what,
                         const std::string& fix) const {
    std::string where = file_;
    if (at.IsDefined() && at.Mark().line >= 0) where += ":" + std::to_string(at.Mark().line + 1);
    throw InputError(where + ": " + (path.empty() ? "" : path + ": ") + what + "; " + fix);
  }
  /// Rethrows an error about a nested file (URDF, mesh), prefixed with the scene file and key path.
  [[noreturn]] void fail_nested(const YAML::Node& at, const std::string& path, const InputError& e) const {
    std::string where = file_;
    if (at.IsDefined() && at.Mark().line >= 0) where += ":" + std::to_string(at.Mark().line + 1);
    throw InputError(where + ": " + path + ": " + e.what());
  }

  /// Checks that `n` is a map whose keys are all in required or optional, and all required are there.
  void check_map(const YAML::Node& n, const std::string& path, const std::vector<std::string>& required,
                 const std::vector<std::string>& optional, const std::string& example) const {
    if (!n.IsMap()) fail(n, path, "found " + found(n) + ", expected a map", "write " + example);
    std::vector<std::string> allowed = required;
    allowed.insert(allowed.end(), optional.begin(), optional.end());
    std::set<std::string> seen;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar())
        fail(kv.first, path, "found " + found(kv.first) + " used as a key, expected a plain key name",
             "write " + example);
      const std::string key = kv.first.Scalar();
      const std::string key_path = path.empty() ? key : path + "." + key;
      if (!seen.insert(key).second) fail(kv.first, key_path, "key appears twice", "keep one of them");
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        std::string hint = "allowed keys here: " + join(allowed);
        for (const auto& a : allowed)
          if (edit_distance(key, a) <= 2) hint = "did you mean '" + a + "'? (allowed: " + join(allowed) + ")";
        fail(kv.first, key_path, "unknown key '" + key + "'", hint);
      }
    }
    for (const auto& r : required)
      if (!n[r]) fail(n, path.empty() ? r : path + "." + r, "missing required key '" + r + "'", "add it: " + example);
  }

  double number(const YAML::Node& n, const std::string& path, const std::string& expect) const {
    if (!n.IsScalar()) fail(n, path, "found " + found(n) + ", expected a number", "write " + expect);
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, path, "found " + found(n) + ", expected a number", "write " + expect);
    }
    if (!std::isfinite(v)) fail(n, path, "found " + found(n) + ", expected a finite number", "write " + expect);
    return v;
  }

  /// A number in (0, max] (a size, a mass, a scale).
  double positive(const YAML::Node& n, const std::string& path, const std::string& expect,
                  double max = limits::kMaxLength) const {
    const double v = number(n, path, expect);
    if (!(v > 0)) fail(n, path, "found " + found(n) + ", a size must be positive", "write " + expect);
    if (v > max) fail(n, path, "found " + found(n) + ", larger than the limit " + fmt(max), "write " + expect);
    return v;
  }

  /// What the numbers of a list are, for their range check.
  enum class Kind {
    kCoordinate,  ///< a position (m), |v| <= limits::kMaxCoordinate
    kLength,      ///< a size (m), in (0, max_length()]
    kAngle,       ///< a yaw (rad), |v| <= limits::kMaxYaw
  };

  /// Largest size of a shape: twice the larger side of the bounds once they are known (m).
  void set_max_length(double max) { max_length_ = std::min(max, limits::kMaxLength); }

  double value(const YAML::Node& n, const std::string& path, Kind kind, const std::string& expect) const {
    if (kind == Kind::kLength) return positive(n, path, expect, max_length_);
    const double v = number(n, path, expect);
    const double max = kind == Kind::kAngle ? limits::kMaxYaw : limits::kMaxCoordinate;
    if (std::abs(v) > max)
      fail(n, path,
           "found " + found(n) + ", outside [-" + fmt(max) + ", " + fmt(max) + "]" +
               (kind == Kind::kAngle ? " rad (angles are in radians)" : " m"),
           "write " + expect);
    return v;
  }

  /// A list of exactly one of the lengths in `sizes` of numbers; element i is of kinds[min(i, last)].
  std::vector<double> numbers(const YAML::Node& n, const std::string& path, std::vector<std::size_t> sizes,
                              const std::string& expect, const std::vector<Kind>& kinds) const {
    if (!n.IsSequence() || std::find(sizes.begin(), sizes.end(), n.size()) == sizes.end()) {
      std::string want;
      for (auto s : sizes) want += (want.empty() ? "" : " or ") + std::to_string(s);
      fail(n, path, "found " + found(n) + ", expected a list of " + want + " numbers", "write " + expect);
    }
    std::vector<double> v;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string p = path + "[" + std::to_string(i) + "]";
      v.push_back(value(n[i], p, kinds[std::min(i, kinds.size() - 1)], expect));
    }
    return v;
  }

  Vec2 point(const YAML::Node& n, const std::string& path) const {
    const auto v = numbers(n, path, {2}, "[x, y] in metres", {Kind::kCoordinate});
    return {v[0], v[1]};
  }

  std::string text(const YAML::Node& n, const std::string& path, const std::string& expect) const {
    if (!n.IsScalar() || n.Scalar().empty())
      fail(n, path, "found " + found(n) + ", expected a string", "write " + expect);
    return n.Scalar();
  }

  BoxShape box(const YAML::Node& n, const std::string& path) const {
    const auto s = numbers(n, path, {3}, "[size_x, size_y, size_z], all > 0 (m)", {Kind::kLength});
    return BoxShape{Vec3(s[0], s[1], s[2])};
  }

  CylinderShape cylinder(const YAML::Node& n, const std::string& path) const {
    const auto s = numbers(n, path, {2}, "[radius, height], both > 0 (m)", {Kind::kLength});
    return CylinderShape{s[0], s[1]};
  }

  Shape shape(const YAML::Node& n, const std::string& path, const std::filesystem::path& dir) const {
    const std::string example =
        "{box: [sx, sy, sz]}, {cylinder: [radius, height]}, {mesh: {file: F, scale: S}} or "
        "{compound: [{box: [sx, sy, sz], pose: [x, y]}, ...]}";
    if (!n.IsMap() || n.size() != 1) {
      if (n.IsMap() && n.size() == 0) fail(n, path, "found an empty map, expected one shape", "write " + example);
      if (n.IsMap()) fail(n, path, "found " + found(n) + ", expected exactly one shape kind", "write " + example);
      fail(n, path, "found " + found(n) + ", expected a map with one shape", "write " + example);
    }
    const auto kv = *n.begin();
    if (!kv.first.IsScalar())
      fail(kv.first, path,
           "found " + found(kv.first) + " used as the shape kind, expected box, cylinder, mesh or compound",
           "write " + example);
    const std::string kind = kv.first.Scalar();
    const std::string p = path + "." + kind;
    if (kind == "box") return box(kv.second, p);
    if (kind == "cylinder") return cylinder(kv.second, p);
    if (kind == "compound") return compound(kv.second, p);
    if (kind == "mesh") {
      const YAML::Node m = kv.second;
      check_map(m, p, {"file"}, {"scale"}, "{file: meshes/rock.stl, scale: 0.001}");
      const std::string rel = text(m["file"], p + ".file", "a mesh path relative to the scene file");
      const double scale = m["scale"] ? positive(m["scale"], p + ".scale",
                                                 "metres per file unit, > 0 (e.g. 0.001 for mm)",
                                                 limits::kMaxMeshScale)
                                      : 1.0;
      const std::filesystem::path resolved = (dir / rel).lexically_normal();
      std::error_code ec;
      if (!std::filesystem::exists(resolved, ec))
        fail(m["file"], p + ".file",
             "mesh file '" + rel + "' not found (looked for " + resolved.string() + ")",
             "fix the path; it is relative to the scene file");
      MeshShape mesh;
      try {
        mesh = load_mesh(resolved, scale);
      } catch (const InputError& e) {
        fail_nested(m["file"], p + ".file", e);
      }
      Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
      for (const auto& part : mesh.parts)
        for (const auto& v : part) {
          lo = lo.cwiseMin(v);
          hi = hi.cwiseMax(v);
        }
      const double reach = std::max(lo.head<2>().cwiseAbs().maxCoeff(), hi.head<2>().cwiseAbs().maxCoeff());
      const double extent = (hi - lo).maxCoeff();
      if (extent > max_length_ || reach > max_length_)
        fail(m["scale"] ? m["scale"] : m["file"], p + ".scale",
             "the mesh '" + rel + "' reaches " + fmt(std::max(extent, reach)) + " m from its origin after scale " +
                 fmt(scale) + ", more than the limit " + fmt(max_length_) + " m (twice the larger side of the bounds)",
             "check the scale (STL files are often in millimetres: scale 0.001)");
      return mesh;
    }
    std::string hint = "use box, cylinder, mesh or compound";
    for (const std::string k : {"box", "cylinder", "mesh", "compound"})
      if (edit_distance(kind, k) <= 2) hint = "did you mean '" + k + "'? (" + hint + ")";
    fail(kv.first, p, "unknown shape kind '" + kind + "'", hint);
  }

  /// [x, y] or [x, y, yaw] (m, rad).
  Pose2 pose(const YAML::Node& n, const std::string& path) const {
    const auto v = numbers(n, path, {2, 3}, "[x, y] or [x, y, yaw] (m, rad)",
                           {Kind::kCoordinate, Kind::kCoordinate, Kind::kAngle});
    return {v[0], v[1], v.size() == 3 ? v[2] : 0.0};
  }

  /// compound: a list of 1 to limits::kMaxCompoundParts parts {box: ... | cylinder: ..., pose: ...}.
  CompoundShape compound(const YAML::Node& n, const std::string& path) const {
    const std::string part_example = "{box: [sx, sy, sz], pose: [x, y]} or {cylinder: [radius, height], pose: [x, y]}";
    if (!n.IsSequence() || n.size() == 0)
      fail(n, path, "found " + found(n) + ", expected a non-empty list of parts",
           "write [" + part_example + ", ...] (poses in the object frame)");
    if (n.size() > limits::kMaxCompoundParts)
      fail(n, path,
           "found " + std::to_string(n.size()) + " parts, more than the limit " +
               std::to_string(limits::kMaxCompoundParts),
           "merge parts into fewer, larger boxes");
    CompoundShape c;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string p = path + "[" + std::to_string(i) + "]";
      const YAML::Node part = n[i];
      check_map(part, p, {"pose"}, {"box", "cylinder"}, part_example);
      if (static_cast<bool>(part["box"]) == static_cast<bool>(part["cylinder"]))
        fail(part, p, "found " + found(part) + ", expected exactly one of box and cylinder", "write " + part_example);
      CompoundPart cp;
      if (part["box"]) cp.shape = box(part["box"], p + ".box");
      else cp.shape = cylinder(part["cylinder"], p + ".cylinder");
      cp.pose = pose(part["pose"], p + ".pose");
      c.parts.push_back(cp);
    }
    return c;
  }

 private:
  std::string file_;
  double max_length_ = limits::kMaxLength;
};

/// True iff `name` is non-empty and only has characters [a-z0-9_-] (a hand-written check: std::regex
/// recurses per character and overflows the stack on long input).
bool valid_name(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

/// One YAML scene file being read: the parsed document, the scene filled in so far, and the node of
/// every key the consistency checks may name (for their line numbers).
class YamlScene {
 public:
  YamlScene(const std::filesystem::path& file, YAML::Node root)
      : file_(file), rd_(file.string()), root_(std::move(root)), dir_(file.parent_path()) {
    scene_.file = file;
  }

  Scene read() {
    const std::string top_example =
        "name, bounds, robot, agent_start, object, goal or goals (and optional obstacles, movables)";
    const bool several = root_.IsMap() && root_["goals"];
    if (several && root_["goal"])
      rd_.fail(root_["goals"], "goals", "found both goal and goals", "give one target as goal: or several as goals:");
    using Keys = std::vector<std::string>;
    rd_.check_map(root_, "", Keys{"name", "bounds", "robot", "agent_start", "object", several ? "goals" : "goal"},
                  {"obstacles", "movables"}, "a map with keys " + top_example);
    read_header();
    scene_.object = movable(root_["object"], "object", false);
    if (!several) read_goal();
    read_obstacles();
    read_movables();
    if (several) read_goals();
    detail::check_scene(scene_, source());
    return scene_;
  }

 private:
  void read_header() {
    const YAML::Node name = root_["name"];
    scene_.name = rd_.text(name, "name", "a name of lower-case letters, digits, '_' and '-'");
    if (scene_.name.size() > limits::kMaxNameLength)
      rd_.fail(name, "name",
               "found a name of " + std::to_string(scene_.name.size()) + " characters, more than the limit " +
                   std::to_string(limits::kMaxNameLength),
               "use a shorter name");
    if (!valid_name(scene_.name))
      rd_.fail(name, "name", "found " + found(name) + ", which has characters outside [a-z0-9_-]",
               "use only lower-case letters, digits, '_' and '-'");

    const YAML::Node bounds = remember("bounds", root_["bounds"]);
    const auto b =
        rd_.numbers(bounds, "bounds", {4}, "[xmin, ymin, xmax, ymax] in metres", {Reader::Kind::kCoordinate});
    if (!(b[0] < b[2]) || !(b[1] < b[3]))
      rd_.fail(bounds, "bounds", "found xmin " + fmt(b[0]) + ", ymin " + fmt(b[1]) + ", xmax " + fmt(b[2]) +
                                      ", ymax " + fmt(b[3]) + ": empty rectangle",
               "write [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax");
    scene_.bounds = {{b[0], b[1]}, {b[2], b[3]}};
    rd_.set_max_length(2.0 * scene_.bounds.size().maxCoeff());

    const std::string robot = rd_.text(root_["robot"], "robot", "the URDF path relative to the scene file");
    try {
      scene_.agent = load_agent_urdf((dir_ / robot).lexically_normal());
    } catch (const InputError& e) {
      rd_.fail_nested(root_["robot"], "robot", e);
    }
    scene_.agent_start = rd_.point(remember("agent_start", root_["agent_start"]), "agent_start");
  }

  /// The target (`object`, name optional) or a movable (`movables[i]`, name required).
  MovableObject movable(const YAML::Node& n, const std::string& path, bool named) {
    const std::string example = std::string("{") + (named ? "name: box1, " : "") +
                                "shape: {box: [0.9, 0.1, 0.1]}, start: [x, y]}";
    using Keys = std::vector<std::string>;
    rd_.check_map(n, path, named ? Keys{"name", "shape", "start"} : Keys{"shape", "start"},
                  named ? Keys{"mass"} : Keys{"mass", "name"}, example);
    MovableObject m;
    if (n["name"]) m.name = rd_.text(remember(path + ".name", n["name"]), path + ".name", "a name of [A-Za-z0-9_.-]");
    m.shape = rd_.shape(remember(path + ".shape", n["shape"]), path + ".shape", dir_);
    const Pose2 start = rd_.pose(remember(path + ".start", n["start"]), path + ".start");
    m.start = start.position();
    m.yaw = start.yaw;
    m.shape = turned(m.shape, start.yaw);  // a turned start is part of the rigid shape (DESIGN.md 2b)
    if (n["mass"]) m.mass = rd_.positive(n["mass"], path + ".mass", "the object mass in kg, > 0", limits::kMaxMass);
    return m;
  }

  void read_goal() {
    const YAML::Node goal = remember("goal", root_["goal"]);
    rd_.check_map(goal, "goal", {"center", "size"}, {"yaw", "yaw_tolerance"},
                  "{center: [x, y], size: [sx, sy]} (optional yaw: rad, yaw_tolerance: rad)");
    const Vec2 gc = rd_.point(goal["center"], "goal.center");
    const auto gs =
        rd_.numbers(goal["size"], "goal.size", {2}, "[size_x, size_y], both > 0 (m)", {Reader::Kind::kLength});
    scene_.goal = {gc - 0.5 * Vec2(gs[0], gs[1]), gc + 0.5 * Vec2(gs[0], gs[1])};
    scene_.goal_yaw = goal_yaw(goal, "goal");
  }

  /// The optional `yaw` and `yaw_tolerance` of the goal map `goal` at `path` (DESIGN.md 2b).
  std::optional<GoalYaw> goal_yaw(const YAML::Node& goal, const std::string& path) const {
    const YAML::Node yaw = goal["yaw"], tolerance = goal["yaw_tolerance"];
    if (!yaw) {
      if (tolerance)
        rd_.fail(tolerance, path + ".yaw_tolerance", "found a yaw tolerance but no goal yaw",
                 "add " + path + ".yaw (rad) or remove the tolerance (without a yaw any orientation counts)");
      return std::nullopt;
    }
    GoalYaw g;
    g.yaw = rd_.value(yaw, path + ".yaw", Reader::Kind::kAngle, "the object's final yaw in radians");
    if (tolerance) {
      const std::string expect = "a tolerance in [0, 3.1416] rad (default " + fmt(kDefaultYawToleranceRad) + ")";
      g.tolerance = rd_.number(tolerance, path + ".yaw_tolerance", expect);
      if (g.tolerance < 0.0 || g.tolerance > M_PI)
        rd_.fail(tolerance, path + ".yaw_tolerance", "found " + found(tolerance) + ", outside [0, pi] rad",
                 "write " + expect);
    }
    return g;
  }

  /// `goals: [{object: NAME, center: [x, y], size: [sx, sy]}, ...]` (DESIGN.md 2b): one entry per
  /// movable that must end in its rectangle, each movable once. The first goal's object becomes
  /// Scene::object (the file's `object`, if another, takes its place among the movables).
  void read_goals() {
    const YAML::Node n = list("goals", limits::kMaxMovables + 1, "{object: NAME, center: [x, y], size: [sx, sy]}",
                              "give at most one goal per movable");
    if (n.size() == 0)
      rd_.fail(root_["goals"], "goals", "found an empty list", "give at least one {object: NAME, center, size}");
    std::vector<std::string> names{scene_.object.name};
    for (const auto& m : scene_.movables) names.push_back(m.name);
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string p = "goals[" + std::to_string(i) + "]";
      const YAML::Node g = remember(p, n[i]);
      rd_.check_map(g, p, {"object", "center", "size"}, {}, "{object: NAME, center: [x, y], size: [sx, sy]}");
      Goal goal;
      goal.object = rd_.text(remember(p + ".object", g["object"]), p + ".object", "the name of a movable");
      if (std::find(names.begin(), names.end(), goal.object) == names.end()) {
        std::string known;
        for (const auto& name : names) known += (known.empty() ? "'" : ", '") + name + "'";
        rd_.fail(g["object"], p + ".object", "no movable is named '" + goal.object + "'",
                 "name one of " + known + " (object.name, movables[i].name)");
      }
      for (const auto& other : scene_.goals)
        if (other.object == goal.object)
          rd_.fail(g["object"], p + ".object", "a second goal for '" + goal.object + "'",
                   "give each movable at most one goal");
      const Vec2 c = rd_.point(remember(p + ".center", g["center"]), p + ".center");
      const auto sz = rd_.numbers(remember(p + ".size", g["size"]), p + ".size", {2}, "[size_x, size_y], both > 0 (m)",
                                  {Reader::Kind::kLength});
      goal.region = {c - 0.5 * Vec2(sz[0], sz[1]), c + 0.5 * Vec2(sz[0], sz[1])};
      scene_.goals.push_back(goal);
    }
    detail::make_first_goal_the_target(scene_);
  }

  /// A list under `key` (absent or null: none), at most `max` long.
  const YAML::Node list(const std::string& key, std::size_t max, const std::string& example, const std::string& fix) {
    const YAML::Node n = root_[key];
    if (!n || n.IsNull()) return YAML::Node(YAML::NodeType::Sequence);
    if (!n.IsSequence()) rd_.fail(n, key, "found " + found(n) + ", expected a list", "write a list of " + example);
    if (n.size() > max)
      rd_.fail(n, key, "found " + std::to_string(n.size()) + " " + key + ", more than the limit " + std::to_string(max),
               fix);
    return n;
  }

  void read_obstacles() {
    const YAML::Node obstacles = list("obstacles", limits::kMaxObstacles, "{shape: ..., pose: [x, y] or [x, y, yaw]}",
                                      "merge obstacles into fewer, larger shapes");
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const std::string p = "obstacles[" + std::to_string(i) + "]";
      const YAML::Node o = remember(p, obstacles[i]);
      rd_.check_map(o, p, {"shape", "pose"}, {}, "{shape: {box: [sx, sy, sz]}, pose: [x, y] or [x, y, yaw]}");
      Obstacle ob;
      ob.shape = rd_.shape(o["shape"], p + ".shape", dir_);
      ob.pose = rd_.pose(o["pose"], p + ".pose");
      scene_.obstacles.push_back(std::move(ob));
    }
  }

  void read_movables() {
    const YAML::Node movables = list("movables", limits::kMaxMovables, "{name: N, shape: ..., start: [x, y]}",
                                     "keep at most " + std::to_string(limits::kMaxMovables) + " movables");
    for (std::size_t i = 0; i < movables.size(); ++i)
      scene_.movables.push_back(movable(movables[i], "movables[" + std::to_string(i) + "]", true));
  }

  const YAML::Node& remember(const std::string& key, const YAML::Node& n) { return nodes_[key] = n; }

  /// Keys located by their nodes' lines; a key not remembered (e.g. goal.center) by its parent's.
  detail::SceneSource source() const {
    const std::string f = file_.string();
    auto at = [this, f](const std::string& key) {
      std::string k = key;
      for (auto it = nodes_.find(k); ; it = nodes_.find(k)) {
        if (it != nodes_.end() && it->second.IsDefined() && it->second.Mark().line >= 0)
          return f + ":" + std::to_string(it->second.Mark().line + 1) + ": " + key;
        const auto dot = k.find_last_of('.');
        if (dot == std::string::npos) return f + ": " + key;
        k = k.substr(0, dot);
      }
    };
    return {at, [](const std::string& key) { return key; }};
  }

  std::filesystem::path file_;
  Reader rd_;
  YAML::Node root_;
  std::filesystem::path dir_;
  Scene scene_;
  std::map<std::string, YAML::Node> nodes_;
};

}  // namespace

namespace detail {

Scene read_yaml_scene(const std::filesystem::path& file) {
  const std::string f = file.string();
  YAML::Node root;
  try {
    root = YAML::LoadFile(f);
  } catch (const YAML::BadFile&) {
    throw InputError(f + ": cannot read the scene file; check its permissions");
  } catch (const YAML::Exception& e) {
    throw InputError(f + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": malformed YAML (" + e.msg + "); fix the syntax there (indentation, brackets, colons)");
  }
  if (root.IsNull() || !root.IsDefined())
    throw InputError(f + ": the scene file is empty; write a map with keys name, bounds, robot, agent_start, "
                     "object, goal (and optional obstacles, movables)");
  return YamlScene(file, root).read();
}

}  // namespace detail
}  // namespace regrasp
