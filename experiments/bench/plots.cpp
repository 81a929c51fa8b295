/// \file Fig. 5 (cairo, via viz::Canvas) and the OMPL benchmark log (see report.h).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "bench/report.h"
#include "viz/canvas.h"

namespace regrasp::bench {
namespace {

std::string hostname() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

/// Deterministic jitter in [-1, 1] for the i-th point.
double jitter(int i) { return std::fmod(i * 0.6180339887498949, 1.0) * 2.0 - 1.0; }

/// One coloured disc and label per method along the top of a 24 x 14 plot, from x0.
void draw_legend(viz::Canvas& c, const std::vector<std::string>& methods, const PaperNumbers& paper, double x0,
                 viz::Color ink) {
  double lx = x0;
  for (size_t m = 0; m < methods.size(); ++m) {
    c.fill_disc({lx + 0.15, 12.35}, 0.15, viz::palette(static_cast<int>(m)));
    c.text({lx + 0.45, 12.15}, paper.method_label(methods[m]), ink, 20);
    lx += 3.2;
  }
}

}  // namespace

void write_fig5(const std::vector<RunResult>& results, const PaperNumbers& paper, const std::filesystem::path& file) {
  const std::vector<std::string> sets{"r2", "r3", "r4"};
  std::vector<std::string> methods;
  for (const auto& [id, label] : paper.methods) methods.push_back(id);
  for (const auto& r : results)
    if (std::find(methods.begin(), methods.end(), r.spec.method) == methods.end()) methods.push_back(r.spec.method);
  // Successful times per (set, method).
  std::map<std::pair<int, int>, std::vector<double>> times;
  double lo = 1e300, hi = 0.0;
  for (const auto& r : results) {
    const auto s = std::find(sets.begin(), sets.end(), r.spec.group);
    if (s == sets.end() || !r.success()) continue;
    const int m = static_cast<int>(std::find(methods.begin(), methods.end(), r.spec.method) - methods.begin());
    const double t = std::max(r.time_s, 1e-3);
    times[{static_cast<int>(s - sets.begin()), m}].push_back(t);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  const bool empty = times.empty();
  double d0 = empty ? 0.0 : std::floor(std::log10(lo));
  double d1 = empty ? 3.0 : std::ceil(std::log10(hi));
  if (d1 <= d0) d1 = d0 + 1;

  // Plot in a virtual 24 x 14 world; the plot area is [3, 23] x [2, 11.5].
  const Rect view{{0.0, 0.0}, {24.0, 14.0}};
  viz::Canvas c(view, 1200, file);
  c.fill_rect(view, {1, 1, 1});
  const double x0 = 3.0, x1 = 23.0, y0 = 2.0, y1 = 11.5;
  const auto ymap = [&](double t) { return y0 + (std::log10(t) - d0) / (d1 - d0) * (y1 - y0); };
  const viz::Color ink{0.1, 0.1, 0.1}, grid{0.85, 0.85, 0.85};
  for (int d = static_cast<int>(d0); d <= static_cast<int>(d1); ++d) {
    const double t = std::pow(10.0, d);
    c.line({x0, ymap(t)}, {x1, ymap(t)}, grid, 0.03);
    std::ostringstream label;
    label << (d >= 0 ? std::to_string(static_cast<long long>(std::llround(t))) : std::to_string(t).substr(0, 5)) << " s";
    c.text({0.6, ymap(t) - 0.15}, label.str(), ink, 20);
    for (int k = 2; k <= 9 && d < static_cast<int>(d1); ++k) c.line({x0 - 0.15, ymap(k * t)}, {x0, ymap(k * t)}, ink, 0.02);
  }
  c.stroke_rect({{x0, y0}, {x1, y1}}, ink, 0.04);
  const double group_w = (x1 - x0) / static_cast<double>(sets.size());
  const double slot = group_w / (static_cast<double>(methods.size()) + 1.0);
  int point = 0;
  for (size_t s = 0; s < sets.size(); ++s) {
    const double gx = x0 + s * group_w;
    if (s > 0) c.line({gx, y0}, {gx, y1}, grid, 0.03);
    c.text({gx + 0.4 * group_w, 1.2}, sets[s], ink, 24);
    for (size_t m = 0; m < methods.size(); ++m) {
      const double mx = gx + (m + 1.0) * slot;
      const auto it = times.find({static_cast<int>(s), static_cast<int>(m)});
      if (it == times.end()) continue;
      for (double t : it->second) c.fill_disc({mx + 0.28 * slot * jitter(point++), ymap(t)}, 0.09, viz::palette(static_cast<int>(m)));
      std::vector<double> v = it->second;
      std::sort(v.begin(), v.end());
      const double median = v[v.size() / 2];
      c.line({mx - 0.35 * slot, ymap(median)}, {mx + 0.35 * slot, ymap(median)}, ink, 0.05);
    }
  }
  // Legend and title.
  c.text({x0, 13.2}, "Fig. 5: solution times of successful runs (solved and validated) on r2, r3, r4 (log scale; bar = median)",
         ink, 20);
  draw_legend(c, methods, paper, x0, ink);
  if (empty) c.text({x0 + 5.0, 0.5 * (y0 + y1)}, "no successful runs on r2, r3, r4 in these results", ink, 24);
  c.save();
}

void write_time_vs_regrasps(const std::vector<RunResult>& results, const PaperNumbers& paper,
                            const std::filesystem::path& file) {
  const auto methods = methods_of(results);
  int x_max = 1;
  double lo = 1e300, hi = 0.0;
  for (const auto& r : results) {
    if (r.spec.min_regrasps < 0 || !r.success()) continue;
    x_max = std::max(x_max, r.spec.min_regrasps);
    lo = std::min(lo, std::max(r.time_s, 1e-2));
    hi = std::max(hi, r.time_s);
  }
  const bool empty = hi <= 0.0;
  const double d0 = empty ? -1.0 : std::floor(std::log10(lo)), d1 = empty ? 2.0 : std::max(d0 + 1, std::ceil(std::log10(hi)));
  x_max = static_cast<int>(std::ceil(x_max / 5.0)) * 5;
  // A virtual 24 x 14 world; the plot area is [3, 23] x [2, 11.5].
  const Rect view{{0.0, 0.0}, {24.0, 14.0}};
  viz::Canvas c(view, 1200, file);
  c.fill_rect(view, {1, 1, 1});
  const double x0 = 3.0, x1 = 23.0, y0 = 2.0, y1 = 11.5;
  const auto xmap = [&](double k) { return x0 + k / x_max * (x1 - x0); };
  const auto ymap = [&](double t) { return y0 + (std::log10(std::max(t, 1e-2)) - d0) / (d1 - d0) * (y1 - y0); };
  const viz::Color ink{0.1, 0.1, 0.1}, grid{0.85, 0.85, 0.85};
  for (int d = static_cast<int>(d0); d <= static_cast<int>(d1); ++d) {
    const double t = std::pow(10.0, d);
    c.line({x0, ymap(t)}, {x1, ymap(t)}, grid, 0.03);
    c.text({0.6, ymap(t) - 0.15}, (d >= 0 ? std::to_string(static_cast<long long>(std::llround(t))) : std::to_string(t).substr(0, 2 - d)) + " s",
           ink, 20);
  }
  for (int k = 0; k <= x_max; k += 5) {
    c.line({xmap(k), y0}, {xmap(k), y0 - 0.15}, ink, 0.03);
    c.text({xmap(k) - 0.2, y0 - 0.7}, std::to_string(k), ink, 20);
  }
  c.text({0.5 * (x0 + x1) - 3.0, 0.3}, "min_regrasps of the problem (regrasp map)", ink, 20);
  c.stroke_rect({{x0, y0}, {x1, y1}}, ink, 0.04);
  int point = 0;
  for (size_t m = 0; m < methods.size(); ++m) {
    const viz::Color col = viz::palette(static_cast<int>(m));
    for (const auto& r : results) {
      if (r.spec.method != methods[m] || r.spec.min_regrasps < 0 || !r.success()) continue;
      const double jit = 0.5 * jitter(point++);
      c.fill_disc({xmap(r.spec.min_regrasps + 0.3 * jit), ymap(r.time_s)}, 0.07, col);
    }
    std::vector<Vec2> curve;  // median per bin, at the bin's mean min_regrasps
    for (const RegraspBin& b : regrasp_bins()) {
      std::vector<double> t, k;
      for (const auto& r : results)
        if (r.spec.method == methods[m] && r.success() && r.spec.min_regrasps >= b.lo && r.spec.min_regrasps <= b.hi) {
          t.push_back(r.time_s);
          k.push_back(r.spec.min_regrasps);
        }
      if (t.empty()) continue;
      double mean_k = 0.0;
      for (double v : k) mean_k += v / static_cast<double>(k.size());
      curve.push_back({xmap(mean_k), ymap(median(t))});
    }
    if (curve.size() >= 2) c.polyline(curve, col, 0.08);
    for (const auto& p : curve) c.stroke_disc(p, 0.14, ink, 0.03);
  }
  c.text({x0, 13.2}, "Time of successful runs (solved and validated) against the fewest regrasps; line = median per bin",
         ink, 20);
  draw_legend(c, methods, paper, x0, ink);
  if (empty) c.text({x0 + 5.0, 0.5 * (y0 + y1)}, "no successful runs with a known min_regrasps", ink, 24);
  c.save();
}

std::string ompl_log(const std::vector<RunResult>& results, const std::string& experiment, const ReportInfo& info) {
  std::vector<std::string> statuses;
  for (const auto& r : results)
    if (std::find(statuses.begin(), statuses.end(), r.status) == statuses.end()) statuses.push_back(r.status);
  std::sort(statuses.begin(), statuses.end());
  std::vector<std::pair<std::string, std::string>> planners;  // (method, group)
  for (const auto& r : results)
    if (std::find(planners.begin(), planners.end(), std::pair{r.spec.method, r.spec.group}) == planners.end())
      planners.emplace_back(r.spec.method, r.spec.group);
  std::sort(planners.begin(), planners.end());  // independent of the order runs finished in
  std::ostringstream o;
  o << "regrasp version 0.1.0\n"
    << "Experiment " << experiment << "\n"
    << "Running on " << hostname() << "\n"
    << "Starting at " << info.date << "\n"
    << "<<<|\n" << "command: " << info.command << "\n"
    << "each run: regrasp plan SCENE --method M --seed S --time-limit T (own process), replayed in Bullet\n"
    << "planner configurations are METHOD.GROUP (GROUP: scene name, or maze set r1..r4)\n" << "|>>>\n"
    << "<<<|\n" << cpu_model() << "\n" << "|>>>\n"
    << info.seed << " is the random seed\n"
    << info.time_limit << " seconds per run\n"
    << "0 MB per run\n"
    << info.total_s << " seconds spent to collect the data\n"
    << "1 enum type\nstatus";
  for (const auto& s : statuses) o << "|" << s;
  o << "\n" << planners.size() << " planners\n";
  for (const auto& [method, group] : planners) {
    std::vector<const RunResult*> runs;
    for (const auto& r : results)
      if (r.spec.method == method && r.spec.group == group) runs.push_back(&r);
    o << method << "." << group << "\n"
      << "2 common properties\nmethod = " << method << "\ngroup = " << group << "\n"
      << "10 properties for each run\n"
      << "time REAL\nsolved BOOLEAN\ncorrect solution BOOLEAN\nmap time REAL\nrefinement time REAL\n"
      << "nlp solves INTEGER\nregrasps INTEGER\nseed INTEGER\nwall time REAL\nstatus ENUM\n"
      << runs.size() << " runs\n";
    for (const RunResult* r : runs) {
      const auto status = std::find(statuses.begin(), statuses.end(), r->status) - statuses.begin();
      o << r->time_s << "; " << r->solved << "; " << r->validated << "; " << r->map_time_s << "; "
        << r->refine_time_s << "; " << r->nlp_solves << "; " << r->regrasps << "; " << r->spec.seed << "; "
        << r->wall_s << "; " << status << "; \n";
    }
    o << ".\n";
  }
  return o.str();
}

}  // namespace regrasp::bench
