// Map construction per named scene (not a ctest). Reports the medians of the whole Algorithm 1
// (grasps included) and of each stage as counters, on one thread by default.
//   bench_map [--benchmark_filter=tunnel] [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "collision/collision_world.h"
#include "core/scene.h"
#include "map/regrasp_plans.h"

using namespace regrasp;

static void BM_Map(benchmark::State& state, const std::string& name, int threads) {
  const Scene scene = load_scene(std::filesystem::path(REGRASP_SOURCE_DIR) / "scenes" / (name + ".yaml"));
  const CollisionWorld world(scene);
  MapOptions o;
  o.threads = threads;
  MapTimings sum;
  double voxel = 0.0;
  for (auto _ : state) {
    const RegraspPlans plans = find_regrasp_plans(world, GraspOptions{}, o);
    benchmark::DoNotOptimize(plans.min_regrasps);
    sum.grasps_s += plans.timings.grasps_s;
    sum.esdf_s += plans.timings.esdf_s;
    sum.scores_s += plans.timings.scores_s;
    sum.segment_s += plans.timings.segment_s;
    sum.graph_s += plans.timings.graph_s;
    sum.final_level_s += plans.timings.final_level_s;
    voxel = plans.map.grid.voxel;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["grasps_s"] = sum.grasps_s / n;
  state.counters["esdf_s"] = sum.esdf_s / n;
  state.counters["scores_s"] = sum.scores_s / n;
  state.counters["segment_s"] = sum.segment_s / n;
  state.counters["graph_s"] = sum.graph_s / n;
  state.counters["final_level_s"] = sum.final_level_s / n;
  state.counters["voxel"] = voxel;
}

int main(int argc, char** argv) {
  // test/mesh_object: a two-part mesh as the object (its grasp NLPs took 156 s on Bullet's hull query).
  for (const char* name : {"cage_small", "cage", "tunnel", "maze1", "maze2", "maze3", "test/mesh_object"})
    for (int threads : {1, 2})
      benchmark::RegisterBenchmark((std::string(name) + "/threads:" + std::to_string(threads)).c_str(),
                                   BM_Map, std::string(name), threads)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
