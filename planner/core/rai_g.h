#pragma once
/// \file rai `.g` files (the scene format of the rai robotics code, github.com/MarcToussaint/rai): a
/// reader for the subset the published manipulation puzzles use, and their mapping to a Scene.
///
/// Syntax read (anything else is an InputError naming the file, the line and the key):
/// - `# comment` to the end of the line; items are separated by white space, `,` or `;`.
/// - `Include 'file.g'`, `Include: <file.g>` or `Include: "file.g"`: the items of another file
///   (relative to this one) read in place, at most kMaxIncludeDepth deep.
/// - A frame: `name (parent) { key:value ... }` or `name { ... }`. `=` may stand for `:`.
/// - Values: a number (`-.05`, `1e-3`); `[n n ...]` (numbers separated by spaces or commas, also
///   empty); a word (`ssBox`); a text in `"..."`, `'...'` or `<...>`; `{ ... }` a sub-graph (such
///   as a set of flags, `logical:{ object }`); a key alone is a flag. A list closed by `]]` is read as
///   closed by one `]` (manipulation-puzzles' p2-maze-easy.g has one; rai reads the stray `]` as a
///   flag without meaning).
///
/// Mapping to a Scene (lengths in m, angles in rad; z is dropped, every body stands on the floor):
/// - Poses: `X` is the pose in the world, `Q` the pose relative to the parent frame (`Q` wins when a
///   frame has both; neither: the parent's pose). Either is `[x y z]`, `[qw qx qy qz]`,
///   `[x y z qw qx qy qz]` or a text of transformations applied in order: `t(x y z)` translation,
///   `d(deg ax ay az)` and `r(rad ax ay az)` rotation about an axis, `q(qw qx qy qz)` quaternion
///   (or 7 plain numbers). Frames that matter to the scene may only turn about z.
/// - Shapes (`shape:` or its old name `type:`): `ssBox` `size:[sx sy sz r]` (a box with edges rounded
///   by r: read as the full box, whose corners reach 0.3 r beyond the rounded one), `box`
///   `size:[sx sy sz]`, `ssCylinder` `size:[h r c]`, `cylinder` `size:[h r]`. `camera` and `marker`
///   only on frames without contact.
/// - `contact:` non-zero makes a shape collide; without it (rai's default 0) a frame is a picture only
///   (goal markers, cameras) and is skipped, roles aside.
/// - Roles (`logical:{ ... }`; rai's older puzzles): `gripper` is the agent: a frame with `joint:transXY` and a cylinder,
///   its limits `[xlo xhi ylo yhi]` relative to its parent (without them the bounds limit it); it
///   becomes a 2-DoF disc URDF built in memory (AgentModel::urdf_text) like robots/disc_agent.urdf
///   (velocity 2 m/s, effort 100 N, 1.5 kg). `object` with `joint:rigid` is a movable: its own shape
///   and those of the frames below it (rigidly joined: a compound) with its frame origin as centre;
///   the movable named `obj` (or the only movable) is the target, the others are Scene::movables.
///   `table` frames are placement regions, not walls: the colliding one is the floor and gives the
///   bounds (the rectangle around its footprint).
/// - The 23-lgp-benchmarks dialect (github.com/MarcToussaint/23-lgp-benchmarks, a file with any
///   is_* role): `is_gripper` is the agent (its `limits` are [xlo ylo xhi yhi], lower then upper, where
///   the files above write [xlo xhi ylo yhi]); `is_object`, and a `joint:rigid` frame whose parent is
///   an `is_place` (its fol/pnp-byTouch.fol: objects rest on places), are movables; a colliding
///   `is_place` is the floor as `table` is; `is_place` and `is_pose` frames without contact are goal
///   places.
/// - `joint:transXYPhi` (sofa.g): the gripper is an agent that turns, a disc URDF with the yaw joint
///   after x and y (as robots/disc_agent_yaw.urdf: slider_y 0.5 kg, yaw effort 50 N m, velocity 2
///   rad/s); its `limits` are [xlo ylo philo xhi yhi phihi] in the 23-lgp-benchmarks dialect, [xlo xhi
///   ylo yhi philo phihi] in the older one (m and rad, relative to the joint's parent). The agent's yaw
///   in its Q is the URDF's yaw 0 (a disc looks the same at every yaw; the planners start every yaw
///   joint at 0), so the joint's limits are [philo, phihi] less that start yaw, which they must
///   contain; without `limits` the joint is continuous. Only a disc turns: an ssBox or box
///   transXYPhi agent is an error (the planners' turning agent is a disc), as are shapes attached.
/// - A movable whose frame is turned about z (by its Q or its parents') starts turned
///   (MovableObject::yaw, as a YAML `start: [x, y, yaw]`); a tilted frame is an error.
/// - The goal is the frame named `goal`: the rectangle around its shape's footprint. When a `.lgp`
///   file of the same name lies beside the `.g`, its `terminal: "(on PLACE OBJ) (poseEq POSE OBJ)
///   ..."` gives the goals instead (Scene::goals, the first term's object the target): `on`, OBJ's
///   centre in the rectangle around PLACE's footprint; `poseEq`, OBJ's centre within 1 cm (each
///   axis) of POSE's origin, and with a transXYPhi agent also OBJ's yaw within 0.05 rad of POSE's
///   (Scene::goal_yaw; only the first term may then be a poseEq: the target's); with a transXY agent
///   positions only (it cannot turn what it carries). Another predicate, an unknown frame or movable, or two goals for one
///   object are errors naming the `.lgp` line. Nothing else of the `.lgp` is read.
/// - Every other colliding shape is a static obstacle named by its frame (also one with
///   `joint:rigid` but no `object` role, as two walls of SeGMan's wall-easy.g are).
/// - Keys read but without meaning here: color, friction, mass, inertia, nomass, sampleUniform, width,
///   height, focalLength, zRange (cameras). Masses of movables are the scene default (0.5 kg).
/// Frames may share a name (SeGMan's files define camera_gl in the included base file and again), but
/// not a name that a parent, the goal or the target refers to.
/// The scene name is the file name without `.g`, lower-cased, other characters than [a-z0-9_-] as `_`.
#include <filesystem>
#include <string>
#include <vector>

