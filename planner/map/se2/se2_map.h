#pragma once
/// \file The regrasp map in SE(2) (issue 30, item 2): the paper's map over object positions and yaws,
/// for an agent with a yaw joint (AgentModel::yaw) that turns what it carries.
///
/// - Yaw bins. B bins (Se2MapOptions::bins, 16 by default), bin b holding the object turned by
///   2 pi b / B from its start yaw, so that the start lies on bin 0's centre: theta_b = theta_start +
///   2 pi b / B (rad). The goal's bins are those whose yaw meets Scene::goal_yaw (GoalYaw::met_by), or
///   the nearest bin when the tolerance is under pi / B (the refiner places the exact yaw); every bin
///   without a goal yaw.
/// - Grasps fix the relative pose: the K anchors u_k = p_OA are computed once (map/grasps.h, the grasp
///   cache) on the start shape; in bin b the agent stands at q + R(2 pi b / B) u_k for an object centre
///   q. The disc is round, so its yaw joint only turns what it holds.
/// - Per bin, the 2-D map of today (map/regrasp_map.h: MapGrid over the turned shape's centre bounds,
///   phi of the turned footprint, ESDF pre-filter, areas, regrasp and transport edges), every bin at
///   the same voxel. Algorithm 1's levels halve the voxel of all bins together until a path exists
///   (down to min_voxel), and double the bins up to Se2MapOptions::max_bins (16, 32, 32, ...).
/// - Turn links. Holding grasp k, turning from bin b to b + 1 turns the object about the agent centre
///   p_A = q + R_b u_k to q' = p_A - R_{b+1} u_k. A cell q of bin b (grasp k in its area's signature)
///   links its node (b, area(q), k) to (b + 1, area(q'), k) when k is in the signature there too, the
///   agent at p_A is free and the sweep is free (map/se2/turn_sweep.h: checked at turn_checks + 1
///   yaws, each widened by the arc between two checks: conservative). Weight: Eq. 4 of the smaller
///   phi of the two cells, plus turn_weight; of the many cell pairs that join two nodes the link keeps
///   the lightest one that is free (its cells are the seed of the turn).
/// - Search: Dijkstra (map/graph_search.h dijkstra()) over (bin, area, grasp) nodes from the goal
///   nodes; start nodes: bin 0's (the 2-D map's). An agent without a yaw joint (or bins = 1) has bin 0
///   alone and no turn links: its bin 0 map has the same map_fingerprint as find_regrasp_plans() with
///   finer_while_fewer off (tests/planner/map/se2 checks it on several scenes).
///
/// Measured cost (4fe4251, cold: --no-grasp-cache, median of 3, 2 shared cores at load 9-10, three
/// rounds, README "SE(2) map"): tunnel with the yaw disc, 16 bins, path at the first level: 2.3-2.9x
/// the 2-D map (1.28 s vs 0.57 s); bar_corner, 16 bins (no path): 1.6-2.7x, the default 16 -> 32
/// bins (path at 0.0125 m): 2.5-4.0x bar_corner_2dof's 2-D map. The target was <= 10x. The grasp
/// NLPs, yaw-invariant and computed once, are most of it; with a warm grasp cache the SE(2) map of
/// tunnel costs 42x the 2-D one (0.59 s vs 0.014 s: 0.14 s of bins, 0.33 s of turn links).
#include <cstdint>
#include <optional>
#include <vector>

#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "core/geometry.h"
#include "map/grasps.h"
#include "map/regrasp_map.h"

