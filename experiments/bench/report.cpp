/// \file Tables I and II, the paper numbers file, write_reports() (see report.h).
#include "bench/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/error.h"

namespace regrasp::bench {
namespace {

std::string f(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}
std::string pm(double mean, double sd) { return f("%.2f", mean) + " ± " + f("%.2f", sd); }

bool is_rmp(const std::string& method) { return method.rfind("rmp", 0) == 0; }

/// Groups in report order: the paper's rows first, then the others as they first appear.
std::vector<std::string> group_order(const std::vector<RunResult>& results, const PaperNumbers& paper) {
  std::vector<std::string> seen;
  for (const auto& r : results)
    if (std::find(seen.begin(), seen.end(), r.spec.group) == seen.end()) seen.push_back(r.spec.group);
  std::vector<std::string> out;
  for (const auto& row : paper.rows)
    if (std::find(seen.begin(), seen.end(), row.group) != seen.end()) out.push_back(row.group);
  for (const auto& g : seen)
    if (std::find(out.begin(), out.end(), g) == out.end()) out.push_back(g);
  return out;
}

/// Methods in report order: the paper's, then others as they appear; only those with results.
std::vector<std::string> method_order(const std::vector<RunResult>& results, const PaperNumbers& paper) {
  std::vector<std::string> seen;
  for (const auto& r : results)
    if (std::find(seen.begin(), seen.end(), r.spec.method) == seen.end()) seen.push_back(r.spec.method);
  std::vector<std::string> out;
  for (const auto& [id, label] : paper.methods)
    if (std::find(seen.begin(), seen.end(), id) != seen.end()) out.push_back(id);
  for (const auto& m : seen)
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  return out;
}

std::vector<const RunResult*> select(const std::vector<RunResult>& results, const std::string& group,
                                     const std::string& method) {
  std::vector<const RunResult*> out;
  for (const auto& r : results)
    if (r.spec.group == group && r.spec.method == method) out.push_back(&r);
  return out;
}

int scene_count(const std::vector<RunResult>& results, const std::string& group) {
  std::set<std::string> scenes;
  for (const auto& r : results)
    if (r.spec.group == group) scenes.insert(r.spec.suite + "/" + r.spec.scene);
  return static_cast<int>(scenes.size());
}

std::string header(const std::string& title, const ReportInfo& info) {
  std::ostringstream o;
  o << "# " << title << "\n\n";
  if (!info.command.empty()) o << "Command: `" << info.command << "`";
  if (!info.date.empty()) o << "  \nDate: " << info.date;
  if (!info.commit.empty()) o << "  \nCommit: " << info.commit;
  if (!info.machine.empty()) o << "  \nMachine: " << info.machine;
  o << "  \nTime limit per run: " << f("%g", info.time_limit) << " s; base seed " << info.seed
    << "; bench wall time " << f("%.0f", info.total_s) << " s.\n\n";
  return o.str();
}

/// The Markdown header and separator lines of a table with one column per method.
std::string column_header(const std::string& first, const std::vector<std::string>& methods, const PaperNumbers& paper) {
  std::ostringstream h, sep;
  h << "| " << first << " |";
  sep << "|---|";
  for (const auto& m : methods) {
    h << " " << paper.method_label(m) << " |";
    sep << "---|";
  }
  h << "\n" << sep.str() << "\n";
  return h.str();
}

const nlohmann::json& at(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw InputError(where + ": missing key `" + key + "`");
  return j.at(key);
}

}  // namespace

Stat stat(const std::vector<double>& values) {
  Stat s;
  s.n = static_cast<int>(values.size());
  if (s.n == 0) return s;
  for (double v : values) s.mean += v;
  s.mean /= s.n;
  if (s.n > 1) {
    double ss = 0.0;
    for (double v : values) ss += (v - s.mean) * (v - s.mean);
    s.std = std::sqrt(ss / (s.n - 1));
  }
  return s;
}

std::string PaperNumbers::method_label(const std::string& id) const {
  const size_t plus = id.find('+');  // option sets: the base's label, then the sets as given
  const std::string base = id.substr(0, plus);
  for (const auto& [m, label] : methods)
    if (m == base) return plus == std::string::npos ? label : label + id.substr(plus);
  return id;
}

std::string PaperNumbers::row_label(const std::string& group) const {
  for (const auto& r : rows)
    if (r.group == group) return r.label;
  return group;
}

std::filesystem::path default_paper_numbers() {
#ifdef REGRASP_SOURCE_DIR
  const std::filesystem::path built_in = std::filesystem::path(REGRASP_SOURCE_DIR) / "experiments/paper_numbers.json";
  if (std::filesystem::exists(built_in)) return built_in;
#endif
  return "experiments/paper_numbers.json";
}

PaperNumbers load_paper_numbers(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open; pass --paper experiments/paper_numbers.json");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(file.string() + ": not JSON: " + e.what());
  }
  const std::string w = file.string();
  PaperNumbers p;
  try {
    for (const auto& m : at(j, "methods", w)) p.methods.emplace_back(m.at("id"), m.at("label"));
    for (const auto& r : at(j, "rows", w)) p.rows.push_back({r.at("group"), r.at("label"), r.at("size")});
    for (const auto& [group, methods] : at(j, "table1", w).items())
      for (const auto& [method, v] : methods.items())
        p.table1[group][method] = v.is_null() ? std::nullopt : std::optional<double>(v.get<double>());
    for (const auto& [group, methods] : at(j, "table2", w).items())
      for (const auto& [method, v] : methods.items()) {
        if (v.is_null()) {
          p.table2[group][method] = std::nullopt;
          continue;
        }
        PaperTime t{v.at("mean"), v.at("std"), std::nullopt, std::nullopt};
        if (v.contains("refine_mean")) t.refine_mean = v.at("refine_mean").get<double>();
        if (v.contains("refine_std")) t.refine_std = v.at("refine_std").get<double>();
        p.table2[group][method] = t;
      }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(w + ": malformed entry: " + e.what());
  }
  return p;
}

