// Mapping a parsed rai `.g` world to a Scene (rai_g.h has the rules): frames and their attributes,
// world poses through the parent chain, roles, then the scene checked as every scene is.
#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/format.h"
#include "core/limits.h"
#include "core/rai_g.h"
#include "core/scene_check.h"

namespace regrasp {
namespace {

using detail::fmt;
using rai::Item;
using rai::Value;

/// A rigid transformation in 3-D: position (m) and unit quaternion.
struct Transform final {
  Vec3 p{0.0, 0.0, 0.0};
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Transform operator*(const Transform& b) const { return {p + q * b.p, (q * b.q).normalized()}; }
};

/// Half the side of the goal square of a (poseEq POSE OBJ) term (m): rai's poseEq is an equality;
/// the planners place into a rectangle, and 1 cm is within the NLP's grasp anchor tolerance (2 cm).
constexpr double kPoseEqTolM = 0.01;

/// Keys whose values shape the scene, and keys read but without meaning for a planar scene.
const std::set<std::string> kUsedKeys = {"shape", "type", "size", "Q", "X", "joint", "limits", "contact", "logical"};
const std::set<std::string> kIgnoredKeys = {"color",         "friction", "mass",  "inertia", "nomass",
                                            "sampleUniform", "width",    "height", "focalLength", "zRange"};
const std::set<std::string> kRoles = {"gripper", "object", "table", "is_gripper", "is_object", "is_place", "is_pose"};

/// One frame of the world with what the scene needs of it.
struct Frame final {
  const Item* item = nullptr;
  std::map<std::string, const Item*> attrs;
  int parent = -1;
  std::string joint;  ///< "", "rigid" or "transXY"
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

std::string scene_name(const std::filesystem::path& file) {
  std::string name;
  for (char c : file.stem().string()) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    name += ok ? c : '_';
  }
  if (name.empty()) name = "scene";
  return name.substr(0, limits::kMaxNameLength);
}

/// Text of a number for the URDF (round trip exact).
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// The disc agent's URDF, as robots/disc_agent.urdf: radius r and height h (m), centre limits (m).
std::string disc_urdf(const std::string& name, double r, double h, const Rect& limits) {
  const std::string inertia = num(1.0 * (3 * r * r + h * h) / 12.0), izz = num(0.5 * r * r);
  auto joint = [](const char* j, const char* parent, const char* child, const char* origin, const char* axis, double lo,
                  double hi) {
    return std::string("  <joint name=\"") + j + "\" type=\"prismatic\">\n    <parent link=\"" + parent +
           "\"/><child link=\"" + child + "\"/>" + origin + "\n    <axis xyz=\"" + axis + "\"/><limit lower=\"" +
           num(lo) + "\" upper=\"" + num(hi) + "\" effort=\"100\" velocity=\"2.0\"/>\n  </joint>\n";
  };
  const std::string origin = "<origin xyz=\"0 0 " + num(0.5 * h) + "\"/>";
  return "<?xml version=\"1.0\"?>\n<!-- Built in memory from a rai .g gripper frame. -->\n<robot name=\"" + name +
         "\">\n  <link name=\"world\"/>\n  <link name=\"slider_x\">\n    <inertial><mass value=\"0.5\"/><inertia "
         "ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/></inertial>\n  </link>\n"
         "  <link name=\"agent\">\n    <inertial><mass value=\"1.0\"/><inertia ixx=\"" +
         inertia + "\" ixy=\"0\" ixz=\"0\" iyy=\"" + inertia + "\" iyz=\"0\" izz=\"" + izz + "\"/></inertial>\n" +
         "    <collision><geometry><cylinder radius=\"" + num(r) + "\" length=\"" + num(h) +
         "\"/></geometry></collision>\n  </link>\n" +
         joint("x", "world", "slider_x", origin.c_str(), "1 0 0", limits.lo.x(), limits.hi.x()) +
         joint("y", "slider_x", "agent", "", "0 1 0", limits.lo.y(), limits.hi.y()) + "</robot>\n";
}

/// Reads one world: frames, poses, roles, and the scene made of them. Methods throw InputError.
class RaiScene final {
 public:
  explicit RaiScene(const std::filesystem::path& file) : file_(file) {}

