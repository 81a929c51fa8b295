/// \file solve_lgp: the multi-bound tree search over pick/place skeletons (lgp.h), each skeleton
/// bounded by the pose bound, then the keyframe NLP, then the whole trajectory NLP (segment_solve.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <random>
#include <utility>

#include "core/error.h"
#include "nlp/grid_path.h"
#include "nlp/lgp.h"
#include "nlp/phases.h"
#include "nlp/segment_solve.h"

namespace regrasp {

namespace {

/// The multi-bound tree search of solve_lgp over grasp-sector skeletons (see lgp.h).
class SkeletonSearch final {
 public:
  SkeletonSearch(const Problem& problem, const Config& from, const Rect& goal, const LgpOptions& options,
                 Deadline deadline)
      : problem_(problem), from_(from), goal_(goal), options_(options), nopt_(options.nlp), deadline_(deadline),
        rng_(options.nlp.seed), anywhere_(problem.scene->object_center_bounds()),
        keyframe_solves_(static_cast<size_t>(options.max_depth) + 1, 0) {}

  Segment run() {
    out_.failure = "pose bound infeasible for every skeleton";
    out_.cause = FailureCause::kPoseBound;
    sample_grasps();
    for (int s = 0; s < options_.sectors; ++s) add_node({s});
    while (nlp::Clock::now() < deadline_) {
      if (out_.nlp_solves >= options_.max_nlp_solves) {
        out_.failure += " (NLP budget of " + std::to_string(options_.max_nlp_solves) + " reached)";
        out_.cause = FailureCause::kNlpBudget;
        break;
      }
      // The next depth's skeletons once no skeleton of the deepest one is waiting for its first bound.
      const double deepest = static_cast<double>(depth_);
      if (depth_ < options_.max_depth && (queue_.empty() || queue_.top().first >= deepest + 1.0)) {
        grow();
        continue;
      }
      if (queue_.empty()) break;
      const int n = pop();
      Node& node = nodes_[static_cast<size_t>(n)];
      if (node.level == Level::kPose) {
        int& used = keyframe_solves_[node.sectors.size()];
        if (used >= options_.keyframe_restarts) continue;  // this depth's keyframe budget is spent
        ++used;
        if (keyframe_bound(node)) push(n);
        else retry_or_prune(n);
      } else if (Segment seg = path_bound(node); seg.success) {
        return seg;
      } else {
        node.level = Level::kPose;  // a fresh keyframe initialisation next time, if the budget allows
        retry_or_prune(n);
      }
    }
    if (nlp::Clock::now() >= deadline_ && out_.failure.find("deadline") == std::string::npos) {
      out_.failure += " (deadline reached)";
      out_.cause = FailureCause::kDeadline;
    }
    return std::move(out_);
  }

 private:
  enum class Level { kPose, kKeyframe };  ///< the last bound a node passed
  struct Node final {
    std::vector<int> sectors;  ///< per pick/place pair: the sector of its grasp
    Level level = Level::kPose;
    int attempts = 0;          ///< failed keyframe or path bounds of this node
    double fitness = 0.0;      ///< pose bound: fraction of its end sectors' grasps that pass, in [0, 1]
    double keyframe_cost = 0.0;
    nlp::SkeletonSpec spec;    ///< the keyframe NLP's spec and solution (after kKeyframe)
    nlp::TrajectoryValues keyframes;
    std::vector<Vec2> sampled_grasps, sampled_places;  ///< the pose-bound samples it started from
  };
  /// Touching grasps in evenly spaced directions (seeded phase), the ones free at the start, and the
  /// free final configurations in the goal: everything the pose bound reads.
  void sample_grasps() {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double phase = 2.0 * M_PI * unit(rng_);
    const int k = options_.pose_samples;
    for (int i = 0; i < k; ++i)
      grasps_.push_back(nlp::touch_grasp(problem_, phase + 2.0 * M_PI * i / k, 0.5 * nopt_.touch_max_m));
    start_ok_.assign(static_cast<size_t>(k), false);
    for (const double margin : {nopt_.margin_m, nopt_.min_margin_m}) {  // comfortably, else narrowly
      bool any = false;
      for (int i = 0; i < k; ++i)
        if (nlp::agent_ok(problem_, from_.p_WO + grasps_[static_cast<size_t>(i)], margin))
          any = start_ok_[static_cast<size_t>(i)] = true;
      if (any || margin <= nopt_.min_margin_m) break;
    }
    // Placements keep the comfortable margin where any grasp allows one; only a goal that no grasp can
    // reach with it gets the narrow-passage margin (a place near a wall is where the replay is tightest).
    finals_.assign(static_cast<size_t>(k), std::nullopt);
    for (const double margin : {nopt_.margin_m, nopt_.min_margin_m}) {
      bool any = false;
      for (int i = 0; i < k && nlp::Clock::now() < deadline_; ++i)
        if ((finals_[static_cast<size_t>(i)] =
                 nlp::find_placement(problem_, goal_, grasps_[static_cast<size_t>(i)], margin, true, rng_)))
          any = true;
      if (any || margin <= nopt_.min_margin_m) break;
    }
  }

