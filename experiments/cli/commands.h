#pragma once
/// \file Subcommands of the `regrasp` executable. Each add_*_command registers one subcommand on
/// `app`; when it is selected, its callback runs and stores the process exit code in `exit_code`
/// (0 success, 1 ran but did not solve / validate, 2 bad input). Bad input is thrown as InputError
/// and turned into exit code 2 with the message on stderr by main().
#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

#include "core/format.h"
#include "core/plan.h"

namespace regrasp::cli {

void add_info_command(CLI::App& app, int& exit_code);
void add_render_command(CLI::App& app, int& exit_code);
void add_map_command(CLI::App& app, int& exit_code);
void add_plan_command(CLI::App& app, int& exit_code);
void add_replay_command(CLI::App& app, int& exit_code);
void add_mazes_command(CLI::App& app, int& exit_code);
void add_scenes_command(CLI::App& app, int& exit_code);
void add_bench_command(CLI::App& app, int& exit_code);
void add_bench_merge_command(CLI::App& app, int& exit_code);
void add_view_command(CLI::App& app, int& exit_code);

/// The scene a plan names (PlanFile::scene): as given (relative to the current folder), else relative
/// to the plan's folder. Throws InputError naming `plan_path` and the fix (--scene SCENE) otherwise.
[[nodiscard]] std::filesystem::path plan_scene_path(const PlanFile& pf, const std::string& plan_path);

/// Help of --no-grasp-cache (map, plan, bench).
inline constexpr const char* kNoGraspCacheHelp =
    "compute the grasp anchors instead of reading them from SCENE_DIR/.regrasp-cache (same anchors, slower)";

/// Help of --clearance (map, plan, bench).
inline constexpr const char* kClearanceHelp =
    "clearance model: comfort (default: the map and narrow passages keep 4 mm, the optimizer 13 mm where it\n"
    "can) or contact (touching allowed as in rai and SeGMan: the map's object cells 0 mm, its agent samples\n"
    "relaxed by the cell's half diagonal with every finer level checked; the optimizer's margins -0.1 mm, one\n"
    "obstacle row per side so that a corridor as wide as the agent holds; seed paths may cut 4 mm; the\n"
    "replay's 5 mm tolerance as always); `contact` = METHOD+contact";

/// Option checks that CLI11's own miss: CLI::Range lets NaN through (every comparison with NaN is
/// false), and an unsigned option reads "-1" as 2^64 - 1.
/// A finite number in [lo, hi].
inline CLI::Validator finite_range(double lo, double hi) {
  const std::string range = "[" + detail::fmt(lo) + ", " + detail::fmt(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& text) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || v < lo || v > hi)
          return "Value " + text + " is not a finite number in " + range;
        return {};
      },
      "FINITE in " + range);
}
/// A finite number in (0, hi].
inline CLI::Validator positive_finite(double hi) {
  const std::string range = "(0, " + detail::fmt(hi) + "]";
  return CLI::Validator(
      [hi, range](std::string& text) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(text, v) || !std::isfinite(v) || !(v > 0.0) || v > hi)
          return "Value " + text + " is not a finite number in " + range;
        return {};
      },
      "FINITE in " + range);
}
/// An integer >= 0 written in decimal digits (for seeds).
inline CLI::Validator non_negative_integer() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
          return "Value " + text + " is not an integer >= 0";
        return {};
      },
      "INTEGER >= 0");
}

/// A progress log for the generators: each line goes to stderr as "[T s] line" (T seconds since
/// this call), nothing if `quiet`.
[[nodiscard]] std::function<void(const std::string&)> elapsed_log(bool quiet);

}  // namespace regrasp::cli
