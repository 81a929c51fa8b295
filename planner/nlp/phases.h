#pragma once
/// \file Building blocks shared by use_grasp and solve_lgp: touching grasps, free placements, initial
/// guesses from grid paths, the time parameterization, and the independent densified check.
/// Internal to regrasp::nlp.
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "nlp/trajectory_nlp.h"

namespace regrasp::nlp {

/// The grasp p_OA whose agent disc touches the object (distance `offset`, m) in direction `angle`
/// (rad) from the object centre. Translation invariant (the object never rotates).
[[nodiscard]] Vec2 touch_grasp(const Problem& problem, double angle, double offset);

/// True iff the agent at p_WA keeps `clearance` (m) from obstacles and lies in its bounds.
[[nodiscard]] bool agent_ok(const Problem& problem, const Vec2& p_WA, double clearance);
/// True iff the object at p_WO keeps `clearance` from obstacles and lies in its bounds.
[[nodiscard]] bool object_ok(const Problem& problem, const Vec2& p_WO, double clearance);

/// A placement q in `region` (intersected with the object bounds) with the object and the agent at
/// q + p_OA free (`clearance`). `centre_first`: try the region centre and a grid around it before
/// random samples. Empty if none of the samples is free.
/// `yaw` (rad): the object turned by it (relative to Scene::object.shape), p_OA then in world axes.
[[nodiscard]] std::optional<Vec2> find_placement(const Problem& problem, const Rect& region,
                                                 const Vec2& p_OA, double clearance,
                                                 bool centre_first, std::mt19937_64& rng, double yaw = 0.0);

/// Steps of a phase whose seed path is `length` (m) long: one per 0.7 spec.max_step and the hold,
/// within [steps_per_phase, max_steps_per_phase].
[[nodiscard]] int steps_for(double length, const SkeletonSpec& spec, const NlpOptions& options);

/// The clearances of the seed paths (seed_path): 1 cm more than the NLP's margin where they can, the
/// margin, then the narrow-passage one (at most a quarter of the first).
struct SeedClearances final {
  double clearance = 0.0;
  double comfort = 0.0;
  double min_clearance = 0.0;
};
[[nodiscard]] SeedClearances seed_clearances(const NlpOptions& options);

/// The transit seed path of initial_guess() from from.p_WA to `to` round the object resting at
/// from.p_WO (turned by from.theta_O), searched inside `box` only (m). Empty if none.
[[nodiscard]] std::vector<Vec2> transit_seed(const Problem& problem, const Config& from, const Vec2& to,
                                             const Rect& box, const NlpOptions& options, Deadline deadline);

/// Steps per phase and the initial trajectory: grid paths (transit: agent avoiding obstacles and the
/// resting object; transfer: the carried object and agent) between the given grasps and placements,
/// resampled evenly so that a step is at most 0.7 max_step. Fills spec.steps. Returns false if a grid
/// path does not exist (a straight line is used instead, the NLP may still repair it).
/// The seed searches give up at `deadline` (then false). `narrow`, if given, gets one entry per
/// phase: true iff its seed path keeps only the narrow-passage clearance (seed_path).
bool initial_guess(const Problem& problem, SkeletonSpec& spec, const std::vector<Vec2>& grasps,
                   const std::vector<Vec2>& places, const NlpOptions& options, TrajectoryValues& guess,
                   Deadline deadline = Deadline::max(), std::vector<bool>* narrow = nullptr);

/// The peak speed (m/s) of a phase whose steps keep `margin_m` from the obstacles: max_speed where
/// the margin is clearance::kComfortM or more, slower in proportion below it, down to a quarter at
/// kNarrowM and less. The replay's tracking error grows with speed and eats into the margin: at
/// full speed, narrow-passage plans of the generality staircases left the carried object 6 mm deep
/// in a wall (tracking 10 mm) against the replay's 5 mm tolerance.
[[nodiscard]] double phase_speed(double margin_m, const NlpOptions& options);

/// The plan phases of a solved skeleton, with times: per phase a constant step time chosen so that no
/// step is faster than phase_speed() at the phase's smallest step margin (the squared-acceleration
/// cost makes the profile start and stop smoothly; every pick and place has a zero-velocity hold).
/// Yaw mode (values.yaws set): waypoints carry the yaws, no step turns faster than
/// NlpOptions::yaw_rate_fraction of the joint's max_velocity, and a transfer's grasp is p_OA in the
/// object's frame, R(-Theta_{k-1}) g_k (what the replay measures at the pick).
[[nodiscard]] std::vector<Phase> to_phases(const SkeletonSpec& spec, const TrajectoryValues& values,
                                           const NlpOptions& options);

/// Independent check of phases along the densified path (straight segments between waypoints, 2 mm
/// steps): agent and carried object penetration <= penetration_tol, the agent never closer than
/// -0.5 mm to the resting object in transit, grasps touch (distance <= touch_max + 1 mm), the object
/// ends in `goal`. Returns an empty string if all hold, else what failed first. Waypoints with yaws
/// (a yaw agent's turning plan): a transfer turns the object with the agent about the grasp (object
/// yaw = its yaw at the pick + the agent's turn since), the densified steps also keep the farthest
/// object point's arc under 2 mm, and `theta_O0` is the object's start yaw (rad, relative to
/// Scene::object.shape). An agent that is not one disc (AgentModel::body) is checked with its body at
/// the yaw interpolated between waypoints (exact Bullet distances; its farthest point's arc also under
/// 2 mm per densified step), against the obstacles and the resting object; a disc as before.
[[nodiscard]] std::string check_phases(const Problem& problem, const std::vector<Phase>& phases,
                                       const Vec2& p_WO0, const Rect& goal, const NlpOptions& options,
                                       double theta_O0 = 0.0);

}  // namespace regrasp::nlp
