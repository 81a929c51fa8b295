#include "core/plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "core/limits.h"
#include "core/scene.h"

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

std::vector<std::string> fallback_names(unsigned fallbacks) {
  std::vector<std::string> out;
  for (const auto& [bit, name] : {std::pair{kFallbackSeed, "seed"}, std::pair{kFallbackAcceptable, "acceptable"},
                                  std::pair{kFallbackUnconvergedWindow, "unconverged-window"},
                                  std::pair{kFallbackFreeGrasp, "free-grasp"}})
    if (fallbacks & bit) out.emplace_back(name);
  return out;
}

std::map<std::string, int> Plan::fallback_counts() const {
  std::map<std::string, int> out;
  for (const Phase& ph : phases)
    for (const auto& name : fallback_names(ph.fallbacks)) ++out[name];
  return out;
}

void append_phases(Plan& plan, std::vector<Phase> phases, const std::string& object) {
  const double offset = plan.phases.empty() ? 0.0 : plan.phases.back().path.back().t + kPlanPauseS;
  for (Phase& phase : phases) {
    for (auto& w : phase.path) w.t += offset;
    if (phase.kind == PhaseKind::kTransfer && phase.object.empty()) phase.object = object;
    plan.phases.push_back(std::move(phase));
  }
}

bool operator==(const Plan& a, const Plan& b) {
  if (a.phases.size() != b.phases.size() || a.with_yaw != b.with_yaw) return false;
  for (std::size_t k = 0; k < a.phases.size(); ++k) {
    const Phase& p = a.phases[k];
    const Phase& q = b.phases[k];
    if (p.kind != q.kind || p.object != q.object || p.grasp.has_value() != q.grasp.has_value() ||
        (p.grasp && *p.grasp != *q.grasp) || p.path.size() != q.path.size())
      return false;
    for (std::size_t i = 0; i < p.path.size(); ++i)
      if (p.path[i].t != q.path[i].t || p.path[i].x != q.path[i].x || p.path[i].y != q.path[i].y ||
          p.path[i].yaw != q.path[i].yaw)
        return false;
  }
  return true;
}

Plan slowed(const Plan& plan, std::size_t phase, double factor) {
  if (phase >= plan.phases.size())
    throw InputError("slowed: phase " + std::to_string(phase) + " of a plan of " +
                     std::to_string(plan.phases.size()) + " phases");
  if (!(factor >= 1.0) || !std::isfinite(factor)) throw InputError("slowed: factor must be a finite number >= 1");
  Plan out = plan;
  double added = 0.0;  // time inserted so far (s)
  for (std::size_t k = phase; k < out.phases.size(); ++k) {
    auto& path = out.phases[k].path;
    for (std::size_t i = 0; i < path.size(); ++i) {
      const double original = plan.phases[k].path[i].t;
      if (k == phase && i > 0) added += (factor - 1.0) * (original - plan.phases[k].path[i - 1].t);
      path[i].t = original + added;
    }
  }
  return out;
}

json attempts_json(const std::vector<PlanAttempt>& attempts) {
  json out = json::array();
  for (const PlanAttempt& a : attempts)
    out.push_back({{"call", a.call}, {"object", a.object}, {"node", a.node}, {"from", {a.from.x(), a.from.y()}},
                   {"to", {a.to.x(), a.to.y()}}, {"area", a.area}, {"grasp", a.grasp}, {"cause", a.cause},
                   {"nlp_solves", a.nlp_solves}, {"time_s", a.time_s}});
  return out;
}

