// regrasp.plan, regrasp.replay and their value types: Plan (PLAN.json), Phase, PlanStats,
// PlanResult, Verdict.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/plan.h"
#include "planners/blockers.h"
#include "planners/goals.h"
#include "planners/plan_record.h"
#include "planners/planner.h"
#include "sim/replay.h"
#include "viz/plan_picture.h"

#include "common.h"

namespace regrasp::python {

namespace {

// The strides step over a whole Waypoint, so its yaw (the 4th double, 0 unless the agent has a yaw
// joint) stays out of the (n, 3) view.
static_assert(sizeof(Waypoint) >= 3 * sizeof(double) && offsetof(Waypoint, t) == 0 &&
                  offsetof(Waypoint, x) == sizeof(double) && offsetof(Waypoint, y) == 2 * sizeof(double),
              "Phase.path views a std::vector<Waypoint> as an (n, 3) array [t, x, y]");
static_assert(offsetof(Waypoint, yaw) == 3 * sizeof(double), "Phase.yaw views the 4th double of every Waypoint");

/// What plan() returns: how the solve ended, its PLAN.json record and its counters.
struct PlanOutcome final {
  PlanStatus status = PlanStatus::kError;
  std::string message;
  PlanFile plan;
  PlanStats stats;
};

PlanOutcome plan(const std::shared_ptr<Scene>& scene, const std::string& method, std::uint64_t seed,
                 double time_limit, int grasps, int max_depth, std::optional<int> max_nlp_solves, bool verbose,
                 bool validate, const std::string& clearance, int blocker_depth, bool grid_reasoning, bool namo) {
  if (!(time_limit > 0.0) || !std::isfinite(time_limit))
    throw InputError("plan: time_limit: must be a positive number of seconds");
  if (max_nlp_solves && *max_nlp_solves < 1) throw InputError("plan: max_nlp_solves: must be >= 1");
  if (blocker_depth < 0 || blocker_depth > 8) throw InputError("plan: blocker_depth: must be in [0, 8]");
  require_round_agent(scene->agent, "plan()");
  clearance::Model model = clearance::Model::kComfort;
  if (!clearance::parse(clearance, model))
    throw InputError("plan: clearance: unknown model '" + clearance + "'; use 'comfort' or 'contact'");
  // The contact model as a method option set (METHOD+contact), named so in the Plan's method.
  const std::string named =
      model == clearance::Model::kContact && clearance_model(parse_method(method)) != model ? method + "+contact"
                                                                                              : method;
  PlannerOptions options;
  options.seed = seed;
  options.clearance = clearance_model(parse_method(named));
  options.grasps.count = grasps;
  options.lgp.max_depth = max_depth;
  options.verbose = verbose;
  if (validate) {  // a replay inside the search stops at the time limit
    sim::ReplayOptions during;
    during.physics.strict_hold = strict_replay(parse_method(named));  // METHOD+strict
    during.deadline = Termination::after(std::min(time_limit, 1e7)).deadline;
    options.validate = sim::plan_validator(during);
  }
  auto planner = make_planner(named, options);  // InputError for an unknown method
  PlanOutcome out;
  run_released(
      [&](const std::atomic<bool>& cancel) {
        Termination termination = Termination::after(std::min(time_limit, 1e7));
        if (max_nlp_solves) termination.max_nlp_solves = *max_nlp_solves;
        termination.cancel = &cancel;
        // The same as `regrasp plan` (planners/goals.h plan_scene): with movables besides the
        // target, the blocker search and every goal.
        BlockerOptions blockers;
        blockers.max_depth = blocker_depth;
        blockers.grid_reasoning = grid_reasoning;
        blockers.namo = namo;
        GoalsPlanResult b = plan_scene(*scene, named, options, termination, blockers);
        PlanResult result = std::move(b.result);
        const std::vector<std::string> moved = std::move(b.moved);
        out.status = result.status;
        out.message = result.message;
        out.stats = result.stats;
        out.plan = plan_record(result, scene->file.string(), *scene, planner->name(), seed);
        for (const auto& m : scene->movables)  // the movables the plan leaves where they start
          if (std::find(moved.begin(), moved.end(), m.name) == moved.end()) out.plan.fixed_movables.push_back(m.name);
      },
      /*solver_lock=*/true);
  return out;
}

std::string source_of(const py::object& plan) {
  return py::hasattr(plan, "_source") ? plan.attr("_source").cast<std::string>() : std::string("plan");
}

sim::Verdict replay(const std::shared_ptr<Scene>& scene, const py::object& plan_object,
                    const std::optional<std::filesystem::path>& frames,
                    const std::optional<std::filesystem::path>& strobe, bool strict) {
  const PlanFile& file = plan_object.cast<const PlanFile&>();
  check_plan_for_scene(file, source_of(plan_object), *scene, scene->file.string());
  sim::ReplayOptions options;
  if (frames) options.frames_dir = *frames;
  if (strobe) options.strobe_file = *strobe;
  options.physics.strict_hold = strict;
  const Plan copy = file.plan;  // the replay runs without the GIL: no Python thread can touch it
  sim::Verdict verdict;
  run_released([&](const std::atomic<bool>&) { verdict = sim::replay(*scene, copy, options); },
               /*solver_lock=*/false);
  return verdict;
}

py::dict failures_to_py(const std::array<int, kFailureCauses>& failures) {
  py::dict d;
  for (int c = 1; c < kFailureCauses; ++c)
    if (const int n = failures[static_cast<size_t>(c)]; n > 0) d[to_string(static_cast<FailureCause>(c))] = n;
  return d;
}

/// Per phase of `plan`: for a transfer, (n, 4) [t, x, y, yaw] of the object it carries (viz::carried_pose,
/// the object's yaw in the world: its start yaw plus every turn of the transfers before); None for a transit.
py::list object_poses(const PlanFile& f, const Scene& scene) {
  std::map<std::string, double> turned;  // per movable: its yaw relative to its start shape (rad)
  auto start_yaw = [&](const std::string& name) {
    if (name == scene.object.name) return scene.object.yaw;
    for (const MovableObject& m : scene.movables)
      if (m.name == name) return m.yaw;
    throw InputError("object_poses: the plan moves '" + name + "', which scene '" + scene.name +
                     "' has no movable of; pass the scene the plan was made for");
  };
  py::list out;
  for (const Phase& ph : f.plan.phases) {
    if (ph.kind != PhaseKind::kTransfer) {
      out.append(py::none());
      continue;
    }
    const std::string name = ph.object.empty() ? scene.object.name : ph.object;
    const double yaw0 = start_yaw(name);
    double& rel = turned[name];
    std::vector<double> v;
    v.reserve(4 * ph.path.size());
    for (const Waypoint& w : ph.path) {
      const Pose2 p = viz::carried_pose(ph, rel, w);
      v.insert(v.end(), {w.t, p.x, p.y, yaw0 + p.yaw});
    }
    if (!ph.path.empty()) rel = viz::carried_pose(ph, rel, ph.path.back()).yaw;
    out.append(owned_array<double, 2>(std::move(v), {static_cast<py::ssize_t>(ph.path.size()), 4}));
  }
  return out;
}

py::object phase_grasp(const Phase& p) { return p.grasp ? py::object(to_py(*p.grasp)) : py::object(py::none()); }

void bind_phase(py::module_& m) {
  py::class_<Phase>(m, "Phase",
                    "One phase of a plan: the agent moves alone (transit) or carries the object rigidly (transfer: "
                    "object centre = agent centre - grasp).")
      .def_property_readonly("kind",
                             [](const Phase& p) { return p.kind == PhaseKind::kTransfer ? "transfer" : "transit"; })
      .def_property_readonly("grasp", &phase_grasp, "p_OA (x, y) (m) of a transfer, None in a transit")
      .def_readonly("object", &Phase::object,
                    "name of the movable a transfer carries ('' in a transit; '' in an old plan: the target)")
      .def_property_readonly(
          "fallbacks", [](const Phase& p) { return fallback_names(p.fallbacks); },
          "the fallbacks that made this phase (seed, acceptable, unconverged-window, free-grasp); [] for none")
      .def_property_readonly(
          "path",
          [](py::object self) {
            const auto& p = self.cast<const Phase&>();
            return readonly_view<double, 2>(reinterpret_cast<const double*>(p.path.data()),
                                            {static_cast<py::ssize_t>(p.path.size()), 3},
                                            {sizeof(Waypoint), sizeof(double)}, self);
          },
          "(n, 3) float64: agent waypoints [t (s), x (m), y (m)] (a view)")
      .def_property_readonly(
          "yaw",
          [](py::object self) {
            const auto& p = self.cast<const Phase&>();
            return readonly_view<double, 1>(p.path.empty() ? nullptr : &p.path.front().yaw,
                                            {static_cast<py::ssize_t>(p.path.size())}, {sizeof(Waypoint)}, self);
          },
          "(n,) float64: the agent's yaw joint at each waypoint (rad; 0 for an agent without one) (a view)")
      .def_property_readonly(
          "object_path",
          [](const Phase& p) {
            std::vector<double> v;
            const Vec2 g = p.grasp.value_or(Vec2::Zero());
            for (const Waypoint& w : p.path) {
              v.push_back(w.t);
              v.push_back(w.x - g.x());
              v.push_back(w.y - g.y());
            }
            return owned_array<double, 2>(std::move(v), {static_cast<py::ssize_t>(p.path.size()), 3});
          },
          "(n, 3) float64 [t, x, y]: the object centre along a transfer (agent - grasp); in a transit the agent "
          "path, as the object rests. For an agent that turns what it carries use Plan.object_poses(scene).")
      .def("__repr__", [](const Phase& p) {
        return std::string("<regrasp.Phase ") + (p.kind == PhaseKind::kTransfer ? "transfer" : "transit") + ", " +
               std::to_string(p.path.size()) + " waypoints>";
      });
}

void bind_plan_file(py::module_& m) {
  py::class_<PlanFile>(m, "Plan", py::dynamic_attr(),
                       "A plan with its PLAN.json record (DESIGN.md section 3): what `regrasp plan -o` writes and "
                       "`regrasp replay` reads.")
      .def_static(
          "load",
          [](const std::filesystem::path& path) {
            py::object plan = py::cast(read_plan_file(path));
            plan.attr("_source") = path.string();  // replay() names the file in its errors, as the command does
            return plan;
          },
          py::arg("path"), "Reads PLAN.json. Raises InputError naming the file and the field.")
      .def(
          "save", [](const PlanFile& f, const std::filesystem::path& path) { write_plan_file(f, path); },
          py::arg("path"),
           "Writes PLAN.json (replayable with `regrasp replay PATH`).")
      .def_readwrite("scene", &PlanFile::scene, "scene path as given")
      .def_readwrite("scene_name", &PlanFile::scene_name)
      .def_readwrite("method", &PlanFile::method)
      .def_readwrite("seed", &PlanFile::seed)
      .def_readwrite("solved", &PlanFile::solved)
      .def_readwrite("validated", &PlanFile::validated, "True/False after a replay, None if not replayed")
      .def_readwrite("search_validated", &PlanFile::search_validated,
                     "the search's own replay of this plan (True/False), None if it did not replay it; "
                     "`validated` is the judge's (a fresh replay), never this")
      .def_readwrite("status", &PlanFile::status, "solved | timeout | infeasible | exhausted | error")
      .def_readwrite("time_s", &PlanFile::time_s)
      .def_readwrite("map_time_s", &PlanFile::map_time_s)
      .def_readwrite("refine_time_s", &PlanFile::refine_time_s)
      .def_readwrite("nlp_solves", &PlanFile::nlp_solves)
      .def_readwrite("regrasps", &PlanFile::regrasps)
      .def_readwrite("failures", &PlanFile::failures, "failed refinement calls by cause")
      .def_readwrite("fixed_movables", &PlanFile::fixed_movables,
                     "movables besides the target that the plan leaves where they start")
      .def_property_readonly(
          "phases",
          [](py::object self) {
            py::list l;
            for (const Phase& p : self.cast<const PlanFile&>().plan.phases)
              l.append(py::cast(&p, py::return_value_policy::reference_internal, self));
            return l;
          },
          "list of Phase")
      .def_property_readonly("duration", [](const PlanFile& f) { return f.plan.duration(); }, "s")
      .def_property_readonly(
          "with_yaw", [](const PlanFile& f) { return f.plan.with_yaw; },
          "True iff the agent has a yaw joint: PLAN.json waypoints are [t, x, y, yaw] (Phase.yaw)")
      .def("object_poses", &object_poses, py::arg("scene"),
           "Per phase: for a transfer an (n, 4) float64 array [t (s), x (m), y (m), yaw (rad)] of the object it "
           "carries (centre = agent - R(yaw) grasp, turned as the agent turns; yaw in the world, from the object's "
           "start yaw), None for a transit. Raises InputError if the plan moves a movable `scene` lacks.")
      .def("to_dict", [](const PlanFile& f) { return to_py(to_json(f)); }, "the PLAN.json content")
      .def(
          "picture",
          [](const PlanFile& f, const std::shared_ptr<Scene>& scene, int width_px) {
            return png_bytes([&](const std::filesystem::path& path) {
              viz::write_plan_picture(*scene, f.plan, path, width_px);
            });
          },
          py::arg("scene"), py::arg("width") = 900, "A picture of the plan over its scene as PNG bytes.")
      .def("__repr__", [](const PlanFile& f) {
        return "<regrasp.Plan " + f.method + " on '" + f.scene_name + "': " + f.status + ", " +
               std::to_string(f.plan.phases.size()) + " phases, " + std::to_string(f.regrasps) + " regrasps>";
      });
}

void bind_results(py::module_& m) {
  py::class_<PlanStats>(m, "PlanStats", "Counters and wall times (s) of one solve.")
      .def_readonly("total_s", &PlanStats::total_s)
      .def_readonly("map_s", &PlanStats::map_s, "regrasp map construction, grasps included (RMP family)")
      .def_readonly("refine_s", &PlanStats::refine_s)
      .def_readonly("nlp_solves", &PlanStats::nlp_solves)
      .def_readonly("regrasps", &PlanStats::regrasps)
      .def_readonly("nodes_expanded", &PlanStats::nodes_expanded)
      .def_readonly("configurations", &PlanStats::configurations)
      .def_readonly("min_regrasps", &PlanStats::min_regrasps, "the map's fewest regrasps (RMP family), else -1")
      .def_readonly("regrasps_before_shortcut", &PlanStats::regrasps_before_shortcut,
                    "regrasps of the plan the search found before the shortcut addition shortened it, else -1")
      .def_readonly("shortcut_s", &PlanStats::shortcut_s, "time spent shortening the plan (s, part of refine_s)")
      .def_property_readonly("failures", [](const PlanStats& s) { return failures_to_py(s.failures); },
                             "failed refinement calls by cause");

  py::class_<PlanOutcome>(m, "PlanResult", "What plan() returns.")
      .def_property_readonly("status", [](const PlanOutcome& o) { return to_string(o.status); },
                             "solved | timeout | infeasible | exhausted | error")
      .def_property_readonly("solved", [](const PlanOutcome& o) { return o.status == PlanStatus::kSolved; })
      .def_readonly("message", &PlanOutcome::message, "one line: why it stopped")
      .def_property_readonly(
          "plan", [](py::object self) { return py::cast(&self.cast<PlanOutcome&>().plan,
                                                        py::return_value_policy::reference_internal, self); },
          "the Plan (empty phases unless solved)")
      .def_property_readonly(
          "stats", [](py::object self) { return py::cast(&self.cast<const PlanOutcome&>().stats,
                                                         py::return_value_policy::reference_internal, self); })
      .def("__repr__", [](const PlanOutcome& o) {
        return "<regrasp.PlanResult " + to_string(o.status) + ": " + o.message + ">";
      });

  py::class_<sim::Verdict>(m, "Verdict", "The physics replay's verdict (sim/replay.h).")
      .def_readonly("validated", &sim::Verdict::validated)
      .def_readonly("goal_reached", &sim::Verdict::goal_reached)
      .def_readonly("object_at_rest", &sim::Verdict::object_at_rest)
      .def_readonly("grasps_touched", &sim::Verdict::grasps_touched)
      .def_readonly("max_penetration_m", &sim::Verdict::max_penetration_m)
      .def_readonly("max_object_drift_m", &sim::Verdict::max_object_drift_m)
      .def_readonly("max_tracking_error_m", &sim::Verdict::max_tracking_error_m)
      .def_readonly("max_bounds_violation_m", &sim::Verdict::max_bounds_violation_m)
      .def_readonly("max_grasp_distance_m", &sim::Verdict::max_grasp_distance_m)
      .def_readonly("max_grasp_offset_error_m", &sim::Verdict::max_grasp_offset_error_m)
      .def_readonly("failure_reason", &sim::Verdict::failure_reason)
      .def_readonly("failure_time_s", &sim::Verdict::failure_time_s)
      .def_readonly("failure_phase", &sim::Verdict::failure_phase)
      .def_property_readonly("failures", [](const sim::Verdict& v) { return to_py(sim::to_json(v)["failures"]); },
                             "first failure of each check: [{'check', 'reason', 'time_s', 'phase'}, ...]")
      .def_property_readonly("final_object_pose", [](const sim::Verdict& v) {
        return py::make_tuple(v.final_object_pose.x, v.final_object_pose.y, v.final_object_pose.yaw);
      })
      .def_property_readonly("final_agent_position",
                             [](const sim::Verdict& v) { return to_py(v.final_agent_position); })
      .def_readonly("final_object_speed_mps", &sim::Verdict::final_object_speed_mps)
      .def_readonly("simulated_time_s", &sim::Verdict::simulated_time_s)
      .def_readonly("steps", &sim::Verdict::steps)
      .def_readonly("frames_written", &sim::Verdict::frames_written)
      .def_readonly("state_hash", &sim::Verdict::state_hash)
      .def("to_dict", [](const sim::Verdict& v) { return to_py(sim::to_json(v)); },
           "as `regrasp replay --json` writes it")
      .def("__str__", &sim::describe)
      .def("__repr__", [](const sim::Verdict& v) {
        return std::string("<regrasp.Verdict validated=") + (v.validated ? "True" : "False") + ">";
      });
}

}  // namespace

void bind_plan(py::module_& m) {
  bind_phase(m);
  bind_plan_file(m);
  bind_results(m);
  const PlannerOptions defaults;
  m.def("plan", &plan, py::arg("scene"), py::arg("method") = "rmp", py::arg("seed") = 1,
        py::arg("time_limit") = 60.0, py::arg("grasps") = defaults.grasps.count,
        py::arg("max_depth") = defaults.lgp.max_depth, py::arg("max_nlp_solves") = py::none(),
        py::arg("verbose") = false, py::arg("validate") = true, py::arg("clearance") = "comfort",
        py::arg("blocker_depth") = BlockerOptions{}.max_depth, py::arg("grid_reasoning") = BlockerOptions{}.grid_reasoning,
        py::arg("namo") = BlockerOptions{}.namo,
        "Plans the scene's task with one of regrasp.methods(), optionally with option sets such as "
        "'rmp+no-premap' or 'rmp+paper' (see `regrasp plan --help`), within time_limit (s). With validate "
        "(default), as `regrasp plan`, every plan the search completes is replayed in physics first and one the "
        "replay rejects is a failed step the search goes on from; call replay() for the verdict. validate=False: as "
        "`regrasp plan --no-replay`. Runs with the GIL released, one plan at a time in the process (Ipopt); Ctrl-C stops "
        "it (KeyboardInterrupt) after the refinement step under way. On a scene with movables besides the "
        "target, the movables in its way are moved first (as `regrasp plan`; Plan.fixed_movables lists those "
        "left where they start; blocker_depth, grid_reasoning=False and namo=False as `regrasp plan --blocker-depth N --no-grid-reasoning --no-namo`); with several goals (Scene.goals) each is planned in an order the search chooses. "
        "clearance: 'comfort' (default) or 'contact' (touching allowed, as rai and SeGMan plan; as `regrasp plan "
        "--clearance contact`, the method then named METHOD+contact). Method 'rmp+strict': the search's replays are "
        "strict (as `regrasp plan --strict-replay`; pass strict=True to replay() for the judge's). An unsolved problem is a result, not an error; bad input raises InputError.");
  m.def("replay", &replay, py::arg("scene"), py::arg("plan"), py::arg("frames_dir") = py::none(),
        py::arg("strobe") = py::none(), py::arg("strict") = false,
        "Replays the plan in Bullet physics (as `regrasp replay`) and returns the Verdict; strict=True as "
        "`regrasp replay --strict-replay` (the held object keeps its floor friction); frames_dir: PNG "
        "frames there, strobe: one overlaid picture (.png or .svg). Raises InputError for a plan of another "
        "scene. Runs with the GIL released.");
  m.def("methods", &planner_methods, "the base planner names plan() accepts (each may carry option sets)");
}

}  // namespace regrasp::python
