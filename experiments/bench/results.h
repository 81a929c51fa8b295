#pragma once
/// \file One benchmark run (spec and result) and the results.csv file (DESIGN.md section 3): one row
/// per finished run, appended as runs finish, so an interrupted bench resumes where it stopped.
#include <cstdint>
#include <filesystem>
#include <set>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace regrasp::bench {

/// What to run: one `regrasp plan` call.
struct RunSpec final {
  std::string suite;        ///< scenes | maze | quick | the --scenes folder name
  std::string group;        ///< row of Table I: the set (r1..r4) for maze problems, else the scene name
  std::string scene;        ///< scene name (file stem)
  std::string scene_file;   ///< path passed to the worker
  std::string method;       ///< rmp | rmpfix | rmpfree | rnd | rndh, optionally with option sets (rmp+paper)
  std::uint64_t seed = 0;
  /// Fewest regrasps of the scene's regrasp map, from its set's MANIFEST; -1 if unknown.
  int min_regrasps = -1;
  /// Identity of a run for resuming: (suite, scene, method, seed).
  [[nodiscard]] std::string key() const;
};

/// The outcome of one run: the PLAN.json summary plus what the parent saw.
struct RunResult final {
  RunSpec spec;
  bool solved = false;
  bool validated = false;    ///< false when not replayed or not valid
  double time_s = 0.0;       ///< total planning time reported by the worker (s); wall time if none
  double map_time_s = 0.0;
  double refine_time_s = 0.0;
  int nlp_solves = 0;
  int regrasps = 0;
  /// solved | not_validated | timeout (the planner's or killed by the parent) | infeasible (the map
  /// has no path) | exhausted (the search gave up) | error | crashed
  /// (killed by a signal or no PLAN.json) | bad_input (worker exit 2) | any other worker status.
  std::string status;
  double wall_s = 0.0;       ///< wall time measured by the parent (s)
  int exit_code = -1;        ///< worker exit code, -1 if killed by a signal
  /// PLAN.json's search_validated: the search's own replay of the returned plan, beside `validated`
  /// (the judge's fresh replay); empty when the search did not replay that plan.
  std::optional<bool> search_validated;
  /// The machine's 1-minute load average (/proc/loadavg) when the run ended, so that a table can say
  /// how busy the machine was (bench runs `--jobs` workers itself); empty where unknown.
  std::optional<double> load_avg;
  /// The judge and the search's replay disagree on this run's plan (they should never).
  [[nodiscard]] bool judge_differs() const { return search_validated && *search_validated != validated; }
  /// Counts in Table I: solved and validated in physics.
  [[nodiscard]] bool success() const { return solved && validated; }
};

/// The results.csv header line (no newline): the contract columns, then wall_s, exit_code,
/// min_regrasps, search_validated (true | false | empty) and load_avg (empty if unknown), appended in
/// that order; files of earlier versions without the last one, two or three read with min_regrasps
/// -1, no search_validated and no load_avg.
[[nodiscard]] std::string csv_header();
/// The 1-minute load average now (/proc/loadavg), empty if it cannot be read.
[[nodiscard]] std::optional<double> machine_load();
/// One CSV line (no newline) of a result. Strings are quoted if they contain ',' or '"'.
[[nodiscard]] std::string csv_row(const RunResult& r);
/// Splits one CSV line (RFC 4180 quoting) into `out`; false if a quote is left open.
[[nodiscard]] bool split_csv_line(const std::string& line, std::vector<std::string>& out);
/// Reads a results.csv. Throws InputError naming the file and line on a malformed row (a truncated
/// last line, as left by a killed bench, is ignored).
[[nodiscard]] std::vector<RunResult> read_results(const std::filesystem::path& file);
/// Appends one row (writing the header first if the file is new or empty) and flushes it to disk.
void append_result(const std::filesystem::path& file, const RunResult& r);
/// Writes `results` as a whole results.csv (header and one row each), replacing `file`.
void write_results(const std::filesystem::path& file, const std::vector<RunResult>& results);
/// Keys of the runs already in a results.csv (empty if the file does not exist).
[[nodiscard]] std::set<std::string> finished_keys(const std::filesystem::path& file);

/// Summary fields of a PLAN.json written by `regrasp plan`. Missing optional fields keep their
/// defaults; throws InputError if the file is missing or not a JSON object.
void read_plan_summary(const std::filesystem::path& plan_json, RunResult& r);

}  // namespace regrasp::bench