json to_json(const PlanFile& f) {
  json phases = json::array();
  for (const auto& ph : f.plan.phases) {
    json path = json::array();
    for (const auto& w : ph.path)
      path.push_back(f.plan.with_yaw ? json::array({w.t, w.x, w.y, w.yaw}) : json::array({w.t, w.x, w.y}));
    json phase = {{"kind", ph.kind == PhaseKind::kTransit ? "transit" : "transfer"},
                  {"grasp", ph.grasp ? json::array({ph.grasp->x(), ph.grasp->y()}) : json(nullptr)}};
    if (!ph.object.empty()) phase["object"] = ph.object;
    if (ph.fallbacks) phase["fallbacks"] = fallback_names(ph.fallbacks);
    phase["path"] = std::move(path);
    phases.push_back(std::move(phase));
  }
  json j;
  j["scene"] = f.scene;
  j["scene_name"] = f.scene_name;
  j["method"] = f.method;
  j["seed"] = f.seed;
  j["status"] = f.status;
  j["solved"] = f.solved;
  j["validated"] = f.validated ? json(*f.validated) : json(nullptr);
  if (f.search_validated) j["search_validated"] = *f.search_validated;
  j["time_s"] = f.time_s;
  j["map_time_s"] = f.map_time_s;
  j["refine_time_s"] = f.refine_time_s;
  j["nlp_solves"] = f.nlp_solves;
  j["regrasps"] = f.regrasps;
  if (!f.failures.empty()) j["failures"] = f.failures;
  if (!f.fixed_movables.empty()) j["fixed_movables"] = f.fixed_movables;
  if (!f.goals.empty()) j["goals"] = f.goals;
  if (f.regrasps_before_shortcut) j["regrasps_before_shortcut"] = *f.regrasps_before_shortcut;
  if (!f.attempts.empty()) j["attempts"] = attempts_json(f.attempts);
  j["phases"] = std::move(phases);
  // Derived from the phases (read back from them, not from here): phases per fallback.
  if (const auto counts = f.plan.fallback_counts(); !counts.empty()) j["fallbacks"] = counts;
  return j;
}

namespace {

std::string j_text(double v) { return json(v).dump(); }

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

/// A number in [lo, hi].
double number(const json& j, const std::string& source, const std::string& key, double lo, double hi) {
  if (!j.is_number()) fail(source, key, "expected a number, got " + std::string(j.type_name()));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(source, key, "must be finite");
  if (v < lo || v > hi)
    fail(source, key, "found " + j.dump() + ", expected a number in [" + j_text(lo) + ", " + j_text(hi) + "]");
  return v;
}

/// A position (m) within the coordinate limit.
double coordinate(const json& j, const std::string& source, const std::string& key) {
  return number(j, source, key, -limits::kMaxCoordinate, limits::kMaxCoordinate);
}

/// A count: an integer in [0, limits::kMaxCount] (not a float such as 1e308, not negative).
int count(const json& j, const std::string& source, const std::string& key) {
  if (!j.is_number_integer() || j.get<long long>() < 0 || j.get<long long>() > limits::kMaxCount)
    fail(source, key, "found " + j.dump() + ", expected an integer in [0, " + std::to_string(limits::kMaxCount) + "]");
  return static_cast<int>(j.get<long long>());
}

/// An index: an integer in [-1, limits::kMaxCount] (-1: none).
int index_or_none(const json& j, const std::string& source, const std::string& key) {
  if (!j.is_number_integer() || j.get<long long>() < -1 || j.get<long long>() > limits::kMaxCount)
    fail(source, key, "found " + j.dump() + ", expected an integer in [-1, " + std::to_string(limits::kMaxCount) + "]");
  return static_cast<int>(j.get<long long>());
}

/// A string of at most limits::kMaxNameLength characters.
std::string name_field(const json& j, const std::string& source, const std::string& key) {
  if (!j.is_string() || j.get_ref<const std::string&>().size() > limits::kMaxNameLength)
    fail(source, key, "expected a name (a string of at most " + std::to_string(limits::kMaxNameLength) + " characters)");
  return j.get<std::string>();
}

/// PLAN.json's optional `attempts` list (attempts_json()).
std::vector<PlanAttempt> parse_attempts(const json& list, const std::string& source) {
  if (!list.is_array() || list.size() > static_cast<std::size_t>(limits::kMaxCount))
    fail(source, "attempts", "expected a list of attempts (as `regrasp plan -o` writes it)");
  std::vector<PlanAttempt> out;
  out.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& e = list[i];
    const std::string where = "attempts[" + std::to_string(i) + "]";
    if (!e.is_object()) fail(source, where, "expected an object {call, object, node, from, to, area, grasp, cause, ...}");
    const auto point = [&](const char* k) {
      const json& v = field(e, k, source, where);
      if (!v.is_array() || v.size() != 2) fail(source, where + "." + k, "expected [x, y] (m)");
      return Vec2{coordinate(v[0], source, where + "." + k + "[0]"), coordinate(v[1], source, where + "." + k + "[1]")};
    };
    PlanAttempt a;
    a.call = name_field(field(e, "call", source, where), source, where + ".call");
    a.object = name_field(field(e, "object", source, where), source, where + ".object");
    a.node = index_or_none(field(e, "node", source, where), source, where + ".node");
    a.from = point("from");
    a.to = point("to");
    a.area = index_or_none(field(e, "area", source, where), source, where + ".area");
    a.grasp = index_or_none(field(e, "grasp", source, where), source, where + ".grasp");
    a.cause = name_field(field(e, "cause", source, where), source, where + ".cause");
    a.nlp_solves = count(field(e, "nlp_solves", source, where), source, where + ".nlp_solves");
    a.time_s = number(field(e, "time_s", source, where), source, where + ".time_s", 0.0, limits::kMaxTime);
    out.push_back(std::move(a));
  }
  return out;
}

