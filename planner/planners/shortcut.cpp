#include "planners/shortcut.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <tuple>

#include "planners/regrasp_walks.h"
#include "planners/search_tree.h"

namespace regrasp::detail {
namespace {

constexpr double kPlaceSideM = 0.004;  ///< shortcuts and re-solves place within this square round the plan's rest (m)
constexpr double kFloodCellM = 0.025;  ///< carry_reachable cells (m)
constexpr int kFloodCells = 1000000;   ///< carry_reachable cells visited at most (a 20 x 20 m scene has 640000)
constexpr int kTriesPerStep = 2;       ///< shortcuts tried per step that ran NLPs, farthest first
/// shortcuts tried per step in all: those that fail before any NLP (no placement, no seed path:
/// tenths of a second) do not count as tries, up to this many
constexpr int kAttemptsPerStep = 8;
constexpr int kRounds = 3;  ///< shorten() passes over the plan, each over the shorter plan of the one before

Vec2 at(const Waypoint& w) { return {w.x, w.y}; }

}  // namespace

std::vector<PlanStep> plan_steps(const Plan& plan) {
  std::vector<PlanStep> steps;
  std::vector<Phase> pending;
  for (const Phase& phase : plan.phases) {
    pending.push_back(phase);
    if (phase.kind != PhaseKind::kTransfer) continue;
    PlanStep step;
    step.grasp = *phase.grasp;
    step.end.p_WA = at(phase.path.back());
    step.end.p_WO = step.end.p_WA - step.grasp;
    step.phases = std::move(pending);
    pending.clear();
    steps.push_back(std::move(step));
  }
  if (!steps.empty() && !pending.empty()) {
    for (Phase& p : pending) steps.back().phases.push_back(std::move(p));
    steps.back().end.p_WA = at(steps.back().phases.back().path.back());
  }
  for (PlanStep& step : steps) {  // times from 0, as Segment::phases
    const double t0 = step.phases.front().path.front().t;
    for (Phase& p : step.phases)
      for (Waypoint& w : p.path) w.t -= t0;
  }
  return steps;
}

namespace {

/// A shortcut tried from step `from`; `careful`: solved with careful() options.
struct Key final {
  int from = -1;
  Shortcut shortcut;
  bool careful = false;
  bool operator==(const Key& o) const {
    return from == o.from && shortcut.to == o.shortcut.to && shortcut.grasp == o.shortcut.grasp &&
           careful == o.careful;
  }
};

/// A shortcut use_grasp could not solve: to the step end `end` with `grasp`, carefully or not. From
/// an earlier step (or in an earlier round) it fails again: shorten()'s rounds share these.
struct FailedShortcut final {
  Vec2 end{0.0, 0.0};
  Vec2 grasp{0.0, 0.0};
  bool careful = false;
};

/// Two step ends of shorten()'s rounds are the same if closer than this (m): a re-solved step rests
/// within kPlaceSideM of the plan's.
constexpr double kSameEndM = 0.005;

bool contains(const std::vector<Key>& keys, const Key& key) {
  return std::any_of(keys.begin(), keys.end(), [&](const Key& k) { return k == key; });
}

/// The later step ends (indices into `steps`, > i) the flood from `from` reaches with grasp p_OA at
/// `clearance` (m), farthest first; empty if none.
std::vector<int> reached_ends(const Problem& problem, const std::vector<PlanStep>& steps, int i, const Vec2& from,
                              const Vec2& p_OA, double clearance, Deadline deadline) {
  const int n = static_cast<int>(steps.size());
  std::vector<Vec2> ends;
  for (int j = i + 1; j < n; ++j) ends.push_back(steps[static_cast<size_t>(j)].end.p_WO);
  const auto reach = carry_reachable(problem, from, p_OA, ends, clearance, kFloodCellM, kFloodCells, deadline);
  std::vector<int> out;
  for (int j = n - 1; j > i; --j)
    if (reach[static_cast<size_t>(j - i - 1)]) out.push_back(j);
  return out;
}

}  // namespace

std::vector<Shortcut> shortcuts_from(const Problem& problem, const std::vector<PlanStep>& steps, int i,
                                     const Config& from, const std::vector<Vec2>& anchors, const NlpOptions& nlp,
                                     Deadline deadline) {
  std::vector<Vec2> grasps{steps[static_cast<size_t>(i)].grasp};
  for (const Vec2& a : anchors)
    if ((a - grasps.front()).norm() > nlp.anchor_tol_m) grasps.push_back(a);
  const double relaxed = nlp.min_margin_m - kFloodCellM / std::sqrt(2.0);
  std::vector<Shortcut> out;
  Shortcut long_shot;
  for (size_t g = 0; g < grasps.size(); ++g) {
    const auto loose = reached_ends(problem, steps, i, from.p_WO, grasps[g], relaxed, deadline);
    if (loose.empty()) continue;
    if (g > 0 && !walks_nearby(problem, from, grasps[g], nlp, deadline)) continue;
    if (loose.front() > long_shot.to) long_shot = {loose.front(), grasps[g]};
    for (int j : reached_ends(problem, steps, i, from.p_WO, grasps[g], nlp.min_margin_m, deadline))
      out.push_back({j, grasps[g]});
  }
  std::stable_sort(out.begin(), out.end(), [](const Shortcut& a, const Shortcut& b) { return a.to > b.to; });
  if (long_shot.to > (out.empty() ? -1 : out.front().to)) out.insert(out.begin(), long_shot);
  return out;
}

namespace {

/// shorten()'s passes: each builds a chain of segments from the start; a shortcut that the replay
/// refused is solved carefully in the next pass, and banned if refused again (or at once if the
/// re-solve of a later step failed).
class Shortener final {
 public:
  Shortener(const Problem& problem, const std::vector<Vec2>& anchors, const NlpOptions& nlp,
            const PlannerOptions& options, Deadline budget_end, const Termination& termination, Clock::time_point t0,
            std::vector<PlanStep> steps, std::vector<FailedShortcut>& failed)
      : problem_(problem), anchors_(anchors), nlp_(nlp), attempt_(nlp), options_(options), budget_end_(budget_end),
        termination_(termination), t0_(t0), steps_(std::move(steps)),
        n_(static_cast<int>(steps_.size())), goal_(goal_target(*problem.scene)), failed_(failed) {
    attempt_.restarts = 2;  // the second with 0.6 times the step after a corner cut (use_grasp)
    careful_ = careful(attempt_);
    // A shortcut started before budget_end may finish within as long again (a long transfer's NLP
    // cut off at budget_end is wasted), never past the deadline.
    const auto now = Clock::now();
    attempt_end_ =
        budget_end_ <= now ? budget_end_ : std::min(termination_.deadline, budget_end_ + (budget_end_ - now));
  }

