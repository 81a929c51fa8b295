#pragma once
/// \file Physics replay of a plan (issue 6): the plan's agent path is tracked by the URDF agent's joint
/// motors in a fresh Bullet world; transfers hold the object with a fixed constraint; the Verdict says
/// whether the plan works under physics, with the figures behind it.
///
/// Execution semantics (documented contract):
/// - The planned agent centre at plan time t is the linear interpolation of the waypoints [t, x, y]; its
///   slope is the motors' velocity target. An agent with a yaw joint follows the waypoints' yaw the
///   same way ([t, x, y, yaw]; held at 0 for a plan of [t, x, y]), its error checked as yaw_tracking. Phase k spans from its first waypoint to the first waypoint
///   of phase k+1 (the gap between them is interpolated too; the agent should not move in it).
/// - At each phase boundary the plan clock pauses while the agent settles on the boundary point (speed
///   <= rest_speed_mps and error <= settle_error_m, at most boundary_settle_s): like a real controller,
///   it opens or closes the gripper only once it has arrived. Then a transfer ends with the constraint
///   removed (release), and the next transfer starts with a touch check and the constraint (grasp).
/// - While grasped the agent carries the object: the object's contacts with the floor and with the agent
///   are switched off (they would fight the constraint); it still collides with the obstacles and the
///   other movables.
/// - After the last phase the world runs settle_s more before the final checks. An empty plan (nothing
///   to do: the object starts in the goal) is only that: the agent held at its start for settle_s,
///   then the final checks (failures in phase -1).
/// - Every movable is a dynamic body: the target and Scene::movables. A transfer carries the movable its
///   Phase::object names (the target when unnamed). Any movable that moves more than drift_tolerance_m
///   while not held fails `drift`, the agent pressing into one fails `pushing`; movables push each other
///   physically (a carried body knocking a resting one shows as the latter's drift).
/// - Times in the Verdict are plan times (s); the pauses do not advance them.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/geometry.h"
#include "core/plan.h"
#include "core/scene.h"
#include "frames.h"
#include "physics_world.h"

