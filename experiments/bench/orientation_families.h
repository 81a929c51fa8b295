#pragma once
/// \file Scene families that need orientation (issue 30 item 5): seeded generators of problems where
/// the carried object must turn, for the yaw disc agent (a disc with x, y and yaw joints, written as
/// URDF beside the scenes). Labelled feasible by construction (the generator's geometry says why) or
/// by the reference flood of orientation_reference.h (independent of the planner's map); a candidate
/// the reference cannot decide is skipped. Each problem also says whether it needs a turn (no
/// placement of the object at its start yaw lies in the goal): then a 2-DoF twin of the scene (the
/// same with the 2-DoF disc) is written under 2dof/, infeasible by construction.
/// Families:
///  - piano: a bar of aspect 4:1 to 10:1 in an L-shaped corridor narrower than the bar is long, the
///    goal deep in the other leg; two kinds: a corner room where it turns (feasible by construction)
///    or a plain bend (labelled by the reference).
///  - turned-slot: a stick (aspect 4:1 to 10:1) in a square room, started turned 0-65 deg from the
///    wall whose slot (a pocket t + 4..6 cm wide) holds the goal just inside it: the stick enters only
///    turned to the slot's axis (labelled by the reference).
///  - sofa: a box (aspect 1.5:1 to 3:1, longer where the doorway needs it) that starts with its long side across a doorway narrower than
///    it, in a wall 0.1-0.3 m thick between two rooms; the goal lies in the other room (labelled by
///    the reference).
///  - yawed-maze, yawed-staircase, yawed-serpentine, yawed-slot (yawed_families.h): the generality
///    families with the object and the goal at random yaw (labelled by the reference).
/// Agent radii 0.10-0.25 m. Development seeds from 1, test seeds from 1000001 (scene_families.h).
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bench/orientation_reference.h"
#include "bench/scene_families.h"

namespace regrasp::bench {

/// piano, turned-slot, sofa (the order of `--family orientation`).
[[nodiscard]] const std::vector<std::string>& orientation_family_names();
/// True iff `family` is one of orientation_family_names().
[[nodiscard]] bool is_orientation_family(const std::string& family);

/// One generated problem: a rectangular bar, the yaw disc, wall boxes, a goal rectangle.
struct OrientationProblem final {
  std::string family, kind;
  std::uint64_t seed = 0;
  double agent_radius = 0.15;          ///< m
  std::array<double, 4> bounds{};      ///< xmin ymin xmax ymax (m)
  std::array<double, 2> agent_start{};
  double bar_length = 1.0, bar_width = 0.1;  ///< m
  std::array<double, 3> bar_start{};   ///< x, y, yaw (m, rad)
  std::array<double, 4> goal{};        ///< centre x, y, sides sx, sy (m)
  std::vector<WallBox> walls;
  bool feasible = true;                ///< the label (yaw agent)
  bool needs_turn = false;             ///< no placement at the start yaw is in the goal (2-DoF: infeasible)
  std::string label_by;                ///< construction | reference
  std::string why;                     ///< one line: why the label holds
  std::string turn_why;                ///< one line: why it needs a turn (empty if it does not)
  std::string reference;               ///< the reference's one line (run on every problem)
  bool reference_found = false;
  std::string params;                  ///< "key=value ..." (MANIFEST, comment)
};

/// Options of an orientation family; an unset field is drawn from the seed.
struct OrientationFamilyOptions final {
  std::string family = "piano";
  std::optional<double> agent_radius;  ///< m, valid [0.1, 0.25] (drawn: 0.10, 0.11, ..., 0.25)
  std::optional<std::string> kind;     ///< piano: room | bend (drawn: room for 2 seeds in 3)
};

/// Checks the set fields; InputError naming the command-line option and the fix.
void check_orientation_options(const OrientationFamilyOptions& o);

/// The problem of `o.family` for `seed`, labelled; runs the reference on it (OrientationProblem::
/// reference). Throws InputError on bad options.
[[nodiscard]] OrientationProblem make_orientation_problem(const OrientationFamilyOptions& o, std::uint64_t seed);

/// The reference query of `p` (orientation_reference.h): its walls, bounds, bar, agent and goal.
[[nodiscard]] OrientationQuery orientation_query(const OrientationProblem& p);

/// Writes `p` as out/<name>.yaml with the yaw agent's URDF under out/robots/; with `two_dof` the same
/// scene with the 2-DoF disc instead. Returns the path.
std::filesystem::path write_orientation_problem(const OrientationProblem& p, const std::string& name,
                                                const std::filesystem::path& out, const std::string& comment,
                                                bool two_dof = false);

/// Name and text of the yaw disc URDF of radius r (m): x, y prismatic (+-limit m), yaw revolute +-pi.
[[nodiscard]] std::string yaw_agent_urdf_name(double radius);
[[nodiscard]] std::string yaw_agent_urdf(double radius, double limit);

/// The column line of an orientation MANIFEST.
inline constexpr const char* kOrientationManifestColumns = "# name family label needs_turn seed label_by params";

/// One MANIFEST line.
struct OrientationEntry final {
  std::string name, family;
  bool feasible = true, needs_turn = false;
  std::uint64_t seed = 0;
  std::string label_by, params;
};

/// Generates `count` problems per family (orientation_family_names() or yawed_family_names()) into
/// out/ (seeds of `set` in order; a reference-labelled candidate the reference cannot decide is skipped,
/// and the count of skipped ones goes to `log`), names them <family>_<set>_<NNN>, writes
/// out/MANIFEST, and for each problem that needs a turn out/2dof/<name>_2dof.yaml (its MANIFEST
/// beside: infeasible by construction). Removes stale files of these families and this set first;
/// MANIFEST lines of other families are kept (a family added later joins a set without touching it).
std::vector<OrientationEntry> generate_orientation_set(const std::filesystem::path& out,
                                                       const std::vector<std::string>& families,
                                                       const std::string& set, int count,
                                                       const OrientationFamilyOptions& options,
                                                       const std::function<void(const std::string&)>& log = {});

/// Reads an orientation MANIFEST; InputError naming the file and line on a malformed line.
[[nodiscard]] std::vector<OrientationEntry> read_orientation_manifest(const std::filesystem::path& file);

}  // namespace regrasp::bench