  Scene build() {
    items_ = rai::read_g_file(file_);
    collect();
    for (Frame& f : frames_) read_attributes(f);
    lgp_dialect_ = std::any_of(frames_.begin(), frames_.end(), [](const Frame& f) {
      return f.roles.count("is_gripper") || f.roles.count("is_object") || f.roles.count("is_place") ||
             f.roles.count("is_pose");
    });
    read_terminal();
    for (std::size_t i = 0; i < frames_.size(); ++i) (void)world(static_cast<int>(i));
    find_owners();
    Scene s;
    s.file = file_;
    s.name = scene_name(file_);
    s.bounds = floor_bounds();
    read_agent(s);
    read_movables(s);
    read_goal(s);
    read_obstacles(s);
    detail::check_scene(s, source());
    return s;
  }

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
  void collect() {
    for (const Item& it : items_) {
      if (it.value.kind != Value::Kind::kGraph)
        throw InputError(it.file.string() + ":" + std::to_string(it.line) + ": " + it.key + ": found " +
                         rai::describe(it.value) +
                         " at the top level, expected a frame { ... } or an Include; "
                         "only frames and Includes are supported");
      if (frames_.size() >= limits::kMaxObstacles)
        throw InputError(it.file.string() + ":" + std::to_string(it.line) + ": " + it.key +
                         ": more frames than the limit " + std::to_string(limits::kMaxObstacles) +
                         "; merge walls into fewer, larger boxes");
      if (!index_.emplace(it.key, static_cast<int>(frames_.size())).second) second_.emplace(it.key, frames_.size());
      Frame f;
      f.item = &it;
      frames_.push_back(std::move(f));
    }
    for (Frame& f : frames_) {
      if (f.item->parent.empty()) continue;
      const auto p = index_.find(f.item->parent);
      if (p == index_.end())
        fail(f, "", "the parent frame '" + f.item->parent + "' is not defined", "define it or fix the name");
      f.parent = unique(f.item->parent, "parent");
    }
  }

  /// The frame called `name`, which must be the only one of that name (`role` says why it matters).
  int unique(const std::string& name, const std::string& role) const {
    const auto it = index_.find(name);
    if (it == index_.end()) return -1;
    if (const auto again = second_.find(name); again != second_.end()) {
      const Item& a = *frames_[static_cast<std::size_t>(it->second)].item;
      const Item& b = *frames_[again->second].item;
      throw InputError(b.file.string() + ":" + std::to_string(b.line) + ": " + name +
                       ": a second frame of this name (" + "the first is at " + a.file.string() + ":" +
                       std::to_string(a.line) + ") used as the " + role + "; give the frames their own names");
    }
    return it->second;
  }

  /// The attributes of a frame: known keys only, each once, with values of the right kind.
  void read_attributes(Frame& f) {
    for (const Item& a : f.item->value.items) {
      if (!kUsedKeys.count(a.key) && !kIgnoredKeys.count(a.key))
        throw InputError(a.file.string() + ":" + std::to_string(a.line) + ": " + f.name() + "." + a.key +
                         ": unsupported key '" + a.key +
                         "'; supported: shape (or type), size, Q, X, joint, limits, contact, logical (color, "
                         "friction, mass, inertia, nomass, sampleUniform, width, height, focalLength, zRange are read and ignored)");
      if (!f.attrs.emplace(a.key, &a).second) fail(f, a.key, "the key appears twice in this frame", "keep one");
    }
    if (f.attr("shape") && f.attr("type")) fail(f, "type", "the frame has both shape and type", "keep shape");
    if (const Item* j = f.attr("joint")) {
      if (j->value.kind == Value::Kind::kWord && j->value.text == "transXYPhi")
        fail(f, "joint", "joint:transXYPhi (an agent that turns) is not supported yet",
             "use joint:transXY (the agent translates only); turning agents are planned for a later version");
      if (j->value.kind != Value::Kind::kWord || (j->value.text != "rigid" && j->value.text != "transXY"))
        fail(f, "joint", "found " + rai::describe(j->value) + ", an unsupported joint",
             "use joint:transXY for the agent (it translates) or joint:rigid for a movable");
      f.joint = j->value.text;
    }
    if (const Item* c = f.attr("contact")) {
      if (c->value.kind == Value::Kind::kFlag) f.collides = true;
      else if (c->value.kind == Value::Kind::kNumber) f.collides = c->value.number != 0.0;
      else
        fail(f, "contact", "found " + rai::describe(c->value) + ", expected a number", "write contact:1 or contact:0");
    }
    if (const Item* l = f.attr("logical")) {
      if (l->value.kind != Value::Kind::kGraph)
        fail(f, "logical", "found " + rai::describe(l->value) + ", expected a set of roles",
             "write logical:{ object }");
      for (const Item& r : l->value.items) {
        if (r.value.kind != Value::Kind::kFlag || !kRoles.count(r.key))
          fail(f, "logical", "unsupported role '" + r.key + "'",
               "use gripper (the agent), object (a movable) or table, or the 23-lgp-benchmarks roles is_gripper, "
               "is_object, is_place, is_pose");
        f.roles.insert(r.key);
      }
      // The 23-lgp-benchmarks dialect (rai_g.h): its roles as the ones above.
      if (f.roles.count("is_gripper")) f.roles.insert("gripper");
      if (f.roles.count("is_object")) f.roles.insert("object");
      if (f.roles.count("is_place") && f.collides) f.roles.insert("table");
    }
    f.shape = read_shape(f);
  }

