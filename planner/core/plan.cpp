#include "core/plan.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"

namespace regrasp {

using nlohmann::json;

int Plan::regrasps() const {
  int transfers = 0;
  for (const auto& p : phases) transfers += p.kind == PhaseKind::kTransfer;
  return transfers > 0 ? transfers - 1 : 0;
}

double Plan::duration() const {
  for (auto it = phases.rbegin(); it != phases.rend(); ++it)
    if (!it->path.empty()) return it->path.back().t;
  return 0.0;
}

json to_json(const PlanFile& f) {
  json phases = json::array();
  for (const auto& ph : f.plan.phases) {
    json path = json::array();
    for (const auto& w : ph.path) path.push_back({w.t, w.x, w.y});
    phases.push_back({{"kind", ph.kind == PhaseKind::kTransit ? "transit" : "transfer"},
                      {"grasp", ph.grasp ? json::array({ph.grasp->x(), ph.grasp->y()}) : json(nullptr)},
                      {"path", std::move(path)}});
  }
  json j;
  j["scene"] = f.scene;
  j["scene_name"] = f.scene_name;
  j["method"] = f.method;
  j["seed"] = f.seed;
  j["status"] = f.status;
  j["solved"] = f.solved;
  j["validated"] = f.validated ? json(*f.validated) : json(nullptr);
  j["time_s"] = f.time_s;
  j["map_time_s"] = f.map_time_s;
  j["refine_time_s"] = f.refine_time_s;
  j["nlp_solves"] = f.nlp_solves;
  j["regrasps"] = f.regrasps;
  if (!f.failures.empty()) j["failures"] = f.failures;
  j["phases"] = std::move(phases);
  return j;
}

namespace {

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw InputError(source + ": " + key + ": " + what);
}

const json& field(const json& j, const char* key, const std::string& source, const std::string& where) {
  const auto it = j.find(key);
  if (it == j.end())
    fail(source, where.empty() ? key : where + "." + key,
         "missing; a plan file needs it (write plans with `regrasp plan -o`)");
  return *it;
}

double number(const json& j, const std::string& source, const std::string& key) {
  if (!j.is_number()) fail(source, key, "expected a number, got " + std::string(j.type_name()));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(source, key, "must be finite");
  return v;
}

}  // namespace

PlanFile plan_from_json(const json& j, const std::string& source) {
  if (!j.is_object()) fail(source, "(top level)", "expected a JSON object");
  PlanFile f;
  const auto str = [&](const char* k) {
    const json& v = field(j, k, source, "");
    if (!v.is_string()) fail(source, k, "expected a string");
    return v.get<std::string>();
  };
  f.scene = str("scene");
  if (j.contains("scene_name") && j["scene_name"].is_string()) f.scene_name = j["scene_name"];
  f.method = str("method");
  if (j.contains("status") && j["status"].is_string()) f.status = j["status"];
  const json& seed = field(j, "seed", source, "");
  if (!seed.is_number_unsigned() && !seed.is_number_integer())
    fail(source, "seed", "expected a non-negative integer");
  f.seed = seed.get<std::uint64_t>();
  const json& solved = field(j, "solved", source, "");
  if (!solved.is_boolean()) fail(source, "solved", "expected true or false");
  f.solved = solved.get<bool>();
  const json& validated = field(j, "validated", source, "");
  if (validated.is_boolean()) f.validated = validated.get<bool>();
  else if (!validated.is_null()) fail(source, "validated", "expected true, false or null");
  f.time_s = number(field(j, "time_s", source, ""), source, "time_s");
  f.map_time_s = number(field(j, "map_time_s", source, ""), source, "map_time_s");
  f.refine_time_s = number(field(j, "refine_time_s", source, ""), source, "refine_time_s");
  f.nlp_solves = static_cast<int>(number(field(j, "nlp_solves", source, ""), source, "nlp_solves"));
  f.regrasps = static_cast<int>(number(field(j, "regrasps", source, ""), source, "regrasps"));
  if (const auto it = j.find("failures"); it != j.end()) {
    if (!it->is_object()) fail(source, "failures", "expected an object {cause: count}");
    for (const auto& [cause, n] : it->items()) {
      if (!n.is_number_unsigned() || n.get<std::uint64_t>() > 1000000000u)
        fail(source, "failures." + cause, "expected a count (an integer in [0, 1e9])");
      f.failures[cause] = static_cast<int>(n.get<std::uint64_t>());
    }
  }
  const json& phases = field(j, "phases", source, "");
  if (!phases.is_array()) fail(source, "phases", "expected a list of phases");
  double last_t = -std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < phases.size(); ++i) {
    const std::string at = "phases[" + std::to_string(i) + "]";
    const json& p = phases[i];
    if (!p.is_object()) fail(source, at, "expected an object {kind, grasp, path}");
    Phase ph;
    const json& kind = field(p, "kind", source, at);
    if (kind == "transit") ph.kind = PhaseKind::kTransit;
    else if (kind == "transfer") ph.kind = PhaseKind::kTransfer;
    else fail(source, at + ".kind", "expected \"transit\" or \"transfer\"");
    const json& grasp = field(p, "grasp", source, at);
    if (ph.kind == PhaseKind::kTransfer) {
      if (!grasp.is_array() || grasp.size() != 2)
        fail(source, at + ".grasp", "a transfer phase needs a grasp [ux, uy] (m)");
      ph.grasp = Vec2(number(grasp[0], source, at + ".grasp[0]"), number(grasp[1], source, at + ".grasp[1]"));
    } else if (!grasp.is_null()) {
      fail(source, at + ".grasp", "a transit phase has grasp null");
    }
    const json& path = field(p, "path", source, at);
    if (!path.is_array() || path.empty()) fail(source, at + ".path", "expected a non-empty list of [t, x, y]");
    for (size_t k = 0; k < path.size(); ++k) {
      const std::string wk = at + ".path[" + std::to_string(k) + "]";
      if (!path[k].is_array() || path[k].size() != 3) fail(source, wk, "expected [t, x, y]");
      Waypoint w{number(path[k][0], source, wk + "[0]"), number(path[k][1], source, wk + "[1]"),
                 number(path[k][2], source, wk + "[2]")};
      if (w.t < last_t) fail(source, wk, "time goes backwards (times must not decrease over the plan)");
      last_t = w.t;
      ph.path.push_back(w);
    }
    f.plan.phases.push_back(std::move(ph));
  }
  return f;
}

void write_plan_file(const PlanFile& file, const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path.string() + ": cannot write the plan file (is the folder writable?)");
  out << to_json(file).dump(1) << "\n";
  if (!out) throw InputError(path.string() + ": writing the plan file failed");
}

PlanFile read_plan_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open the plan file (does it exist?)");
  std::stringstream ss;
  ss << in.rdbuf();
  json j;
  try {
    j = json::parse(ss.str());
  } catch (const json::parse_error& e) {
    throw InputError(path.string() + ": not valid JSON (truncated or malformed?): " + e.what());
  }
  return plan_from_json(j, path.string());
}

}  // namespace regrasp
