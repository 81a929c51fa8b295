// Loading and validating scene files (DESIGN.md section 2) with yaml-cpp. Every problem becomes one
// InputError line: "<file>:<line>: <key path>: <what was found>; <what is expected>".
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "core/format.h"
#include "core/limits.h"
#include "core/scene.h"

namespace regrasp {
namespace {

using detail::fmt;
std::string fmt(const Vec2& p) { return "(" + fmt(p.x()) + ", " + fmt(p.y()) + ")"; }
std::string fmt(const Rect& r) {
  return "[" + fmt(r.lo.x()) + ", " + fmt(r.hi.x()) + "] x [" + fmt(r.lo.y()) + ", " + fmt(r.hi.y()) + "]";
}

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

  Shape shape(const YAML::Node& n, const std::string& path, const std::filesystem::path& dir) const {
    const std::string example = "{box: [sx, sy, sz]}, {cylinder: [radius, height]} or {mesh: {file: F, scale: S}}";
    if (!n.IsMap() || n.size() != 1) {
      if (n.IsMap() && n.size() == 0) fail(n, path, "found an empty map, expected one shape", "write " + example);
      if (n.IsMap()) fail(n, path, "found " + found(n) + ", expected exactly one shape kind", "write " + example);
      fail(n, path, "found " + found(n) + ", expected a map with one shape", "write " + example);
    }
    const auto kv = *n.begin();
    if (!kv.first.IsScalar())
      fail(kv.first, path, "found " + found(kv.first) + " used as the shape kind, expected box, cylinder or mesh",
           "write " + example);
    const std::string kind = kv.first.Scalar();
    const std::string p = path + "." + kind;
    if (kind == "box") {
      const auto s = numbers(kv.second, p, {3}, "[size_x, size_y, size_z], all > 0 (m)", {Kind::kLength});
      return BoxShape{Vec3(s[0], s[1], s[2])};
    }
    if (kind == "cylinder") {
      const auto s = numbers(kv.second, p, {2}, "[radius, height], both > 0 (m)", {Kind::kLength});
      return CylinderShape{s[0], s[1]};
    }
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
    std::string hint = "use box, cylinder or mesh";
    for (const std::string k : {"box", "cylinder", "mesh"})
      if (edit_distance(kind, k) <= 2) hint = "did you mean '" + k + "'? (" + hint + ")";
    fail(kv.first, p, "unknown shape kind '" + kind + "'", hint);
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

Footprint agent_disc(const Vec2& p_WA, double radius) { return Footprint{{}, {{p_WA, radius}}}; }

/// Axis-aligned bounding box of a footprint.
Rect bbox(const Footprint& f) {
  const double inf = std::numeric_limits<double>::infinity();
  Rect r{{inf, inf}, {-inf, -inf}};
  for (const auto& poly : f.polygons)
    for (const auto& v : poly) {
      r.lo = r.lo.cwiseMin(v);
      r.hi = r.hi.cwiseMax(v);
    }
  for (const auto& [c, rad] : f.discs) {
    r.lo = r.lo.cwiseMin(c - Vec2(rad, rad));
    r.hi = r.hi.cwiseMax(c + Vec2(rad, rad));
  }
  return r;
}

Rect intersect(const Rect& a, const Rect& b) { return {a.lo.cwiseMax(b.lo), a.hi.cwiseMin(b.hi)}; }

}  // namespace

Rect Scene::agent_center_bounds() const { return intersect(bounds.shrunk(agent.radius), agent.joint_limits); }

Rect Scene::object_center_bounds() const {
  const Rect box = bbox(footprint(object.shape, Pose2{}));
  return {bounds.lo - box.lo, bounds.hi - box.hi};
}

Scene load_scene(const std::filesystem::path& file) {
  const std::string f = file.string();
  Reader rd(f);
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(f + ": scene file not found; check the path");
  if (std::filesystem::is_directory(file, ec)) throw InputError(f + ": is a directory; name a .yaml scene file");
  YAML::Node root;
  try {
    root = YAML::LoadFile(f);
  } catch (const YAML::BadFile&) {
    throw InputError(f + ": cannot read the scene file; check its permissions");
  } catch (const YAML::Exception& e) {
    throw InputError(f + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                     ": malformed YAML (" + e.msg + "); fix the syntax there (indentation, brackets, colons)");
  }
  const std::string top_example = "name, bounds, robot, agent_start, object, goal (and optional obstacles)";
  if (root.IsNull() || !root.IsDefined())
    throw InputError(f + ": the scene file is empty; write a map with keys " + top_example);
  rd.check_map(root, "", {"name", "bounds", "robot", "agent_start", "object", "goal"}, {"obstacles"},
               "a map with keys " + top_example);
  const std::filesystem::path dir = file.parent_path();

  Scene scene;
  scene.file = file;
  scene.name = rd.text(root["name"], "name", "a name of lower-case letters, digits, '_' and '-'");
  if (scene.name.size() > limits::kMaxNameLength)
    rd.fail(root["name"], "name",
            "found a name of " + std::to_string(scene.name.size()) + " characters, more than the limit " +
                std::to_string(limits::kMaxNameLength),
            "use a shorter name");
  if (!valid_name(scene.name))
    rd.fail(root["name"], "name", "found " + found(root["name"]) + ", which has characters outside [a-z0-9_-]",
            "use only lower-case letters, digits, '_' and '-'");

  const auto b = rd.numbers(root["bounds"], "bounds", {4}, "[xmin, ymin, xmax, ymax] in metres",
                            {Reader::Kind::kCoordinate});
  if (!(b[0] < b[2]) || !(b[1] < b[3]))
    rd.fail(root["bounds"], "bounds", "found xmin " + fmt(b[0]) + ", ymin " + fmt(b[1]) + ", xmax " + fmt(b[2]) +
                                          ", ymax " + fmt(b[3]) + ": empty rectangle",
            "write [xmin, ymin, xmax, ymax] with xmin < xmax and ymin < ymax");
  scene.bounds = {{b[0], b[1]}, {b[2], b[3]}};
  rd.set_max_length(2.0 * scene.bounds.size().maxCoeff());

  const std::string robot = rd.text(root["robot"], "robot", "the URDF path relative to the scene file");
  try {
    scene.agent = load_agent_urdf((dir / robot).lexically_normal());
  } catch (const InputError& e) {
    rd.fail_nested(root["robot"], "robot", e);
  }
  scene.agent_start = rd.point(root["agent_start"], "agent_start");

  const YAML::Node obj = root["object"];
  rd.check_map(obj, "object", {"shape", "start"}, {"mass"}, "{shape: {box: [0.9, 0.1, 0.1]}, start: [x, y]}");
  scene.object.shape = rd.shape(obj["shape"], "object.shape", dir);
  scene.object.start = rd.point(obj["start"], "object.start");
  if (obj["mass"])
    scene.object.mass = rd.positive(obj["mass"], "object.mass", "the object mass in kg, > 0", limits::kMaxMass);

  const YAML::Node goal = root["goal"];
  rd.check_map(goal, "goal", {"center", "size"}, {}, "{center: [x, y], size: [sx, sy]}");
  const Vec2 gc = rd.point(goal["center"], "goal.center");
  const auto gs = rd.numbers(goal["size"], "goal.size", {2}, "[size_x, size_y], both > 0 (m)",
                                {Reader::Kind::kLength});
  scene.goal = {gc - 0.5 * Vec2(gs[0], gs[1]), gc + 0.5 * Vec2(gs[0], gs[1])};

  const YAML::Node obstacles = root["obstacles"];
  if (obstacles && !obstacles.IsNull()) {
    if (!obstacles.IsSequence())
      rd.fail(obstacles, "obstacles", "found " + found(obstacles) + ", expected a list",
              "write a list of {shape: ..., pose: [x, y] or [x, y, yaw]}");
    if (obstacles.size() > limits::kMaxObstacles)
      rd.fail(obstacles, "obstacles",
              "found " + std::to_string(obstacles.size()) + " obstacles, more than the limit " +
                  std::to_string(limits::kMaxObstacles),
              "merge obstacles into fewer, larger shapes");
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const std::string p = "obstacles[" + std::to_string(i) + "]";
      const YAML::Node o = obstacles[i];
      rd.check_map(o, p, {"shape", "pose"}, {}, "{shape: {box: [sx, sy, sz]}, pose: [x, y] or [x, y, yaw]}");
      Obstacle ob;
      ob.shape = rd.shape(o["shape"], p + ".shape", dir);
      const auto pose = rd.numbers(o["pose"], p + ".pose", {2, 3}, "[x, y] or [x, y, yaw] (m, rad)",
                                 {Reader::Kind::kCoordinate, Reader::Kind::kCoordinate, Reader::Kind::kAngle});
      ob.pose = {pose[0], pose[1], pose.size() == 3 ? pose[2] : 0.0};
      scene.obstacles.push_back(std::move(ob));
    }
  }