  /// The size list of a frame: `count` numbers, the first `positive` of them > 0, all finite, small.
  std::vector<double> sizes(const Frame& f, std::size_t count, std::size_t positive, const std::string& expect) const {
    const Item* s = f.attr("size");
    if (!s) fail(f, "", "a shape needs a size", "add size:" + expect);
    if (s->value.kind != Value::Kind::kNumbers || s->value.numbers.size() != count)
      fail(f, "size", "found " + rai::describe(s->value) + ", expected " + std::to_string(count) + " numbers",
           "write size:" + expect);
    const auto& v = s->value.numbers;
    for (std::size_t i = 0; i < count; ++i)
      if ((i < positive && !(v[i] > 0.0)) || v[i] < 0.0 || v[i] > limits::kMaxLength)
        fail(f, "size", "size[" + std::to_string(i) + "] = " + fmt(v[i]) + " is out of range",
             "write size:" + expect + " with sizes > 0 (m)");
    return v;
  }

  /// The planar shape of a frame (none without a shape key, or for a picture-only camera or marker).
  std::optional<Shape> read_shape(const Frame& f) const {
    const Item* k = f.attr("shape") ? f.attr("shape") : f.attr("type");
    if (!k) return std::nullopt;
    const std::string key = f.attr("shape") ? "shape" : "type";
    const std::string kind = k->value.kind == Value::Kind::kWord ? k->value.text : "";
    if ((kind == "camera" || kind == "marker") && !f.collides) return std::nullopt;
    if (kind == "ssBox") {
      const auto s = sizes(f, 4, 3, "[sx sy sz r]");
      return BoxShape{Vec3(s[0], s[1], s[2])};
    }
    if (kind == "box") {
      const auto s = sizes(f, 3, 3, "[sx sy sz]");
      return BoxShape{Vec3(s[0], s[1], s[2])};
    }
    if (kind == "ssCylinder") {
      const auto s = sizes(f, 3, 2, "[h r c]");
      return CylinderShape{s[1], s[0]};
    }
    if (kind == "cylinder") {
      const auto s = sizes(f, 2, 2, "[h r]");
      return CylinderShape{s[1], s[0]};
    }
    fail(f, key,
         "found " + rai::describe(k->value) + ", an unsupported shape" +
             (kind == "camera" || kind == "marker" ? " for a frame with contact" : ""),
         "use ssBox, box, ssCylinder or cylinder (camera and marker only without contact)");
  }

  Transform transform_of(const Frame& f, const std::string& key) const;
  Transform transform_numbers(const Frame& f, const std::string& key, const std::vector<double>& n) const;
  Transform transform_text(const Frame& f, const std::string& key, const std::string& text) const;

