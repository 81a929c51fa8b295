#pragma once
/// \file The optimization-based TAMP layer (paper section III-A, Eq. 1; section IV-C): trajectory NLPs
/// over pick/place skeletons solved with Ipopt, and a multi-bound tree search over skeletons.
/// Implemented along the paper's steps: segment_solve.{h,cpp} (one skeleton's NLP: margins, windows,
/// the densified check), use_grasp.cpp (the refiner's pick-carry-place), solve_lgp.cpp (the skeleton
/// search).
///
/// Every function here runs Ipopt, which is not thread-safe: call them from one thread at a time.
/// Results are deterministic for a given seed (and deadline that is not reached).
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "core/clearance.h"
#include "core/plan.h"
#include "core/scene.h"

namespace regrasp {

/// The static problem: non-owning views; all three must outlive every call and describe one scene.
struct Problem final {
  const Scene* scene = nullptr;
  const CollisionWorld* world = nullptr;
  const Esdf* esdf = nullptr;  ///< initialisation aid only (grid paths); constraints use `world`
};

/// A symbolic-free configuration: agent centre and resting object centre (m, world frame).
struct Config final {
  Vec2 p_WA{0.0, 0.0};
  Vec2 p_WO{0.0, 0.0};
  /// An agent with a yaw joint (issue 30): the joint's value (rad) and the resting object's yaw
  /// relative to Scene::object.shape (rad). Both 0 for a 2-DoF agent and for every plan that does
  /// not turn what it carries.
  double psi_A = 0.0;
  double theta_O = 0.0;
};

/// Where a place may put the object: its centre must end inside `region` (m, world frame).
struct PlaceTarget final {
  Rect region;
};

/// Options of one trajectory NLP (and of the solves inside solve_lgp).
struct NlpOptions final {
  /// Minimum number of time steps per phase (>= 2). A phase gets more when its initial path is long,
  /// so that no step exceeds the step-length rule (see max_step()).
  int steps_per_phase = 20;
  /// Upper bound on the steps of one phase (>= steps_per_phase): a phase whose initial path needs
  /// more steps under the step rule cannot be solved (its seed breaks the rule at every step). 6000
  /// covers ~400 m at the 4 x 4 m mazes' step of ~6.6 cm; phases beyond long_nlp_steps are solved in
  /// windows, so the work grows linearly with the steps. (200 covered 13 m: every long transfer of
  /// the 20-27 m generality mazes ended at max_iter; 1500 covered 60-100 m: the one-grasp shortcut
  /// of dev maze 16, a 40 x 40 maze, needed more and failed in every window after the 1500th step.)
  int max_steps_per_phase = 6000;
  int max_iterations = 80;          ///< Ipopt max_iter per solve (successful solves take 10-40)
  double max_cpu_time_s = 2.0;      ///< Ipopt max_cpu_time per solve (s), for up to long_nlp_steps steps
  /// A trajectory NLP with more steps than this is long: its CPU time budget grows in proportion to
  /// its steps, and Ipopt uses the monotone barrier from mu = 0.01 instead of the adaptive probing
  /// oracle, which is faster on short warm-started NLPs but wanders off long seeds.
  int long_nlp_steps = 400;
  /// Required clearance from static obstacles (m), >= -1e-3 (negative: that much penetration
  /// accepted; the contact model's -clearance::kContactTolM).
  double margin_m = 0.01;
  /// The clearance of narrow passages (m), in [-1e-3, margin_m]: where the seed path cannot keep
  /// margin_m (a detour or slot with less room), the NLP requires only this; placements and picks
  /// fall back to it too (the clearance model, core/clearance.h).
  double min_margin_m = clearance::kNarrowM;
  double touch_max_m = 0.002;       ///< the pick touch: agent-object distance in [0, touch_max_m] (m)
  double object_clearance_m = 0.005;///< transit waypoints keep this from the resting object (m), >= -1e-3
  /// The seed paths' floor (m): >= 0, their smallest clearance is max(min_margin_m, this) (the
  /// comfort model's 1 mm); < 0, a seed, an initial guess only, may cut this deep into an obstacle and
  /// the NLP pulls it out (the contact model's -clearance::kContactSeedM).
  double seed_min_clearance_m = 1e-3;
  /// The 2-D trajectory NLP's obstacle rows, one per side instead of one per body (the contact model,
  /// core/clearance.h): each contact's hinge counts in the rows of the sides (+x, +y, -x, -y) its
  /// normal faces, fully within 45 degrees, fading to 0 at 90, so that two opposite walls never share
  /// a row. One row (false, the comfort model) sums every wall: a corridor then asks for
  /// margin + 0.29 band from each side, which a 0.400 m agent in a 0.400 m corridor cannot keep.
  bool sided_hinges = false;
  double anchor_tol_m = 0.02;       ///< grasp pose constraint |p_OA - anchor| <= anchor_tol_m (m)
  /// Tolerated penetration between waypoints (densified check, m); the physics replay adds about
  /// 1.5 mm of tracking error and allows 5 mm.
  double penetration_tol_m = 0.0025;
  double max_speed_mps = 0.5;       ///< peak agent speed of the returned time parameterization (m/s)
  double min_step_time_s = 0.05;    ///< smallest time between two waypoints (s)
  double grid_m = 0.05;             ///< cell size of the initialisation grid paths (m)
  /// Lagrangian Hessian given to Ipopt: Gauss-Newton (exact for the quadratic terms, J^T J for the
  /// obstacle terms; curvature of the signed distances dropped) or Ipopt's limited-memory BFGS.
  enum class Hessian { kGaussNewton, kLimitedMemory };
  Hessian hessian = Hessian::kGaussNewton;
  int restarts = 3;                 ///< attempts with different seeded initialisations (>= 1)
  /// A trajectory NLP that ends without converging (max_iter, max_cpu_time, restoration failure)
  /// returns its initial guess instead when the guess satisfies every constraint (to 1e-4): the
  /// seed path is feasible, Ipopt wandered off it (TrajectoryResult::status "seed (max_iter)").
  /// The densified check and the replay still judge it. Off: such a solve fails.
  bool seed_fallback = true;
  /// Yaw mode of the trajectory NLP (an agent with a yaw joint turning what it carries): weight of
  /// the yaw's squared accelerations and steps in the cost relative to the position's (m^2/rad^2, >= 0:
  /// a radian of turn costs what sqrt(yaw_weight_m2) m of travel does). 0.25: half a metre per
  /// radian, about the reach of the 1 m bar the agent turns (set by that scale, not tuned).
  double yaw_weight_m2 = 0.25;
  /// Peak yaw rate of the returned time parameterization, as a fraction of the yaw joint's
  /// YawJoint::max_velocity, in (0, 1]. 0.25: the ratio of max_speed_mps (0.5 m/s) to the disc's
  /// 2 m/s prismatic joints, so that the yaw is tracked as closely as the position (not tuned).
  double yaw_rate_fraction = 0.25;
  std::uint64_t seed = 1;
};

/// Options of solve_lgp.
struct LgpOptions final {
  NlpOptions nlp;
  int max_depth = 2;           ///< skeletons of 1 .. max_depth pick/place pairs (>= 1)
  int pose_samples = 48;       ///< touching grasp directions sampled by the pose bound (>= 1)
  /// Grasp sides per pick/place pair, in [1, pose_samples]: the pose_samples directions split into this
  /// many equal sectors (90 degrees each by default), and a skeleton chooses one sector per pair.
  int sectors = 4;
  /// Keyframe bounds per depth (>= 1), shared best first by that depth's skeletons: a skeleton whose
  /// keyframe or path bound failed is retried (fresh initialisation) after the others.
  int keyframe_restarts = 4;
  /// No new bound (keyframe or path NLP) starts once the search has made this many NLP solves (>= 0): a
  /// budget that does not depend on wall time (RMP's solve_lgp before the map). The bound under way
  /// finishes, so a path bound's margin re-solve may end one above it.
  int max_nlp_solves = 1 << 30;
};

/// Every solve stops by this time point (checked in Ipopt's intermediate callback and between solves).
using Deadline = std::chrono::steady_clock::time_point;

/// Why a use_grasp or solve_lgp call failed, by the step that stopped it (Segment::cause).
enum class FailureCause {
  kNone,            ///< succeeded
  kNoPlacement,     ///< no free placement of the object (and agent) in the target region
  kNoPathSeed,      ///< no collision-free seed path for a transit or transfer (seed_path)
  kPoseBound,       ///< solve_lgp: no free final configuration in the goal (pose bound)
  kKeyframeBound,   ///< solve_lgp: the keyframe NLP failed (sequence bound)
  kNlpInfeasible,   ///< the trajectory NLP converged to an infeasible point or its restoration failed
  kNlpBudget,       ///< the trajectory NLP ran out of iterations or CPU time
  kDensifiedCheck,  ///< the NLP solution failed the independent check along the densified path
  kDeadline,        ///< the time limit came first
  /// A plan the search found failed PlannerOptions::validate (the physics replay) in a phase this
  /// step made, also when slowed down; counted by the planners, never returned by the NLP calls.
  kReplayRejected,
  /// use_grasp succeeded but the object ends where it already rests in a configuration of the
  /// search tree (same map area, within 1 cm): no progress; counted by the RMP family.
  kNoProgress,
};
inline constexpr int kFailureCauses = 11;
/// snake_case name: none, no_placement, no_path_seed, pose_bound, keyframe_bound, nlp_infeasible,
/// nlp_budget, densified_check, deadline, replay_rejected, no_progress.
[[nodiscard]] const char* to_string(FailureCause cause);

/// A solved (or failed) piece of a plan.
struct Segment final {
  bool success = false;
  /// Consecutive transit / transfer phases; the first waypoint is the `from` agent position at t = 0,
  /// times strictly increasing. Transfer phases carry the grasp p_OA; object = agent - grasp.
  std::vector<Phase> phases;
  Config end;               ///< configuration at the end (object resting at its last placement)
  int nlp_solves = 0;       ///< Ipopt solves run (including failed ones and bounds)
  std::string failure;      ///< why it failed (empty on success)
  FailureCause cause = FailureCause::kNone;  ///< the step that stopped it (kNone on success)
};

/// The 2-phase pick/place NLP of the refiner (use_grasp of Alg. 3): transit from `from` to a pick that
/// touches the object with zero velocity (grasp pose constraint |p_OA - anchor| <= tol when `anchor`
/// is set: RMP; free grasp otherwise: RMPfree), then transfer with the object rigidly attached, ending
/// with the object centre inside `place.region` and zero velocity. Grasp, path and placement are
/// optimized jointly. Never throws for an infeasible problem (returns success = false); throws
/// InputError for an invalid Problem or options.
[[nodiscard]] Segment use_grasp(const Problem& problem, const Config& from,
                                std::optional<Vec2> anchor_p_OA, const PlaceTarget& place,
                                const NlpOptions& options, Deadline deadline);

/// The grasp (p_OA, m) whose pick use_grasp seeds for `anchor` with the object resting at p_WO: a
/// touching grasp within 0.9 NlpOptions::anchor_tol_m of the anchor (the pose constraint's ball,
/// which the map's perturbed feasibility samples cover too): the anchor's direction if its pick keeps
/// NlpOptions::min_margin_m + 1 mm from the obstacles, else the nearest direction in the ball that
/// does, else the freest one. In a corridor barely wider than the agent, an anchor a few cm off the
/// centre line is in collision while the ball holds a free pick. Cost: up to 17 distance queries.
[[nodiscard]] Vec2 anchored_grasp(const Problem& problem, const Vec2& p_WO, const Vec2& anchor,
                                  const NlpOptions& options);

/// Multi-bound tree search (MBTS: Toussaint & Lopes ICRA 2017, Toussaint et al. ICRA 2018) for a
/// sequence of pick/place pairs from `from` that ends with the object centre in `goal`.
///
/// The tree: a node is a skeleton, one grasp sector (LgpOptions::sectors) per pick/place pair; its depth
/// is its number of pairs, 1 .. max_depth. The root's children are the depth-1 skeletons, one per sector;
/// a node's children append a pair in another sector than its last (the same side twice in a row is one
/// pair). Intermediate places may put the object anywhere in its bounds, the last one in `goal`.
/// Every node is bounded, cheapest bound first; a failed bound prunes it:
///  1. pose bound (no NLP, when the node is created): some touching grasp of the first pair's sector
///     is free at the start, and some grasp of the last pair's sector has a free placement in the goal
///     (one pair: the same grasp) - sampled, pose_samples directions. A failed first pair prunes the
///     whole subtree, a failed last pair only the node;
///  2. sequence (keyframe) bound: the NLP over one configuration per mode switch (picks and places),
///     jointly, started from the pose bound's samples; its cost (squared path length) ranks the node;
///  3. path bound: the full trajectory NLP started from grid paths between the keyframes (between the
///     pose-bound samples where the keyframes have none), then the independent densified check
///     (re-solved once with 0.6 times the step on a corner cut).
/// Expansion, best first: fewer pairs first; at one depth every skeleton's keyframe bound (by pose-bound
/// fitness, within keyframe_restarts per depth) before the path bounds (by keyframe cost); a skeleton
/// whose keyframe or path bound failed is retried with a fresh initialisation after the others while
/// its depth's budget lasts. The next depth's skeletons (at most 256) are created once nothing of
/// the current depth ranks before them.
/// Returns the first path that passes. Deterministic for NlpOptions::seed (if the deadline is not
/// reached); returns by `deadline`; never throws for an infeasible problem (InputError for invalid
/// options). On failure `failure` and `cause` tell which bound failed last (kPoseBound: no skeleton
/// passed the pose bound).
[[nodiscard]] Segment solve_lgp(const Problem& problem, const Config& from, const Rect& goal,
                                const LgpOptions& options, Deadline deadline);

/// Which of `grasps` (p_OA, m) the agent may reach from `from`: false only if the agent surely cannot
/// get from from.p_WA to from.p_WO + p_OA round the resting object (turned by from.theta_O) and the
/// obstacles keeping
/// NlpOptions::min_margin_m, inside `window` (intersected with the agent's bounds). A flood fill over
/// cells of `cell_m` with the free test relaxed by cell_m / sqrt 2 (a necessary condition: a complete
/// flood that misses a grasp proves it unreachable); a flood cut short by `max_cells` or the deadline
/// answers true for the grasps it has not reached. Cost: one agent check per visited cell.
[[nodiscard]] std::vector<bool> reachable_grasps(const Problem& problem, const Config& from,
                                                 const std::vector<Vec2>& grasps, const NlpOptions& options,
                                                 const Rect& window, double cell_m, int max_cells,
                                                 Deadline deadline = Deadline::max());

/// True iff the transit seed of use_grasp (the same grid paths and clearances) exists from from.p_WA
/// to from.p_WO + p_OA round the resting object, searched inside `window` (m) only: the exact test
/// that reachable_grasps() bounds from above.
[[nodiscard]] bool transit_seed_exists(const Problem& problem, const Config& from, const Vec2& p_OA,
                                       const NlpOptions& options, const Rect& window,
                                       Deadline deadline = Deadline::max());

/// Which `targets` (object centres, m) the object resting at p_WO may be carried to with grasp p_OA
/// (m): an 8-connected flood fill over object positions on cells of `cell_m` whose centre keeps the
/// carried object and the agent at its grasp `clearance_m` from the obstacles (negative: that much
/// penetration allowed). With clearance_m = c - cell_m / sqrt 2 an unreached target cannot be reached
/// at clearance c (as reachable_grasps()); with c itself, it is what a grid seed path on that grid
/// would find. A flood cut short by `max_cells` or the deadline answers true for the targets it has
/// not reached. Cost: up to two distance queries (object, agent) per visited cell.
[[nodiscard]] std::vector<bool> carry_reachable(const Problem& problem, const Vec2& p_WO, const Vec2& p_OA,
                                                const std::vector<Vec2>& targets, double clearance_m,
                                                double cell_m, int max_cells, Deadline deadline = Deadline::max());

/// The step-length rule: the largest agent displacement between two waypoints (m) such that nothing
/// tunnels through the thinnest obstacle and a straight segment between two waypoints that keep
/// `margin_m` cannot cut a corner deeper than `penetration_tol_m` (see segment_solve.cpp for the derivation).
[[nodiscard]] double max_step(const Problem& problem, const NlpOptions& options);

}  // namespace regrasp
