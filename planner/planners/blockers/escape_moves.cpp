// The agent's way out when movables shut it in, carried by the blocker search (blocker_search.h, escape.h).
#include "planners/blockers/blocker_search.h"

#include <cstdio>
#include <limits>

#include "collision/collision_world.h"
#include "collision/esdf.h"

namespace regrasp::blockers_detail {

using detail::seconds_since;

namespace {
constexpr double kEscapeSearchS = 10.0;  ///< longest search for the agent's way out (s), all tries
constexpr int kEscapeReplans = 3;        ///< new searches after a move of the way out failed
/// Half the side of the square a movable's centre must end in on a move of the way out (m): the
/// moves open gaps of a few cm, so they must land close to where the search put them.
constexpr double kEscapePlaceM = 0.01;

}  // namespace

bool BlockerSearch::escape(const std::string& name, const std::set<std::string>& pinned) {
  const Deadline until = std::min(termination_.deadline, Termination::after(kEscapeSearchS).deadline);
  std::set<std::string> fixed = pinned;
  fixed.insert(name);
  EscapeOptions options;
  const State before = state_;
  std::vector<EscapeMove> way, failed;
  size_t next = 0;
  for (int carried = 0; carried <= 2 * options.max_moves;) {
    if (next == way.size()) {
      const EscapePlan found = escape_moves(scene_, state_.at, state_.p_WA, name, fixed, options, until, failed);
      if (!found.shut_in || (found.found && found.moves.empty())) return carried > 0;
      trace("escape", "agent shut in away from " + name + ": " +
                          (found.found ? std::to_string(found.moves.size()) + " move(s)" : "no way out") + " (" +
                          std::to_string(found.expansions) + " states)");
      if (!found.found) break;
      if (carried == 0 && found.moves.size() == 1 && found.moves.front().unstopped) {
        trace("escape", "one move as long as a move goes: left to parking");
        return false;
      }
      way = found.moves;
      next = 0;
      options.shut_in_fraction = std::numeric_limits<double>::infinity();  // once moving, on until out
    }
    if (carry(way[next])) {
      ++next;
      ++carried;
    } else {
      if (static_cast<int>(failed.size()) >= kEscapeReplans) break;
      failed.push_back(way[next]);
      way.clear();
      next = 0;
    }
  }
  state_ = before;
  return false;
}

bool BlockerSearch::carry(const EscapeMove& move) {
  const MovableObject& m = scene_.movables[static_cast<size_t>(move.movable)];
  Scene sub = single_object_scene(scene_, m.name, state_.at);
  sub.agent_start = state_.p_WA;
  const Vec2 h(kEscapePlaceM, kEscapePlaceM);
  sub.goal = Rect{move.to - h, move.to + h};
  const CollisionWorld world(sub);
  const Esdf esdf(sub, options_.esdf_voxel_m);
  const Problem problem{&sub, &world, &esdf};
  const Config from{state_.p_WA, state_.at.p_WM[static_cast<size_t>(move.movable)]};
  Segment seg;
  for (const NlpOptions& nlp : {nlp_, detail::careful(nlp_)}) {
    seg = use_grasp(problem, from, move.p_OA, PlaceTarget{sub.goal}, nlp, termination_.deadline);
    stats_.nlp_solves += seg.nlp_solves;
    stats_.count(seg);
    stats_.attempts.push_back({"use_grasp", m.name, -1, from.p_WO, move.to, -1, -1, seg.cause, seg.nlp_solves,
                               seconds_since(t0_)});
    if (seg.success) break;
  }
  char line[200];
  std::snprintf(line, sizeof line, "%s from (%.3f, %.3f) to (%.3f, %.3f), grasp (%.3f, %.3f)", m.name.c_str(),
                from.p_WO.x(), from.p_WO.y(), move.to.x(), move.to.y(), move.p_OA.x(), move.p_OA.y());
  if (!seg.success) {
    trace("escape", std::string(line) + ": failed (" + seg.failure + ")");
    return false;
  }
  const Plan plan{seg.phases};
  if (options_.validate) {
    const PlanCheck check = options_.validate(sub, plan);
    if (!check.accepted) {
      ++stats_.failures[static_cast<size_t>(FailureCause::kReplayRejected)];
      stats_.attempts.push_back({"validate", m.name, -1, from.p_WO, move.to, -1, -1, FailureCause::kReplayRejected,
                                 0, seconds_since(t0_)});
      trace("escape", std::string(line) + ": replay rejected (" + check.reason + ")");
      return false;
    }
  }
  trace("escape", std::string(line) + ": moved");
  commit(m.name, plan);
  return true;
}

}  // namespace regrasp::blockers_detail
