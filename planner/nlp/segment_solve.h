#pragma once
/// \file One skeleton's trajectory NLP, from its seed to a checked Segment: the option checks, the
/// placement with the comfortable then the narrow-passage margin, the margin ladder of the solve,
/// windows for long seeds, the densified check, and the failure cause of a failed solve. Shared by
/// use_grasp (use_grasp.cpp) and solve_lgp (solve_lgp.cpp). Internal to regrasp::nlp.
#include <chrono>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "nlp/lgp.h"
#include "nlp/trajectory_nlp.h"

namespace regrasp::nlp {

using Clock = std::chrono::steady_clock;

/// Throws InputError naming the NlpOptions field that is out of range, or a Problem without scene or world.
void validate(const Problem& problem, const NlpOptions& options);

/// Direction of v (rad, atan2).
[[nodiscard]] double angle_of(const Vec2& v);

/// True iff the carried object can meet an obstacle corner to corner (polygon against polygon): then
/// the trajectory NLP also constrains the object half way between steps (see max_step()).
[[nodiscard]] bool sharp_corners(const Scene& scene);

/// The Segment of a feasible solve `res` of `spec`: its phases (each carrying res.fallbacks) and the
/// densified check's verdict against `goal` (`failure` empty iff it passed).
[[nodiscard]] Segment success_segment(const Problem& problem, const SkeletonSpec& spec, const TrajectoryResult& res,
                                      const NlpOptions& options, const Rect& goal, std::string& failure);

/// A free placement in `region` for grasp p_OA keeping the comfortable margin, else the
/// narrow-passage one (find_placement).
[[nodiscard]] std::optional<Vec2> placement(const Problem& problem, const Rect& region, const Vec2& p_OA,
                                            const NlpOptions& options, bool centre_first, std::mt19937_64& rng);

/// The trajectory NLP at the comfortable margin; where it fails and some phase's seed exists only
/// below that margin (`narrow`), once more with the narrow-passage margin in those phases (a seed
/// longer than NlpOptions::long_nlp_steps is solved in overlapping windows). Returns the last result
/// and the options it was solved with; adds the Ipopt solves it ran to `nlp_solves`.
[[nodiscard]] std::pair<TrajectoryResult, NlpOptions> solve_with_margins(
    const Problem& problem, SkeletonSpec& spec, TrajectoryValues& guess, const std::vector<bool>& narrow,
    const NlpOptions& options, double step_scale, Deadline deadline, int& nlp_solves);

/// The cause of a failed trajectory NLP from its status (deadline, nlp_budget, else nlp_infeasible).
[[nodiscard]] FailureCause nlp_cause(const std::string& status);

}  // namespace regrasp::nlp
