// Speed of the NLP layer: one 2-phase use_grasp solve on each named scene, solve_lgp on Cage-Small, and
// solve_lgp's deadline figures (how long it takes, how far past a deadline it returns).
// Run: bench_nlp --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "nlp/phases.h"
#include "scenes.h"

namespace regrasp {
namespace {

using Clock = std::chrono::steady_clock;

const test::Loaded& scene(const std::string& file) {
  static std::map<std::string, test::Loaded> cache;
  auto it = cache.find(file);
  if (it == cache.end()) it = cache.emplace(file, test::load_named(file)).first;
  return it->second;
}

/// A use_grasp target that is solvable from the start: the goal if use_grasp reaches it, else the
/// first 0.3 m square (centres 0.5 or 0.8 m from the object, 8 directions) it reaches; with the grasp
/// of that solution as the anchor. Found once per scene (restarts 3), like a refiner step.
struct Target {
  bool found = false;
  PlaceTarget place;
  Vec2 anchor{0.0, 0.0};
};

const Target& target(const std::string& file) {
  static std::map<std::string, Target> cache;
  if (auto it = cache.find(file); it != cache.end()) return it->second;
  const auto& l = scene(file);
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  std::vector<Rect> regions{l.scene.goal};
  for (double d : {0.5, 0.8})
    for (int i = 0; i < 8; ++i) {
      const Vec2 c = l.scene.object.start + d * Vec2(std::cos(i * M_PI / 4), std::sin(i * M_PI / 4));
      regions.push_back({c - Vec2(0.15, 0.15), c + Vec2(0.15, 0.15)});
    }
  Target t;
  for (const Rect& r : regions) {
    const Segment seg = use_grasp(pb, from, std::nullopt, PlaceTarget{r}, NlpOptions{},
                                  Clock::now() + std::chrono::seconds(10));
    if (seg.success) {
      t = {true, PlaceTarget{r}, *seg.phases.at(1).grasp};
      break;
    }
  }
  return cache.emplace(file, t).first->second;
}

/// use_grasp from the start to the scene's target: anchored (RMP), one attempt = one 2-phase NLP
/// solve; or free (RMPfree) with the default restarts, as the planners call it.
/// `lbfgs`: Ipopt's limited-memory Hessian instead of the Gauss-Newton one (for comparison).
void BM_UseGrasp(benchmark::State& state, const std::string& file, bool anchored, bool lbfgs = false) {
  const auto& l = scene(file);
  const Target& t = target(file);
  if (!t.found) {
    state.SkipWithError("no solvable target found");
    return;
  }
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  NlpOptions opt;
  if (anchored) opt.restarts = 1;
  if (lbfgs) opt.hessian = NlpOptions::Hessian::kLimitedMemory;
  int ok = 0, runs = 0, solves = 0;
  for (auto _ : state) {
    const Segment seg = use_grasp(pb, from, anchored ? std::optional<Vec2>(t.anchor) : std::nullopt, t.place,
                                  opt, Clock::now() + std::chrono::seconds(10));
    ok += seg.success;
    solves += seg.nlp_solves;
    ++runs;
  }
  state.counters["success_rate"] = runs ? static_cast<double>(ok) / runs : 0.0;
  state.counters["nlp_solves"] = runs ? static_cast<double>(solves) / runs : 0.0;
}

void BM_SolveLgpCageSmall(benchmark::State& state) {
  const auto& l = scene("cage_small.yaml");
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  int ok = 0, runs = 0;
  for (auto _ : state) {
    const Segment seg = solve_lgp(pb, from, l.scene.goal, LgpOptions{}, Clock::now() + std::chrono::seconds(30));
    ok += seg.success;
    ++runs;
  }
  state.counters["success_rate"] = runs ? static_cast<double>(ok) / runs : 0.0;
}

/// The tight figures behind test_lgp's "walled-off goal fails within its time limit", which asserts
/// only a generous margin: how long solve_lgp takes to give up on the walled-off goal (5 s deadline),
/// and how far past a 0.2 s deadline it returns on Maze3 (one Ipopt iteration at most, by design).
void BM_SolveLgpDeadline(benchmark::State& state, bool walled, double limit_s) {
  static const test::Loaded walled_goal = test::finish(test::walled_goal_scene());
  const auto& l = walled ? walled_goal : scene("maze3.yaml");
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  const auto limit = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(limit_s));
  double took = 0.0, overshoot = -limit_s;  // the largest of (time taken - limit) over the runs
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const Segment seg = solve_lgp(pb, from, l.scene.goal, LgpOptions{}, t0 + limit);
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    benchmark::DoNotOptimize(seg.success);
    took += s;
    overshoot = std::max(overshoot, s - limit_s);
  }
  state.counters["took_s"] = took / static_cast<double>(state.iterations());
  state.counters["max_overshoot_s"] = overshoot;  // negative: every run returned before the deadline
}

BENCHMARK_CAPTURE(BM_SolveLgpDeadline, walled_goal_5s, true, 5.0)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_SolveLgpDeadline, maze3_200ms, false, 0.2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK_CAPTURE(BM_UseGrasp, cage_small_anchored, std::string("cage_small.yaml"), true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, cage_small_free, std::string("cage_small.yaml"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, cage_anchored, std::string("cage.yaml"), true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, cage_free, std::string("cage.yaml"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, tunnel_anchored, std::string("tunnel.yaml"), true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, tunnel_free, std::string("tunnel.yaml"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, maze1_anchored, std::string("maze1.yaml"), true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, maze1_free, std::string("maze1.yaml"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, maze2_anchored, std::string("maze2.yaml"), true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, maze2_free, std::string("maze2.yaml"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, maze3_anchored, std::string("maze3.yaml"), true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, maze3_free, std::string("maze3.yaml"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, tunnel_anchored_lbfgs, std::string("tunnel.yaml"), true, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, maze2_anchored_lbfgs, std::string("maze2.yaml"), true, true)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolveLgpCageSmall)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace regrasp

BENCHMARK_MAIN();