  [[nodiscard]] int sector_of(int grasp) const { return grasp * options_.sectors / options_.pose_samples; }

  /// The grasps of `sector` that may serve pair `pair` of a skeleton with `pairs` pairs: free at the
  /// start (first pair), with a free placement in the goal (last pair); any grasp of a middle pair.
  [[nodiscard]] std::vector<int> usable(int sector, int pair, int pairs) const {
    std::vector<int> out;
    for (int i = 0; i < options_.pose_samples; ++i) {
      if (sector_of(i) != sector) continue;
      if (pair == 0 && !start_ok_[static_cast<size_t>(i)]) continue;
      if (pair + 1 == pairs && !finals_[static_cast<size_t>(i)]) continue;
      out.push_back(i);
    }
    return out;
  }

  /// Creates the skeleton `sectors` and runs its pose bound: queued if it passes. Unless its first
  /// pair fails (which fails every extension of it too) it may be extended by grow().
  void add_node(std::vector<int> sectors) {
    const int pairs = static_cast<int>(sectors.size());
    const auto first = usable(sectors.front(), 0, std::max(pairs, 2));  // free at the start
    const auto last = usable(sectors.back(), pairs - 1, pairs);
    if (first.empty()) return;
    if (!last.empty()) {
      Node node;
      node.sectors = sectors;
      const double per_sector = static_cast<double>(options_.pose_samples) / options_.sectors;
      node.fitness = std::min(1.0, static_cast<double>(first.size()) / per_sector) *
                     std::min(1.0, static_cast<double>(last.size()) / per_sector);
      nodes_.push_back(std::move(node));
      push(static_cast<int>(nodes_.size()) - 1);
    }
    frontier_.push_back(std::move(sectors));
  }

  /// One pair more: the children of the deepest skeletons whose first pair passed (in another sector
  /// than their last pair: the same side again, one pair would have done), at most kMaxFrontier.
  void grow() {
    std::vector<std::vector<int>> parents;
    parents.swap(frontier_);
    ++depth_;
    for (const auto& parent : parents) {
      for (int s = 0; s < options_.sectors && frontier_.size() < kMaxFrontier; ++s) {
        if (s == parent.back()) continue;
        std::vector<int> child = parent;
        child.push_back(s);
        add_node(std::move(child));
      }
    }
  }

  /// Best first: fewer pairs; at equal depth, keyframe bounds of all skeletons before path bounds,
  /// keyframe bounds by pose-bound fitness, path bounds by keyframe cost; retries after the others.
  [[nodiscard]] double priority(const Node& node) const {
    const double depth = static_cast<double>(node.sectors.size());
    const double retry = 0.2 * node.attempts;
    if (node.level == Level::kPose) return depth + 0.1 * (1.0 - node.fitness) + retry;
    return depth + 0.5 + 0.4 * node.keyframe_cost / (node.keyframe_cost + 1.0) + retry;
  }

  void push(int n) { queue_.emplace(priority(nodes_[static_cast<size_t>(n)]), n); }
  int pop() {
    const int n = queue_.top().second;
    queue_.pop();
    return n;
  }

  void retry_or_prune(int n) {
    Node& node = nodes_[static_cast<size_t>(n)];
    if (++node.attempts < options_.keyframe_restarts) push(n);
  }

  [[nodiscard]] std::string label(const Node& node) const {
    return std::to_string(node.sectors.size()) + (node.sectors.size() == 1 ? " pair" : " pairs");
  }

  /// The keyframe bound: one configuration per mode switch, solved jointly; the first attempt starts
  /// from the middle of each pair's usable grasps, later ones from random ones.
  bool keyframe_bound(Node& node) {
    const int pairs = static_cast<int>(node.sectors.size());
    std::vector<Vec2> g0, p0;
    for (int k = 0; k < pairs; ++k) {
      const auto cands = usable(node.sectors[static_cast<size_t>(k)], k, pairs);
      const size_t pick = node.attempts == 0 ? cands.size() / 2
                                             : std::uniform_int_distribution<size_t>(0, cands.size() - 1)(rng_);
      const int gi = cands[pick];
      g0.push_back(grasps_[static_cast<size_t>(gi)]);
      if (k + 1 == pairs) {
        p0.push_back(*finals_[static_cast<size_t>(gi)]);
      } else {
        const auto q = nlp::placement(problem_, anywhere_, g0.back(), nopt_, false, rng_);
        p0.push_back(q ? *q : anywhere_.center());
      }
    }
    nlp::SkeletonSpec& spec = node.spec;
    spec = {};
    spec.p_WA0 = from_.p_WA;
    spec.p_WO0 = from_.p_WO;
    spec.anchors.assign(static_cast<size_t>(pairs), std::nullopt);
    spec.place_regions.assign(static_cast<size_t>(pairs), anywhere_);
    spec.place_regions.back() = goal_;
    spec.keyframes = true;
    nlp::TrajectoryValues guess;
    nlp::initial_guess(problem_, spec, g0, p0, nopt_, guess, deadline_);
    const auto key = nlp::solve_trajectory(problem_, spec, guess, nopt_, deadline_);
    ++out_.nlp_solves;
    if (!key.feasible) {
      out_.failure = "keyframe bound (" + label(node) + "): " + key.status;
      out_.cause = key.status == "deadline" ? FailureCause::kDeadline : FailureCause::kKeyframeBound;
      return false;
    }
    node.level = Level::kKeyframe;
    node.keyframe_cost = key.cost;
    node.keyframes = key.values;
    node.sampled_grasps = std::move(g0);
    node.sampled_places = std::move(p0);
    return true;
  }

