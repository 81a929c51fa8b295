#include "planners/planner.h"

#include <algorithm>

#include "core/error.h"
#include "planners/planners_impl.h"

namespace regrasp {

std::string to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved: return "solved";
    case PlanStatus::kTimeout: return "timeout";
    case PlanStatus::kInfeasible: return "infeasible";
    case PlanStatus::kExhausted: return "exhausted";
    default: return "error";
  }
}

Termination Termination::after(double seconds) {
  Termination t;
  t.deadline = std::chrono::steady_clock::now() +
               std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
  return t;
}

const std::vector<std::string>& planner_methods() {
  static const std::vector<std::string> methods{"rmp", "rmpfix", "rmpfree", "rnd", "rndh"};
  return methods;
}

namespace {

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// One addition: its name in method names, its field, the bases it applies to, and what it does.
struct AdditionInfo final {
  const char* name;
  bool PlannerAdditions::*field;
  std::vector<std::string> bases;
  const char* summary;
};

const std::vector<AdditionInfo>& addition_table() {
  static const std::vector<std::string> family{"rmp", "rmpfix", "rmpfree"};
  static const std::vector<AdditionInfo> table{
      {"premap", &PlannerAdditions::premap_lgp, family, "solve_lgp from the start before the map is built"},
      {"tried", &PlannerAdditions::tried_set, family,
       "each (configuration, map state) attempted once; without, retries with fresh NLP seeds"},
      {"penalty", &PlannerAdditions::failure_penalty, family,
       "select_node adds 0.25 map distance per failed attempt from a configuration, and per one that "
       "brought the object no closer"},
      {"lower-source", &PlannerAdditions::lower_source, {"rmp", "rmpfree"},
       "a failed attempt lowers the source state's score as well as the target's"},
      {"regrasp-cost", &PlannerAdditions::regrasp_edge_cost, family,
       "+1.0 on every regrasp edge weight; without, Eq. 4 as printed"},
      {"comfort", &PlannerAdditions::comfort_margin, {"rmp", "rmpfix", "rmpfree", "rnd", "rndh"},
       "the NLPs keep 13 mm from obstacles; without, 10 mm"},
      {"agent-reach", &PlannerAdditions::agent_reach, {"rmp", "rmpfix"},
       "attempt only grasps and regrasps the agent can walk round the object to"},
      {"search-replay", &PlannerAdditions::search_replay, {"rmp", "rmpfix", "rmpfree", "rnd", "rndh"},
       "replay each plan the search completes (PlannerOptions::validate); a rejected one is slowed "
       "down, then a failed step the search goes on from"},
      {"finer-map", &PlannerAdditions::finer_map, family,
       "opt-in: finer map levels after the first with a path, while they need fewer regrasps"},
      {"shortcut", &PlannerAdditions::shortcut, family,
       "once a plan is found, carry the object on with one grasp to a later rest of the plan where a "
       "flood of object positions says it can; the shorter plan is kept if the replay accepts it"},
      {"free-fallback", &PlannerAdditions::free_fallback, {"rmp"},
       "once the anchored search runs dry, go on with free grasps (as RMPfree) from every configuration"},
      {"seed-fallback", &PlannerAdditions::seed_fallback, {"rmp", "rmpfix", "rmpfree", "rnd", "rndh"},
       "a trajectory NLP that ends without converging returns its seed if the seed satisfies every "
       "constraint"},
      {"lgp-gate", &PlannerAdditions::lgp_gate, family,
       "solve_lgp only from configurations where the map says one pick/place may reach the goal; "
       "without, from every selected configuration (the paper)"},
  };
  return table;
}

bool applies(const AdditionInfo& a, const std::string& base) {
  return std::find(a.bases.begin(), a.bases.end(), base) != a.bases.end();
}

std::vector<std::string> names_for(const std::string& base) {
  std::vector<std::string> out;
  for (const auto& a : addition_table())
    if (applies(a, base)) out.push_back(a.name);
  return out;
}

void check_base(const std::string& base, const std::string& what) {
  const auto& m = planner_methods();
  if (std::find(m.begin(), m.end(), base) == m.end())
    throw InputError(what + ": unknown method '" + base + "'; expected one of " + join(m) +
                     ", optionally followed by +OPTION sets (e.g. rmp+no-premap, rmp+paper)");
}

}  // namespace

PlannerAdditions paper_additions() {
  PlannerAdditions a;
  for (const auto& info : addition_table()) a.*info.field = false;
  return a;
}

PlannerAdditions default_additions(const std::string& base_method) {
  check_base(base_method, "--method");
  PlannerAdditions a;
  for (const auto& info : addition_table())
    if (!applies(info, base_method)) a.*info.field = false;
  if (base_method == "rmpfix") a.tried_set = a.failure_penalty = false;
  return a;
}

const std::vector<std::string>& addition_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& a : addition_table()) out.push_back(a.name);
    return out;
  }();
  return names;
}

