// Speed of the NLP layer: one 2-phase use_grasp solve on each named scene, solve_lgp on Cage-Small.
// Run: bench_nlp --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>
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

/// One use_grasp solve from the start: the grasp is free (RMPfree), the target the scene's goal for
/// scenes that need no regrasp, else a region near the object (a typical refiner step).
void BM_UseGrasp(benchmark::State& state, const std::string& file, bool to_goal) {
  const auto& l = scene(file);
  const Problem pb = l.problem();
  const Config from{l.scene.agent_start, l.scene.object.start};
  const Vec2 c = l.scene.object.start;
  const PlaceTarget place{to_goal ? l.scene.goal : Rect{c - Vec2(0.5, 0.5), c + Vec2(0.5, 0.5)}};
  NlpOptions opt;
  opt.restarts = 1;
  int ok = 0, runs = 0, solves = 0;
  for (auto _ : state) {
    const Segment seg = use_grasp(pb, from, std::nullopt, place, opt, Clock::now() + std::chrono::seconds(10));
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

BENCHMARK_CAPTURE(BM_UseGrasp, cage_small_goal, std::string("cage_small.yaml"), true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, cage_near, std::string("cage.yaml"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, tunnel_near, std::string("tunnel.yaml"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, maze1_near, std::string("maze1.yaml"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, maze2_near, std::string("maze2.yaml"), false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UseGrasp, maze3_near, std::string("maze3.yaml"), false)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SolveLgpCageSmall)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace regrasp

BENCHMARK_MAIN();