  /// The pose of frame i in the world: its parents' first (without recursion: chains may be long).
  const Transform& world(int i) {
    std::vector<int> chain;  // i and its ancestors without a pose yet, nearest first
    for (int k = i; k >= 0 && frames_[static_cast<std::size_t>(k)].pose_state != 2;
         k = frames_[static_cast<std::size_t>(k)].parent) {
      Frame& f = frames_[static_cast<std::size_t>(k)];
      if (f.pose_state == 1) fail(f, "", "the frame is its own ancestor (a cycle of parents)", "break the cycle");
      f.pose_state = 1;
      chain.push_back(k);
    }
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      Frame& f = frames_[static_cast<std::size_t>(*it)];
      const Transform base = f.parent >= 0 ? frames_[static_cast<std::size_t>(f.parent)].X : Transform{};
      f.X = f.attr("Q") ? base * transform_of(f, "Q") : f.attr("X") ? transform_of(f, "X") : base;
      f.pose_state = 2;
    }
    return frames_[static_cast<std::size_t>(i)].X;
  }

  /// owner_[i]: the nearest frame at or above frame i that has a joint (the body i moves with), -1 if
  /// none. Runs after world(), so the parent chains are free of cycles.
  void find_owners() {
    owner_.assign(frames_.size(), -2);  // -2: not known yet
    std::vector<int> chain;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      chain.clear();
      int k = static_cast<int>(i);
      while (k >= 0 && owner_[static_cast<std::size_t>(k)] == -2 &&
             frames_[static_cast<std::size_t>(k)].joint.empty()) {
        chain.push_back(k);
        k = frames_[static_cast<std::size_t>(k)].parent;
      }
      if (k >= 0 && owner_[static_cast<std::size_t>(k)] == -2) owner_[static_cast<std::size_t>(k)] = k;
      const int owner = k < 0 ? -1 : owner_[static_cast<std::size_t>(k)];
      for (int c : chain) owner_[static_cast<std::size_t>(c)] = owner;
    }
  }

  /// The frames that move with frame `body` (itself included).
  std::vector<int> owned_by(int body) const {
    std::vector<int> out;
    for (std::size_t i = 0; i < frames_.size(); ++i)
      if (owner_[i] == body) out.push_back(static_cast<int>(i));
    return out;
  }

  /// A joint below the agent or a movable is not supported (they are single rigid bodies).
  void check_nested_joints(int body, const std::string& what) const {
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (!f.joint.empty() && f.parent >= 0 && owner_[static_cast<std::size_t>(f.parent)] == body)
        fail(f, "joint", "a joint inside " + what + " '" + frames_[static_cast<std::size_t>(body)].name() + "'",
             "it moves as one rigid body: remove the joint");
    }
  }

  /// The planar pose of a frame that may only turn about z.
  Pose2 planar(const Frame& f) const {
    const Eigen::Quaterniond& q = f.X.q;
    if (std::abs(q.x()) > 1e-6 || std::abs(q.y()) > 1e-6) {
      const std::string key = f.attr("Q") ? "Q" : f.attr("X") ? "X" : "";
      fail(f, key, "the frame is tilted (its rotation is not about z)", "turn it about z only; the scene is planar");
    }
    return {f.X.p.x(), f.X.p.y(), 2.0 * std::atan2(q.z(), q.w())};
  }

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

Transform RaiScene::transform_of(const Frame& f, const std::string& key) const {
  const Value& v = f.attr(key)->value;
  if (v.kind == Value::Kind::kText) return transform_text(f, key, v.text);
  if (v.kind != Value::Kind::kNumbers)
    fail(f, key, "found " + rai::describe(v) + ", expected a pose",
         "write [x y z], [qw qx qy qz], [x y z qw qx qy qz] or <t(x y z) d(deg ax ay az)>");
  return transform_numbers(f, key, v.numbers);
}

