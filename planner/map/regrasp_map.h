#pragma once
/// \file The regrasp map (paper section IV-B, Algorithm 2): a grid of object positions, the
/// feasibility score phi(q, u_k) of every anchor in every cell, the signatures e(q) (bit k set iff
/// phi >= alpha), the areas (4-connected cells with identical non-empty signatures, connected only
/// where the object can slide between the two cell centres, so that coarse voxels never jump
/// through an obstacle thinner than a voxel) and the graph of
/// (area, grasp) nodes with regrasp edges (same area, different grasps) and transport edges (same
/// grasp, adjacent areas). Immutable once built; the mutable weights and goal distances of a query
/// live in MapState (graph_search.h), Pinocchio style: algo(map, state, ...).
#include <bit>
#include <cstdint>
#include <chrono>
#include <vector>

#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "core/geometry.h"
#include "map/feasibility.h"

namespace regrasp {

/// Regular grid of object centres over Scene::object_center_bounds(): nx * ny square cells of side
/// `voxel`, centred on the bounds (every cell centre lies inside them). Cell id = j * nx + i.
struct MapGrid final {
  Vec2 origin{0.0, 0.0};  ///< lower-left corner of cell (0, 0) (m)
  double voxel = 0.0;     ///< cell side (m)
  int nx = 0;
  int ny = 0;
  [[nodiscard]] int cells() const { return nx * ny; }
  [[nodiscard]] Vec2 center(int cell) const {
    return origin + voxel * Vec2(cell % nx + 0.5, cell / nx + 0.5);
  }
  /// Cell containing p, or -1 if p is outside the grid.
  [[nodiscard]] int cell_at(const Vec2& p) const;
  [[nodiscard]] Rect cell_rect(int cell) const;
};

/// Options of one map (Algorithm 2) and of the multi-resolution search (Algorithm 1).
struct MapOptions final {
  FeasibilityOptions feasibility;  ///< B, epsilon
  /// Feasibility threshold: a grasp is valid in a cell iff phi >= alpha. 0.5: a grasp is kept if at
  /// least half of its perturbations are free, i.e. the anchor has room to be refined in some
  /// direction; 1.0 would drop every grasp touching a wall tangentially.
  double alpha = 0.5;
  /// v0, first (coarsest) voxel of Algorithm 1 (m). 0.05: at 0.2 and 0.1 m the named scenes already
  /// have paths, but pessimistic ones (Cage: 3 regrasps at 0.1 m, 2 from 0.05 m down, as the grid
  /// oracle of the scenes says), and a 0.05 m level costs < 0.05 s.
  double voxel = 0.05;
  double min_voxel = 0.0125; ///< gamma: Algorithm 1 stops below it (m); >= voxel means one level
  /// After the first level with a start-to-goal path, go on halving the voxel (down to min_voxel)
  /// while the finer map needs fewer regrasps, and keep the last one that did. Off: Algorithm 1 stops
  /// at the first level with a path (the paper). A coarse voxel can miss the turns of an object in
  /// a corridor a few voxels wide: serpentine_dev_005 needs 28 regrasps at 0.05 m and 1 at 0.025 m.
  bool finer_while_fewer = false;
  /// finer_while_fewer builds a finer level only if it would have at most this many free cells
  /// (four times the level's): the scores cost per free cell, 1e5 of them about 0.5 s on 2 cores
  /// (52k in 0.28 s on serpentine_dev_005), so that a 20 x 20 m maze keeps its map within a second.
  double finer_max_free_cells = 1e5;
  double weight_epsilon = 1e-3;  ///< the eps of Eq. 4, w = -log(min(phi, phi') - eps), in (0, alpha)
  /// Added to the Eq. 4 weight of every regrasp edge (>= 0). 0 is the paper's weighting, under which
  /// the shortest path often regrasps more than needed (a regrasp edge costs as little as one step of
  /// transport, e.g. Maze1: 4 regrasps on the path, 1 needed). 1.0, about the cost of crossing an
  /// area where the grasp is barely feasible (-log(0.5) = 0.7), gives the fewest regrasps on the
  /// named scenes but Maze1 (2 vs 1). Refinement attempts cost per regrasp, hence the default.
  double regrasp_weight = 1.0;
  /// ESDF voxel (m) of the pre-filter, at least (see esdf_max_cells). Never changes the map (the ESDF
  /// only decides what it can prove; the rest goes to the collision world), only the time: 0.02 was
  /// the fastest on a 24 x 24 m maze (ESDF 0.12 s CPU + scores; 0.01: 0.47 s + scores), once the
  /// collision world's free checks became cheap (collision_world.cpp).
  double esdf_voxel = 0.02;
  /// The ESDF voxel grows beyond esdf_voxel until the ESDF grid has at most this many cells (> 0):
  /// in a 60 x 60 m scene of walls the ESDF at 0.02 m (9.2M cells) took 0.76 s CPU, at 0.05 m (1.5M
  /// cells) 0.12 s, for 0.04 s more of scores. map_esdf_voxel() gives the voxel used.
  double esdf_max_cells = 1.5e6;
  bool use_esdf = true;      ///< false: every check goes to Bullet (for tests)
  int threads = 0;           ///< threads of the ESDF, scores and links; 0 = std::thread::hardware_concurrency()
  /// find_regrasp_plans throws TimeLimitReached when a level would start after this time, and
  /// build_regrasp_map when its scores or links are not done by it (checked before every cell).
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

/// Map grid cells at most (make_grid throws InputError beyond).
inline constexpr double kMaxMapCells = 2e7;

/// Cell classes in RegraspMap::cell_area besides area ids >= 0.
inline constexpr int kCellBlocked = -1;  ///< the object collides or leaves its bounds
inline constexpr int kCellNoGrasp = -2;  ///< the object fits but no grasp has phi >= alpha

/// A connected set of cells with one signature.
struct MapArea final {
  std::uint64_t signature = 0;  ///< bit k set iff grasp k is valid in every cell of the area
  std::vector<int> cells;       ///< cell ids, ascending
  /// Mean of phi(q, u_k) over the cells, per grasp (0 outside the signature). The mean (rather than
  /// the min, which is >= alpha by construction) tells a narrow, barely feasible strip from a broad
  /// area where the grasp is robust, and it stays >= alpha for every grasp in the signature.
  std::vector<double> phi;
  Vec2 centroid{0.0, 0.0};      ///< mean cell centre (m)
  bool goal = false;            ///< some cell centre lies in Scene::goal
  int first_node = 0;           ///< id of node (area, lowest grasp of the signature)
  std::vector<int> neighbours;  ///< adjacent areas (sharing a cell side), ascending
};

/// A grasp state (area, grasp).
struct MapNode final {
  int area = 0;
  int grasp = 0;
};

/// An undirected edge between two nodes; regrasp: same area; otherwise transport: same grasp.
struct MapEdge final {
  int a = 0;
  int b = 0;
  bool regrasp = false;
};

/// Counters and times (s) of building one map.
struct MapBuildStats final {
  double scores_s = 0.0;
  double segment_s = 0.0;
  double graph_s = 0.0;
  int free_cells = 0;  ///< cells where the object is free
  CheckStats checks;
};

/// The regrasp map at one voxel size. Immutable value type.
struct RegraspMap final {
  MapGrid grid;
  std::vector<Vec2> anchors;         ///< the K grasps p_OA (m)
  /// Per grasp, for an agent that is not one disc: the agent's yaw (rad, world frame) at anchor k in
  /// this map (GraspSet::yaws turned with the object); empty for a disc.
  std::vector<double> yaws;
  int samples = 1;                   ///< B: phi = count / B
  double alpha = 0.5;
  double weight_epsilon = 1e-3;
  double regrasp_weight = 0.0;       ///< MapOptions::regrasp_weight
  std::vector<std::uint8_t> counts;  ///< per cell * K + k: free perturbed samples (0 if blocked)
  std::vector<int> cell_area;        ///< per cell: area id, kCellBlocked or kCellNoGrasp
  /// Per cell, between cells that both have a grasp: bit 0 set iff the object can translate to the
  /// right neighbour (cell + 1), bit 1 iff to the one above (cell + nx), without collision
  /// (FeasibilityChecker::object_path_free). Areas and transport edges use only these links.
  std::vector<std::uint8_t> links;
  std::vector<MapArea> areas;
  std::vector<MapNode> nodes;        ///< ordered by area, then grasp
  std::vector<MapEdge> edges;
  /// CSR: edges of node n are adjacency[offsets[n]..offsets[n+1]), ascending. All regrasp edges come
  /// before all transport edges in `edges`, so a node's regrasp edges come first (transport_begin()).
  std::vector<int> adjacency_offsets;
  std::vector<int> adjacency;          ///< edge ids
  std::vector<int> adjacency_nodes;    ///< per entry of `adjacency`: the node at the edge's other end
  int start_area = -1;               ///< area of the object start (-1 if none)
  std::vector<int> start_nodes;      ///< (start_area, u) for u in its signature
  std::vector<int> goal_nodes;       ///< nodes of goal areas
  MapBuildStats stats;

