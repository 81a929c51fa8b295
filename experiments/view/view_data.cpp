#include "view/view_data.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include <zlib.h>

#include "bench/results.h"
#include "core/error.h"
#include "nlp/lgp.h"

namespace regrasp::view {
namespace {

using nlohmann::json;

json xy(const Vec2& p) { return json::array({p.x(), p.y()}); }
json rect(const Rect& r) { return json::array({r.lo.x(), r.lo.y(), r.hi.x(), r.hi.y()}); }

/// Polygons and discs of a footprint: {polygons: [[[x, y], ...], ...], discs: [[x, y, r], ...]}.
json footprint_data(const Footprint& f) {
  json polygons = json::array();
  for (const auto& poly : f.polygons) {
    json pts = json::array();
    for (const Vec2& p : poly) pts.push_back(xy(p));
    polygons.push_back(std::move(pts));
  }
  json discs = json::array();
  for (const auto& [c, r] : f.discs) discs.push_back({c.x(), c.y(), r});
  return {{"polygons", std::move(polygons)}, {"discs", std::move(discs)}};
}

json movable_data(const MovableObject& m, bool target) {
  return {{"name", m.name}, {"target", target}, {"start", xy(m.start)},
          {"shape", footprint_data(footprint(m.shape, Pose2{}))}};
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned n = static_cast<unsigned>(bytes[i]) << 16 |
                       (i + 1 < bytes.size() ? static_cast<unsigned>(bytes[i + 1]) << 8 : 0u) |
                       (i + 2 < bytes.size() ? static_cast<unsigned>(bytes[i + 2]) : 0u);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
}

/// Bytes deflated (zlib format) and base64-encoded: what the page inflates with DecompressionStream.
std::string packed(const void* data, size_t size) {
  uLongf out_size = compressBound(static_cast<uLong>(size));
  std::vector<std::uint8_t> out(out_size);
  if (compress2(out.data(), &out_size, static_cast<const Bytef*>(data), static_cast<uLong>(size), 6) != Z_OK)
    throw std::runtime_error("view: zlib compress2 failed");
  out.resize(out_size);
  return base64(out);
}
template <typename T>
json packed_array(const std::vector<T>& v, const char* type) {
  return {{"type", type}, {"length", v.size()}, {"deflated_base64", packed(v.data(), v.size() * sizeof(T))}};
}

double round_to(double v, double step) { return std::round(v / step) * step; }

/// A CSV field as JSON: true/false, a number when it reads as one whole, else the text.
json csv_value(const std::string& s) {
  if (s == "true") return true;
  if (s == "false") return false;
  if (s.empty()) return nullptr;
  try {
    size_t used = 0;
    const double v = std::stod(s, &used);
    if (used == s.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  return s;
}

}  // namespace

json scene_data(const Scene& scene) {
  json obstacles = json::array();
  for (const Obstacle& o : scene.obstacles) {
    if (!o.movable.empty()) continue;  // drawn as the movable it stands for
    obstacles.push_back({{"name", o.name}, {"shape", footprint_data(footprint(o.shape, o.pose))}});
  }
  json movables = json::array({movable_data(scene.object, true)});
  for (const MovableObject& m : scene.movables) movables.push_back(movable_data(m, false));
  json out = {{"name", scene.name},
              {"file", scene.file.string()},
              {"bounds", rect(scene.bounds)},
              {"goal", rect(scene.goal)},
              {"agent_radius", scene.agent.radius},
              {"agent_start", xy(scene.agent_start)},
              {"obstacles", std::move(obstacles)},
              {"movables", std::move(movables)}};
  // An agent that is not one disc (AgentModel::body): its footprint in its own frame, drawn turned.
  if (!scene.agent.round()) out["agent_shape"] = footprint_data(footprint(*scene.agent.body, Pose2{}));
  return out;
}

json map_data(const RegraspPlans& plans) {
  const RegraspMap& m = plans.map;
  const int k = m.grasps();
  std::vector<std::uint8_t> phi(m.counts.size());  // 0..255 for phi 0..1
  for (size_t i = 0; i < m.counts.size(); ++i)
    phi[i] = static_cast<std::uint8_t>(std::lround(255.0 * std::min(1.0, m.counts[i] / static_cast<double>(m.samples))));
  json anchors = json::array();
  for (const Vec2& a : m.anchors) anchors.push_back(xy(a));
  std::vector<std::uint32_t> signatures;  // per area: low and high 32 bits
  std::vector<std::uint8_t> goal;
  for (const MapArea& a : m.areas) {
    signatures.push_back(static_cast<std::uint32_t>(a.signature & 0xffffffffu));
    signatures.push_back(static_cast<std::uint32_t>(a.signature >> 32));
    goal.push_back(a.goal ? 1 : 0);
  }
  json path = json::array();
  for (const int n : plans.path) {
    const MapNode& node = m.nodes[static_cast<size_t>(n)];
    path.push_back({node.area, node.grasp});
  }
  static_assert(sizeof(int) == 4, "cell_area is sent as Int32Array");
  return {{"origin", xy(m.grid.origin)},
          {"voxel", m.grid.voxel},
          {"nx", m.grid.nx},
          {"ny", m.grid.ny},
          {"grasps", k},
          {"alpha", m.alpha},
          {"areas", m.areas.size()},
          {"cell_area", packed_array(m.cell_area, "int32")},
          {"phi", packed_array(phi, "uint8")},
          {"area_signature", packed_array(signatures, "uint32")},
          {"area_goal", packed_array(goal, "uint8")},
          {"anchors", std::move(anchors)},
          {"start_area", m.start_area},
          {"min_regrasps", plans.min_regrasps},
          {"path", std::move(path)}};
}

json plan_data(const PlanFile& file) {
  json j = to_json(file);
  j.erase("attempts");  // the page holds them once, beside the plan (views.h plan_view)
  return j;
}

json replay_data(const std::vector<sim::FrameState>& frames, const sim::Verdict& verdict) {
  json rows = json::array();
  json tracking = json::array();
  // The bodies' yaws follow their positions only where one turned (a yaw agent's plan).
  const bool turned = std::any_of(frames.begin(), frames.end(), [](const sim::FrameState& f) {
    return std::abs(f.object.yaw) > 1e-3 ||
           std::any_of(f.movables.begin(), f.movables.end(), [](const Pose2& m) { return std::abs(m.yaw) > 1e-3; });
  });
  for (const sim::FrameState& f : frames) {
    json row = {round_to(f.plan_time_s, 1e-4), round_to(f.sim_time_s, 1e-4), f.phase,
                round_to(f.p_WA.x(), 1e-5), round_to(f.p_WA.y(), 1e-5),
                round_to(f.target.x(), 1e-5), round_to(f.target.y(), 1e-5),
                round_to(f.object.x, 1e-5), round_to(f.object.y, 1e-5)};
    for (const Pose2& m : f.movables) {
      row.push_back(round_to(m.x, 1e-5));
      row.push_back(round_to(m.y, 1e-5));
    }
    if (turned) {
      row.push_back(round_to(f.object.yaw, 1e-5));
      for (const Pose2& m : f.movables) row.push_back(round_to(m.yaw, 1e-5));
    }
    rows.push_back(std::move(row));
    tracking.push_back(round_to((f.p_WA - f.target).norm(), 1e-6));
  }
  json out = {{"columns", turned ? "plan_t, sim_t, phase, agent x, y, planned x, y, object x, y, movables x, y ..., "
                                   "object yaw, movables yaw ..."
                                 : "plan_t, sim_t, phase, agent x, y, planned x, y, object x, y, movables x, y ..."},
              {"frames", std::move(rows)},
              {"tracking_error_m", std::move(tracking)},
              {"verdict", sim::to_json(verdict)}};
  // The agent's simulated yaw per frame, where it turned (a box agent's turn shows in the picture).
  if (std::any_of(frames.begin(), frames.end(), [](const sim::FrameState& f) { return std::abs(f.agent_yaw) > 1e-3; })) {
    json yaws = json::array();
    for (const sim::FrameState& f : frames) yaws.push_back(round_to(f.agent_yaw, 1e-5));
    out["agent_yaw"] = std::move(yaws);
  }
  return out;
}

json recorded_replay(const Scene& scene, const Plan& plan, int max_frames) {
  std::vector<sim::FrameState> frames;
  sim::ReplayOptions options;
  const double span = plan.phases.empty() ? 0.0 : plan.duration() - plan.phases.front().path.front().t;
  // Pauses at the phase boundaries (at most boundary_settle_s each) and the final settling add time.
  const double simulated = span + options.boundary_settle_s * static_cast<double>(plan.phases.size()) + options.settle_s;
  options.frame_interval_s = std::max(0.04, simulated / std::max(1, max_frames));
  options.on_frame = [&frames](const sim::FrameState& f) { frames.push_back(f); };
  const sim::Verdict verdict = sim::replay(scene, plan, options);
  return replay_data(frames, verdict);
}

json bench_data(const std::filesystem::path& dir) {
  const std::filesystem::path csv = dir / "results.csv";
  std::ifstream in(csv);
  if (!in)
    throw InputError(csv.string() + ": not found; give a folder written by `regrasp bench --out DIR` (it has results.csv)");
  std::string line;
  const auto next_line = [&in, &line] {
    if (!std::getline(in, line)) return false;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files
    return true;
  };
  if (!next_line()) throw InputError(csv.string() + ": empty; expected a header line (suite,scene,method,...)");
  std::vector<std::string> header;
  if (!bench::split_csv_line(line, header)) throw InputError(csv.string() + ": line 1: a quote is left open");
  json rows = json::array();
  for (int number = 2; next_line(); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> fields;
    if (!bench::split_csv_line(line, fields) || fields.size() != header.size())
      throw InputError(csv.string() + ": line " + std::to_string(number) + ": " + std::to_string(fields.size()) +
                       " fields, the header has " + std::to_string(header.size()) + "; rewrite the file with `regrasp bench`");
    json row = json::object();
    for (size_t i = 0; i < header.size(); ++i) row[header[i]] = csv_value(fields[i]);
    rows.push_back(std::move(row));
  }
  json tables = json::array();
  std::vector<std::filesystem::path> md;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".md") md.push_back(entry.path());
  std::sort(md.begin(), md.end());
  for (const auto& p : md) {
    std::ifstream f(p);
    std::stringstream text;
    text << f.rdbuf();
    tables.push_back({{"file", p.filename().string()}, {"text", text.str()}});
  }
  return {{"dir", dir.string()}, {"columns", header}, {"rows", std::move(rows)}, {"tables", std::move(tables)}};
}

}  // namespace regrasp::view