  /// Passes until one yields a shorter plan that complete() accepts into `result`, or none is left.
  void run(PlanResult& result) {
    // A pass after budget_end only retries a refused shortcut carefully.
    for (int pass = 0; pass < kPasses && !cancelled() && Clock::now() < (refused_.empty() ? budget_end_ : attempt_end_);
         ++pass) {
      SearchTree chain({problem_.scene->agent_start, problem_.scene->object.start});
      tags_.assign(1, -1);
      const int end = build(chain);
      if (end == kNoShortcut) return;
      if (end >= 0) {
        PlanResult trial = result;
        const Completion c = complete(problem_, chain, end, {}, options_, trial, t0_);
        result.stats.failures = trial.stats.failures;
        if (c) {
          trace(options_.verbose, t0_, "shortcut",
                std::to_string(result.plan.regrasps()) + " regrasps -> " + std::to_string(trial.plan.regrasps()));
          result.plan = std::move(trial.plan);
          result.stats.regrasps = result.plan.regrasps();
          return;
        }
        failed_at_ = c.discarded >= 0 ? c.discarded : end;
      }
      // The last shortcut at or before the failure: solved carefully next time if the replay
      // refused it, else banned.
      int k = failed_at_;
      while (k > 0 && tags_[static_cast<size_t>(k)] < 0) k = chain[k].parent;
      if (k <= 0) return;
      const Key& key = taken_[static_cast<size_t>(tags_[static_cast<size_t>(k)])];
      if (end >= 0 && !key.careful) refused_.push_back(key);
      else banned_.push_back(key);
    }
  }