namespace regrasp {

/// Options of the SE(2) map.
struct Se2MapOptions final {
  /// Per bin: Algorithm 1's voxels (voxel, min_voxel), alpha, the feasibility samples and clearance,
  /// the weights, the ESDF, threads and the deadline. finer_while_fewer is not used (the levels stop
  /// at the first with a path, as Algorithm 1).
  MapOptions map;
  /// Yaw bins B of the first level, in [1, 1024]. 16: 22.5 degrees a bin, a 1 m bar's end moves 0.2 m
  /// per bin turned about its centre. Set by the design (the first stage's planner/map/se2_map.h), not
  /// on a benchmark. An agent without a yaw joint always has one bin.
  int bins = 16;
  /// Each level without a path doubles the bins (as it halves the voxel) up to this many; 0: 2 * bins.
  /// scenes/test/bar_corner.yaml (a 1 m bar round a 0.5 m corridor's corner) has a path only from 32
  /// bins and voxel 0.0125 m on (16 bins: none at any voxel down to 0.006 m).
  int max_bins = 0;
  /// Yaws checked per turn besides its start (in [1, 64]). 8: 32 bins of 11.25 degrees are checked
  /// every 1.4 degrees, which widens a 1 m bar held at its side (0.56 m from the agent's centre to
  /// its farthest corner) by 7 mm; with 4 checks (14 mm) bar_corner has no path. Set on bar_corner,
  /// the one SE(2) scene so far, not on a development set.
  int turn_checks = 8;
  /// Added to the Eq. 4 weight of every turn link (>= 0). 0.2, set on a development set of the map's
  /// paths: scenes/test/bar_corner_w055/w060/w070.yaml and tunnel, cage, cage_small with the yaw disc.
  /// At 0 a turn costs as little as a slide and paths turn back and forth (cage: 7 turns spanning 90
  /// degrees for a net 22.5; tunnel: 2 turns where none is needed); every weight from 0.05 to 1.0 gave
  /// the same paths there, without those turns and with the same regrasps; 0.2 is inside that range,
  /// a fifth of the regrasp weight. Not set on bar_corner.yaml, not checked with the refiner yet.
  double turn_weight = 0.2;
};

/// A node: the object in `area` of bin `bin` held by grasp `grasp`; `local` is its node id in the
/// bin's RegraspMap.
struct Se2Node final {
  int bin = 0;
  int area = 0;
  int grasp = 0;
  int local = 0;
};

enum class Se2EdgeKind { regrasp, transport, turn };

/// An undirected edge between two nodes. A turn joins bin b (node a) and bin b + 1 mod B (node b);
/// cell_a and cell_b are the cells of its lightest free cell pair (-1 for the other kinds).
struct Se2Edge final {
  int a = 0;
  int b = 0;
  Se2EdgeKind kind = Se2EdgeKind::transport;
  double weight = 0.0;  ///< Eq. 4 (+ the regrasp or turn weight), > 0
  int cell_a = -1;
  int cell_b = -1;
};

/// One step of the path the refiner can follow: the object held by `grasp` from node `from` to node
/// `to`, and its poses (x, y in m, yaw in rad, world frame) along the way: for a transport the cell
/// centres of the route at the bin's yaw, for a turn the checked yaws about the agent centre, for a
/// regrasp the place where the object rests while the agent changes its grasp (one pose).
struct Se2Step final {
  Se2EdgeKind kind = Se2EdgeKind::transport;
  int from = 0;
  int to = 0;
  int grasp = 0;
  std::vector<Pose2> object;
};

/// One level of Algorithm 1 over all bins.
struct Se2Level final {
  double voxel = 0.0;     ///< m
  int bins = 1;           ///< yaw bins
  int nodes = 0;
  int edges = 0;
  int turn_links = 0;     ///< turn edges (node pairs)
  bool path = false;
  double bins_s = 0.0;    ///< the per-bin maps (s)
  double turns_s = 0.0;   ///< the turn links (s)
};

/// The SE(2) regrasp map at its kept level, its search and the path. Value type.
struct Se2Map final {
  GraspSet grasps;                  ///< the anchors in the start frame
  double start_yaw = 0.0;           ///< Scene::object.yaw (rad)
  std::vector<double> bin_yaw;      ///< theta_b (rad), size B
  std::vector<char> goal_bin;       ///< per bin: its yaw counts for the goal
  std::vector<RegraspMap> bins;     ///< the 2-D map of each bin (anchors turned to the bin)
  std::vector<int> node_offset;     ///< per bin: id of its first node; size B + 1
  std::vector<Se2Node> nodes;
  std::vector<double> phi;          ///< per node: phi of its area and grasp in its bin (RegraspMap::area_phi)
  std::vector<Se2Edge> edges;       ///< per bin its regrasp, then transport edges; then all turn links
  std::vector<int> adjacency_offsets, adjacency, adjacency_nodes;  ///< CSR (graph_search.h build_csr)
  std::vector<int> start_nodes;     ///< bin 0's start nodes
  std::vector<int> goal_nodes;      ///< goal nodes of the goal bins
  int turn_links = 0;
  std::vector<double> distance;     ///< per node: Dijkstra distance to the goal (inf: none)
  std::vector<int> next;            ///< per node: next node towards the goal (-1: goal or none)
  std::vector<int> path;            ///< best start-to-goal node path (empty if none)
  int min_regrasps = -1;            ///< fewest regrasps of any start-to-goal path (-1: none)
  std::vector<Se2Step> steps;       ///< the path as steps (se2_steps())
  std::vector<Se2Level> levels;
  double grasps_s = 0.0, esdf_s = 0.0, total_s = 0.0;  ///< wall times (s)