#include "core/scene.h"

namespace regrasp {

/// Loads a rai `.g` world as a scene (mapping in the file comment), validated as a YAML scene is.
/// Throws InputError "<file>:<line>: <frame>.<key>: <what>; <fix>" for anything it cannot map.
[[nodiscard]] Scene load_rai_scene(const std::filesystem::path& file);

namespace rai {

/// Deepest chain of Includes.
inline constexpr int kMaxIncludeDepth = 16;
/// Largest `.g` file read (bytes).
inline constexpr unsigned long long kMaxFileBytes = 16ull << 20;
/// Most top-level items (frames) of one read, the items of its Includes counted as they are read:
/// limits::kMaxObstacles. A 2.5 KB file including a 30,000-frame file 128 times was read for 25 s and
/// 4.4 GB before the scene refused its frames; it now stops within the fourth copy.
inline constexpr std::size_t kMaxItems = 100000;

struct Item;

/// The value of one `.g` item.
struct Value final {
  enum class Kind { kFlag, kNumber, kNumbers, kWord, kText, kGraph };
  Kind kind = Kind::kFlag;
  double number = 0.0;          ///< kNumber
  std::vector<double> numbers;  ///< kNumbers
  std::string text;             ///< kWord (`ssBox`), kText (without its quotes or brackets)
  std::vector<Item> items;      ///< kGraph
};

/// One item: a frame `name (parent) { ... }`, an attribute `key:value` inside one, or a flag.
struct Item final {
  std::string key;     ///< frame name or attribute key
  std::string parent;  ///< the `(parent)` after a frame name, empty if none
  Value value;
  std::filesystem::path file;  ///< the file it was read from
  int line = 0;                ///< 1-based line of its key
};

/// Parses `.g` text; `file` names it in messages and anchors its Includes, which are read and
/// spliced in place (`depth` counts the Includes above). Throws InputError on a syntax error and
/// once the top-level items, Includes spliced, exceed kMaxItems.
[[nodiscard]] std::vector<Item> parse_g(const std::string& text, const std::filesystem::path& file, int depth = 0);
/// Reads and parses a `.g` file. Throws InputError if it is missing, too large or malformed, or holds
/// (with its Includes) more than kMaxItems top-level items.
[[nodiscard]] std::vector<Item> read_g_file(const std::filesystem::path& file, int depth = 0);
/// How a value is written, in words, for messages ("the word 'ssBox'", "a list of 4 numbers").
[[nodiscard]] std::string describe(const Value& v);

}  // namespace rai
}  // namespace regrasp
