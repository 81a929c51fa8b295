// A rai `.g` world's frames (rai_scene_reader.h): the top-level items as frames, their attributes,
// shapes and roles, poses composed through the parent chain, the bodies frames move with, the floor,
// and the scene's keys located at the frames they come from (for the scene checks' messages).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "core/format.h"
#include "core/limits.h"
#include "core/rai_scene_reader.h"

namespace regrasp::rai {
namespace {

/// Keys whose values shape the scene, and keys read but without meaning for a planar scene.
const std::set<std::string> kUsedKeys = {"shape", "type", "size", "Q", "X", "joint", "limits", "contact", "logical"};
const std::set<std::string> kIgnoredKeys = {"color",         "friction", "mass",  "inertia", "nomass",
                                            "sampleUniform", "width",    "height", "focalLength", "zRange"};
const std::set<std::string> kRoles = {"gripper", "object", "table", "is_gripper", "is_object", "is_place", "is_pose"};

}  // namespace

using detail::fmt;

/// Frames from the top-level items; anything else at the top level is unsupported.
void RaiScene::collect() {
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
int RaiScene::unique(const std::string& name, const std::string& role) const {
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
void RaiScene::read_attributes(Frame& f) {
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
    if (j->value.kind != Value::Kind::kWord ||
        (j->value.text != "rigid" && j->value.text != "transXY" && j->value.text != "transXYPhi"))
      fail(f, "joint", "found " + rai::describe(j->value) + ", an unsupported joint",
           "use joint:transXY for the agent (it translates), joint:transXYPhi (it translates and turns) or "
           "joint:rigid for a movable");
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
std::vector<double> RaiScene::sizes(const Frame& f, std::size_t count, std::size_t positive, const std::string& expect) const {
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
std::optional<Shape> RaiScene::read_shape(const Frame& f) const {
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

/// The pose of frame i in the world: its parents' first (without recursion: chains may be long).
const Transform& RaiScene::world(int i) {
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
    // Each Q keeps to limits::kMaxCoordinate, and so must the pose they compose to.
    if (!(std::abs(f.X.p.x()) <= limits::kMaxCoordinate && std::abs(f.X.p.y()) <= limits::kMaxCoordinate))
      fail(f, f.attr("Q") ? "Q" : f.attr("X") ? "X" : "",
           "its pose composed through its parents lies at (" + fmt(f.X.p.x()) + ", " + fmt(f.X.p.y()) +
               "), outside [-1e4, 1e4]",
           "move it or its parents nearer the origin (positions in metres)");
    f.pose_state = 2;
  }
  return frames_[static_cast<std::size_t>(i)].X;
}

/// owner_[i]: the nearest frame at or above frame i that has a joint (the body i moves with), -1 if
/// none. Runs after world(), so the parent chains are free of cycles.
void RaiScene::find_owners() {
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
std::vector<int> RaiScene::owned_by(int body) const {
  std::vector<int> out;
  for (std::size_t i = 0; i < frames_.size(); ++i)
    if (owner_[i] == body) out.push_back(static_cast<int>(i));
  return out;
}

/// A joint below the agent or a movable is not supported (they are single rigid bodies).
void RaiScene::check_nested_joints(int body, const std::string& what) const {
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    const Frame& f = frames_[i];
    if (!f.joint.empty() && f.parent >= 0 && owner_[static_cast<std::size_t>(f.parent)] == body)
      fail(f, "joint", "a joint inside " + what + " '" + frames_[static_cast<std::size_t>(body)].name() + "'",
           "it moves as one rigid body: remove the joint");
  }
}

/// The planar pose of a frame that may only turn about z.
Pose2 RaiScene::planar(const Frame& f) const {
  const Eigen::Quaterniond& q = f.X.q;
  if (std::abs(q.x()) > 1e-6 || std::abs(q.y()) > 1e-6) {
    const std::string key = f.attr("Q") ? "Q" : f.attr("X") ? "X" : "";
    const double lean = std::acos(std::clamp((q * Vec3::UnitZ()).z(), -1.0, 1.0)) * 180.0 / M_PI;
    fail(f, key,
         "the frame is tilted: its z axis leans " + fmt(lean) +
             " deg from the world's (its rotation, composed through its parents, is not about z)",
         "turn it and its parents about z only, e.g. Q:<t(x y z) d(deg 0 0 1)> or Q:[x y z qw 0 0 qz]; the scene "
         "is planar");
  }
  return {f.X.p.x(), f.X.p.y(), 2.0 * std::atan2(q.z(), q.w())};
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

}  // namespace regrasp::rai