  /// The path bound: the full trajectory NLP initialised from grid paths between the keyframes (or,
  /// where those have no grid path, e.g. a grasp the keyframe NLP moved out of the agent's reach,
  /// between the pose-bound samples the keyframe NLP started from), then the densified check
  /// (re-solved once with 0.6 times the step on a corner cut).
  Segment path_bound(const Node& node) {
    nlp::SkeletonSpec spec = node.spec;
    spec.keyframes = false;
    spec.object_midpoints = nlp::sharp_corners(*problem_.scene);
    for (const double step_scale : {1.0, 0.6}) {
      if (nlp::Clock::now() >= deadline_ || out_.nlp_solves >= options_.max_nlp_solves) break;
      spec.max_step = step_scale * max_step(problem_, nopt_);
      nlp::TrajectoryValues guess;
      std::vector<bool> narrow;
      if (!nlp::initial_guess(problem_, spec, node.keyframes.grasps, node.keyframes.places, nopt_, guess, deadline_,
                              &narrow) &&
          !nlp::initial_guess(problem_, spec, node.sampled_grasps, node.sampled_places, nopt_, guess, deadline_,
                              &narrow)) {
        out_.failure = "path bound (" + label(node) + "): no seed path between the keyframes";
        out_.cause = FailureCause::kNoPathSeed;
        break;
      }
      const auto [res, popt] =
          nlp::solve_with_margins(problem_, spec, guess, narrow, nopt_, step_scale, deadline_, out_.nlp_solves);
      if (!res.feasible) {
        out_.failure = "path bound (" + label(node) + "): " + res.status;
        out_.cause = nlp::nlp_cause(res.status);
        break;
      }
      std::string failure;
      Segment seg = nlp::success_segment(problem_, spec, res, popt, goal_, failure);
      seg.nlp_solves = out_.nlp_solves;
      if (seg.success) return seg;
      out_.failure = "densified check (" + label(node) + "): " + failure;
      out_.cause = FailureCause::kDensifiedCheck;
    }
    return {};
  }

  const Problem& problem_;
  const Config from_;
  const Rect goal_;
  const LgpOptions& options_;
  const NlpOptions& nopt_;
  const Deadline deadline_;
  std::mt19937_64 rng_;
  const Rect anywhere_;          ///< where intermediate places may put the object
  std::vector<Vec2> grasps_;     ///< pose_samples touching grasps p_OA
  std::vector<bool> start_ok_;   ///< per grasp: its pick at the start is free
  std::vector<std::optional<Vec2>> finals_;  ///< per grasp: a free placement in the goal
  std::vector<Node> nodes_;
  /// (priority, node), smallest first; ties by creation order (deterministic).
  std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>, std::greater<>> queue_;
  std::vector<int> keyframe_solves_;  ///< per depth: keyframe bounds run
  /// Skeletons of the deepest depth created so far whose first pair passed the pose bound (grow()
  /// extends them); capped so that a large max_depth cannot exhaust memory.
  static constexpr size_t kMaxFrontier = 256;
  std::vector<std::vector<int>> frontier_;
  int depth_ = 1;  ///< the deepest skeletons created so far (pairs)
  Segment out_;
};

}  // namespace

Segment solve_lgp(const Problem& problem, const Config& from, const Rect& goal,
                  const LgpOptions& options, Deadline deadline) {
  nlp::validate(problem, options.nlp);
  if (options.max_depth < 1) throw InputError("nlp: LgpOptions.max_depth: must be >= 1");
  if (options.pose_samples < 1) throw InputError("nlp: LgpOptions.pose_samples: must be >= 1");
  if (options.keyframe_restarts < 1) throw InputError("nlp: LgpOptions.keyframe_restarts: must be >= 1");
  if (options.sectors < 1 || options.sectors > options.pose_samples)
    throw InputError("nlp: LgpOptions.sectors: must be in [1, pose_samples]");
  return SkeletonSearch(problem, from, goal, options, deadline).run();
}

}  // namespace regrasp