/// [x y z], [qw qx qy qz] or [x y z qw qx qy qz].
Transform RaiScene::transform_numbers(const Frame& f, const std::string& key, const std::vector<double>& n) const {
  if (n.size() != 3 && n.size() != 4 && n.size() != 7)
    fail(f, key, "found " + std::to_string(n.size()) + " numbers, expected a pose",
         "write [x y z], [qw qx qy qz], [x y z qw qx qy qz] or <t(x y z) d(deg ax ay az)>");
  for (double x : n)
    if (!std::isfinite(x) || std::abs(x) > limits::kMaxCoordinate)
      fail(f, key, "a number " + fmt(x) + " outside [-1e4, 1e4]", "write positions in metres");
  Transform t;
  std::size_t at = 0;
  if (n.size() != 4) t.p = Vec3(n[0], n[1], n[2]), at = 3;
  if (n.size() != 3) {
    const Eigen::Quaterniond q(n[at], n[at + 1], n[at + 2], n[at + 3]);
    if (!(q.norm() > 1e-9)) fail(f, key, "the quaternion is zero", "write a unit quaternion qw qx qy qz");
    t.q = q.normalized();
  }
  return t;
}

/// A text of transformations `t(x y z) d(deg ax ay az) r(rad ax ay az) q(qw qx qy qz)` applied in
/// order (each relative to the frame so far), or 7 plain numbers.
Transform RaiScene::transform_text(const Frame& f, const std::string& key, const std::string& text) const {
  std::istringstream in(text);
  Transform t;
  const auto first = text.find_first_not_of(" \t\r\n<|");
  if (first != std::string::npos &&
      (std::isdigit(static_cast<unsigned char>(text[first])) || text[first] == '-' || text[first] == '.')) {
    std::vector<double> seven;
    std::istringstream nums(text.substr(first));
    for (double x; seven.size() < 8 && nums >> x;) seven.push_back(x);
    if (seven.size() != 7)
      fail(f, key, "found '" + text + "', expected 7 numbers x y z qw qx qy qz", "write them, or t(x y z) ...");
    return transform_numbers(f, key, seven);
  }
  auto args = [&](char tag, int count) {
    std::vector<double> a(static_cast<std::size_t>(count));
    char open = 0, close = 0;
    in >> open;
    for (double& x : a) in >> x;
    in >> close;
    if (!in || open != '(' || close != ')' || std::any_of(a.begin(), a.end(), [](double x) {
          return !std::isfinite(x) || std::abs(x) > limits::kMaxCoordinate;
        }))
      fail(f, key, std::string("cannot read ") + tag + "(...) in '" + text + "'",
           std::string("write ") + tag + "( with " + std::to_string(count) + " numbers and a ')'");
    return a;
  };
  for (char c; in >> c;) {
    if (c == '<' || c == '>' || c == '|') continue;
    if (c == 't') {
      const auto a = args('t', 3);
      t = t * Transform{Vec3(a[0], a[1], a[2]), Eigen::Quaterniond::Identity()};
    } else if (c == 'd' || c == 'r') {
      const auto a = args(c, 4);
      const Vec3 axis(a[1], a[2], a[3]);
      if (!(axis.norm() > 1e-12))
        fail(f, key, "a rotation about a zero axis in '" + text + "'", "give a non-zero axis");
      const double angle = c == 'd' ? a[0] * M_PI / 180.0 : a[0];
      t = t * Transform{Vec3::Zero(), Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()))};
    } else if (c == 'q') {
      const auto a = args('q', 4);
      const Eigen::Quaterniond q(a[0], a[1], a[2], a[3]);
      if (!(q.norm() > 1e-9)) fail(f, key, "the quaternion is zero in '" + text + "'", "write a unit quaternion");
      t = t * Transform{Vec3::Zero(), q.normalized()};
    } else {
      fail(f, key, std::string("unsupported transformation '") + c + "' in '" + text + "'",
           "use t(x y z), d(deg ax ay az), r(rad ax ay az) or q(qw qx qy qz)");
    }
  }
  return t;
}

/// The bounds: the rectangle around the colliding table frames (the floor).
Rect RaiScene::floor_bounds() {
  Rect r;
  bool any = false;
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const Frame& f = frames_[i];
    if (!f.roles.count("table") || !f.collides) continue;
    if (!f.shape) fail(f, "", "the floor (a table frame with contact) has no shape", "give it shape:ssBox and a size");
    const Rect b = detail::bounding_box(footprint(*f.shape, planar(f)));
    r = any ? Rect{r.lo.cwiseMin(b.lo), r.hi.cwiseMax(b.hi)} : b;
    if (!any) floor_ = static_cast<int>(i);
    any = true;
    used_.insert(static_cast<int>(i));
  }
  if (!any)
    fail_file("floor", "no frame has logical:{ table } and contact:1",
              "add the floor, e.g. floor (world) { shape:ssBox, size:[4 4 .1 .01], contact:1, logical:{ table } }");
  return r;
}