/// The key path of the first number out of range (parse error 406) in JSON text: a SAX pass that
/// tracks where it is and stops at the first error.
class PathTracker final : public nlohmann::json_sax<json> {
 public:
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    enter();
    stack_.push_back({false, 0, ""});
    return true;
  }
  bool key(string_t& k) override {
    stack_.back().key = k;
    return true;
  }
  bool end_object() override { return leave(); }
  bool start_array(std::size_t) override {
    enter();
    stack_.push_back({true, -1, ""});
    return true;
  }
  bool end_array() override { return leave(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    // The failing value is the next element of the innermost container.
    if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
    return false;
  }
  /// e.g. "phases[2].path[0][1]"; "(top level)" outside every container.
  [[nodiscard]] std::string path() const {
    std::string p;
    for (const auto& l : stack_) {
      if (l.array) p += "[" + std::to_string(std::max(l.index, 0L)) + "]";
      else p += (p.empty() ? "" : ".") + l.key;
    }
    return p.empty() ? "(top level)" : p;
  }

 private:
  struct Level {
    bool array;
    long index;
    std::string key;
  };
  bool value() {
    if (!stack_.empty() && stack_.back().array) ++stack_.back().index;
    return true;
  }
  void enter() { value(); }
  bool leave() {
    stack_.pop_back();
    return true;
  }
  std::vector<Level> stack_;
};

