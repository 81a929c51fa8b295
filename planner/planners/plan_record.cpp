#include "planners/plan_record.h"

namespace regrasp {

PlanFile plan_record(const PlanResult& result, const std::string& scene_path, const Scene& scene,
                     const std::string& method, std::uint64_t seed) {
  PlanFile file;
  file.scene = scene_path;
  file.scene_name = scene.name;
  file.method = method;
  file.seed = seed;
  file.solved = result.solved();
  file.status = to_string(result.status);
  file.time_s = result.stats.total_s;
  file.map_time_s = result.stats.map_s;
  file.refine_time_s = result.stats.refine_s;
  file.nlp_solves = result.stats.nlp_solves;
  file.regrasps = result.stats.regrasps;
  for (int c = 1; c < kFailureCauses; ++c)
    if (const int n = result.stats.failures[static_cast<size_t>(c)]; n > 0)
      file.failures[to_string(static_cast<FailureCause>(c))] = n;
  if (result.stats.regrasps_before_shortcut >= 0) file.regrasps_before_shortcut = result.stats.regrasps_before_shortcut;
  if (scene.goals.size() > 1)
    for (const Goal& g : scene.goals) file.goals.push_back(g.object);
  for (const RefinementAttempt& a : result.stats.attempts)
    file.attempts.push_back({a.call, a.object, a.node, a.from, a.to, a.area, a.grasp, to_string(a.cause), a.nlp_solves,
                             a.time_s});
  file.plan = result.plan;
  file.plan.with_yaw = scene.agent.yaw.has_value();  // the waypoints' yaws: 0 unless the plan turns (nlp/turning.h)
  for (auto& ph : file.plan.phases)  // single-object planners carry the target
    if (ph.kind == PhaseKind::kTransfer && ph.object.empty()) ph.object = scene.object.name;
  return file;
}

}  // namespace regrasp