/// The agent: the one gripper frame, a cylinder on a transXY joint, as a disc URDF built in memory.
void RaiScene::read_agent(Scene& s) {
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const Frame& f = frames_[i];
    if (f.joint == "transXY" && !f.roles.count("gripper"))
      fail(f, "joint", "a transXY joint on a frame that is not the agent",
           "give it logical:{ gripper } or remove the joint");
    if (!f.roles.count("gripper")) continue;
    if (agent_ >= 0)
      fail(f, "logical", "a second gripper (the first is '" + frames_[static_cast<std::size_t>(agent_)].name() + "')",
           "keep one agent");
    agent_ = static_cast<int>(i);
  }
  if (agent_ < 0) fail_file("gripper", "no frame has logical:{ gripper }", "mark the agent's frame so");
  const Frame& f = frames_[static_cast<std::size_t>(agent_)];
  if (f.joint != "transXY")
    fail(f, "joint", "the agent needs joint:transXY", "add joint:transXY (it translates in x, y)");
  const auto* cyl = f.shape ? std::get_if<CylinderShape>(&*f.shape) : nullptr;
  if (!cyl || !f.collides)
    fail(f, f.shape ? "shape" : "", "the agent must be a colliding cylinder",
         "write shape:ssCylinder, size:[h r c], contact:1");
  const Pose2 base = f.parent >= 0 ? planar(frames_[static_cast<std::size_t>(f.parent)]) : Pose2{};
  if (std::abs(std::remainder(base.yaw, 2.0 * M_PI)) > 1e-9)
    fail(frames_[static_cast<std::size_t>(f.parent)], "", "the agent's joint frame is turned about z",
         "keep the transXY joint's parent aligned with the world (its axes are the agent's x and y)");
  Rect centre_limits = s.bounds;
  if (const Item* l = f.attr("limits")) {
    const auto& v = l->value.numbers;
    if (l->value.kind != Value::Kind::kNumbers || v.size() != 4 ||
        std::abs(v[0]) > limits::kMaxCoordinate || std::abs(v[1]) > limits::kMaxCoordinate ||
        std::abs(v[2]) > limits::kMaxCoordinate || std::abs(v[3]) > limits::kMaxCoordinate)
      fail(f, "limits", "found " + rai::describe(l->value) + ", expected 4 numbers",
           lgp_dialect_ ? "write limits:[-4 -4 4 4] (xlo ylo xhi yhi, m, relative to the joint's parent frame)"
                        : "write limits:[-4 4 -4 4] (xlo xhi ylo yhi, m, relative to the joint's parent frame)");
    // rai's older files write [xlo xhi ylo yhi]; 23-lgp-benchmarks [xlo ylo xhi yhi] (lower, upper).
    const Vec2 lo = lgp_dialect_ ? Vec2(v[0], v[1]) : Vec2(v[0], v[2]);
    const Vec2 hi = lgp_dialect_ ? Vec2(v[2], v[3]) : Vec2(v[1], v[3]);
    if (!(lo.x() < hi.x()) || !(lo.y() < hi.y()))
      fail(f, "limits", "found " + rai::describe(l->value) + ", an empty range of the agent's centre",
           lgp_dialect_ ? "write limits:[xlo ylo xhi yhi] with lo < hi (m, relative to the joint's parent frame)"
                        : "write limits:[xlo xhi ylo yhi] with lo < hi (m, relative to the joint's parent frame)");
    centre_limits = {base.position() + lo, base.position() + hi};
  }
  const std::string where = f.item->file.string() + ":" + std::to_string(f.item->line) + ": " + f.name();
  try {
    s.agent = load_agent_urdf_text(disc_urdf(f.name(), cyl->radius, cyl->height, centre_limits), file_);
  } catch (const InputError& e) {
    throw InputError(where + ": the agent built from this frame is not valid (" + e.what() +
                     "); fix its size and limits");
  }
  check_nested_joints(agent_, "the agent");
  for (int i : owned_by(agent_)) {
    const Frame& p = frames_[static_cast<std::size_t>(i)];
    if (i != agent_ && p.shape && p.collides)
      fail(p, "shape", "a colliding shape attached to the agent", "the agent is one disc: remove it or its contact");
    used_.insert(i);
  }
  s.agent_start = planar(f).position();
}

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
  }
  if (parts.parts.empty())
    fail(f, "", "the movable has no colliding shape", "give it (or a frame below it) a shape, a size and contact:1");
  MovableObject out;
  out.name = f.name();
  out.start = X_WM.position();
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