/// The key path in `text` where parsing failed.
std::string error_path(const std::string& text) {
  PathTracker tracker;
  json::sax_parse(text, &tracker, json::input_format_t::json, false);
  return tracker.path();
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
  if (!seed.is_number_unsigned())  // nlohmann stores every non-negative integer as unsigned
    fail(source, "seed", "found " + seed.dump() + ", expected an integer in [0, 18446744073709551615]");
  f.seed = seed.get<std::uint64_t>();
  const json& solved = field(j, "solved", source, "");
  if (!solved.is_boolean()) fail(source, "solved", "expected true or false");
  f.solved = solved.get<bool>();
  const json& validated = field(j, "validated", source, "");
  if (validated.is_boolean()) f.validated = validated.get<bool>();
  else if (!validated.is_null()) fail(source, "validated", "expected true, false or null");
  if (const auto it = j.find("search_validated"); it != j.end()) {
    if (!it->is_boolean()) fail(source, "search_validated", "expected true or false (or leave it out)");
    f.search_validated = it->get<bool>();
  }
  const auto seconds = [&](const char* k) { return number(field(j, k, source, ""), source, k, 0.0, limits::kMaxTime); };
  f.time_s = seconds("time_s");
  f.map_time_s = seconds("map_time_s");
  f.refine_time_s = seconds("refine_time_s");
  f.nlp_solves = count(field(j, "nlp_solves", source, ""), source, "nlp_solves");
  f.regrasps = count(field(j, "regrasps", source, ""), source, "regrasps");
  if (const auto it = j.find("failures"); it != j.end()) {
    if (!it->is_object()) fail(source, "failures", "expected an object {cause: count}");
    for (const auto& [cause, n] : it->items()) {
      if (!n.is_number_unsigned() || n.get<std::uint64_t>() > 1000000000u)
        fail(source, "failures." + cause, "expected a count (an integer in [0, 1e9])");
      f.failures[cause] = static_cast<int>(n.get<std::uint64_t>());
    }
  }
  if (const auto it = j.find("regrasps_before_shortcut"); it != j.end())
    f.regrasps_before_shortcut = count(*it, source, "regrasps_before_shortcut");
  if (const auto it = j.find("fixed_movables"); it != j.end()) {
    if (!it->is_array() || it->size() > limits::kMaxMovables)
      fail(source, "fixed_movables", "expected a list of at most " + std::to_string(limits::kMaxMovables) + " names");
    for (const auto& n : *it) {
      if (!n.is_string()) fail(source, "fixed_movables", "expected a list of names (strings)");
      f.fixed_movables.push_back(n.get<std::string>());
    }
  }
  if (const auto it = j.find("goals"); it != j.end()) {
    if (!it->is_array() || it->size() > limits::kMaxMovables + 1)
      fail(source, "goals", "expected a list of at most " + std::to_string(limits::kMaxMovables + 1) + " names");
    for (const auto& n : *it) {
      if (!n.is_string()) fail(source, "goals", "expected a list of names (strings)");
      f.goals.push_back(n.get<std::string>());
    }
  }
  if (const auto it = j.find("attempts"); it != j.end()) f.attempts = parse_attempts(*it, source);
  const json& phases = field(j, "phases", source, "");
  if (!phases.is_array()) fail(source, "phases", "expected a list of phases");
  double first_t = std::numeric_limits<double>::quiet_NaN();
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
      ph.grasp = Vec2(coordinate(grasp[0], source, at + ".grasp[0]"), coordinate(grasp[1], source, at + ".grasp[1]"));
    } else if (!grasp.is_null()) {
      fail(source, at + ".grasp", "a transit phase has grasp null");
    }
    if (const auto obj = p.find("object"); obj != p.end() && !obj->is_null()) {
      if (ph.kind != PhaseKind::kTransfer)
        fail(source, at + ".object", "a transit phase carries no object (leave object out or null)");
      if (!obj->is_string() || obj->get<std::string>().empty() ||
          obj->get<std::string>().size() > limits::kMaxNameLength)
        fail(source, at + ".object",
             "found " + obj->dump().substr(0, 60) + ", expected the name of the carried movable (a string of 1 to " +
                 std::to_string(limits::kMaxNameLength) + " characters)");
      ph.object = obj->get<std::string>();
    }
    if (const auto fb = p.find("fallbacks"); fb != p.end()) {
      const auto known = fallback_names(~0u);
      if (!fb->is_array()) fail(source, at + ".fallbacks", "expected a list of fallback names (or leave it out)");
      for (const json& n : *fb) {
        const auto it = n.is_string() ? std::find(known.begin(), known.end(), n.get<std::string>()) : known.end();
        if (it == known.end())
          fail(source, at + ".fallbacks",
               "found " + n.dump().substr(0, 40) + ", expected one of seed, acceptable, unconverged-window, free-grasp");
        ph.fallbacks |= 1u << static_cast<unsigned>(it - known.begin());
      }
    }
    const json& path = field(p, "path", source, at);
    if (!path.is_array() || path.empty())
      fail(source, at + ".path", "expected a non-empty list of [t, x, y] (or [t, x, y, yaw])");
    for (size_t k = 0; k < path.size(); ++k) {
      const std::string wk = at + ".path[" + std::to_string(k) + "]";
      if (!path[k].is_array() || (path[k].size() != 3 && path[k].size() != 4))
        fail(source, wk, "expected [t, x, y] or, for an agent with a yaw joint, [t, x, y, yaw]");
      const bool yaw = path[k].size() == 4;
      if (i == 0 && k == 0) f.plan.with_yaw = yaw;
      if (yaw != f.plan.with_yaw)
        fail(source, wk,
             std::string("found ") + (yaw ? "[t, x, y, yaw]" : "[t, x, y]") + " but the plan's first waypoint is " +
                 (f.plan.with_yaw ? "[t, x, y, yaw]" : "[t, x, y]") + "; give every waypoint the same form");
      Waypoint w{number(path[k][0], source, wk + "[0]", -limits::kMaxTime, limits::kMaxTime),
                 coordinate(path[k][1], source, wk + "[1]"), coordinate(path[k][2], source, wk + "[2]"),
                 yaw ? number(path[k][3], source, wk + "[3]", -limits::kMaxYaw, limits::kMaxYaw) : 0.0};
      // The replay's rule: times increase along the plan; only a phase's first waypoint may repeat
      // the previous phase's last time (the replay used to refuse the rest without naming the file).
      if (w.t < last_t) fail(source, wk, "time goes backwards (times must not decrease over the plan)");
      if (w.t == last_t && k > 0)
        fail(source, wk + "[0]",
             "t = " + j_text(w.t) + " s repeats the previous waypoint's time; times must increase within a phase");
      if (std::isnan(first_t)) first_t = w.t;
      if (w.t - first_t > limits::kMaxPlanDuration)
        fail(source, wk + "[0]",
             "t = " + j_text(w.t) + " s is " + j_text(w.t - first_t) + " s after the first waypoint; a plan may last at most " +
                 j_text(limits::kMaxPlanDuration) + " s");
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

PlanFile parse_plan_text(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(source + ": not valid JSON (truncated or malformed?): " + e.what());
  } catch (const json::exception& e) {  // out_of_range 406: a number too large for a double (1e999)
    throw InputError(source + ": " + error_path(text) +
                     ": a number is too large (beyond +-1.8e308); write a finite number in range (" + e.what() + ")");
  }
  return plan_from_json(j, source);
}