  [[nodiscard]] bool found() const { return !path.empty(); }
  [[nodiscard]] double voxel() const { return bins.front().grid.voxel; }
  /// Edges of one kind along the path.
  [[nodiscard]] int path_count(Se2EdgeKind kind) const;
  /// The edge between two adjacent path nodes (the lightest if several), -1 if none.
  [[nodiscard]] int edge_between(int a, int b) const;
};

/// Bin yaws (rad): start_yaw + 2 pi b / bins.
[[nodiscard]] std::vector<double> se2_bin_yaws(double start_yaw, int bins);
/// Per bin: whether its yaw counts for the goal (all bins without a goal yaw; the nearest when none
/// lies within the tolerance).
[[nodiscard]] std::vector<char> se2_goal_bins(const std::optional<GoalYaw>& goal_yaw, const std::vector<double>& bin_yaw);

/// Builds the SE(2) map of `world`'s scene (its object at the start, the target among resting
/// movables as obstacles) with precomputed anchors and ESDF (esdf may be null). One bin for an agent
/// without a yaw joint. Throws InputError on bad options, TimeLimitReached past options.map.deadline.
[[nodiscard]] Se2Map build_se2_map(const CollisionWorld& world, const Esdf* esdf, const GraspSet& grasps,
                                   const Se2MapOptions& options);
/// The same from scratch: anchors and ESDF by map_inputs() (grasp cache unless grasp_options.cache
/// is off), timed.
[[nodiscard]] Se2Map build_se2_map(const CollisionWorld& world, const GraspOptions& grasp_options,
                                   const Se2MapOptions& options);

/// 64-bit FNV-1a over the bins' map_fingerprint()s and every edge (ends, kind, cells): equal maps,
/// equal hashes (`regrasp map --json`'s map_hash for an agent with a yaw joint).
[[nodiscard]] std::uint64_t se2_map_fingerprint(const Se2Map& map);

/// The path's steps: per run of one grasp in one bin a transport step along linked cells (leg_route
/// of graph_search.h), per turn link a turn step, per regrasp edge a regrasp step; the last transport
/// ends inside Scene::goal where its area reaches it.
[[nodiscard]] std::vector<Se2Step> se2_steps(const Se2Map& map, const Scene& scene);
/// The same for any node path of `map` (e.g. a refinement's, from se2_state.h), the object resting
/// at `at` (x, y in m, yaw in rad, world frame) where it starts.
[[nodiscard]] std::vector<Se2Step> se2_steps(const Se2Map& map, const Scene& scene, const std::vector<int>& path,
                                             Pose2 at);

}  // namespace regrasp