  int nlp_solves() const { return solves_; }
  bool cancelled() const { return termination_.cancelled(); }

 private:
  static constexpr int kPasses = 3;
  static constexpr int kNoShortcut = -2;  ///< build(): the chain took no shortcut

  /// One pass: the chain's end node, -1 if a re-solved step failed (failed_at_: the node it started
  /// from), kNoShortcut if no shortcut was taken.
  int build(SearchTree& chain) {
    int node = 0;
    bool original = true;  // the chain is the plan's own so far
    for (int i = 0; i < n_;) {
      if (Clock::now() >= termination_.deadline || cancelled()) return kNoShortcut;
      const PlanStep& s = steps_[static_cast<size_t>(i)];
      if (const auto seg = try_shortcuts(i, chain[node].config)) {
        node = add(chain, node, seg->first, static_cast<int>(taken_.size()));
        taken_.push_back(seg->second);
        original = false;
        i = seg->second.shortcut.to + 1;
        continue;
      }
      Segment seg;
      if (original) {
        seg.success = true;
        seg.phases = s.phases;
        seg.end = s.end;
      } else {
        seg = solve(Key{i, {i, s.grasp}}, chain[node].config, nlp_, termination_.deadline);
        if (!seg.success) {
          trace(options_.verbose, t0_, "shortcut", "step " + std::to_string(i) + " re-solved: " + seg.failure);
          failed_at_ = node;
          return -1;
        }
      }
      node = add(chain, node, seg, -1);
      ++i;
    }
    return original || !problem_.scene->goal.contains(chain[node].config.p_WO) ? kNoShortcut : node;
  }

  /// The first shortcut from step i (object and agent at `from`) that use_grasp solves, with its key.
  std::optional<std::pair<Segment, Key>> try_shortcuts(int i, const Config& from) {
    // After budget_end: only refused shortcuts (carefully) and those an earlier pass solved from here.
    const bool late = Clock::now() >= budget_end_;
    const bool retry = std::any_of(refused_.begin(), refused_.end(), [&](const Key& k) { return k.from == i; }) ||
                       std::any_of(solved_.begin(), solved_.end(), [&](const auto& s) { return same(std::get<1>(s), from); });
    if (i + 1 >= n_ || (late && !retry) || Clock::now() >= attempt_end_ || cancelled()) return std::nullopt;
    int tries = 0, attempts = 0;
    const auto cands = shortcuts_from(problem_, steps_, i, from, anchors_, nlp_, late ? attempt_end_ : budget_end_);
    if (options_.verbose)
      trace(true, t0_, "shortcut",
            "step " + std::to_string(i) + " of " + std::to_string(n_) + ": " + std::to_string(cands.size()) +
                " candidates" +
                (cands.empty() ? "" : ", the farthest to the end of step " + std::to_string(cands.front().to)));
    for (const Shortcut& sc : cands) {
      if (tries >= kTriesPerStep || attempts >= kAttemptsPerStep || Clock::now() >= attempt_end_ || cancelled()) break;
      Key key{i, sc};
      key.careful = contains(refused_, key);
      if (contains(banned_, key) || (!key.careful && Clock::now() >= budget_end_ && !cached(key, from))) continue;
      // A shortcut to the same end with the same grasp that failed from an earlier step fails again.
      const Vec2 o = steps_[static_cast<size_t>(sc.to)].end.p_WO;
      if (std::any_of(failed_.begin(), failed_.end(), [&](const FailedShortcut& f) {
            return (f.end - o).norm() < kSameEndM && f.grasp == sc.grasp && f.careful == key.careful;
          }))
        continue;
      // The agent must walk on from the new grasp to the next one.
      if (sc.to + 1 < n_ &&
          !walks_nearby(problem_, Config{o + sc.grasp, o}, steps_[static_cast<size_t>(sc.to + 1)].grasp, nlp_, budget_end_)) {
        ++attempts;
        trace(options_.verbose, t0_, "shortcut",
              "step " + std::to_string(i) + " to the end of step " + std::to_string(sc.to) +
                  ": the agent could not walk on to the next grasp there");
        continue;
      }
      ++attempts;
      Segment seg = solve(key, from, key.careful ? careful_ : attempt_, attempt_end_);
      if (seg.nlp_solves > 0) ++tries;
      char line[240];
      std::snprintf(line, sizeof line, "step %d to the end of step %d with grasp (%.3f, %.3f)%s: %s (%d NLPs)", i,
                    sc.to, sc.grasp.x(), sc.grasp.y(), key.careful ? ", carefully" : "",
                    seg.success ? "solved" : seg.failure.c_str(), seg.nlp_solves);
      trace(options_.verbose, t0_, "shortcut", line);
      if (seg.success) return std::make_pair(std::move(seg), key);
      failed_.push_back({o, sc.grasp, key.careful});
    }
    return std::nullopt;
  }