std::string addition_summary(const std::string& name) {
  for (const auto& a : addition_table()) {
    if (name != a.name) continue;
    std::vector<std::string> off;
    for (const auto& base : a.bases)
      if (!(default_additions(base).*a.field)) off.push_back(base);
    return std::string(a.summary) + " (" + join(a.bases) + (off.empty() ? "" : "; off in " + join(off)) + ")";
  }
  throw InputError("unknown option '" + name + "'; expected one of " + join(addition_names()));
}

MethodSpec parse_method(const std::string& text) {
  MethodSpec spec;
  spec.name = text;
  size_t at = text.find('+');
  spec.base = text.substr(0, at);
  check_base(spec.base, "--method " + text);
  while (at != std::string::npos) {
    const size_t next = text.find('+', at + 1);
    const std::string token = text.substr(at + 1, next == std::string::npos ? std::string::npos : next - at - 1);
    at = next;
    const std::vector<std::string> valid = names_for(spec.base);
    const auto usage = [&] {
      return "; " + spec.base + " takes paper, contact, strict, NAME or no-NAME with NAME one of " + join(valid);
    };
    if (token == "paper") {
      spec.sets.emplace_back("paper", false);
      continue;
    }
    if (token == "contact" || token == "strict") {  // the clearance model / the strict replay: not additions
      spec.sets.emplace_back(token, true);
      continue;
    }
    const bool on = token.rfind("no-", 0) != 0;
    const std::string name = on ? token : token.substr(3);
    if (std::find(addition_names().begin(), addition_names().end(), name) == addition_names().end())
      throw InputError("--method " + text + ": unknown option '" + token + "'" + usage());
    if (std::find(valid.begin(), valid.end(), name) == valid.end())
      throw InputError("--method " + text + ": option '" + name + "' does not apply to " + spec.base + usage());
    spec.sets.emplace_back(name, on);
  }
  return spec;
}

bool strict_replay(const MethodSpec& spec) {
  for (const auto& set : spec.sets)
    if (set.first == "strict") return true;
  return false;
}

clearance::Model clearance_model(const MethodSpec& spec) {
  for (const auto& set : spec.sets)
    if (set.first == "contact") return clearance::Model::kContact;
  return clearance::Model::kComfort;
}

PlannerAdditions apply_sets(const MethodSpec& spec, PlannerAdditions additions) {
  for (const auto& [name, on] : spec.sets) {
    if (name == "contact" || name == "strict") continue;
    if (name == "paper") {
      additions = paper_additions();
      continue;
    }
    for (const auto& a : addition_table())
      if (name == a.name) additions.*a.field = on;
  }
  return additions;
}

void apply_clearance(clearance::Model model, PlannerOptions& options) {
  if (model != clearance::Model::kContact) return;
  options.map.feasibility.clearance_m = 0.0;
  options.map.relax_agent_by_cell = true;
  for (NlpOptions* o : {&options.nlp, &options.lgp.nlp}) {
    o->margin_m = o->min_margin_m = o->object_clearance_m = -clearance::kContactTolM;
    o->seed_min_clearance_m = -clearance::kContactSeedM;
    o->sided_hinges = true;
  }
}

PlannerOptions resolve_options(const std::string& base_method, PlannerOptions options) {
  if (!options.additions) options.additions = default_additions(base_method);
  apply_clearance(options.clearance, options);
  if (!options.additions->comfort_margin) {
    const double plain = NlpOptions{}.margin_m;
    for (NlpOptions* o : {&options.nlp, &options.lgp.nlp}) {
      o->margin_m = std::min(o->margin_m, plain);
      o->min_margin_m = std::min(o->min_margin_m, o->margin_m);
    }
  }
  if (!options.additions->seed_fallback)
    for (NlpOptions* o : {&options.nlp, &options.lgp.nlp}) o->seed_fallback = false;
  if (!options.additions->search_replay) options.validate = nullptr;
  return options;
}

std::unique_ptr<Planner> make_planner(const std::string& method, const PlannerOptions& options) {
  using detail::RmpPlanner;
  const MethodSpec spec = parse_method(method);
  PlannerOptions o = options;
  if (!spec.sets.empty()) o.additions = apply_sets(spec, o.additions.value_or(default_additions(spec.base)));
  if (clearance_model(spec) == clearance::Model::kContact) o.clearance = clearance::Model::kContact;
  o = resolve_options(spec.base, std::move(o));
  if (spec.base == "rmp") return std::make_unique<RmpPlanner>(RmpPlanner::Variant::kRmp, o, spec.name);
  if (spec.base == "rmpfix") return std::make_unique<RmpPlanner>(RmpPlanner::Variant::kFix, o, spec.name);
  if (spec.base == "rmpfree") return std::make_unique<RmpPlanner>(RmpPlanner::Variant::kFree, o, spec.name);
  return std::make_unique<detail::RandomPlacementPlanner>(spec.base == "rndh", o, spec.name);
}

}  // namespace regrasp
