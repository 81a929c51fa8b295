// Tight time-limit figures (not a ctest): how long RMP takes to prove the walled-off goal infeasible,
// and by how much RND overshoots a 2 s limit. test_planners asserts only the status and generous
// margins; run this on an idle machine for the real numbers:
//   bench_planners [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "planners/planner.h"
#include "walled_goal.h"

using namespace regrasp;

static void BM_WalledGoal(benchmark::State& state, const std::string& method, double limit) {
  const Scene scene = test::walled_goal_scene();
  const CollisionWorld world(scene);
  const Esdf esdf(scene, 0.02);
  const Problem problem{&scene, &world, &esdf};
  double overshoot = 0.0;
  int infeasible = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const PlanResult r = make_planner(method, {})->solve(problem, Termination::after(limit));
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    overshoot += took - limit;
    infeasible += r.status == PlanStatus::kInfeasible;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["overshoot_s"] = overshoot / n;  // negative: returned before the limit
  state.counters["infeasible"] = infeasible / n;
}

int main(int argc, char** argv) {
  benchmark::RegisterBenchmark("walled_goal/rmp", BM_WalledGoal, std::string("rmp"), 60.0)
      ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
  benchmark::RegisterBenchmark("walled_goal/rnd/limit:2", BM_WalledGoal, std::string("rnd"), 2.0)
      ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
