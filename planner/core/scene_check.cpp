// Consistency checks of a loaded scene (scene_check.h): bounds, starts, goal, overlaps, names.
#include "core/scene_check.h"

#include <algorithm>
#include <limits>

#include "core/error.h"
#include "core/format.h"
#include "core/limits.h"

namespace regrasp::detail {

Rect bounding_box(const Footprint& f) {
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

std::string fmt(const Vec2& p) {
  std::string s("(");
  s += fmt(p.x()) + ", " + fmt(p.y()) + ")";
  return s;
}

std::string fmt(const Rect& r) {
  std::string s("[");
  s += fmt(r.lo.x()) + ", " + fmt(r.hi.x()) + "] x [" + fmt(r.lo.y()) + ", " + fmt(r.hi.y()) + "]";
  return s;
}

bool valid_movable_name(const std::string& name) {
  return !name.empty() && name.size() <= limits::kMaxNameLength && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '.';
  });
}

namespace {

/// Throws the one-line InputError of a failed check.
[[noreturn]] void fail(const SceneSource& src, const std::string& key, const std::string& what,
                       const std::string& fix) {
  throw InputError(src.at(key) + ": " + what + "; " + fix);
}

std::string movable_key(std::size_t i) { return "movables[" + std::to_string(i) + "]"; }

/// The agent's footprint at its start (yaw 0): the disc, or its body (AgentModel::body).
Footprint agent_at_start(const Scene& s) {
  if (s.agent.round()) return Footprint{{}, {{s.agent_start, s.agent.radius}}};
  return footprint(*s.agent.body, Pose2{s.agent_start.x(), s.agent_start.y(), 0.0});
}

/// "the agent disc (radius R m)", or "the agent (box ...)" for one that is not a disc.
std::string agent_words(const AgentModel& a) {
  return a.round() ? "the agent disc (radius " + fmt(a.radius) + " m)" : "the agent (" + describe(*a.body) + ")";
}

Footprint at_start(const MovableObject& m) { return footprint(m.shape, Pose2{m.start.x(), m.start.y(), 0.0}); }

/// The agent and the target inside their centre rectangles, the goal inside the bounds.
void check_bounds(const Scene& s, const SceneSource& src) {
  const Rect agent_box = s.agent_center_bounds();
  if (agent_box.empty())
    fail(src, "bounds",
         "no room for the agent: bounds " + fmt(s.bounds) + " shrunk by its radius " + fmt(s.agent.radius) +
             " m and cut by the URDF joint limits " + fmt(s.agent.joint_limits) + " leave nothing",
         "enlarge the bounds or widen the joint limits");
  if (!agent_box.contains(s.agent_start))
    fail(src, "agent_start",
         "the agent centre " + fmt(s.agent_start) + " is outside " + fmt(agent_box) +
             " (bounds shrunk by the agent radius " + fmt(s.agent.radius) + " m, cut by the joint limits)",
         "move " + src.name("agent_start") + " inside that rectangle");
  const Rect object_box = s.object_center_bounds();
  if (object_box.empty())
    fail(src, "object.shape", "the object (" + describe(s.object.shape) + ") does not fit in bounds " + fmt(s.bounds),
         "make the object smaller or the bounds larger");
  if (!object_box.contains(s.object.start))
    fail(src, "object.start",
         "the object centre " + fmt(s.object.start) + " is outside " + fmt(object_box) +
             " (bounds shrunk by the object's half extents)",
         "move " + src.name("object.start") + " inside that rectangle");
  const std::vector<Goal> targets = s.targets();
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Goal& g = targets[i];
    const std::string key = s.goals.empty() ? "goal" : "goals[" + std::to_string(i) + "]";
    const MovableObject* m = s.find_movable(g.object);
    const Rect box = m ? s.movable_center_bounds(*m) : object_box;
    const Rect goal_in = intersect(g.region, s.bounds);
    if (goal_in.lo != g.region.lo || goal_in.hi != g.region.hi)
      fail(src, key, "the goal rectangle " + fmt(g.region) + " reaches outside bounds " + fmt(s.bounds),
           "move " + src.name(key + ".center") + " or shrink " + src.name(key + ".size") +
               " so that the goal lies inside the bounds");
    if (intersect(g.region, box).empty())
      fail(src, key,
           "no centre of '" + g.object + "' in the goal " + fmt(g.region) +
               " keeps it inside the bounds (its centre must stay in " + fmt(box) + ")",
           "move the goal away from the boundary");
  }
}


/// Throws unless `name` (of `key`) is a valid movable name.
void check_name(const SceneSource& src, const std::string& key, const std::string& name) {
  if (!valid_movable_name(name))
    fail(src, key,
         "found '" + name.substr(0, 40) + (name.size() > 40 ? "...'" : "'") + ", not a name of 1 to " +
             std::to_string(limits::kMaxNameLength) + " characters [A-Za-z0-9_.-]",
         "use only letters, digits, '_', '-' and '.'");
}

