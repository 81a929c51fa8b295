#pragma once
/// \file The benchmark runner: every run is a worker process (`WORKER plan SCENE --method M --seed S
/// --time-limit T -o RUN.json`; Ipopt is not thread-safe, and a crash stays in its process), up to
/// `jobs` at once, each killed (with its process group) when it exceeds time_limit + grace and then
/// recorded as `timeout`. Each finished run is appended to OUT/results.csv at once; runs already in
/// that file are skipped, so an interrupted bench resumes where it stopped.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "bench/results.h"

namespace regrasp::bench {

/// Options of run_all().
struct RunnerOptions final {
  /// Worker executable; empty: this executable (/proc/self/exe). Tests point it at a script.
  std::filesystem::path worker;
  double time_limit = 60.0;  ///< s, passed as --time-limit; > 0
  /// s the parent waits past time_limit before it kills a worker (the worker should stop itself at
  /// time_limit; the replay and writing PLAN.json come after). >= 0.
  double grace = 15.0;
  int jobs = 1;              ///< workers at once, >= 1
  bool replay = true;        ///< false: pass --no-replay (validated is then false for every run)
  std::filesystem::path out; ///< results.csv, runs/ (PLAN.json per run), logs/ (worker output)
  bool progress_bar = false; ///< a redrawn bar with ETA on stderr (tty); else one line per run
  bool quiet = false;        ///< no progress output at all
};

/// What run_all() did.
struct RunSummary final {
  int skipped = 0;       ///< already in results.csv
  int finished = 0;      ///< run now
  int succeeded = 0;     ///< solved and validated among `finished`
  int judged = 0;        ///< runs among `finished` whose plan the search had replayed too
  int judge_differs = 0; ///< among `judged`: the fresh replay's verdict differs from the search's
  bool interrupted = false;  ///< SIGINT/SIGTERM: running workers were killed, their runs not recorded
  double wall_s = 0.0;
};

/// Runs every spec not yet in options.out/results.csv, in order, `jobs` at a time. Throws InputError
/// on bad options (no worker, time_limit <= 0, jobs < 1) before starting anything.
RunSummary run_all(const std::vector<RunSpec>& specs, const RunnerOptions& options);

/// The worker command line of one run (argv without the executable): plan SCENE --method M --seed S
/// --time-limit T -o RUN.json [--no-replay].
[[nodiscard]] std::vector<std::string> worker_args(const RunSpec& spec, const RunnerOptions& options,
                                                   const std::filesystem::path& plan_json);

/// Path of this executable (readlink /proc/self/exe).
[[nodiscard]] std::filesystem::path self_executable();

}  // namespace regrasp::bench