  [[nodiscard]] int grasps() const { return static_cast<int>(anchors.size()); }
  /// phi(q, u_k) of a cell, in [0, 1].
  [[nodiscard]] double phi(int cell, int k) const {
    return counts[static_cast<size_t>(cell) * anchors.size() + k] / static_cast<double>(samples);
  }
  /// Area of the cell containing p_WO, or kCellBlocked / kCellNoGrasp (also outside the grid).
  [[nodiscard]] int area_at(const Vec2& p_WO) const;
  /// area_at(p_WO) if that is an area, else the area of the nearest (by cell centre) of the cell's 8
  /// neighbours that is in one; -1 if none. How the map places the object start (start_area): an
  /// object resting next to a cell without grasps is less than a voxel from its area.
  [[nodiscard]] int area_near(const Vec2& p_WO) const;
  /// Aggregated phi(a, u_k) (MapArea::phi).
  [[nodiscard]] double area_phi(int area, int k) const { return areas[area].phi[k]; }
  /// Node (area, k), or -1 if k is not in the area's signature.
  [[nodiscard]] int node_of(int area, int k) const;
  /// Index into `adjacency` of the first transport edge of `node` (its popcount - 1 regrasp edges precede).
  [[nodiscard]] int transport_begin(int node) const {
    return adjacency_offsets[node] + std::popcount(areas[nodes[node].area].signature) - 1;
  }
  /// Node ids adjacent to `node` (over regrasp and transport edges).
  [[nodiscard]] std::vector<int> neighbours(int node) const;
  /// A good place for the object in `area` to use grasps ka and kb (ka == kb: one grasp): the cell
  /// centre maximising min(phi(cell, ka), phi(cell, kb)), ties to the one nearest the centroid; inside
  /// Scene::goal if the area is a goal area and `in_goal` is set (if such a cell exists).
  [[nodiscard]] Vec2 placement(int area, int ka, int kb, const Rect* in_goal = nullptr) const;
  /// A place for the object in `area` that reads no grasp score (RMPfree: the area, not the grasp):
  /// the cell centre nearest the area's centroid; inside Scene::goal under the same rule as placement().
  [[nodiscard]] Vec2 central_placement(int area, const Rect* in_goal = nullptr) const;
};

/// Algorithm 2 at one voxel: scores (in options.threads threads, identical results for any count),
/// segmentation and graph. `esdf` may be null (Bullet only). Start area = area of the cell containing
/// the object start; if that cell has no grasp, the nearest of its 8 neighbours that is in an area.
/// Throws TimeLimitReached once options.deadline passes before the scores and links are done.
[[nodiscard]] RegraspMap build_regrasp_map(const CollisionWorld& world, const Esdf* esdf,
                                           const std::vector<Vec2>& anchors, double voxel,
                                           const MapOptions& options);
/// The same for an agent that is not one disc: anchor k puts the agent at yaw yaws[k] (rad, world
/// frame), its body checked there (FeasibilityChecker's yaw constructor). Empty yaws: the call above.
[[nodiscard]] RegraspMap build_regrasp_map(const CollisionWorld& world, const Esdf* esdf,
                                           const std::vector<Vec2>& anchors, const std::vector<double>& yaws,
                                           double voxel, const MapOptions& options);

/// Checks alpha, the weight epsilon, the regrasp weight and the feasibility samples and epsilon
/// (InputError naming the option), as build_regrasp_map() does first.
void check_score_options(const MapOptions& options);

/// The grid build_regrasp_map() uses for a scene and voxel. Throws InputError if voxel <= 0.
[[nodiscard]] MapGrid make_grid(const Scene& scene, double voxel);

/// 64-bit FNV-1a hash of everything a map decides: grid, anchors (bit patterns), counts, cell areas,
/// links, area signatures, cells and goal flags, nodes, edges, start area and goal nodes (not the
/// timings). Equal maps, equal hashes: a cheap check that a speed-up or another thread count built
/// the same map.
[[nodiscard]] std::uint64_t map_fingerprint(const RegraspMap& map);

}  // namespace regrasp
