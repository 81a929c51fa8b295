#pragma once
/// \file Scene families with movables (issue 29): seeded generators of navigation-among-movable-
/// obstacles problems, each written as a scene file with `movables:` (DESIGN.md 2b) and labelled
/// feasible or infeasible either by construction (the generator's geometry says why) or by the
/// reference search of movable_reference.h (independent of the planner: its own geometry and grid).
/// Families: doorways (1-6 doors plugged by bars), corridor (1-6 boxes in a row in a narrow corridor
/// between two rooms), shutin (closet, corner, lid-and-door), clutter (5-20 movables of mixed shapes
/// at random axis-aligned poses), nested (a plug whose parking bay is closed by a second movable).
/// Agent radii 0.10-0.25 m. A doorways or corridor problem is infeasible by construction for one in
/// five seeds: one plug fills a chamber in its passage and is wider than the passage on both sides.
/// Development seeds from 1, test seeds from 1000001, as the generality families (scene_families.h).
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bench/scene_families.h"

namespace regrasp::bench {

/// doorways, corridor, shutin, clutter, nested (the order of `--family movables`).
[[nodiscard]] const std::vector<std::string>& movable_family_names();
/// True iff `family` is one of movable_family_names().
[[nodiscard]] bool is_movable_family(const std::string& family);

/// One convex part of a footprint in its body's frame (m): an axis-aligned rectangle (centre cx, cy,
/// sides sx, sy) or a disc (centre, radius sx).
struct Part final {
  bool disc = false;
  double cx = 0.0, cy = 0.0, sx = 0.0, sy = 0.0;
};

/// A movable of a generated problem: name, kind (bar | box | cylinder | ell), parts, centre (m).
struct MovableSpec final {
  std::string name;
  std::string kind;
  std::vector<Part> parts;
  double x = 0.0, y = 0.0;
  double height = 0.2;  ///< m
};

/// One generated problem with movables.
struct MovableProblem final {
  std::string family;
  std::uint64_t seed = 0;
  double agent_radius = 0.2;           ///< m
  std::array<double, 4> bounds{};      ///< xmin ymin xmax ymax (m)
  std::array<double, 2> agent_start{};
  MovableSpec target;                  ///< the object to bring into the goal
  std::array<double, 2> goal_center{};
  double goal_size = 0.3;              ///< side of the square goal (m)
  std::vector<WallBox> walls;          ///< static boxes
  std::vector<MovableSpec> movables;   ///< besides the target
  bool feasible = true;                ///< the label
  std::string label_by;                ///< construction | reference
  std::string why;                     ///< one line: why the label holds
  std::string params;                  ///< "key=value ..." (MANIFEST, comment)
};

/// Options of a movable family; an unset field is drawn from the seed.
struct MovableFamilyOptions final {
  std::string family = "doorways";
  std::optional<double> agent_radius;  ///< m, valid [0.1, 0.25] (sets: 0.10, 0.11, ..., 0.25)
  /// doorways: doors [1, 6]; corridor: boxes [1, 6]; clutter: movables [5, 20]. Ignored by the others.
  std::optional<int> count;
  /// Force the infeasible-by-construction variant (doorways, corridor) on or off; unset: one seed in 5.
  std::optional<bool> infeasible;
};

/// Checks the set fields; InputError naming the command-line option and the fix.
void check_movable_options(const MovableFamilyOptions& o);

/// The problem of `o.family` for `seed`, labelled by construction. Families labelled by the
/// reference (clutter, nested, shutin's lid-and-door) get label_by = "reference" and feasible as
/// the reference search says (movable_reference.h); the generator calls it. Throws InputError on bad
/// options.
[[nodiscard]] MovableProblem make_movable_problem(const MovableFamilyOptions& o, std::uint64_t seed);

/// Writes `p` as out/<name>.yaml (with the agent URDF under out/robots/); returns the path.
std::filesystem::path write_movable_problem(const MovableProblem& p, const std::string& name,
                                            const std::filesystem::path& out, const std::string& comment);

/// The column line of a movables MANIFEST.
inline constexpr const char* kMovableManifestColumns = "# name family label movables seed label_by params";

/// One MANIFEST line.
struct MovableEntry final {
  std::string name, family;
  bool feasible = true;
  int movables = 0;
  std::uint64_t seed = 0;
  std::string label_by, params;
};

/// Generates `count` problems per family into out/ (seeds of `set` in order; a reference-labelled
/// candidate the reference cannot decide is skipped, see movable_reference.h), names them
/// <family>_<set>_<NNN>, writes out/MANIFEST and returns the entries. Removes stale files of these
/// families and this set first. `log` (may be empty) gets one line per candidate.
std::vector<MovableEntry> generate_movable_set(const std::filesystem::path& out,
                                               const std::vector<std::string>& families, const std::string& set,
                                               int count, const MovableFamilyOptions& options,
                                               const std::function<void(const std::string&)>& log = {});

/// Reads a movables MANIFEST; InputError naming the file and line on a malformed line.
[[nodiscard]] std::vector<MovableEntry> read_movable_manifest(const std::filesystem::path& file);

}  // namespace regrasp::bench
