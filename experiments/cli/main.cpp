// The `regrasp` command: planning with regrasp maps, physics replay, and the paper's experiments.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "cli/commands.h"
#include "core/error.h"
#include "regrasp_build_info.h"

int main(int argc, char** argv) {
  CLI::App app{
      "regrasp: sequential manipulation planning with regrasp maps (Levit & Toussaint), validated in\n"
      "Bullet physics. Exit codes: 0 success, 1 ran but did not solve or validate, 2 bad input.\n"
      "Run `regrasp COMMAND --help` for each command."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "regrasp " REGRASP_VERSION " (commit " REGRASP_COMMIT ")");
  int exit_code = 0;
  regrasp::cli::add_info_command(app, exit_code);
  regrasp::cli::add_render_command(app, exit_code);
  regrasp::cli::add_map_command(app, exit_code);
  regrasp::cli::add_plan_command(app, exit_code);
  regrasp::cli::add_replay_command(app, exit_code);
  regrasp::cli::add_mazes_command(app, exit_code);
  regrasp::cli::add_scenes_command(app, exit_code);
  regrasp::cli::add_bench_command(app, exit_code);
  regrasp::cli::add_bench_merge_command(app, exit_code);
  regrasp::cli::add_view_command(app, exit_code);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const regrasp::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const regrasp::TimeLimitReached& e) {
    std::cerr << "time limit: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 3;
  }
  return exit_code;
}
