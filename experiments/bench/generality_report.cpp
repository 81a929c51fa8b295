/// \file The generality report (issue 12): success, time and plan length per scene family, and the
/// time against the fewest regrasps and against the scene area (see report.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include "bench/report.h"
#include "core/scene.h"

namespace regrasp::bench {
namespace {

std::string fixed(double v, int digits) {
  if (std::isnan(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

}  // namespace

const std::vector<double>& area_bins() {
  static const std::vector<double> edges{0.0, 10.0, 25.0, 50.0, 100.0, 200.0, 400.0, 800.0,
                                         std::numeric_limits<double>::infinity()};
  return edges;
}

double scene_area(const std::filesystem::path& file) {
  try {
    const Scene scene = load_scene(file);
    return scene.bounds.size().x() * scene.bounds.size().y();
  } catch (const std::exception&) {
    return std::nan("");
  }
}

const std::vector<RegraspBin>& regrasp_bins() {
  static const std::vector<RegraspBin> bins{{0, 0},   {1, 2},   {3, 5},   {6, 10},   {11, 15},
                                            {16, 20}, {21, 25}, {26, 30}, {31, 1000}};
  return bins;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<std::string> methods_of(const std::vector<RunResult>& results) {
  std::vector<std::string> out;
  for (const auto& r : results)
    if (std::find(out.begin(), out.end(), r.spec.method) == out.end()) out.push_back(r.spec.method);
  return out;
}

bool has_generality_runs(const std::vector<RunResult>& results) {
  return std::any_of(results.begin(), results.end(), [](const RunResult& r) { return r.spec.min_regrasps >= 0; });
}

std::string generality_markdown(const std::vector<RunResult>& results, const PaperNumbers& paper,
                                const ReportInfo& info) {
  std::vector<std::string> families;
  for (const auto& r : results)
    if (r.spec.min_regrasps >= 0 && std::find(families.begin(), families.end(), r.spec.group) == families.end())
      families.push_back(r.spec.group);
  const auto methods = methods_of(results);
  struct Cell {
    int runs = 0, ok = 0, short_plans = 0;  // short: regrasps <= min_regrasps + 2
    std::vector<double> times;
    std::map<int, int> extra;               // regrasps - min_regrasps of successful runs
    std::map<std::string, int> statuses;    // of the other runs
  };
  std::map<std::pair<std::string, std::string>, Cell> cells;  // (family or "all", method)
  for (const auto& r : results) {
    if (r.spec.min_regrasps < 0) continue;
    for (const std::string& row : {r.spec.group, std::string("all")}) {
      Cell& c = cells[{row, r.spec.method}];
      ++c.runs;
      if (r.success()) {
        ++c.ok;
        c.times.push_back(r.time_s);
        const int extra = r.regrasps - r.spec.min_regrasps;
        ++c.extra[std::min(extra, 3)];
        if (extra <= 2) ++c.short_plans;
      } else {
        ++c.statuses[r.validated || !r.solved ? r.status : "not_validated"];
      }
    }
  }
  families.push_back("all");
  std::ostringstream md;
  const auto header = [&] {
    md << "| Family |";
    for (const auto& m : methods) md << ' ' << paper.method_label(m) << " |";
    md << "\n|---|";
    for (size_t i = 0; i < methods.size(); ++i) md << "---|";
    md << '\n';
  };
  md << "# Generality: success per scene family\n\n"
     << "Command: `" << info.command << "` (" << info.date << ", " << fixed(info.time_limit, 0)
     << " s per run, seed " << info.seed << ")" << (info.commit.empty() ? "" : "; commit " + info.commit)
     << (info.machine.empty() ? "" : "; " + info.machine) << ". A success is a plan solved **and** validated in the physics replay.\n"
     << "min_regrasps is the fewest regrasps of the problem's regrasp map (its MANIFEST); the map does not model "
        "the agent's walk round the resting object, so it can be below the true minimum.\n\n"
     << "**Success (%)**, successes/runs, and the median time of successful runs (s)\n\n";
  header();
  for (const auto& f : families) {
    md << "| " << (f == "all" ? "**all**" : f) << " |";
    for (const auto& m : methods) {
      const Cell& c = cells[{f, m}];
      if (c.runs == 0) {
        md << " - |";
        continue;
      }
      md << ' ' << fixed(100.0 * c.ok / c.runs, 1) << " (" << c.ok << '/' << c.runs << "), "
         << fixed(median(c.times), 2) << " s |";
    }
    md << '\n';
  }
  md << "\n**Plan length**: successful runs by regrasps - min_regrasps (0 / 1 / 2 / 3 or more), and the share of "
        "all runs solved with at most min_regrasps + 2 regrasps\n\n";
  header();
  for (const auto& f : families) {
    md << "| " << (f == "all" ? "**all**" : f) << " |";
    for (const auto& m : methods) {
      Cell& c = cells[{f, m}];
      if (c.runs == 0) {
        md << " - |";
        continue;
      }
      md << ' ' << c.extra[0] << " / " << c.extra[1] << " / " << c.extra[2] << " / " << c.extra[3] << "; "
         << fixed(100.0 * c.short_plans / c.runs, 1) << " % |";
    }
    md << '\n';
  }
  md << "\n**Other outcomes** (runs that did not succeed, by status)\n\n";
  for (const auto& m : methods) {
    const Cell& c = cells[{"all", m}];
    md << "- " << paper.method_label(m) << ":";
    if (c.statuses.empty()) md << " none";
    for (const auto& [status, n] : c.statuses) md << ' ' << status << ' ' << n;
    md << '\n';
  }
  // Median time per bin of a per-run value (runs whose value is unknown, NaN, left out).
  const auto binned = [&](const std::string& title, const std::string& key, const std::vector<std::string>& labels,
                          const std::function<int(const RunResult&)>& bin_of) {
    md << "\n**Median time of successful runs (s) against " << title << "** (runs in brackets)\n\n| " << key << " |";
    for (const auto& m : methods) md << ' ' << paper.method_label(m) << " |";
    md << "\n|---|";
    for (size_t i = 0; i < methods.size(); ++i) md << "---|";
    md << '\n';
    for (size_t b = 0; b < labels.size(); ++b) {
      md << "| " << labels[b] << " |";
      for (const auto& m : methods) {
        std::vector<double> t;
        int runs = 0;
        for (const auto& r : results)
          if (r.spec.method == m && r.spec.min_regrasps >= 0 && bin_of(r) == static_cast<int>(b)) {
            ++runs;
            if (r.success()) t.push_back(r.time_s);
          }
        md << ' ' << (runs == 0 ? "-" : fixed(median(t), 2) + " (" + std::to_string(t.size()) + "/" + std::to_string(runs) + ")")
           << " |";
      }
      md << '\n';
    }
  };
  std::vector<std::string> regrasp_labels;
  for (const RegraspBin& b : regrasp_bins()) {
    std::string label = std::to_string(b.lo);
    if (b.hi >= 1000) label += '+';
    else if (b.hi != b.lo) label.append("-").append(std::to_string(b.hi));
    regrasp_labels.push_back(std::move(label));
  }
  binned("min_regrasps", "min_regrasps", regrasp_labels, [](const RunResult& r) {
    const auto& bins = regrasp_bins();
    for (size_t b = 0; b < bins.size(); ++b)
      if (r.spec.min_regrasps >= bins[b].lo && r.spec.min_regrasps <= bins[b].hi) return static_cast<int>(b);
    return -1;
  });
  std::map<std::string, double> areas;  // per scene file, read once
  for (const auto& r : results)
    if (r.spec.min_regrasps >= 0 && !areas.count(r.spec.scene_file)) areas[r.spec.scene_file] = scene_area(r.spec.scene_file);
  std::vector<std::string> area_labels;
  const auto& edges = area_bins();
  for (size_t b = 0; b + 1 < edges.size(); ++b)
    area_labels.push_back(std::isinf(edges[b + 1]) ? fixed(edges[b], 0) + "+" : fixed(edges[b], 0) + "-" + fixed(edges[b + 1], 0));
  binned("the scene area (m², its bounds; files that cannot be read are left out)", "area (m²)", area_labels,
         [&](const RunResult& r) {
           const double a = areas[r.spec.scene_file];
           for (size_t b = 0; b + 1 < edges.size(); ++b)
             if (a >= edges[b] && a < edges[b + 1]) return static_cast<int>(b);
           return -1;
         });
  return md.str();
}

}  // namespace regrasp::bench
