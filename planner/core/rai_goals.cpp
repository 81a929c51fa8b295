// The goals of a rai `.g` world (rai_scene_reader.h): the frame named goal, or the terminal of the
// `.lgp` file beside it.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>

#include "core/rai_scene_reader.h"

namespace regrasp::rai {

namespace {

/// Half the side of the goal square of a (poseEq POSE OBJ) term (m): rai's poseEq is an equality;
/// the planners place into a rectangle, and 1 cm is within the NLP's grasp anchor tolerance (2 cm).
constexpr double kPoseEqTolM = 0.01;
/// The yaw tolerance of a (poseEq POSE OBJ) goal for an agent that turns (rad): 0.05 rad (2.9 deg).
/// rai's poseEq equates the whole pose; at 0.05 rad the farthest corner of sofa.g's 0.3 x 0.6 m box
/// (0.34 m from its centre) is 1.7 cm from where POSE puts it, the order of kPoseEqTolM, and the
/// turning NLP still has 0.0375 rad to place within (it keeps min(0.02, tol / 4) back). Set by
/// judgement, not on a benchmark.
constexpr double kPoseEqYawTolRad = 0.05;

}  // namespace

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
      const Pose2 pose = planar(f);
      const Vec2 c = pose.position();
      g.region = {c - Vec2(kPoseEqTolM, kPoseEqTolM), c + Vec2(kPoseEqTolM, kPoseEqTolM)};
      // rai's poseEq equates the whole pose: an agent that turns must meet POSE's yaw too (a 2-DoF
      // agent cannot turn what it carries: positions only, as before).
      if (s.agent.yaw) {
        if (!s.goals.empty())
          throw InputError(at(t) + term + ": with an agent that turns (joint:transXYPhi) this term fixes '" +
                           t.object + "''s yaw too, and only the first term (the target's goal) may ask for a yaw; "
                           "put this term first in the terminal");
        s.goal_yaw = GoalYaw{std::remainder(pose.yaw, 2.0 * M_PI), kPoseEqYawTolRad};
      }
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

}  // namespace regrasp::rai
