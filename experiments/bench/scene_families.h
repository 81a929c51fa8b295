#pragma once
/// \file Scene families for the generality sets (issue 12): seeded generators of maze, staircase,
/// serpentine and slot problems with their parameters (agent radius, corridor width relative to the
/// agent, object shape), each problem written as a scene file (DESIGN.md section 2) and classified by
/// min_regrasps of a regrasp map. Development and test sets come from disjoint seed ranges.
/// Deterministic for a seed on every platform (SplitMix64, no std distributions).
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bench/maze_gen.h"
#include "bench/regrasp_reference.h"

namespace regrasp::bench {

/// The families, in the order `--family all` generates them: maze, staircase, serpentine, slot.
[[nodiscard]] const std::vector<std::string>& family_names();
/// The object shapes: box, stick, cylinder, ell.
[[nodiscard]] const std::vector<std::string>& object_shapes();

/// Parameters of a family. An unset field is drawn per problem from the seed (the set ranges in
/// brackets); a set field is used as given and must lie in its valid range (InputError otherwise).
struct FamilyOptions final {
  std::string family = "maze";            ///< maze | staircase | serpentine | slot
  std::optional<double> agent_radius;     ///< m, valid [0.1, 0.25] (sets: 0.10, 0.11, ..., 0.25)
  /// Corridor (cell) width / agent diameter, valid [1.1, 3] (sets [1.15, 1.5]); grid families only.
  std::optional<double> corridor;
  std::optional<std::string> shape;       ///< box | stick | cylinder | ell (slot: stick only)
  std::optional<double> aspect;           ///< stick length / width, valid [2, 5] (sets 2, 3, 4, 5)
  /// Longest side of the object / corridor width, valid [0.2, 0.8] (sets [0.4, 0.7]); grid families.
  std::optional<double> object_size;
  std::optional<int> size;                ///< maze: cells per side N, valid [7, 40] (sets [7, 40])
  std::optional<int> corners;             ///< staircase [1, 32], serpentine [2, 32]; valid [1, 60]
  /// Corridor cells between two rooms: staircase valid [1, 8] (sets [1, 3]); serpentine long runs
  /// valid [2, 40] (sets [3, 12]).
  std::optional<int> run;
  std::optional<int> walls;               ///< slot: dividing walls M, valid [1, 8] (sets [1, 4])
  /// Slot: clearance per side of the agent's detour gaps (m), valid [0.01, 0.1] (sets [0.01, 0.05]).
  std::optional<double> clearance;
  /// Slot: write the dividing walls as STL meshes in millimetres (sets: a third of the problems).
  std::optional<bool> mesh_walls;
  /// The object's start yaw: "none" (the committed sets, unturned) or "random" (uniform in [-pi, pi),
  /// drawn from its own stream so the rest of the problem is that of "none"; a draw whose turned object
  /// would start in a wall, out of the bounds, on the agent, or unable to reach the goal is drawn
  /// again, up to kYawDraws times, then the object stays unturned and params say `yaw=none-fits`).
  std::string yaw = "none";
};

/// Draws of a random start yaw per problem before it stays unturned (FamilyOptions::yaw).
inline constexpr int kYawDraws = 16;

/// Checks the set fields of `o` against their ranges and each other; throws InputError naming the
/// command-line option (e.g. `--agent-radius`) and the fix.
void check_family_options(const FamilyOptions& o);

/// A static wall box (m, world frame).
struct WallBox final {
  double cx = 0.0, cy = 0.0, sx = 0.0, sy = 0.0;
};

/// One generated problem, everything needed to write its scene file.
struct FamilyProblem final {
  std::string family;
  std::uint64_t seed = 0;
  double agent_radius = 0.0;       ///< m
  std::string shape;               ///< box | stick | cylinder | ell
  double object_x = 0.0;           ///< object extent along x (m); cylinder: diameter
  double object_y = 0.0;           ///< along y
  double object_h = 0.2;           ///< height (m)
  std::array<double, 4> bounds{};  ///< xmin ymin xmax ymax (m)
  std::array<double, 2> agent_start{};
  std::array<double, 2> object_start{};
  double object_yaw = 0.0;         ///< start yaw (rad), written as start: [x, y, yaw] when not 0
  std::array<double, 2> goal_center{};
  double goal_size = 0.3;          ///< side of the square goal (m)
  std::optional<double> goal_yaw;  ///< rad; written as goal `yaw` with `yaw_tolerance` when set
  double goal_yaw_tolerance = 0.0; ///< rad, with goal_yaw
  /// The agent's URDF (name relative to the scene folder, text); empty: the 2-DoF disc of agent_urdf().
  std::string robot_name, robot_text;
  std::vector<WallBox> walls;      ///< box obstacles
  std::vector<WallBox> mesh_walls; ///< obstacles written as STL meshes in millimetres (slot)
  std::vector<std::string> layout; ///< grid families: rows, top first ('#' wall, '.' free); for the comment
  std::string params;              ///< "key=value ..." of the drawn parameters (MANIFEST, comment)
  int expected_regrasps = -1;      ///< what the construction forces, where it is known analytically
  /// The smallest play per side (m) the construction leaves the agent in a passage it must use (grid
  /// families: (cell - 2r) / 2; slot: the detour gaps' c); sets the reference search's grid.
  double agent_play = 0.0;
};

/// The problem of `family` for `seed` (all unset options drawn from the seed). Throws InputError on
/// bad options or if the options cannot make a valid problem (naming the option to change).
[[nodiscard]] FamilyProblem make_problem(const FamilyOptions& options, std::uint64_t seed);

/// The generator seed of `family`'s problem `seed` (FNV-1a of the name mixed by SplitMix64); a
/// stream of its own for each name, e.g. "maze/yaw" for the start yaw of the maze problems.
[[nodiscard]] std::uint64_t family_seed(const std::string& family, std::uint64_t seed);

/// File names (relative to the scene folder) of the agent URDF and the L-shaped object mesh.
[[nodiscard]] std::string agent_urdf_name(double radius);
inline constexpr const char* kEllMeshName = "meshes/ell.obj";
/// Joint limits (m) of the generated agent URDFs: one file per radius serves every scene beside it.
inline constexpr double kAgentJointLimit = 500.0;
/// Text of a disc-agent URDF of radius r (m) with joint limits +-limit (m), like robots/disc_agent.urdf.
[[nodiscard]] std::string agent_urdf(double radius, double limit);
/// Text of the L-shaped mesh (OBJ, metres, two convex parts, footprint 0.6 x 0.6 m, height 0.4 m).
[[nodiscard]] std::string ell_mesh_obj();

/// Writes `problem` as out/<name>.yaml plus the URDF, meshes it needs (robots/, meshes/ beside it).
/// Returns the scene file path.
std::filesystem::path write_problem(const FamilyProblem& problem, const std::string& name,
                                    const std::filesystem::path& out, const std::string& comment);

/// The reference search's options for problem `p` (regrasp_reference.h), from `base`: the grid step
/// lowered to the agent's narrowest interval 2 (agent_play - clearance) (floored to 1 mm) where that is
/// below base.step, and the slot family's regrasp walks unbounded (its detours lead round a wall).
[[nodiscard]] RegraspReferenceOptions reference_options(const FamilyProblem& p, RegraspReferenceOptions base);

/// The seed ranges: dev draws candidates from seeds 1, 2, ..., 999999; test from 1000001, ...
/// 1999999; test2 from 2000001, ..., 2999999, the fresh range drawn once a test set has been run (and
/// so become development data). A family's problem of seed s is make_problem(options, s) in all.
struct SeedRange final {
  std::uint64_t first = 1;
  std::uint64_t last = 999999;
};
/// "dev", "test", "test2" or "test3" (seeds 3000001-3999999, once test2 is spent too); InputError
/// naming --set otherwise.
[[nodiscard]] SeedRange seed_range(const std::string& set);

/// The column line of a generality MANIFEST (read_manifest() reads it: set = family, params ignored).
inline constexpr const char* kFamilyManifestColumns = "# name family min_regrasps seed params";
/// The column line of a generality MANIFEST labelled by the reference search too (the 2-DoF sets from
/// issue 33 on): label `reference` (proven by regrasp_reference.h) or `map-only` (the reference is
/// undecided, the map has a path); ref_regrasps the reference's regrasps (-1 when undecided).
inline constexpr const char* kLabelledFamilyManifestColumns = "# name family min_regrasps seed label ref_regrasps params";

/// Options of generate_family_set().
struct FamilySetOptions final {
  std::vector<std::string> families{"maze"};  ///< in this order
  std::string set = "dev";                    ///< dev | test
  int count = 10;                             ///< problems kept per family, >= 1
  FamilyOptions family;                       ///< family field ignored (taken from `families`)
  ClassifyOptions classify;
  /// The reference search that labels the 2-DoF sets (family.yaw "none"); regrasp_reference.h.
  RegraspReferenceOptions reference;
  int max_candidates = 1000;                  ///< per family; InputError after this many
};

/// One line of a generality MANIFEST.
struct FamilyEntry final {
  std::string name;
  std::string family;
  int min_regrasps = -1;
  std::uint64_t seed = 0;
  std::string params;
  double classify_s = 0.0;  ///< map classification time (s), not written to the MANIFEST
  std::string label;        ///< "reference" | "map-only" in a labelled set, else empty
  int ref_regrasps = -1;    ///< the reference's regrasps, -1 when undecided or not run
};

/// Generates `count` problems per family into out/ (candidates from the set's seed range in order;
/// one whose map has no start-to-goal path is discarded), names them <family>_<set>_<NNN>, writes
/// out/MANIFEST (name family min_regrasps seed params) and returns the entries. Removes stale
/// *.yaml of an earlier run first. `log` (may be empty) gets one line per candidate.
std::vector<FamilyEntry> generate_family_set(const std::filesystem::path& out, const FamilySetOptions& options,
                                             const std::function<void(const std::string&)>& log = {});

}  // namespace regrasp::bench