std::string table1_markdown(const std::vector<RunResult>& results, const PaperNumbers& paper,
                            const ReportInfo& info) {
  const auto groups = group_order(results, paper);
  const auto methods = method_order(results, paper);
  std::ostringstream o;
  o << header("Table I: success rate (%)", info)
    << "Each cell: **ours** (successes/runs) / paper. A run counts as a success only if it was solved AND "
       "validated in the physics replay; timeouts and crashes count as failures. For sets (r1-r4) over the "
       "problems of the set, for single scenes over the runs. Paper: '-' = not solved, 'n/a' = no value in "
       "the paper.\n\n"
    << column_header("Test set (size)", methods, paper);
  for (const auto& g : groups) {
    o << "| " << paper.row_label(g) << " (" << scene_count(results, g) << ") |";
    for (const auto& m : methods) {
      const auto runs = select(results, g, m);
      std::string ours = "—";
      if (!runs.empty()) {
        const auto ok = std::count_if(runs.begin(), runs.end(), [](const RunResult* r) { return r->success(); });
        ours = "**" + f("%.1f", 100.0 * static_cast<double>(ok) / static_cast<double>(runs.size())) + "** (" +
               std::to_string(ok) + "/" + std::to_string(runs.size()) + ")";
      }
      std::string theirs = "n/a";
      const auto row = paper.table1.find(g);
      if (row != paper.table1.end()) {
        const auto cell = row->second.find(m);
        if (cell != row->second.end()) theirs = cell->second ? f("%g", *cell->second) : "-";
      }
      o << " " << ours << " / " << theirs << " |";
    }
    o << "\n";
  }
  return o.str();
}

std::string table2_markdown(const std::vector<RunResult>& results, const PaperNumbers& paper,
                            const ReportInfo& info) {
  const auto methods = method_order(results, paper);
  std::ostringstream o;
  o << header("Table II: run time of successful runs (s)", info)
    << "Mean ± std over the successful runs (solved and validated; their count in parentheses). For RMP "
       "methods the time includes the regrasp map construction; in [brackets] the refinement time, in "
       "{braces} the map construction time (ours only; the paper gives total and refinement). '-' = no "
       "successful run. Paper hardware: i7-11700 @ 2.5 GHz, ESDF on an RTX 3060.\n\n"
    << column_header("Scene", methods, paper);
  for (const auto& g : group_order(results, paper)) {
    const bool is_set = std::any_of(results.begin(), results.end(),
                                    [&](const RunResult& r) { return r.spec.group == g && r.spec.scene != g; });
    if (is_set) continue;  // sets (r1-r4): see fig5.png
    o << "| " << paper.row_label(g) << " (ours) |";
    for (const auto& m : methods) {
      std::vector<double> total, refine, map;
      for (const RunResult* r : select(results, g, m))
        if (r->success()) {
          total.push_back(r->time_s);
          refine.push_back(r->refine_time_s);
          map.push_back(r->map_time_s);
        }
      if (total.empty()) {
        o << " - |";
        continue;
      }
      const Stat t = stat(total);
      o << " " << pm(t.mean, t.std);
      if (is_rmp(m)) {
        const Stat rs = stat(refine), ms = stat(map);
        o << " [" << pm(rs.mean, rs.std) << "] {" << pm(ms.mean, ms.std) << "}";
      }
      o << " (" << t.n << ") |";
    }
    o << "\n| " << paper.row_label(g) << " (paper) |";
    const auto row = paper.table2.find(g);
    for (const auto& m : methods) {
      if (row == paper.table2.end() || !row->second.count(m)) {
        o << " n/a |";
        continue;
      }
      const auto& cell = row->second.at(m);
      if (!cell) {
        o << " - |";
        continue;
      }
      o << " " << pm(cell->mean, cell->std);
      if (cell->refine_mean) o << " [" << pm(*cell->refine_mean, cell->refine_std.value_or(0.0)) << "]";
      o << " |";
    }
    o << "\n";
  }
  return o.str();
}

void write_reports(const std::vector<RunResult>& results, const PaperNumbers& paper, const ReportInfo& info,
                   const std::filesystem::path& dir) {
  const auto write = [&](const char* name, const std::string& text) {
    std::ofstream out(dir / name);
    out << text;
    if (!out) throw InputError((dir / name).string() + ": cannot write");
  };
  write("table1.md", table1_markdown(results, paper, info));
  write("table2.md", table2_markdown(results, paper, info));
  write("ompl.log", ompl_log(results, "regrasp_bench", info));  // one token: OMPL reads the last word
  write_fig5(results, paper, dir / "fig5.png");
  if (has_generality_runs(results)) {
    write("generality.md", generality_markdown(results, paper, info));
    write_time_vs_regrasps(results, paper, dir / "time_vs_regrasps.png");
  }
}

}  // namespace regrasp::bench
