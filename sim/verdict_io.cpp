// The verdict as JSON and as text.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <sstream>

#include "replay.h"

namespace regrasp::sim {

nlohmann::json to_json(const Verdict& v) {
  using nlohmann::json;
  json failures = json::array();
  for (const Failure& f : v.failures)
    failures.push_back({{"check", f.check}, {"reason", f.reason}, {"time_s", f.time_s}, {"phase", f.phase}});
  char hash[19];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(v.state_hash));
  json j = {
      {"validated", v.validated},
      {"goal_reached", v.goal_reached},
      {"object_at_rest", v.object_at_rest},
      {"grasps_touched", v.grasps_touched},
      {"max_penetration_m", v.max_penetration_m},
      {"max_object_drift_m", v.max_object_drift_m},
      {"max_tracking_error_m", v.max_tracking_error_m},
      {"max_yaw_tracking_error_rad", v.max_yaw_tracking_error_rad},
      {"max_bounds_violation_m", v.max_bounds_violation_m},
      {"max_grasp_distance_m", v.max_grasp_distance_m},
      {"max_grasp_offset_error_m", v.max_grasp_offset_error_m},
      {"failure_reason", v.validated ? json(nullptr) : json(v.failure_reason)},
      {"failure_time_s", v.validated ? json(nullptr) : json(v.failure_time_s)},
      {"failure_phase", v.validated ? json(nullptr) : json(v.failure_phase)},
      {"failures", failures},
      {"final_object_pose", {v.final_object_pose.x, v.final_object_pose.y, v.final_object_pose.yaw}},
      {"final_yaw_error_rad", v.final_yaw_error_rad ? json(*v.final_yaw_error_rad) : json(nullptr)},
      {"final_agent_position", {v.final_agent_position.x(), v.final_agent_position.y()}},
      {"final_object_speed_mps", v.final_object_speed_mps},
      {"simulated_time_s", v.simulated_time_s},
      {"steps", v.steps},
      {"frames_written", v.frames_written},
      {"state_hash", hash},
  };
  return j;
}

std::string describe(const Verdict& v) {
  std::ostringstream s;
  char line[256];
  s << "validated: " << (v.validated ? "true" : "false") << "\n";
  s << "goal_reached: " << (v.goal_reached ? "true" : "false") << "\n";
  std::snprintf(line, sizeof line,
                "max_penetration_m: %.4f\nmax_object_drift_m: %.4f\nmax_tracking_error_m: %.4f\n"
                "final_object_pose: [%.4f, %.4f, %.4f]\nsimulated_time_s: %.3f (%d steps)\n",
                v.max_penetration_m, v.max_object_drift_m, v.max_tracking_error_m, v.final_object_pose.x,
                v.final_object_pose.y, v.final_object_pose.yaw, v.simulated_time_s, v.steps);
  s << line;
  if (v.max_yaw_tracking_error_rad > 0.0) {  // an agent with a yaw joint
    std::snprintf(line, sizeof line, "max_yaw_tracking_error_rad: %.4f\n", v.max_yaw_tracking_error_rad);
    s << line;
  }
  if (v.final_yaw_error_rad) {
    std::snprintf(line, sizeof line, "final_yaw_error_rad: %.4f\n", *v.final_yaw_error_rad);
    s << line;
  }
  for (const Failure& f : v.failures) {
    std::snprintf(line, sizeof line, "failed %s at t = %.3f s, phase %d: ", f.check.c_str(), f.time_s, f.phase);
    s << line << f.reason << "\n";
  }
  return s.str();
}

}  // namespace regrasp::sim
