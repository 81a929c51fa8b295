/// \file results.csv reading and writing, PLAN.json summaries (see results.h).
#include "bench/results.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"

namespace regrasp::bench {
namespace {

constexpr const char* kColumns[] = {"suite",         "group",      "scene",  "scene_file", "method",
                                    "seed",          "solved",     "validated", "time_s",  "map_time_s",
                                    "refine_time_s", "nlp_solves", "regrasps", "status",   "wall_s",
                                    "exit_code",     "min_regrasps", "search_validated", "load_avg"};
/// Columns every results.csv has had (up to exit_code).
constexpr int kFirstColumns = 16;
constexpr int kColumnCount = sizeof kColumns / sizeof kColumns[0];

std::string quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}

}  // namespace

bool split_csv_line(const std::string& line, std::vector<std::string>& out) {
  out.clear();
  std::string cur;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return !quoted;
}

std::string RunSpec::key() const { return suite + "|" + scene + "|" + method + "|" + std::to_string(seed); }

std::string csv_header() {
  std::string h;
  for (int i = 0; i < kColumnCount; ++i) {  // not `(i ? "," : "") + std::string(...)`: GCC 12 -Wrestrict false positive
    if (i) h += ',';
    h += kColumns[i];
  }
  return h;
}

std::optional<double> machine_load() {
  std::ifstream in("/proc/loadavg");
  double load = 0.0;
  if (in >> load) return load;
  return std::nullopt;
}

std::string csv_row(const RunResult& r) {
  const RunSpec& s = r.spec;
  std::ostringstream o;
  o << quote(s.suite) << ',' << quote(s.group) << ',' << quote(s.scene) << ',' << quote(s.scene_file) << ','
    << quote(s.method) << ',' << s.seed << ',' << (r.solved ? "true" : "false") << ','
    << (r.validated ? "true" : "false") << ',' << num(r.time_s) << ',' << num(r.map_time_s) << ','
    << num(r.refine_time_s) << ',' << r.nlp_solves << ',' << r.regrasps << ',' << quote(r.status) << ','
    << num(r.wall_s) << ',' << r.exit_code << ',' << s.min_regrasps << ','
    << (r.search_validated ? (*r.search_validated ? "true" : "false") : "") << ','
    << (r.load_avg ? num(*r.load_avg) : "");
  return o.str();
}

std::vector<RunResult> read_results(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open; pass a folder written by `regrasp bench --out`");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::vector<RunResult> out;
  if (lines.empty()) return out;
  std::vector<std::string> f;
  if (!split_csv_line(lines[0], f)) f.clear();  // an open quote: not our header (refused below)
  // Files of earlier versions lack the last columns (load_avg, search_validated, min_regrasps).
  const size_t columns = std::min(f.size(), static_cast<size_t>(kColumnCount));
  if (columns < static_cast<size_t>(kFirstColumns) || f[0] != "suite")
    throw InputError(file.string() + ": line 1: expected the header `" + csv_header() +
                     "`; is this a results.csv of `regrasp bench`?");
  for (size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const std::string where = file.string() + ": line " + std::to_string(i + 1);
    const bool last = i + 1 == lines.size();
    // A bench resumed by a newer version appends rows with more columns than the file's header.
    if (!split_csv_line(lines[i], f) || f.size() < columns || f.size() > static_cast<size_t>(kColumnCount)) {
      if (last) break;  // truncated by an interrupted bench
      throw InputError(where + ": expected " + std::to_string(columns) + " fields, found " +
                       std::to_string(f.size()) + "; remove the line to rerun that run");
    }
    RunResult r;
    try {
      r.spec = {f[0], f[1], f[2], f[3], f[4], std::stoull(f[5])};
      r.solved = f[6] == "true";
      r.validated = f[7] == "true";
      r.time_s = std::stod(f[8]);
      r.map_time_s = std::stod(f[9]);
      r.refine_time_s = std::stod(f[10]);
      r.nlp_solves = std::stoi(f[11]);
      r.regrasps = std::stoi(f[12]);
      r.status = f[13];
      r.wall_s = std::stod(f[14]);
      r.exit_code = std::stoi(f[15]);
      if (f.size() > 16) r.spec.min_regrasps = std::stoi(f[16]);
      if (f.size() > 17 && !f[17].empty()) r.search_validated = f[17] == "true";
      if (f.size() > 18 && !f[18].empty()) r.load_avg = std::stod(f[18]);
    } catch (const std::exception&) {
      if (last) break;
      throw InputError(where + ": a number field does not parse; remove the line to rerun that run");
    }
    out.push_back(r);
  }
  return out;
}

void append_result(const std::filesystem::path& file, const RunResult& r) {
  const bool fresh = !std::filesystem::exists(file) || std::filesystem::file_size(file) == 0;
  const std::string text = (fresh ? csv_header() + "\n" : std::string()) + csv_row(r) + "\n";
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd < 0) throw InputError(file.string() + ": cannot open for appending; check the --out folder");
  const ssize_t n = ::write(fd, text.data(), text.size());  // one write: a row is never split
  ::fsync(fd);
  ::close(fd);
  if (n != static_cast<ssize_t>(text.size())) throw InputError(file.string() + ": short write; disk full?");
}

void write_results(const std::filesystem::path& file, const std::vector<RunResult>& results) {
  std::ofstream out(file, std::ios::trunc);
  out << csv_header() << "\n";
  for (const auto& r : results) out << csv_row(r) << "\n";
  if (!out) throw InputError(file.string() + ": cannot write; check the --out folder");
}

std::set<std::string> finished_keys(const std::filesystem::path& file) {
  std::set<std::string> keys;
  if (!std::filesystem::exists(file)) return keys;
  for (const auto& r : read_results(file)) keys.insert(r.spec.key());
  return keys;
}

void read_plan_summary(const std::filesystem::path& plan_json, RunResult& r) {
  std::ifstream in(plan_json);
  if (!in) throw InputError(plan_json.string() + ": missing (the worker wrote no PLAN.json)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    throw InputError(plan_json.string() + ": not JSON: " + e.what());
  }
  if (!j.is_object()) throw InputError(plan_json.string() + ": expected a JSON object");
  const auto get = [&](const char* key, auto& value) {
    if (j.contains(key) && !j[key].is_null()) {
      try {
        j[key].get_to(value);
      } catch (const std::exception&) {
        throw InputError(plan_json.string() + ": " + key + ": wrong type");
      }
    }
  };
  get("solved", r.solved);
  get("validated", r.validated);
  get("time_s", r.time_s);
  get("map_time_s", r.map_time_s);
  get("refine_time_s", r.refine_time_s);
  get("nlp_solves", r.nlp_solves);
  get("regrasps", r.regrasps);
  get("status", r.status);
  if (j.contains("search_validated") && j["search_validated"].is_boolean())
    r.search_validated = j["search_validated"].get<bool>();
}

}  // namespace regrasp::bench
