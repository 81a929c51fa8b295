// `regrasp plan`: plan with one of the five methods, replay in physics, write PLAN.json and a picture.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/watchdog.h"
#include "core/limits.h"
#include "core/plan.h"
#include "core/scene.h"
#include "planners/blockers.h"
#include "planners/goals.h"
#include "planners/plan_record.h"
#include "planners/planner.h"
#include "sim/replay.h"
#include "view/view_page.h"
#include "view/views.h"
#include "viz/plan_picture.h"

namespace regrasp::cli {

namespace {

struct PlanArgs {
  std::string scene;
  std::string method = "rmp";
  std::uint64_t seed = 1;
  double time_limit = 60.0;
  std::string out;
  std::string picture;
  std::string view;  ///< --view: the viewer page (experiments/view)
  int max_nlp_solves = Termination{}.max_nlp_solves;  ///< --max-nlp-solves
  bool no_replay = false;
  bool strict_replay = false;  ///< --strict-replay: METHOD+strict (sim::PhysicsParams::strict_hold)
  int grasps = 24;
  int depth = PlannerOptions{}.lgp.max_depth;
  bool quiet = false;
  bool verbose = false;
  double margin = -1.0;
  double narrow_margin = -1.0;
  std::string clearance = "comfort";  ///< --clearance: comfort | contact (core/clearance.h)
  std::vector<std::string> off;  ///< additions switched off by --no-NAME flags (addition_names())
  bool paper = false;            ///< --paper: every addition off
  bool no_grasp_cache = false;
  bool fixed_movables = false;   ///< --fixed-movables: the movables besides the target stay where they start
  int blocker_depth = BlockerOptions{}.max_depth;  ///< --blocker-depth
  bool no_grid_reasoning = false;  ///< --no-grid-reasoning: BlockerOptions::grid_reasoning off
  bool no_namo = false;            ///< --no-namo: BlockerOptions::namo off
};

/// The summary of a run on stdout (unless --quiet).
void print_report(const PlanArgs& a, const Scene& scene, const PlanFile& file, const PlanResult& result,
                  const std::optional<sim::Verdict>& verdict) {
  if (a.quiet) return;
  std::cout << std::fixed << std::setprecision(3);
  std::cout << "scene: " << scene.name << " (" << a.scene << ")\n"
            << "method: " << file.method << "  seed: " << a.seed << "\n"
            << "status: " << file.status << " - " << result.message << "\n"
            << "solved: " << (file.solved ? "true" : "false") << "\n"
            << "regrasps: " << file.regrasps << "  phases: " << result.plan.phases.size()
            << "  nlp_solves: " << file.nlp_solves << "  nodes_expanded: " << result.stats.nodes_expanded << "\n";
  if (result.stats.min_regrasps >= 0) std::cout << "map min_regrasps: " << result.stats.min_regrasps << "\n";
  if (result.stats.regrasps_before_shortcut >= 0)
    std::cout << "shortcut: " << result.stats.regrasps_before_shortcut << " -> " << result.stats.regrasps
              << " regrasps in " << result.stats.shortcut_s << " s\n";
  std::cout << "refinement failures:";
  if (file.failures.empty()) std::cout << " none";
  for (const auto& [cause, n] : file.failures) std::cout << " " << cause << " " << n;
  std::cout << "\n";
  // The turning fallbacks of a yaw agent (planner_util.h try_turning, se2_refine.h try_se2_path):
  // their calls and how they ended, apart from the unturned search's (their failures are among the
  // counts above).
  int turning = 0, turned = 0, pairs = 0, pairs_solved = 0;
  for (const RefinementAttempt& t : result.stats.attempts)
    if (t.call == "turning") {
      ++turning;
      turned += t.cause == FailureCause::kNone;
    } else if (t.call == "se2_pair") {
      ++pairs;
      pairs_solved += t.cause == FailureCause::kNone;
    }
  if (turning > 0)
    std::cout << "turning attempts: " << turning << " (" << turned << " reached the goal, " << turning - turned
              << " failed)\n";
  if (pairs > 0)
    std::cout << "SE(2) map pick/places: " << pairs << " (" << pairs_solved << " solved, " << pairs - pairs_solved
              << " failed)\n";
  // Every fallback that made a phase of the returned plan (core/plan.h PhaseFallback), shown always.
  std::cout << "fallbacks in the plan:";
  const auto fallbacks = result.plan.fallback_counts();
  if (fallbacks.empty()) std::cout << " none";
  for (auto it = fallbacks.begin(); it != fallbacks.end(); ++it)
    std::cout << (it == fallbacks.begin() ? " " : ", ") << it->first << " " << it->second
              << (it->second == 1 ? " phase" : " phases");
  std::cout << "\n";
  std::cout << "time_s: " << file.time_s << "  (map " << file.map_time_s << ", refine " << file.refine_time_s << ")\n";
  if (verdict) {
    std::cout << "validated: " << (verdict->validated ? "true" : "false") << "  (penetration "
              << verdict->max_penetration_m << " m, drift " << verdict->max_object_drift_m << " m, tracking "
              << verdict->max_tracking_error_m << " m";
    if (scene.agent.yaw) std::cout << ", yaw tracking " << verdict->max_yaw_tracking_error_rad << " rad";
    if (verdict->final_yaw_error_rad) std::cout << ", final yaw error " << *verdict->final_yaw_error_rad << " rad";
    std::cout << ")\n";
    if (!verdict->validated) std::cout << "replay failure: " << verdict->failure_reason << "\n";
    if (file.search_validated && *file.search_validated != verdict->validated)
      std::cout << "judge: the search's own replay of this plan said " << (*file.search_validated ? "valid" : "invalid")
                << "; the fresh replay above is the verdict (please report this)\n";
  } else {
    std::cout << "validated: null (" << (a.no_replay ? "--no-replay" : "nothing to replay") << ")\n";
  }
  if (!a.out.empty()) std::cout << "plan: " << a.out << "\n";
  if (!a.picture.empty() && result.solved()) std::cout << "picture: " << a.picture << "\n";
  if (!a.view.empty()) std::cout << "view: " << a.view << "\n";
}

/// The method name with the addition flags appended as option sets: rmp --no-premap -> rmp+no-premap.
std::string method_with_flags(const PlanArgs& a) {
  std::string method = a.method;
  if (a.paper) method += "+paper";
  for (const auto& name : a.off) method += "+no-" + name;
  if (a.clearance == "contact" && method.find("+contact") == std::string::npos) method += "+contact";
  if (a.strict_replay && method.find("+strict") == std::string::npos) method += "+strict";
  return method;
}

int run_plan(const PlanArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  if (!(a.time_limit > 0.0) || !std::isfinite(a.time_limit))
    throw InputError("--time-limit: must be a positive number of seconds");
  const double limit = std::min(a.time_limit, limits::kMaxTimeLimit);  // 1e308 s overflowed the clock
  auto after = [&](double seconds) {
    return t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
  };
  const std::string method = method_with_flags(a);
  const MethodSpec spec = parse_method(method);  // bad names: exit 2 before the scene is loaded
  if (a.margin >= 0.0 && !apply_sets(spec, default_additions(spec.base)).comfort_margin)
    throw InputError("--margin: the comfort margin is off (--no-comfort or --paper); give one or the other");
  const clearance::Model model = clearance_model(spec);
  if (model == clearance::Model::kContact && (a.margin >= 0.0 || a.narrow_margin >= 0.0))
    throw InputError("--margin/--narrow-margin: the contact clearance model sets the margins (to touching); "
                     "give either --clearance contact or the margins");
  const Scene loaded = load_scene(a.scene);
  require_round_agent(loaded.agent, "regrasp plan");
  // With movables besides the target: the blocker search (planners/blockers.h) moves those in the
  // way; with --fixed-movables they are obstacles where they start (`scene`: the target among the
  // movables where they start).
  const Scene scene = movables_as_obstacles(loaded);
  const bool with_blockers = !loaded.movables.empty() && !a.fixed_movables;
  const std::size_t goals = loaded.targets().size();
  if (goals > 1 && a.fixed_movables)
    throw InputError(a.scene + ": --fixed-movables: the scene has " + std::to_string(goals) +
                     " goals, whose objects must move; drop --fixed-movables");
  if (goals > 1 && !a.quiet) {
    std::cout << "goals: " << goals << " (";
    for (const Goal& g : loaded.goals) std::cout << (&g == &loaded.goals.front() ? "" : ", ") << g.object;
    std::cout << "), planned one after another in an order the search chooses\n";
  }
  if (!loaded.movables.empty() && !a.quiet)
    std::cout << "movables: " << loaded.movables.size() << " besides the object '" << loaded.object.name << "', "
              << (with_blockers ? "moved out of the way where they block it" : "kept fixed as obstacles where they start (--fixed-movables)")
              << "\n";
  // Leave room for the replay inside the limit: the whole command returns within it (plus ~1 s).
  const double planning_budget = limit > 4.0 ? limit - 1.0 : 0.75 * limit;
  Termination termination;
  termination.deadline = after(planning_budget);
  termination.max_nlp_solves = a.max_nlp_solves;
  PlannerOptions options;
  options.seed = a.seed;
  options.grasps.count = a.grasps;
  options.grasps.cache = !a.no_grasp_cache;
  options.lgp.max_depth = a.depth;
  options.verbose = a.verbose;
  options.clearance = model;
  if (a.margin >= 0.0) {
    for (NlpOptions* o : {&options.nlp, &options.lgp.nlp}) {
      o->margin_m = a.margin;
      o->min_margin_m = std::min(o->min_margin_m, a.margin);
    }
  }
  if (a.narrow_margin >= 0.0) {
    for (NlpOptions* o : {&options.nlp, &options.lgp.nlp}) o->min_margin_m = std::min(a.narrow_margin, o->margin_m);
    options.map.feasibility.clearance_m = a.narrow_margin;
  }
  // The physics replay checks every plan the search completes (PlannerOptions::validate). The plan
  // it accepts last is kept with its verdict, to compare with the judge's below (a fresh replay).
  struct Accepted {
    Plan plan;
    sim::Verdict verdict;
  };
  auto accepted = std::make_shared<std::optional<Accepted>>();
  if (!a.no_replay) {
    sim::ReplayOptions during;
    during.physics.strict_hold = strict_replay(spec);
    during.deadline = termination.deadline;  // a replay inside the search stops at the planning budget
    options.validate =
        sim::plan_validator(during, [accepted](const Plan& p, const sim::Verdict& v) { *accepted = Accepted{p, v}; });
  }
  auto planner = make_planner(method, options);
  // The planner stops between two NLP iterations; the watchdog ends the command 1 s after the limit
  // when one iteration (or the replay) runs on.
  Watchdog watchdog(after(limit + 1.0), [&] {
    PlanResult timeout;
    timeout.status = PlanStatus::kTimeout;
    timeout.message = "time limit reached inside an NLP solve or the replay; ended by the watchdog";
    PlanFile file = plan_record(timeout, a.scene, loaded.goals.size() > 1 ? loaded : scene, planner->name(), a.seed);
    if (!with_blockers)
      for (const auto& m : loaded.movables) file.fixed_movables.push_back(m.name);
    file.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    try {
      if (!a.out.empty()) write_plan_file(file, a.out);
    } catch (const std::exception& e) {
      std::cerr << "regrasp plan: " << e.what() << "\n";
    }
    print_report(a, scene, file, timeout, std::nullopt);
  });
  BlockerOptions blocker_options;
  blocker_options.max_depth = a.blocker_depth;
  blocker_options.grid_reasoning = !a.no_grid_reasoning;
  blocker_options.namo = !a.no_namo;
  GoalsPlanResult planned = plan_scene(loaded, method, options, termination, blocker_options, a.fixed_movables);
  PlanResult result = std::move(planned.result);
  const std::vector<std::string> moved = std::move(planned.moved);
  if (goals > 1 && !a.quiet && result.solved()) {
    std::cout << "goal order:";
    for (const auto& t : planned.order) std::cout << " " << t;
    std::cout << "\n";
  }

  // The loaded scene names every goal (Scene::goals) when there are several.
  PlanFile file = plan_record(result, a.scene, loaded.goals.size() > 1 ? loaded : scene, planner->name(), a.seed);
  for (const auto& m : loaded.movables)  // the movables the plan leaves where they start
    if (std::find(moved.begin(), moved.end(), m.name) == moved.end()) file.fixed_movables.push_back(m.name);
  if (!a.quiet && with_blockers) {
    std::cout << "moved blockers:";
    if (moved.empty()) std::cout << " none";
    for (const auto& m : moved) std::cout << " " << m;
    std::cout << "\n";
  }
  // The judge: a fresh replay of the returned plan in a new physics world, after the search, in the
  // loaded scene (its movables are bodies: a push of one fails). The search's own verdict on the same
  // plan, if it replayed it in the same scene, is kept beside it (search_validated) and never used.
  std::optional<sim::Verdict> verdict;
  if (result.solved() && !a.no_replay) {
    sim::ReplayOptions judge;
    judge.physics.strict_hold = strict_replay(spec);
    verdict = sim::replay(loaded, result.plan, judge);
    file.validated = verdict->validated;
    if (!with_blockers && loaded.movables.empty() && *accepted && (*accepted)->plan == result.plan)
      file.search_validated = (*accepted)->verdict.validated;
    if (!verdict->validated) ++file.failures["replay_rejected"];
  }
  watchdog.finish();
  file.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!a.out.empty()) write_plan_file(file, a.out);
  // The loaded scene when movables move: a transfer of one is drawn with its own shape.
  if (!a.picture.empty() && result.solved()) viz::write_plan_picture(with_blockers ? loaded : scene, result.plan, a.picture);
  if (!a.view.empty()) {  // the page replays the plan again, recording frames (a solved plan only)
    view::ViewOptions vo;
    vo.replay = !a.no_replay && result.solved();
    vo.grasps.count = a.grasps;
    view::write_page(view::plan_view(loaded, file, vo), a.view);
  }
  print_report(a, scene, file, result, verdict);
  if (!result.solved()) return 1;
  if (verdict && !verdict->validated) return 1;
  return 0;
}

}  // namespace

