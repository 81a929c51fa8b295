/// Micro-benchmarks of the collision queries and the ESDF (Google Benchmark; not a ctest).
/// Run: bench_collision --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>

#include "collision/collision_world.h"
#include "collision/esdf.h"

using namespace regrasp;

namespace {

/// A 4 x 4 m scene with 40 random boxes (0.1 - 0.6 m, random yaw) and an agent of radius 0.2 m.
Scene forty_boxes() {
  Scene s;
  s.name = "bench";
  s.file = "bench.yaml";
  s.bounds = {{-2.0, -2.0}, {2.0, 2.0}};
  s.agent.radius = 0.2;
  s.agent.joint_limits = {{-2.0, -2.0}, {2.0, 2.0}};
  s.object.shape = BoxShape{{0.9, 0.1, 0.1}};
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.8, 1.8), yaw(-3.14, 3.14), sz(0.1, 0.6);
  for (int k = 0; k < 40; ++k) s.obstacles.push_back({BoxShape{{sz(rng), sz(rng), 0.4}}, Pose2{u(rng), u(rng), yaw(rng)}});
  return s;
}

std::vector<Vec2> points(int n) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.8, 1.8);
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng));
  return p;
}

const Scene& scene() {
  static const Scene s = forty_boxes();
  return s;
}
const CollisionWorld& world() {
  static const CollisionWorld w(scene());
  return w;
}

template <class Q>
void run(benchmark::State& state, Q query) {
  const auto pts = points(1024);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(query(pts[i++ & 1023]));
}

void BM_AgentFree(benchmark::State& st) { run(st, [](const Vec2& p) { return world().agent_free(p); }); }
void BM_AgentNearest(benchmark::State& st) { run(st, [](const Vec2& p) { return world().agent_nearest(p); }); }
void BM_AgentNearestCutoff(benchmark::State& st) { run(st, [](const Vec2& p) { return world().agent_nearest(p, 0.1); }); }
void BM_AgentContacts(benchmark::State& st) { run(st, [](const Vec2& p) { return world().agent_contacts(p, 0.1).size(); }); }
void BM_ObjectFree(benchmark::State& st) { run(st, [](const Vec2& p) { return world().object_free(p); }); }
void BM_ObjectNearest(benchmark::State& st) { run(st, [](const Vec2& p) { return world().object_nearest(p); }); }
void BM_AgentObject(benchmark::State& st) {
  run(st, [](const Vec2& p) { return world().agent_object(p, Vec2(0.1, 0.2)); });
}
void BM_EsdfBuild(benchmark::State& st) {
  const double voxel = static_cast<double>(st.range(0)) / 1000.0;
  for (auto _ : st) benchmark::DoNotOptimize(Esdf(scene(), voxel).values().data());
}
void BM_EsdfDistance(benchmark::State& st) {
  static const Esdf e(scene(), 0.01);
  run(st, [](const Vec2& p) { return e.distance(p); });
}

}  // namespace

BENCHMARK(BM_AgentFree);
BENCHMARK(BM_AgentNearest);
BENCHMARK(BM_AgentNearestCutoff);
BENCHMARK(BM_AgentContacts);
BENCHMARK(BM_ObjectFree);
BENCHMARK(BM_ObjectNearest);
BENCHMARK(BM_AgentObject);
BENCHMARK(BM_EsdfBuild)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EsdfDistance);
BENCHMARK_MAIN();
