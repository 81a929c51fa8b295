#pragma once
/// \file The paper's Tables I and II beside ours (Markdown), Fig. 5 (PNG) and the OMPL benchmark log,
/// all computed from results.csv rows. The paper's numbers are data: experiments/paper_numbers.json.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bench/results.h"

namespace regrasp::bench {

/// Mean and sample standard deviation (0 for fewer than 2 values).
struct Stat final {
  double mean = 0.0;
  double std = 0.0;
  int n = 0;
};
[[nodiscard]] Stat stat(const std::vector<double>& values);

/// A paper Table II entry (s).
struct PaperTime final {
  double mean = 0.0;
  double std = 0.0;
  std::optional<double> refine_mean;  ///< RMP methods only
  std::optional<double> refine_std;
};

/// experiments/paper_numbers.json.
struct PaperNumbers final {
  struct Row {
    std::string group;  ///< scene name or set (r1..r4)
    std::string label;  ///< as printed in the paper
    int size = 1;
  };
  std::vector<std::pair<std::string, std::string>> methods;  ///< (id, label), in the paper's order
  std::vector<Row> rows;                                      ///< in the paper's order
  /// table1[group][method]: success (%); present with no value where the paper prints '-'.
  std::map<std::string, std::map<std::string, std::optional<double>>> table1;
  /// table2[group][method]; present with no value where the paper prints '-'.
  std::map<std::string, std::map<std::string, std::optional<PaperTime>>> table2;
  /// The paper's label of a method (RMP for rmp; RMP+paper for rmp+paper), else the id.
  [[nodiscard]] std::string method_label(const std::string& id) const;
  [[nodiscard]] std::string row_label(const std::string& group) const;
};

/// Loads the paper numbers. Throws InputError naming the file and key on malformed content.
[[nodiscard]] PaperNumbers load_paper_numbers(const std::filesystem::path& file);
/// experiments/paper_numbers.json of the source tree (compiled-in path), or next to the working dir.
[[nodiscard]] std::filesystem::path default_paper_numbers();

/// Settings printed in the tables' and log's headers.
struct ReportInfo final {
  std::string command;      ///< the bench command line
  std::string date;         ///< ISO date of the report
  double time_limit = 0.0;  ///< s per run
  std::uint64_t seed = 0;
  double total_s = 0.0;     ///< wall time of the bench (s)
  std::string commit;       ///< git commit of the build (`git describe --dirty`), empty if unknown
  std::string machine;      ///< cores, CPU model and memory of the machine that ran it, empty if unknown
};

/// Table I: success rate (%) per row (scene or set) and method, ours / paper; a run counts only if
/// solved and validated in physics. Rows in the paper's order, then other groups as they appear.
[[nodiscard]] std::string table1_markdown(const std::vector<RunResult>& results, const PaperNumbers& paper,
                                          const ReportInfo& info);
/// Table II: mean +- std of the total time over successful runs, [refinement time] and {map time} for
/// RMP methods, one row ours and one row paper per single-scene group.
[[nodiscard]] std::string table2_markdown(const std::vector<RunResult>& results, const PaperNumbers& paper,
                                          const ReportInfo& info);
/// Fig. 5: times of successful runs on r2, r3, r4 per method, log-scale y, as PNG (or SVG).
void write_fig5(const std::vector<RunResult>& results, const PaperNumbers& paper, const std::filesystem::path& file);
/// OMPL benchmark log (ompl_benchmark_statistics.py / Planner Arena): one experiment, one planner
/// configuration per (method, group) named "method.group", typed run properties.
[[nodiscard]] std::string ompl_log(const std::vector<RunResult>& results, const std::string& experiment,
                                   const ReportInfo& info);

/// A bin of min_regrasps, [lo, hi] inclusive; regrasp_bins(): 0, 1-2, 3-5, 6-10, ..., 26-30, 31+.
struct RegraspBin final {
  int lo = 0;
  int hi = 0;
};
[[nodiscard]] const std::vector<RegraspBin>& regrasp_bins();
/// Edges of the scene-area bins (m²): 0, 10, 25, 50, 100, 200, 400, 800, inf; bin b is [e_b, e_b+1).
[[nodiscard]] const std::vector<double>& area_bins();
/// Area of a scene's bounds (m²) read from its file; NaN if the file cannot be loaded.
[[nodiscard]] double scene_area(const std::filesystem::path& file);
/// Median of v (NaN if empty).
[[nodiscard]] double median(std::vector<double> v);
/// The methods of `results` in the order they first appear.
[[nodiscard]] std::vector<std::string> methods_of(const std::vector<RunResult>& results);

/// True iff some run knows its problem's min_regrasps (a generality suite).
[[nodiscard]] bool has_generality_runs(const std::vector<RunResult>& results);
/// The generality report over runs with min_regrasps >= 0: per family (group) and method the success
/// rate and median time, the plan length as regrasps - min_regrasps, the other outcomes, and the
/// median time against min_regrasps and against the scene area (scene_area() of each run's file).
[[nodiscard]] std::string generality_markdown(const std::vector<RunResult>& results, const PaperNumbers& paper,
                                              const ReportInfo& info);
/// Times of successful runs against min_regrasps, one colour per method, log-scale y, with the
/// median per bin of min_regrasps as a line; PNG (or SVG).
void write_time_vs_regrasps(const std::vector<RunResult>& results, const PaperNumbers& paper,
                            const std::filesystem::path& file);

/// Writes table1.md, table2.md, fig5.png and ompl.log into `dir`; for generality runs also
/// generality.md and time_vs_regrasps.png.
void write_reports(const std::vector<RunResult>& results, const PaperNumbers& paper, const ReportInfo& info,
                   const std::filesystem::path& dir);

}  // namespace regrasp::bench