  // Consistency: everything starts inside the bounds and free of collisions.
  const Rect agent_box = scene.agent_center_bounds();
  if (agent_box.empty())
    rd.fail(root["bounds"], "bounds",
            "no room for the agent: bounds " + fmt(scene.bounds) + " shrunk by its radius " +
                fmt(scene.agent.radius) + " m and cut by the URDF joint limits " + fmt(scene.agent.joint_limits) +
                " leave nothing",
            "enlarge the bounds or widen the joint limits");
  if (!agent_box.contains(scene.agent_start))
    rd.fail(root["agent_start"], "agent_start",
            "the agent centre " + fmt(scene.agent_start) + " is outside " + fmt(agent_box) +
                " (bounds shrunk by the agent radius " + fmt(scene.agent.radius) + " m, cut by the joint limits)",
            "move agent_start inside that rectangle");
  const Rect object_box = scene.object_center_bounds();
  if (object_box.empty())
    rd.fail(obj["shape"], "object.shape", "the object (" + describe(scene.object.shape) + ") does not fit in bounds " +
                                              fmt(scene.bounds),
            "make the object smaller or the bounds larger");
  if (!object_box.contains(scene.object.start))
    rd.fail(obj["start"], "object.start",
            "the object centre " + fmt(scene.object.start) + " is outside " + fmt(object_box) +
                " (bounds shrunk by the object's half extents)",
            "move object.start inside that rectangle");
  const Rect goal_in = intersect(scene.goal, scene.bounds);
  if (goal_in.lo != scene.goal.lo || goal_in.hi != scene.goal.hi)
    rd.fail(goal, "goal", "the goal rectangle " + fmt(scene.goal) + " reaches outside bounds " + fmt(scene.bounds),
            "move goal.center or shrink goal.size so that the goal lies inside the bounds");
  if (intersect(scene.goal, object_box).empty())
    rd.fail(goal, "goal",
            "no object centre in the goal " + fmt(scene.goal) + " keeps the object inside the bounds (object centres "
            "must stay in " + fmt(object_box) + ")",
            "move the goal away from the boundary");

