// `regrasp view SCENE|PLAN.json|MAP.json|BENCH_DIR -o view.html`: the viewer page (experiments/view).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "core/error.h"
#include "core/plan.h"
#include "core/scene.h"
#include "view/view_page.h"
#include "view/views.h"

namespace regrasp::cli {
namespace {

struct ViewArgs {
  std::string input;
  std::string out;
  std::string scene;  ///< --scene: the scene of a plan or map file
  bool no_map = false;
  bool no_replay = false;
  int grasps = 24;
  std::uint64_t seed = 1;
  int max_frames = 4000;
};

/// The JSON in `file`, or an InputError naming it.
nlohmann::json read_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": not valid JSON (" + e.what() + "); give PLAN.json from `regrasp plan -o` "
                     "or MAP.json from `regrasp map --json`");
  }
}

/// A field of MAP.json as T, or an InputError naming the file and key.
template <typename T>
T map_field(const nlohmann::json& j, const std::string& key, const std::string& file) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null())
    throw InputError(file + ": " + key + ": missing; write the file again with `regrasp map SCENE --json FILE`");
  try {
    return it->get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(file + ": " + key + ": wrong type; write the file again with `regrasp map SCENE --json FILE`");
  }
}

/// MAP.json: the map rebuilt from its scene at the voxel and with the options the file records.
nlohmann::json map_file_view(const ViewArgs& a, const nlohmann::json& j, view::ViewOptions options) {
  const std::string& file = a.input;
  const std::filesystem::path scene_path =
      a.scene.empty() ? std::filesystem::path(map_field<std::string>(j, "scene", file)) : std::filesystem::path(a.scene);
  if (!std::filesystem::exists(scene_path))
    throw InputError(file + ": scene: '" + scene_path.string() + "' not found; pass --scene SCENE");
  const Scene loaded = load_scene(scene_path);
  options.grasps.count = map_field<int>(j, "grasps", file);
  options.grasps.seed = map_field<std::uint64_t>(j, "seed", file);
  options.map_options.voxel = options.map_options.min_voxel = map_field<double>(j, "voxel", file);
  options.map_options.alpha = map_field<double>(j, "alpha", file);
  options.map_options.regrasp_weight = map_field<double>(j, "regrasp_weight", file);
  options.map_options.feasibility.samples = map_field<int>(j, "samples", file);
  options.map_options.feasibility.epsilon = map_field<double>(j, "epsilon", file);
  nlohmann::json data = view::scene_view(loaded, options);
  data["kind"] = "map";
  data["map_file"] = j;
  return data;
}

nlohmann::json plan_file_view(const ViewArgs& a, const view::ViewOptions& options) {
  const PlanFile pf = read_plan_file(a.input);
  const std::filesystem::path scene_path = a.scene.empty() ? plan_scene_path(pf, a.input) : std::filesystem::path(a.scene);
  const Scene loaded = load_scene(scene_path);
  // A run that found no plan has no phases: its page shows the scene, the map and the attempts.
  if (!pf.plan.phases.empty() || pf.solved) check_plan_for_scene(pf, a.input, loaded, scene_path.string());
  else if (!pf.scene_name.empty() && pf.scene_name != loaded.name)
    throw InputError(a.input + ": scene_name: the plan file is for scene '" + pf.scene_name + "' but " +
                     scene_path.string() + " is scene '" + loaded.name + "'; give the scene it was planned for (--scene)");
  return view::plan_view(loaded, pf, options);
}

int run_view(const ViewArgs& a) {
  view::ViewOptions options;
  options.map = !a.no_map;
  options.replay = !a.no_replay;
  options.grasps.count = a.grasps;
  options.grasps.seed = a.seed;
  options.max_frames = a.max_frames;
  const std::filesystem::path input = a.input;
  if (!std::filesystem::exists(input))
    throw InputError(a.input + ": not found; give a scene (.yaml or .g), PLAN.json, MAP.json or a bench folder");
  nlohmann::json data;
  if (std::filesystem::is_directory(input)) {
    data = view::bench_view(input);
  } else if (input.extension() == ".json") {
    const nlohmann::json j = read_json(input);
    if (j.is_object() && j.contains("phases")) data = plan_file_view(a, options);
    else if (j.is_object() && j.contains("areas") && j.contains("voxel")) data = map_file_view(a, j, options);
    else
      throw InputError(a.input + ": neither PLAN.json (no 'phases') nor MAP.json (no 'areas' and 'voxel'); give the "
                       "file `regrasp plan -o` or `regrasp map --json` wrote");
  } else {
    data = view::scene_view(load_scene(input), options);
  }
  view::write_page(data, a.out);
  std::cout << "view: " << a.out << " (" << std::filesystem::file_size(a.out) << " bytes; " << data["kind"].get<std::string>();
  for (const char* part : {"map", "plan", "replay", "attempts", "bench"})
    if (data.contains(part) && data["kind"] != part) std::cout << ", " << part;
  std::cout << ")\n";
  return 0;
}

}  // namespace

void add_view_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Write one self-contained HTML page (scripts and data inlined; it loads nothing when opened) that\n"
      "shows a scene and its regrasp map (areas, phi per grasp, toggled by layer), a plan animated on a\n"
      "timeline beside its physics replay (tracking error over time), the refinement attempts of a run\n"
      "filterable by cause, or a bench folder's tables and time-vs-regrasps plot (sortable).\n"
      "Exit 0 when written, 2 on bad input.");
  cmd->add_option("INPUT", args->input,
                  "a scene (.yaml or rai .g), PLAN.json (`regrasp plan -o`), MAP.json (`regrasp map --json`)\n"
                  "or a bench folder (`regrasp bench --out DIR`)")
      ->required();
  cmd->add_option("-o,--out", args->out, "the page to write (.html)")->required();
  cmd->add_option("--scene", args->scene, "the scene of PLAN.json or MAP.json (default: the file's `scene` field)");
  cmd->add_flag("--no-map", args->no_map, "leave the regrasp map out (it is rebuilt, as `regrasp map` builds it)");
  cmd->add_flag("--no-replay", args->no_replay, "leave the physics replay of a plan out");
  cmd->add_option("--grasps", args->grasps, "K, grasp anchors of the map of a scene")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of the map of a scene (a plan's map uses the plan's seed)")
      ->check(non_negative_integer())
      ->capture_default_str();
  cmd->add_option("--max-frames", args->max_frames, "replay frames recorded at most (long plans: fewer per second)")
      ->check(CLI::Range(10, 100000))
      ->capture_default_str();
  cmd->callback([args, &exit_code] { exit_code = run_view(*args); });
}

}  // namespace regrasp::cli
