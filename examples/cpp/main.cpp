// Load a scene, build its regrasp map, plan with RMP, replay the plan in physics, print the verdict.
// Usage: regrasp_example [SCENE]   (default: the installed Tunnel scene). Exit 0 iff validated.
#include <iostream>

#include <regrasp/collision/collision_world.h>
#include <regrasp/collision/esdf.h>
#include <regrasp/core/scene.h>
#include <regrasp/map/regrasp_plans.h>
#include <regrasp/planners/planner.h>
#include <regrasp/sim/replay.h>

int main(int argc, char** argv) try {
  using namespace regrasp;
  const Scene scene = load_scene(argc > 1 ? argv[1] : REGRASP_DATA_DIR "/scenes/tunnel.yaml");
  const CollisionWorld world(scene);

  // The regrasp map (Algorithm 1-2): grasp anchors, areas of equal grasp signature, fewest regrasps.
  const RegraspPlans map = find_regrasp_plans(world, GraspOptions{}, MapOptions{});
  std::cout << scene.name << ": " << map.map.areas.size() << " areas at voxel " << map.map.grid.voxel
            << " m, min_regrasps " << map.min_regrasps << "\n";

  // Plan with RMP (Algorithm 3), at most 60 s; every plan the search completes is replayed in physics
  // first, and one the replay rejects is a failed step the search goes on from.
  PlannerOptions options;
  options.seed = 1;
  options.validate = sim::plan_validator();
  const Esdf esdf(scene, options.esdf_voxel_m);
  const PlanResult result = make_planner("rmp", options)->solve({&scene, &world, &esdf}, Termination::after(60.0));
  std::cout << "plan: " << to_string(result.status) << ", " << result.plan.phases.size() << " phases, "
            << result.stats.regrasps << " regrasps, " << result.stats.total_s << " s\n";
  if (!result.solved()) return 1;

  // The verdict of the plan returned (the search accepted it: validated, with the figures behind it).
  const sim::Verdict verdict = sim::replay(scene, result.plan);
  std::cout << sim::describe(verdict);
  return verdict.validated ? 0 : 1;
} catch (const regrasp::InputError& e) {
  std::cerr << "error: " << e.what() << "\n";
  return 2;
}