  /// use_grasp from `from` with key.shortcut's grasp as anchor to the end of its step; a pass that
  /// repeats an earlier one up to here (same key, same configuration) reuses its segment (the
  /// solves are deterministic).
  Segment solve(const Key& key, const Config& from, const NlpOptions& options, Deadline deadline) {
    for (const auto& [k, c, seg] : solved_)
      if (k == key && same(c, from)) return seg;
    Segment seg =
        use_grasp(problem_, from, key.shortcut.grasp, PlaceTarget{region_of(key.shortcut.to)}, options, deadline);
    solves_ += seg.nlp_solves;
    if (seg.success) solved_.emplace_back(key, from, seg);
    return seg;
  }

  static bool same(const Config& a, const Config& b) { return a.p_WA == b.p_WA && a.p_WO == b.p_WO; }

  bool cached(const Key& key, const Config& from) const {
    return std::any_of(solved_.begin(), solved_.end(),
                       [&](const auto& s) { return std::get<0>(s) == key && same(std::get<1>(s), from); });
  }

  int add(SearchTree& chain, int node, const Segment& seg, int tag) {
    const int child = chain.add(node, seg);
    tags_.push_back(tag);
    return child;
  }

  Rect region_of(int j) const {
    return j == n_ - 1 ? goal_ : place_region(*problem_.scene, steps_[static_cast<size_t>(j)].end.p_WO, kPlaceSideM);
  }

  const Problem& problem_;
  const std::vector<Vec2>& anchors_;
  const NlpOptions& nlp_;
  NlpOptions attempt_, careful_;
  const PlannerOptions& options_;
  Deadline budget_end_, attempt_end_;
  Termination termination_;  ///< its deadline ends re-solves and validations; its cancel flag, everything
  Clock::time_point t0_;
  std::vector<PlanStep> steps_;
  int n_;
  Rect goal_;
  int solves_ = 0;
  int failed_at_ = -1;
  std::vector<int> tags_;     ///< per chain node: index into taken_ of its shortcut, -1 for a plan step
  std::vector<Key> taken_;    ///< the shortcuts taken, over all passes
  std::vector<Key> banned_;
  std::vector<Key> refused_;  ///< refused by the replay once: solved carefully (the key without `careful`)
  std::vector<FailedShortcut>& failed_;  ///< shortcuts use_grasp could not solve, this round or before
  std::vector<std::tuple<Key, Config, Segment>> solved_;  ///< successful use_grasps, for later passes
};

}  // namespace

void shorten(const Problem& problem, const std::vector<Vec2>& anchors, const NlpOptions& nlp,
             const PlannerOptions& options, Deadline budget_end, const Termination& termination, PlanResult& result,
             Clock::time_point t0) {
  const auto t_start = Clock::now();
  result.stats.regrasps_before_shortcut = result.plan.regrasps();
  // Rounds: a shorter plan has steps of its own (re-solved after its first shortcut, longer where a
  // shortcut was taken), from which further shortcuts may start.
  std::vector<FailedShortcut> failed;
  for (int round = 0; round < kRounds; ++round) {
    std::vector<PlanStep> steps = plan_steps(result.plan);
    if (steps.size() < 2) break;
    const int before = result.plan.regrasps();
    Shortener shortener(problem, anchors, nlp, options, budget_end, termination, t0, std::move(steps), failed);
    shortener.run(result);
    result.stats.nlp_solves += shortener.nlp_solves();
    if (result.plan.regrasps() >= before || Clock::now() >= budget_end || shortener.cancelled()) break;
  }
  result.stats.shortcut_s += seconds_since(t_start);
}

}  // namespace regrasp::detail
