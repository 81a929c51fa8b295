/// \file Algorithm 3 over the SE(2) regrasp map (see se2_refine.h).
#include "planners/se2_refine.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

#include "core/carried_pose.h"
#include "core/error.h"
#include "map/se2/se2_map.h"
#include "map/se2/se2_state.h"
#include "nlp/turning.h"

namespace regrasp::detail {
namespace {

/// Cells of one reachable_grasps() flood (5 cm cells: 500 m^2), as RegraspWalks' floods.
constexpr int kReachCells = 200000;

/// One grasp's run of a map path up to its first regrasp (or the goal): the run's nodes, the object
/// poses along it (world frame), and the node the regrasp leads to (-1: the run ends in the goal).
struct Pair {
  int grasp = 0;
  std::vector<int> nodes;
  std::vector<Pose2> poses;
  int regrasp_to = -1;
};

class Se2Refinement final {
 public:
  Se2Refinement(const Problem& problem, SearchTree& tree, const NlpOptions& nlp, const Termination& termination,
                const PlannerOptions& options, PlanResult& result, Clock::time_point t0, const Se2Map& map,
                int max_nlp_solves)
      : problem_(problem), scene_(*problem.scene), tree_(tree), nlp_(nlp), termination_(termination),
        options_(options), result_(result), t0_(t0), map_(map), state_(make_se2_state(map)),
        max_nlp_solves_(max_nlp_solves) {}

  Completion run(int root) {
    visits_[root];
    order_.push_back(root);
    while (!out_of_budget()) {
      // select_node: the configuration whose best state is closest to the goal (ties: the older).
      int x = -1, s = -1;
      for (const int t : order_) {
        const std::vector<int> st = states(t);
        if (st.empty()) {
          if (t == root && !visits_[t].reported)
            trace(options_.verbose, t0_, "se2_map", "the agent reaches no start grasp of a map path to the goal");
          visits_[t].reported = true;
          continue;
        }
        if (s < 0 || state_.distance[st.front()] < state_.distance[s]) {
          x = t;
          s = st.front();
        }
      }
      if (x < 0) {
        trace(options_.verbose, t0_, "se2_map", "no configuration has a map path to the goal left");
        return {};
      }
      if (const Completion c = expand(x, s)) return c;
    }
    trace(options_.verbose, t0_, "se2_map",
          "budget spent (" + std::to_string(used_) + " of " + std::to_string(max_nlp_solves_) + " NLP solves)");
    return {};
  }

 private:
  struct Visit {
    /// Per grasp: 0 the agent cannot reach it (reachable_grasps' flood or transit_seed_exists), 1 it has
    /// use_grasp's transit seed, -1 not refuted by the flood and not checked further (empty: no flood yet).
    std::vector<signed char> reach;
    std::set<int> spent;      ///< map states whose same pair was tried twice from here
    bool reported = false;
  };

  bool out_of_budget() const { return used_ >= max_nlp_solves_ || termination_.reached(result_.stats.nlp_solves); }

  /// The bin nearest the object's yaw in `c` (relative to the start shape).
  int bin_of(const Config& c) const {
    const int B = static_cast<int>(map_.bins.size());
    const long b = std::lround(c.theta_O * B / (2.0 * M_PI));
    return static_cast<int>(((b % B) + B) % B);
  }

  /// The grasps of the map in world axes for an object turned by `theta` from its start shape.
  std::vector<Vec2> world_grasps(double theta) const {
    std::vector<Vec2> out;
    for (const Vec2& u : map_.grasps.anchors) out.push_back(rotated(theta, u));
    return out;
  }

  /// get_state: the map nodes of tree node x (its bin, the area near its object, each grasp the agent
  /// reaches, finite goal distance, not spent), nearest to the goal first.
  std::vector<int> states(int x) {
    const Config& c = tree_[x].config;
    Visit& v = visits_[x];
    const int b = bin_of(c);
    const RegraspMap& m = map_.bins[static_cast<size_t>(b)];
    const int area = m.area_near(c.p_WO);
    std::vector<int> out;
    if (area < 0) return out;
    const std::vector<Vec2> grasps = world_grasps(c.theta_O);
    if (v.reach.empty())  // the flood, one for all grasps: -1 (not refuted) or 0
      for (const bool r : reachable_grasps(problem_, c, grasps, nlp_, scene_.agent_center_bounds(), nlp_.grid_m,
                                           kReachCells, termination_.deadline))
        v.reach.push_back(r ? -1 : 0);
    for (int k = 0; k < m.grasps(); ++k) {
      const int local = m.node_of(area, k);
      if (local < 0 || v.reach[static_cast<size_t>(k)] == 0) continue;
      const int n = map_.node_offset[static_cast<size_t>(b)] + local;
      if (std::isfinite(state_.distance[static_cast<size_t>(n)]) && !v.spent.count(n)) out.push_back(n);
    }
    std::stable_sort(out.begin(), out.end(), [&](int a, int n) { return state_.distance[a] < state_.distance[n]; });
    // The first must have use_grasp's own transit seed (checked once per grasp, nearest first).
    while (!out.empty()) {
      signed char& r = v.reach[static_cast<size_t>(map_.nodes[static_cast<size_t>(out.front())].grasp)];
      if (r < 0) {
        const size_t k = static_cast<size_t>(map_.nodes[static_cast<size_t>(out.front())].grasp);
        r = transit_seed_exists(problem_, c, grasps[k], nlp_, scene_.agent_center_bounds(), termination_.deadline) ? 1 : 0;
      }
      if (r == 1) break;
      out.erase(out.begin());
    }
    return out;
  }