/// The goal: the rectangle around the footprint of the frame named goal; with a `.lgp` beside the
/// file, one goal per term of its terminal (rai_g.h).
void RaiScene::read_goal(Scene& s) {
  if (!terms_.empty()) {
    read_goals(s);
    return;
  }
  goal_ = unique("goal", "goal");
  if (goal_ < 0)
    fail_file("goal", "no frame is named 'goal'",
              "add goal (floor) { shape:ssBox, Q:<t(x y 0)>, size:[.2 .2 .1 .005] }");
  const Frame& f = frames_[static_cast<std::size_t>(goal_)];
  if (!f.shape) fail(f, "", "the goal frame has no shape", "give it shape:ssBox and a size (the goal rectangle)");
  s.goal = detail::bounding_box(footprint(*f.shape, planar(f)));
  used_.insert(goal_);
}

/// Scene::goals from the `.lgp` terms: (on PLACE OBJ) the rectangle around PLACE's footprint,
/// (poseEq POSE OBJ) the square of side 2 kPoseEqTolM round POSE's origin.
void RaiScene::read_goals(Scene& s) {
  auto at = [this](const Term& t) { return lgp_file_.string() + ":" + std::to_string(t.line) + ": terminal: "; };
  for (const Term& t : terms_) {
    const std::string term = "(" + t.predicate + " " + t.place + " " + t.object + ")";
    const int place = unique(t.place, "place of a goal");
    if (place < 0)
      throw InputError(at(t) + term + ": no frame is named '" + t.place + "' in " + file_.string() +
                       "; name a place (logical:{ is_place }) or pose (logical:{ is_pose }) frame");
    const Frame& f = frames_[static_cast<std::size_t>(place)];
    const auto m = std::find_if(all_movables_.begin(), all_movables_.end(),
                                [&](int i) { return frames_[static_cast<std::size_t>(i)].name() == t.object; });
    if (m == all_movables_.end())
      throw InputError(at(t) + term + ": '" + t.object + "' is not a movable of " + file_.string() +
                       "; name a frame with joint:rigid on a place (or logical:{ is_object })");
    for (const Goal& g : s.goals)
      if (g.object == t.object)
        throw InputError(at(t) + term + ": a second goal for '" + t.object + "'; give each object one goal");
    Goal g;
    g.object = t.object;
    if (t.predicate == "on") {
      if (!f.shape) fail(f, "", "the place of " + term + " has no shape", "give it shape:ssBox and a size");
      g.region = detail::bounding_box(footprint(*f.shape, planar(f)));
    } else {
      const Vec2 c = planar(f).position();
      g.region = {c - Vec2(kPoseEqTolM, kPoseEqTolM), c + Vec2(kPoseEqTolM, kPoseEqTolM)};
    }
    s.goals.push_back(g);
    goal_frames_.push_back(place);
    used_.insert(place);
  }
  detail::make_first_goal_the_target(s);
  goal_ = goal_frames_.front();
}