void add_plan_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* cmd = app.add_subcommand(
      "plan",
      "Plan the scene's task, then replay the plan in Bullet physics (unless --no-replay).\n"
      "Exit 0 only if solved and validated; 1 if not solved or the replay fails; 2 on bad input.");
  cmd->add_option("SCENE", args->scene,
                  "scene file (YAML or rai .g), with or without movables besides the object")
      ->required();
  cmd->add_flag("--fixed-movables", args->fixed_movables,
                "keep the movables besides the object fixed as obstacles where they start; without it\n"
                "the planner moves those that block the object's route (or the agent's) out of the way,\n"
                "each with its own plan by the same method, and names them in the report");
  cmd->add_option("--blocker-depth", args->blocker_depth,
                  "nesting of blocker moves: 1 moves the object's blockers, 2 also theirs, ...; 0 moves none")
      ->check(CLI::Range(0, 8))
      ->capture_default_str();
  cmd->add_flag("--no-grid-reasoning", args->no_grid_reasoning,
                "blocker search without its grid reasoning (README, \"Movables families\"): blockers in the\n"
                "order the route first touches them and parking places as found, as before issue 29");
  cmd->add_flag("--no-namo", args->no_namo,
                "blocker search without the NAMO search (planners/namo/namo_search.h) that orders the\n"
                "blockers and chooses their places: the rule stack alone, as before issue 29 item 2");
  cmd->add_option("--method", args->method,
                  "rmp: regrasp map + weight updates (Alg. 3); rmpfix: fixed map; rmpfree: no grasp\n"
                  "pose constraint; rnd: random placements; rndh: RND with the visibility heuristic.\n"
                  "Option sets may follow: METHOD+paper, +NAME, +no-NAME (NAME: see the flags below),\n"
                  "e.g. rmp+no-premap, rmpfix+tried")
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "random seed (same seed, same plan)")
      ->check(non_negative_integer())
      ->capture_default_str();
  cmd->add_option("--time-limit", args->time_limit, "wall-clock limit of the whole command (s)")
      ->capture_default_str();
  cmd->add_option("--max-nlp-solves", args->max_nlp_solves,
                  "stop (status timeout) after this many NLP solves: a budget that does not depend on wall time")
      ->check(CLI::Range(1, 1 << 30));
  cmd->add_option("-o,--out", args->out, "write PLAN.json here");
  cmd->add_option("--picture", args->picture, "write a picture of the plan (.png or .svg)");
  cmd->add_flag("--no-replay", args->no_replay, "skip the physics replay (validated: null)");
  cmd->add_flag("--strict-replay", args->strict_replay,
                "strict replay (METHOD+strict): the held object keeps its floor contact and friction, so the agent\n"
                "drags it (default: the floor is left out while it is held); the search's replays and the judge's");
  cmd->add_option("--view", args->view,
                  "write the viewer page (.html, as `regrasp view`) with the map, the plan beside its replay\n"
                  "and every refinement attempt of the search (node, grasp, cause)");
  cmd->add_option("--grasps", args->grasps, "K, grasp anchors of the regrasp map")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--max-depth", args->depth,
                  "deepest skeleton (pick/place pairs) of solve_lgp's tree search towards the goal")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_flag("-q,--quiet", args->quiet, "print nothing");
  char margin_help[96];
  std::snprintf(margin_help, sizeof margin_help, "clearance the optimizer keeps from static obstacles (m; default %g)",
                planner_nlp_defaults().margin_m);
  cmd->add_option("--margin", args->margin, margin_help)->check(finite_range(0.0, 1.0));
  char narrow_help[200];
  std::snprintf(narrow_help, sizeof narrow_help,
                "clearance of narrow passages (m; default %g): the map's feasibility clearance, and the "
                "optimizer's margin where no seed path keeps --margin (at most --margin)",
                clearance::kNarrowM);
  cmd->add_option("--narrow-margin", args->narrow_margin, narrow_help)->check(finite_range(0.0, 0.1));
  cmd->add_option("--clearance", args->clearance, kClearanceHelp)
      ->check(CLI::IsMember({"comfort", "contact"}))
      ->capture_default_str();
  // Additions beyond the paper (PlannerAdditions), each on by default where it applies.
  const std::string group =
      "Additions beyond the paper (--no-NAME = --method METHOD+no-NAME; METHOD+NAME switches one on)";
  cmd->add_flag("--paper", args->paper, "switch every addition below off (METHOD+paper)")->group(group);
  for (const auto& name : addition_names()) {
    cmd->add_flag_callback("--no-" + name, [args, name] { args->off.push_back(name); },
                           "switch off " + name + ": " + addition_summary(name))
        ->group(group);
  }
  cmd->add_flag("-v,--verbose", args->verbose, "trace every NLP attempt of the search on stderr");
  cmd->add_flag("--no-grasp-cache", args->no_grasp_cache, kNoGraspCacheHelp);
  cmd->callback([args, &exit_code] { exit_code = run_plan(*args); });
}

}  // namespace regrasp::cli
