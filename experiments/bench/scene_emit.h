#pragma once
/// \file Writing generated scene files (DESIGN.md section 2) with yaml-cpp's emitter, for every
/// generator of `regrasp mazes` and `regrasp scenes`. Numbers go in as fixed-decimal text (num()), so
/// that a file is the same on every machine and diffs stay small; the emitter does the YAML (keys,
/// flow and block style, comments), so no generator concatenates YAML by hand.
#include <yaml-cpp/yaml.h>

#include <array>
#include <initializer_list>
#include <string>
#include <vector>

namespace regrasp::bench::emit {

/// `v` with `decimals` (0-9) fixed decimals, as printf's "%.Nf" ("-0.125").
[[nodiscard]] std::string num(double v, int decimals = 3);

/// A flow sequence of numbers already written as text: `[0.250, 0.250, 0.4]`.
struct Seq final {
  std::vector<std::string> items;
};
/// The numbers `v`, each with `decimals`.
[[nodiscard]] Seq nums(std::initializer_list<double> v, int decimals = 3);
YAML::Emitter& operator<<(YAML::Emitter& e, const Seq& s);

/// `{box: [sx, sy, sz]}` with 3 decimals (flow map).
void box(YAML::Emitter& e, double sx, double sy, double sz);
/// `{box: [sx, sy, SZ]}`: sx, sy with 3 decimals, the height as written (e.g. "0.4").
void box(YAML::Emitter& e, double sx, double sy, const std::string& sz);

/// What every generated scene file starts with.
struct Head final {
  std::string comment;  ///< the generator's comment lines (without "# "), may be empty
  std::string more;     ///< further comment lines after it (family, seed, labels, layout), may be empty
  std::string name;
  std::array<double, 4> bounds{};  ///< [xmin, ymin, xmax, ymax] (m)
  std::string robot;               ///< the URDF path as the file names it
  std::array<double, 2> agent_start{};
};
/// Starts a scene document on `e`: the comment lines of `h` as `# ` comments, then the top-level block
/// map with name, bounds, robot and agent_start (3 decimals). A comment after a value is set off by
/// 3 spaces.
void begin_scene(YAML::Emitter& e, const Head& h);
/// One wall `{shape: {box: [sx, sy, SZ]}, pose: [cx, cy]}` (3 decimals, the height as written) as an
/// item of the open obstacles sequence.
void wall(YAML::Emitter& e, double sx, double sy, const std::string& sz, double cx, double cy);
/// Ends the document begun by begin_scene() and returns its text, with a final newline. Throws
/// std::logic_error if the emitter reports an error (a generator bug, never the user's input).
[[nodiscard]] std::string end_scene(YAML::Emitter& e);

}  // namespace regrasp::bench::emit