  /// next: the run of path[0]'s grasp along the state's path from it, with its poses from `from`.
  Pair pair_of(const std::vector<int>& path, const Config& from) const {
    Pair pair;
    pair.grasp = map_.nodes[static_cast<size_t>(path.front())].grasp;
    const Pose2 at{from.p_WO.x(), from.p_WO.y(), scene_.object.yaw + from.theta_O};
    for (const Se2Step& st : se2_steps(map_, scene_, path, at)) {
      if (st.kind == Se2EdgeKind::regrasp) {
        pair.regrasp_to = st.to;
        break;
      }
      for (const Pose2& p : st.object)
        if (pair.poses.empty() || std::abs(pair.poses.back().x - p.x) + std::abs(pair.poses.back().y - p.y) +
                                          std::abs(pair.poses.back().yaw - p.yaw) > 1e-12)
          pair.poses.push_back(p);
    }
    for (size_t i = 0; i < path.size(); ++i) {
      pair.nodes.push_back(path[i]);
      if (pair.regrasp_to >= 0 && i + 1 < path.size() && path[i + 1] == pair.regrasp_to) break;
    }
    return pair;
  }

  /// The agent at each of `poses` holding grasp g (world axes when the object rests as in `from`).
  TurnSeed seed_of(const Config& from, const Vec2& g, const std::vector<Pose2>& poses) const {
    TurnSeed seed;
    seed.agent.push_back(from.p_WO + g);
    seed.turn.push_back(0.0);
    for (const Pose2& p : poses) {
      const double turn = (p.yaw - scene_.object.yaw) - from.theta_O;
      seed.agent.push_back(p.position() + rotated(turn, g));
      seed.turn.push_back(turn);
    }
    seed.place = poses.back().position();
    seed.place_turn = seed.turn.back();
    return seed;
  }

  /// The pair's poses cut into pieces of at most `limit` transfer moves each (`moves`: per pose from
  /// the second, turning_transfer_moves of the pair's seed, which is the same for a piece's own seed:
  /// the agent stands at each pose turned with the grasp wherever the piece starts), each piece
  /// ending on one of the map's poses and the next starting there: the index one past each piece's end.
  static std::vector<size_t> cut(const std::vector<int>& moves, int limit) {
    std::vector<size_t> ends;
    const size_t n = moves.size() + 1;  // poses
    for (size_t a = 0;;) {
      size_t e = std::min(a + 2, n);  // at least one move per piece
      int sum = moves[a];
      while (e < n && sum + moves[e - 1] <= limit) sum += moves[e++ - 1];
      ends.push_back(e);
      if (e >= n) break;
      a = e - 1;  // the next piece starts where this one placed the object
    }
    return ends;
  }

  /// The pieces of a pair: one if its seed has at most kSe2PieceSteps steps, else as few pieces as that
  /// limit needs, of about equal steps (no short remnant: each remnant is a place/re-pick more for the
  /// replay to check and nothing the NLP needed).
  std::vector<size_t> pieces(const Config& from, const Pair& pair) const {
    const int limit = kSe2PieceSteps;
    if (pair.poses.size() < 2) return {pair.poses.size()};
    const Vec2 g = rotated(from.theta_O, map_.grasps.anchors[static_cast<size_t>(pair.grasp)]);
    std::vector<int> moves = turning_transfer_moves(problem_, seed_of(from, g, pair.poses), nlp_);
    moves.erase(moves.begin());  // the pick to the first pose: where the object rests, no move
    const std::vector<size_t> ends = cut(moves, limit - 1);
    if (ends.size() < 2) return ends;
    int total = 0;
    for (const int m : moves) total += m;
    const int even = static_cast<int>(std::ceil(1.05 * total / static_cast<double>(ends.size())));
    const std::vector<size_t> balanced = cut(moves, std::min(limit - 1, even));
    return balanced.size() <= ends.size() ? balanced : ends;
  }