  const Footprint object_fp = footprint(scene.object.shape, Pose2{scene.object.start.x(), scene.object.start.y(), 0});
  const Footprint agent_fp = agent_disc(scene.agent_start, scene.agent.radius);
  if (overlaps(agent_fp, object_fp))
    rd.fail(root["agent_start"], "agent_start",
            "the agent disc (radius " + fmt(scene.agent.radius) + " m) at " + fmt(scene.agent_start) +
                " overlaps the object at " + fmt(scene.object.start),
            "move agent_start or object.start apart");
  for (std::size_t i = 0; i < scene.obstacles.size(); ++i) {
    const auto& ob = scene.obstacles[i];
    const Footprint fp = footprint(ob.shape, ob.pose);
    const std::string what = "obstacles[" + std::to_string(i) + "] (" + describe(ob.shape) + " at " +
                             fmt(ob.pose.position()) + ")";
    if (overlaps(object_fp, fp))
      rd.fail(obj["start"], "object.start",
              "the object at " + fmt(scene.object.start) + " starts in collision with " + what,
              "move object.start or that obstacle");
    if (overlaps(agent_fp, fp))
      rd.fail(root["agent_start"], "agent_start",
              "the agent disc (radius " + fmt(scene.agent.radius) + " m) at " + fmt(scene.agent_start) +
                  " starts in collision with " + what,
              "move agent_start or that obstacle");
  }
  return scene;
}

}  // namespace regrasp