PlanFile read_plan_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string() + ": cannot open the plan file (does it exist?)");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_plan_text(ss.str(), path.string());
}

namespace {
std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4f", v);
  return buf;
}
std::string point(double x, double y) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.4f, %.4f)", x, y);
  return buf;
}
}  // namespace

void check_plan_for_scene(const PlanFile& pf, const std::string& plan_source, const Scene& scene,
                          const std::string& scene_source) {
  if (!pf.scene_name.empty() && pf.scene_name != scene.name)
    throw InputError(plan_source + ": scene_name: the plan is for scene '" + pf.scene_name + "' but " + scene_source +
                     " is scene '" + scene.name + "'; replay it with the scene it was planned for (--scene)");
  // A solved plan without phases: the object started in the goal, nothing to do (the replay checks that).
  const bool nothing_to_do = pf.plan.phases.empty() && pf.solved && pf.status == "solved";
  if (!nothing_to_do && (pf.plan.phases.empty() || pf.plan.phases.front().path.empty()))
    throw InputError(plan_source + ": phases: empty (status '" + pf.status + "'); there is no plan to replay");
  std::string names = "'" + scene.object.name + "'";
  for (const auto& m : scene.movables) names += ", '" + m.name + "'";
  for (std::size_t i = 0; i < pf.plan.phases.size(); ++i) {
    const std::string& name = pf.plan.phases[i].object;
    if (!name.empty() && !scene.find_movable(name))
      throw InputError(plan_source + ": phases[" + std::to_string(i) + "].object: the plan carries '" + name +
                       "' but " + scene_source + " has no movable of that name (it has " + names +
                       "); replay it with the scene it was planned for (--scene)");
  }
  if (pf.plan.with_yaw && !scene.agent.yaw)
    throw InputError(plan_source + ": phases[0].path[0]: the plan's waypoints carry a yaw [t, x, y, yaw] but " +
                     scene_source + "'s agent (" + scene.agent.urdf.string() +
                     ") has no yaw joint; replay it with the scene it was planned for (--scene)");
  if (pf.plan.with_yaw)
    for (std::size_t i = 0; i < pf.plan.phases.size(); ++i)
      for (std::size_t k = 0; k < pf.plan.phases[i].path.size(); ++k)
        if (const double yaw = pf.plan.phases[i].path[k].yaw; yaw < scene.agent.yaw->lower || yaw > scene.agent.yaw->upper)
          throw InputError(plan_source + ": phases[" + std::to_string(i) + "].path[" + std::to_string(k) +
                           "][3]: yaw " + number_text(yaw) + " rad is outside the yaw joint '" +
                           scene.agent.yaw->name + "' limits [" + number_text(scene.agent.yaw->lower) + ", " +
                           number_text(scene.agent.yaw->upper) + "] rad; keep the plan's yaw within them");
  for (std::size_t i = 0; i < pf.fixed_movables.size(); ++i) {
    const std::string& name = pf.fixed_movables[i];
    const MovableObject* m = scene.find_movable(name);
    if (!m || m == &scene.object)
      throw InputError(plan_source + ": fixed_movables[" + std::to_string(i) + "]: the plan keeps '" + name +
                       "' fixed but " + scene_source + " has no movable of that name besides the target (it has " +
                       names + "); replay it with the scene it was planned for (--scene)");
  }
  if (nothing_to_do) return;
  const Waypoint& w0 = pf.plan.phases.front().path.front();
  if ((Vec2(w0.x, w0.y) - scene.agent_start).norm() > 1e-3)
    throw InputError(plan_source + ": phases[0].path[0]: the plan starts the agent at " + point(w0.x, w0.y) +
                     " but " + scene_source + " starts it at " + point(scene.agent_start.x(), scene.agent_start.y()) +
                     "; the plan is for another scene or start (--scene)");
}

}  // namespace regrasp
