#pragma once
/// \file Subcommands of the `regrasp` executable. Each add_*_command registers one subcommand on
/// `app`; when it is selected, its callback runs and stores the process exit code in `exit_code`
/// (0 success, 1 ran but did not solve / validate, 2 bad input). Bad input is thrown as InputError
/// and turned into exit code 2 with the message on stderr by main().
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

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

/// A progress log for the generators: each line goes to stderr as "[T s] line" (T seconds since
/// this call), nothing if `quiet`.
[[nodiscard]] std::function<void(const std::string&)> elapsed_log(bool quiet);

}  // namespace regrasp::cli