/// Every movable: a valid name of its own, its centre inside its rectangle.
void check_movables(const Scene& s, const SceneSource& src) {
  check_name(src, "object.name", s.object.name);
  for (std::size_t i = 0; i < s.movables.size(); ++i) {
    const MovableObject& m = s.movables[i];
    const std::string key = movable_key(i);
    check_name(src, key + ".name", m.name);
    if (m.name == s.object.name)
      fail(src, key + ".name", "'" + m.name + "' is the target object's name too", "give every movable its own name");
    for (std::size_t j = 0; j < i; ++j)
      if (s.movables[j].name == m.name)
        fail(src, key + ".name", "'" + m.name + "' is the name of " + movable_key(j) + " too",
             "give every movable its own name");
    const Rect box = s.movable_center_bounds(m);
    if (box.empty())
      fail(src, key + ".shape",
           "the movable '" + m.name + "' (" + describe(m.shape) + ") does not fit in bounds " + fmt(s.bounds),
           "make it smaller or the bounds larger");
    if (!box.contains(m.start))
      fail(src, key + ".start",
           "the movable '" + m.name + "' centre " + fmt(m.start) + " is outside " + fmt(box) +
               " (bounds shrunk by its half extents)",
           "move " + src.name(key + ".start") + " inside that rectangle");
  }
}

/// No movable overlaps the agent, the target, another movable or a static obstacle.
void check_movable_overlaps(const Scene& s, const SceneSource& src, const std::vector<Footprint>& obstacles) {
  const Footprint agent = agent_at_start(s);
  const Footprint object = at_start(s.object);
  std::vector<Footprint> placed;
  for (std::size_t i = 0; i < s.movables.size(); ++i) {
    const MovableObject& m = s.movables[i];
    const std::string key = movable_key(i) + ".start";
    const std::string what = "the movable '" + m.name + "' at " + fmt(m.start);
    const Footprint fp = at_start(m);
    if (overlaps(fp, agent))
      fail(src, key, what + " overlaps " + agent_words(s.agent) + " at " + fmt(s.agent_start),
           "move " + src.name(key) + " or " + src.name("agent_start") + " apart");
    if (overlaps(fp, object))
      fail(src, key, what + " overlaps the object '" + s.object.name + "' at " + fmt(s.object.start),
           "move " + src.name(key) + " or " + src.name("object.start") + " apart");
    for (std::size_t j = 0; j < i; ++j)
      if (overlaps(fp, placed[j]))
        fail(src, key, what + " overlaps the movable '" + s.movables[j].name + "' at " + fmt(s.movables[j].start),
             "move " + src.name(key) + " or " + src.name(movable_key(j) + ".start") + " apart");
    for (std::size_t k = 0; k < obstacles.size(); ++k)
      if (overlaps(fp, obstacles[k]))
        fail(src, key,
             what + " starts in collision with " + src.name("obstacles[" + std::to_string(k) + "]") + " (" +
                 describe(s.obstacles[k].shape) + " at " + fmt(s.obstacles[k].pose.position()) + ")",
             "move " + src.name(key) + " or that obstacle");
    placed.push_back(fp);
  }
}

/// The agent and the target free of each other and of the static obstacles.
void check_overlaps(const Scene& s, const SceneSource& src, const std::vector<Footprint>& obstacles) {
  const Footprint object_fp = at_start(s.object);
  const Footprint agent_fp = agent_at_start(s);
  if (overlaps(agent_fp, object_fp))
    fail(src, "agent_start",
         agent_words(s.agent) + " at " + fmt(s.agent_start) + " overlaps the object at " +
             fmt(s.object.start),
         "move " + src.name("agent_start") + " or " + src.name("object.start") + " apart");
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const auto& ob = s.obstacles[i];
    const std::string what = src.name("obstacles[" + std::to_string(i) + "]") + " (" + describe(ob.shape) + " at " +
                             fmt(ob.pose.position()) + ")";
    if (overlaps(object_fp, obstacles[i]))
      fail(src, "object.start", "the object at " + fmt(s.object.start) + " starts in collision with " + what,
           "move " + src.name("object.start") + " or that obstacle");
    if (overlaps(agent_fp, obstacles[i]))
      fail(src, "agent_start",
           agent_words(s.agent) + " at " + fmt(s.agent_start) + " starts in collision with " + what,
           "move " + src.name("agent_start") + " or that obstacle");
  }
}

}  // namespace

void check_scene(const Scene& scene, const SceneSource& source) {
  check_bounds(scene, source);
  check_movables(scene, source);
  std::vector<Footprint> obstacles;
  obstacles.reserve(scene.obstacles.size());
  for (const auto& ob : scene.obstacles) obstacles.push_back(footprint(ob.shape, ob.pose));
  check_overlaps(scene, source, obstacles);
  check_movable_overlaps(scene, source, obstacles);
}

void make_first_goal_the_target(Scene& s) {
  if (s.goals.empty()) return;
  const std::string first = s.goals.front().object;
  for (auto& m : s.movables)
    if (m.name == first) std::swap(m, s.object);
  s.goal = s.goals.front().region;
}

}  // namespace regrasp::detail