namespace regrasp::sim {

struct ReplayOptions final {
  double time_step_s = 1.0 / 240.0;      ///< fixed physics step (s), > 0
  double penetration_tolerance_m = 0.005;  ///< max depth of agent or object in a static obstacle (m)
  double drift_tolerance_m = 0.005;      ///< max displacement of the object while not grasped (m)
  /// Max distance between the agent's actual and planned centre (m). 2 cm: the motors are effort
  /// limited (URDF), so a plan that accelerates harder than effort/mass lags; 2 cm is well below any
  /// agent radius, so a blocked agent (e.g. against a wall) exceeds it at once.
  double tracking_tolerance_m = 0.02;
  /// Max |actual - planned| yaw of an agent with a yaw joint (rad). 0.05 rad (2.9 degrees), set by
  /// judgement: a held yaw stays within 1e-3 rad on the test scenes, and a turn the motor cannot
  /// follow (blocked, or beyond its effort) exceeds it at once.
  double yaw_tracking_tolerance_rad = 0.05;
  double touch_tolerance_m = 0.005;      ///< grasp needs agent-object signed distance <= this (m)
  double grasp_offset_tolerance_m = 0.01;  ///< actual p_OA within this of the planned grasp (m)
  double rest_speed_mps = 0.01;          ///< object (and agent) count as at rest below this speed
  double settle_error_m = 0.002;         ///< boundary settling: agent within this of the boundary point
  double boundary_settle_s = 0.5;        ///< max pause at a phase boundary (s)
  double settle_s = 0.5;                 ///< world time after the last phase before the final checks (s)
  /// End the replay at the end of the first phase in which a check failed (the verdict then holds
  /// that phase's failures only; the final checks do not run). For a planner that only needs to know
  /// whether, and in which phase, a candidate plan fails: a rejection costs the phases up to it.
  bool stop_at_first_failure = false;
  /// Wall-clock time at which the replay gives up, e.g. a planner's time limit: it then ends with
  /// a `deadline` failure in the phase it reached (no verdict on the plan; checked every 256 steps).
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  PhysicsParams physics;
  /// PNG frames: written into frames_dir every frame_interval_s of simulated time (pauses included)
  /// when frames_dir is non-empty; the folder is created. Names frame_00000.png, ...
  std::filesystem::path frames_dir;
  double frame_interval_s = 0.04;
  int frame_width_px = 640;
  /// Called with the state every frame_interval_s of simulated time (pauses included) when set, with or
  /// without frames_dir: e.g. a viewer recording the replay (experiments/view). Must not throw.
  std::function<void(const FrameState&)> on_frame;
  /// One overlaid picture of the whole replay (see write_strobe) when non-empty: a state every
  /// strobe_interval_s of simulated time. .png or .svg.
  std::filesystem::path strobe_file;
  double strobe_interval_s = 0.5;
};

/// The first failure of one kind of check.
struct Failure final {
  /// penetration | pushing | drift | tracking | yaw_tracking | bounds | touch | grasp_offset | goal |
  /// goal_yaw | rest, or
  /// deadline (ReplayOptions::deadline came first: no verdict)
  std::string check;
  std::string reason;  ///< one line with the numbers
  double time_s = 0.0; ///< plan time (s)
  int phase = 0;       ///< index into Plan::phases
};

struct Verdict final {
  bool validated = false;      ///< goal_reached and every figure within its tolerance and every grasp touched
  /// Every goal met (Scene::targets(): final centres in their goals), the target's yaw within
  /// Scene::goal_yaw (if the goal has one), and the object at rest.
  bool goal_reached = false;
  bool object_at_rest = false; ///< final object speed <= rest_speed_mps
  bool grasps_touched = true;  ///< every transfer began with the agent touching the object
  /// Agent or object into a static obstacle, or agent into the free object (m): contact depth plus the
  /// planned position beyond the contact (see ContactSummary), so a wall that stops a plan counts.
  double max_penetration_m = 0.0;
  /// Largest displacement of a movable (the target or another) from its rest position (start or last
  /// release) while not grasped (m).
  double max_object_drift_m = 0.0;
  double max_tracking_error_m = 0.0;
  /// Largest |actual - planned| yaw of the agent's yaw joint (rad); 0 for an agent without one.
  double max_yaw_tracking_error_rad = 0.0;
  /// Largest distance (m) of the agent centre outside Scene::agent_center_bounds() or of a movable's
  /// centre outside Scene::movable_center_bounds(); must stay <= penetration_tolerance_m.
  double max_bounds_violation_m = 0.0;
  double max_grasp_distance_m = 0.0;  ///< largest agent-object signed distance at a grasp (m)
  double max_grasp_offset_error_m = 0.0;  ///< largest |actual p_OA - planned grasp| at a grasp (m)
  std::vector<Failure> failures;  ///< first failure of each check, in time order; empty iff validated
  std::string failure_reason;     ///< failures.front().reason, or empty
  double failure_time_s = -1.0;   ///< failures.front().time_s, or -1
  int failure_phase = -1;         ///< failures.front().phase, or -1
  /// Centre (m) and yaw (rad) of the target: its start yaw (MovableObject::yaw) plus the body's turn.
  Pose2 final_object_pose;
  /// |final yaw - goal yaw| wrapped into [0, pi] (rad); none when the goal has no yaw.
  std::optional<double> final_yaw_error_rad;
  Vec2 final_agent_position{0, 0};
  double final_object_speed_mps = 0.0;
  double simulated_time_s = 0.0;  ///< world time including pauses and the final settling
  int steps = 0;
  int frames_written = 0;
  std::uint64_t state_hash = 0;   ///< final positions and velocities, bit for bit (determinism)
};

/// Replays `plan` in `scene` under physics. Throws InputError if the plan is ill-formed (empty path, times not increasing, transfer without grasp, a transfer of a movable the scene does not
/// have) or the scene's agent URDF cannot be built,
/// or the frames cannot be written. Deterministic: the same inputs give the same state_hash.
[[nodiscard]] Verdict replay(const Scene& scene, const Plan& plan, const ReplayOptions& options = {});

/// The verdict as a PlanCheck: accepted iff validated; the first failure's phase and reason;
/// timed_out (phase -1) if the replay ran out of time.
[[nodiscard]] PlanCheck to_check(const Verdict& v);

/// A PlanValidator for PlannerOptions::validate: replays the plan in the scene the planner was given
/// with `options` and stop_at_first_failure set. A plan the replay refuses as ill-formed (InputError)
/// is rejected (phase -1) with the error as the reason. `on_accepted`, if set, receives each accepted
/// plan with its verdict, which is that of a full replay (no failure stopped it early).
[[nodiscard]] PlanValidator plan_validator(
    ReplayOptions options = {}, std::function<void(const Plan&, const Verdict&)> on_accepted = {});

/// JSON of the verdict: validated, goal_reached, max_penetration_m, max_object_drift_m,
/// max_tracking_error_m, failure_reason, failure_time_s, failure_phase (null when validated), failures,
/// final_object_pose, state_hash (hex string), ...
[[nodiscard]] nlohmann::json to_json(const Verdict& v);
/// Human-readable multi-line summary starting with `validated: true|false`.
[[nodiscard]] std::string describe(const Verdict& v);

}  // namespace regrasp::sim
