#pragma once
/// \file Grasp anchors (paper section IV-A): the agent positions p_OA relative to the object centre at
/// which the agent disc touches the object, found by solving many small grasp NLPs with Ipopt from
/// random starts and clustering the solutions with seeded k-means++ into K representatives.
#include <cstdint>
#include <chrono>
#include <filesystem>
#include <vector>

#include "collision/collision_world.h"
#include "core/geometry.h"

namespace regrasp {

/// Options of generate_grasps().
struct GraspOptions final {
  int count = 24;            ///< K, number of anchors, in [1, 64] (signatures are 64-bit masks)
  int samples = 300;         ///< grasp NLPs solved (random starts), >= count
  std::uint64_t seed = 1;    ///< seeds the starts and k-means++; same seed, same anchors
  /// Starts are uniform in the object's footprint bounding box grown by the agent radius plus this
  /// margin (m, >= 0). With margin = agent radius the starts project nearly uniformly onto the
  /// touching curve for boxes (the ends get their fair share of solutions).
  double start_margin = -1.0;  ///< < 0 means "the agent radius"
  double tolerance = 1e-9;        ///< Ipopt `tol` (and `constr_viol_tol`)
  double touch_tolerance = 1e-7;  ///< a solution is accepted iff |d(p)| <= this (m)
  int kmeans_iterations = 100; ///< Lloyd iterations at most
  int mesh_max_iterations = 20;  ///< Ipopt iterations per grasp NLP of a mesh object (200 otherwise)
  /// generate_grasps throws TimeLimitReached when a solve would start after this time.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  /// The grasp cache (grasp_cache.h) that find_regrasp_plans() uses: read and store the anchors in a
  /// cache file; false: always compute. Never changes the anchors, only the time.
  bool cache = true;
  /// Cache folder; empty: $REGRASP_GRASP_CACHE if set, else `<scene dir>/.regrasp-cache`.
  std::filesystem::path cache_dir;
};

/// The anchors and everything needed to draw the paper's Fig. 2.
struct GraspSet final {
  /// K anchors p_OA (m, object frame), sorted by angle atan2(y, x) in [0, 2 pi) so that colours are
  /// stable; each touches the object (|signed distance| < 1e-6 m).
  std::vector<Vec2> anchors;
  std::vector<Vec2> solutions;  ///< every accepted NLP solution p_OA (m)
  std::vector<int> cluster;     ///< per solution: index of its anchor in `anchors`
  /// Per anchor, for an agent that is not one disc (AgentModel::body): the agent's yaw (rad) in the
  /// object frame, so that anchor k with the object at pose X_WO puts the agent at X_WO * (anchors[k],
  /// yaws[k]) (body_grasp_set()); empty for a disc, whose yaw changes nothing.
  std::vector<double> yaws;
  int failed_solves = 0;        ///< NLPs that did not converge or did not touch (discarded)
  long long iterations = 0;     ///< Ipopt iterations over all solves
  [[nodiscard]] int size() const { return static_cast<int>(anchors.size()); }
};

/// Solves options.samples grasp NLPs  min_p ||p - p0||^2  s.t.  d(p) = 0, where d is the signed
/// distance between the agent disc at p and the object at the origin (CollisionWorld::agent_object),
/// then clusters the solutions (k-means++ seeded by options.seed) and returns, for each cluster, the
/// solution nearest its centre. Deterministic for a seed. Runs Ipopt on the calling thread only.
/// Throws InputError on bad options or if fewer than K solutions converge.
[[nodiscard]] GraspSet generate_grasps(const CollisionWorld& world, const GraspOptions& options = {});

/// Grasp poses of an agent that is not one disc (AgentModel::body, issue 30 stage 2's first step): a
/// grasp fixes the relative pose of agent and object, the agent's yaw included.
struct BodyGrasps final {
  /// X_OA per grasp: the agent's centre (m) and yaw (rad) in the object frame (the object at the
  /// origin with Scene::object.shape), in the order of their directions; each touches the object
  /// (0 <= agent-object distance <= 1e-7 m) with its forward (+x) axis along -normal.
  std::vector<Pose2> poses;
  std::vector<Vec2> normals;  ///< per grasp: the object's outward unit normal the agent faces (object frame)
};

/// `count` grasp poses of the world's agent (any shape; for a disc generate_grasps() is the planners'),
/// deterministic, without Ipopt: for direction k (angle 2 pi k / count from the object's x axis) the
/// object's boundary point b on that ray from its centre and its outward normal n there; the agent
/// turned to face it (yaw atan2(-n)) and moved along n from afar until its body first touches the
/// object (scan by 2 mm, then bisection to 1e-10 m on CollisionWorld::agent_object's exact
/// distance): the pusher's front face flush against a box face, the hand's palm against a bar end with
/// the fingers round it. A ray that leaves no boundary point (an object whose centre lies outside
/// it) gives no grasp, so there may be fewer than `count`. Throws InputError unless count is in [1, 64].
[[nodiscard]] BodyGrasps body_grasps(const CollisionWorld& world, int count);

/// body_grasps() as the maps' GraspSet: anchors = the poses' centres, yaws = their yaws, each grasp its
/// own solution and cluster (no NLP, so failed_solves and iterations are 0). Throws InputError naming
/// the URDF when no direction gives a grasp.
[[nodiscard]] GraspSet body_grasp_set(const CollisionWorld& world, int count);

/// Seeded k-means with k-means++ initialisation on 2-D points. Returns per point its cluster in
/// [0, k) and writes the centres. Deterministic for a seed. Requires 1 <= k <= points.size().
std::vector<int> kmeans(const std::vector<Vec2>& points, int k, std::uint64_t seed, int iterations,
                        std::vector<Vec2>& centres);

}  // namespace regrasp
