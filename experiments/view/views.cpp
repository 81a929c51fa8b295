#include "view/views.h"

#include "collision/collision_world.h"
#include "map/regrasp_plans.h"
#include "view/view_data.h"

namespace regrasp::view {
namespace {

nlohmann::json map_of(const Scene& loaded, const ViewOptions& options, std::uint64_t seed) {
  const Scene scene = movables_as_obstacles(loaded);
  const CollisionWorld world(scene);
  GraspOptions grasps = options.grasps;
  MapOptions map = options.map_options;
  grasps.seed = seed;
  map.feasibility.seed = seed;
  return map_data(find_regrasp_plans(world, grasps, map));
}

}  // namespace

nlohmann::json scene_view(const Scene& loaded, const ViewOptions& options) {
  nlohmann::json j = {{"kind", "scene"}, {"title", "regrasp view: " + loaded.name}, {"scene", scene_data(loaded)}};
  // The regrasp map puts a disc against the object: none for a box or several-shape agent (it is drawn).
  if (options.map && loaded.agent.round()) j["map"] = map_of(loaded, options, options.grasps.seed);
  return j;
}

nlohmann::json plan_view(const Scene& loaded, const PlanFile& file, const ViewOptions& options) {
  nlohmann::json j = {{"kind", "plan"},
                      {"title", "regrasp view: " + loaded.name + " (" + file.method + ", " + file.status + ")"},
                      {"scene", scene_data(loaded)},
                      {"plan", plan_data(file)}};
  if (options.map && loaded.agent.round()) j["map"] = map_of(loaded, options, file.seed);
  if (options.replay && !file.plan.phases.empty()) j["replay"] = recorded_replay(loaded, file.plan, options.max_frames);
  if (!file.attempts.empty()) j["attempts"] = attempts_json(file.attempts);
  return j;
}

nlohmann::json bench_view(const std::filesystem::path& dir) {
  return {{"kind", "bench"}, {"title", "regrasp view: bench " + dir.filename().string()}, {"bench", bench_data(dir)}};
}

}  // namespace regrasp::view