/// The terminal of the `.lgp` file beside this one (same name), if there is one: `terminal:
/// "(on PLACE OBJ) (poseEq POSE OBJ) ..."`. Other keys of the `.lgp` are not read.
void RaiScene::read_terminal() {
  std::filesystem::path lgp = file_;
  lgp.replace_extension(".lgp");
  std::error_code ec;
  if (!std::filesystem::is_regular_file(lgp, ec)) return;
  lgp_file_ = lgp;
  std::ifstream in(lgp);
  if (!in) throw InputError(lgp.string() + ": cannot read the .lgp file beside " + file_.string() + "; check its permissions");
  const std::regex key(R"(^\s*terminal\s*[:=]\s*(["'<])(.*)$)");
  const std::regex term(R"(^\s*\(\s*([A-Za-z_][A-Za-z0-9_]*)\s+([^\s()]+)\s+([^\s()]+)\s*\))");
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    std::smatch k;
    if (!std::regex_match(line, k, key)) continue;
    const char close = k[1].str() == "<" ? '>' : k[1].str()[0];
    std::string text = k[2].str();
    const auto end = text.find(close);
    if (end == std::string::npos)
      throw InputError(lgp.string() + ":" + std::to_string(n) + ": terminal: the text is not closed by " + close +
                       "; write terminal: \"(on goal obj)\" on one line");
    text = text.substr(0, end);
    std::smatch m;
    while (std::regex_search(text, m, term)) {
      const std::string predicate = m[1].str();
      if (predicate != "on" && predicate != "poseEq")
        throw InputError(lgp.string() + ":" + std::to_string(n) + ": terminal: the term (" + predicate + " " +
                         m[2].str() + " " + m[3].str() + ")" +
                         " is not supported; use (on PLACE OBJ) or (poseEq POSE OBJ)");
      terms_.push_back({predicate, m[2].str(), m[3].str(), n});
      text = m.suffix().str();
    }
    if (text.find_first_not_of(" \t\r") != std::string::npos)
      throw InputError(lgp.string() + ":" + std::to_string(n) + ": terminal: cannot read '" + text +
                       "'; write terms (on PLACE OBJ) or (poseEq POSE OBJ) separated by spaces");
    if (terms_.empty())
      throw InputError(lgp.string() + ":" + std::to_string(n) +
                       ": terminal: no term; write terminal: \"(on goal obj)\"");
    return;
  }
  throw InputError(lgp.string() + ": no terminal: key, so no goal for " + file_.string() +
                   "; write terminal: \"(on goal obj)\" (or remove the .lgp file and name the goal frame goal)");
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

/// Scene keys located at the frames they come from.
detail::SceneSource RaiScene::source() const {
  struct Place {
    int frame;
    std::string attr;
  };
  auto place = [this](const std::string& key) -> Place {
    const auto index = [&](const std::string& prefix) {
      return static_cast<std::size_t>(std::stoul(key.substr(prefix.size())));
    };
    const std::string attr = key.find(".shape") != std::string::npos || key == "goal.size" ? "size"
                             : key.find(".name") != std::string::npos                      ? ""
                                                                                           : "Q";
    if (key == "bounds") return {floor_, "size"};
    if (key == "agent_start") return {agent_, "Q"};
    if (key.rfind("object.", 0) == 0) return {target_, attr};
    if (key.rfind("goals[", 0) == 0) return {goal_frames_.at(index("goals[")), ""};
    if (key.rfind("goal", 0) == 0) return {goal_, key == "goal" ? "" : attr};
    if (key.rfind("movables[", 0) == 0) return {movables_.at(index("movables[")), attr};
    if (key.rfind("obstacles[", 0) == 0) return {obstacles_.at(index("obstacles[")), ""};
    return {-1, ""};
  };
  auto at = [this, place](const std::string& key) {
    const Place p = place(key);
    if (p.frame < 0) return file_.string() + ": " + key;
    const Frame& f = frames_[static_cast<std::size_t>(p.frame)];
    const Item* a = p.attr.empty() ? nullptr : f.attr(p.attr);
    const Item& it = a ? *a : *f.item;
    return it.file.string() + ":" + std::to_string(it.line) + ": " + f.name() + (a ? "." + p.attr : "") + " (" + key +
           ")";
  };
  auto name = [this, place](const std::string& key) {
    const Place p = place(key);
    if (p.frame < 0) return key;
    const std::string frame = "frame '" + frames_[static_cast<std::size_t>(p.frame)].name() + "'";
    return p.attr.empty() ? frame : "the " + p.attr + " of " + frame;
  };
  return {at, name};
}

}  // namespace

Scene load_rai_scene(const std::filesystem::path& file) { return RaiScene(file).build(); }

}  // namespace regrasp