  /// update for a failed pair: every node of its run lowered, the path recomputed.
  void failed(int x, const Pair& pair) {
    se2_update(map_, state_, pair.nodes, false);
    ++tree_[x].failures;
  }

  /// One expansion: the pair of state s from tree node x, refined piece by piece.
  Completion expand(int x, int s) {
    const std::vector<int> path = se2_path_from(state_, s);
    const Config from = tree_[x].config;
    char line[320];
    if (path.size() >= 2) {
      const int e = se2_edge_between(map_, state_, path[0], path[1]);
      if (e >= 0 && map_.edges[static_cast<size_t>(e)].kind == Se2EdgeKind::regrasp) {
        // Its path changes the grasp at once, to one the agent does not reach from here.
        se2_block_edges(map_, state_, {{path[0], path[1]}});
        trace(options_.verbose, t0_, "se2_map",
              "node " + std::to_string(x) + ": the path regrasps to a grasp the agent cannot reach; edge refuted");
        return {};
      }
    }
    const Pair pair = pair_of(path, from);
    if (pair.poses.empty()) {
      visits_[x].spent.insert(s);
      return {};
    }
    if (pair.regrasp_to >= 0) {
      const std::vector<std::pair<int, int>> refuted = unreachable_regrasps(pair);
      if (!refuted.empty()) {
        se2_block_edges(map_, state_, refuted);
        std::snprintf(line, sizeof line,
                      "node %d: at the map's regrasp (%.3f, %.3f, %.3f rad) the agent cannot walk from grasp %d to "
                      "grasp %d; %zu regrasp edge(s) refuted",
                      x, pair.poses.back().x, pair.poses.back().y, pair.poses.back().yaw, pair.grasp,
                      map_.nodes[static_cast<size_t>(pair.regrasp_to)].grasp, refuted.size());
        trace(options_.verbose, t0_, "se2_map", line);
        return {};
      }
    }
    if (!tried_.insert({x, s, pair.nodes.back()}).second) {
      // The update left the same pair first: no second NLP for it from here.
      visits_[x].spent.insert(s);
      return {};
    }
    const std::vector<size_t> ends = pieces(from, pair);
    const Vec2 u = map_.grasps.anchors[static_cast<size_t>(pair.grasp)];
    int node = x;
    size_t begin = 0;
    for (size_t piece = 0; piece < ends.size(); ++piece) {
      if (out_of_budget()) return {};
      const Config at = tree_[node].config;
      const bool last = piece + 1 == ends.size();
      const bool to_goal = last && pair.regrasp_to < 0;
      const std::vector<Pose2> poses(pair.poses.begin() + static_cast<long>(begin),
                                     pair.poses.begin() + static_cast<long>(ends[piece]));
      const Vec2 g = rotated(at.theta_O, u);
      const TurnSeed seed = seed_of(at, g, poses);
      const Pose2& end = poses.back();
      const double end_yaw = end.yaw - scene_.object.yaw;
      const Rect region = to_goal ? goal_target(scene_) : place_region(scene_, end.position(), 2.0 * kSe2PlaceM);
      const auto final_yaw = to_goal ? goal_yaw_range(scene_, region)
                                     : std::make_optional(std::make_pair(end_yaw - kSe2PlaceYawRad, end_yaw + kSe2PlaceYawRad));
      const auto t_call = Clock::now();
      const Segment seg = turning_segment(problem_, at, g, seed, region, final_yaw, std::nullopt, nlp_, termination_.deadline);
      used_ += seg.nlp_solves;
      result_.stats.nlp_solves += seg.nlp_solves;
      result_.stats.count(seg);
      result_.stats.attempts.push_back({"se2_pair", scene_.object.name, node, at.p_WO, region.center(), -1, pair.grasp,
                                        seg.cause, seg.nlp_solves, seconds_since(t0_)});
      std::snprintf(line, sizeof line, "from node %d, grasp %d, piece %zu of %zu, %zu poses%s: %s (%d NLPs, %.3f s)%s%s",
                    node, pair.grasp, piece + 1, ends.size(), poses.size(), to_goal ? " to the goal" : "",
                    seg.success ? "solved" : "failed", seg.nlp_solves, seconds_since(t_call), seg.success ? "" : ": ",
                    seg.failure.c_str());
      trace(options_.verbose, t0_, "se2_pair", line);
      if (!seg.success) {
        failed(x, pair);
        return {};
      }
      if (to_goal) {
        const Completion c = add_and_check_goal(problem_, tree_, node, seg, -1, options_, result_, t0_);
        if (!c) failed(x, pair);  // refused by the replay, or short of the goal
        return c;
      }
      node = tree_.add(node, seg);
      order_.push_back(node);
      begin = ends[piece] - 1;
    }
    se2_update(map_, state_, {pair.nodes.back()}, true);
    return {};
  }

  /// The regrasp edges from the pair's end node the agent cannot make where the map rests the object
  /// at the pair's end: empty if the path's own regrasp has use_grasp's transit seed (from the pair's
  /// grasp to the next, round the object); else that edge and every other regrasp edge of the node
  /// whose grasp reachable_grasps' flood (one for all grasps, a necessary condition) refutes there
  /// (the map rests the object for another next grasp elsewhere in the area: those edges are refuted
  /// on the evidence of this placement, as RMP's RegraspWalks::refute removes twins).
  std::vector<std::pair<int, int>> unreachable_regrasps(const Pair& pair) const {
    const Pose2& end = pair.poses.back();
    Config c;
    c.theta_O = end.yaw - scene_.object.yaw;
    c.p_WO = end.position();
    c.p_WA = c.p_WO + rotated(c.theta_O, map_.grasps.anchors[static_cast<size_t>(pair.grasp)]);
    const std::vector<Vec2> grasps = world_grasps(c.theta_O);
    const int t = pair.nodes.back();
    const int next = map_.nodes[static_cast<size_t>(pair.regrasp_to)].grasp;
    const std::vector<bool> flood = reachable_grasps(problem_, c, grasps, nlp_, scene_.agent_center_bounds(), nlp_.grid_m,
                                                     kReachCells, termination_.deadline);
    if (flood[static_cast<size_t>(next)] &&
        transit_seed_exists(problem_, c, grasps[static_cast<size_t>(next)], nlp_, scene_.agent_center_bounds(),
                            termination_.deadline))
      return {};
    std::vector<std::pair<int, int>> out = {{t, pair.regrasp_to}};
    for (int i = map_.adjacency_offsets[static_cast<size_t>(t)]; i < map_.adjacency_offsets[static_cast<size_t>(t) + 1]; ++i) {
      const int o = map_.adjacency_nodes[static_cast<size_t>(i)];
      if (o != pair.regrasp_to && map_.edges[static_cast<size_t>(map_.adjacency[static_cast<size_t>(i)])].kind == Se2EdgeKind::regrasp &&
          !flood[static_cast<size_t>(map_.nodes[static_cast<size_t>(o)].grasp)])
        out.emplace_back(t, o);
    }
    return out;
  }

  const Problem& problem_;
  const Scene& scene_;
  SearchTree& tree_;
  const NlpOptions& nlp_;
  const Termination& termination_;
  const PlannerOptions& options_;
  PlanResult& result_;
  Clock::time_point t0_;
  const Se2Map& map_;
  Se2State state_;
  int max_nlp_solves_;
  int used_ = 0;
  std::vector<int> order_;       ///< the tree nodes of this search (the root first)
  std::map<int, Visit> visits_;  ///< per tree node of order_
  std::set<std::tuple<int, int, int>> tried_;  ///< (tree node, state, pair end) refined
};

}  // namespace

Completion try_se2_path(const Problem& problem, SearchTree& tree, int node, const NlpOptions& nlp,
                        const Termination& termination, const PlannerOptions& options, PlanResult& result,
                        Clock::time_point t0, int max_nlp_solves) {
  const Scene& scene = *problem.scene;
  if (!scene.agent.yaw || termination.reached(result.stats.nlp_solves)) return {};
  const auto t_map = Clock::now();
  Se2Map map;
  try {
    GraspOptions grasps = options.grasps;
    grasps.seed = options.seed;
    grasps.deadline = std::min(grasps.deadline, termination.deadline);
    Se2MapOptions se2;
    se2.map = options.map;
    se2.map.deadline = std::min(se2.map.deadline, termination.deadline);
    map = build_se2_map(*problem.world, grasps, se2);
  } catch (const TimeLimitReached&) {
    result.stats.map_s += seconds_since(t_map);
    trace(options.verbose, t0, "se2_map", "time limit reached while building the SE(2) map");
    return {};
  }
  result.stats.map_s += seconds_since(t_map);
  char line[240];
  std::snprintf(line, sizeof line, "%d yaw bins, voxel %.4f m, min_regrasps %d, best path %d regrasp(s), %d turn(s) (%.3f s)",
                static_cast<int>(map.bin_yaw.size()), map.voxel(), map.min_regrasps,
                map.path_count(Se2EdgeKind::regrasp), map.path_count(Se2EdgeKind::turn), seconds_since(t_map));
  trace(options.verbose, t0, "se2_map", line);
  if (!map.found()) return {};
  return Se2Refinement(problem, tree, nlp, termination, options, result, t0, map, max_nlp_solves).run(node);
}

}  // namespace regrasp::detail
