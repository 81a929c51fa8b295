// `regrasp replay PLAN.json [--scene SCENE] [--json FILE] [--frames DIR] [--fps N]`: physics replay.
#include <cstdio>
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
#include "sim/replay.h"

namespace regrasp::cli {
namespace {

struct ReplayArgs {
  std::string plan;
  std::string scene;
  std::string json;
  std::string frames;
  std::string strobe;
  double fps = 25.0;
  bool strict = false;  ///< --strict-replay: sim::PhysicsParams::strict_hold
};

void run_replay(const ReplayArgs& a, int& exit_code) {
  const PlanFile pf = read_plan_file(a.plan);
  const std::filesystem::path scene_path = a.scene.empty() ? plan_scene_path(pf, a.plan) : std::filesystem::path(a.scene);
  const Scene scene = load_scene(scene_path);
  check_plan_for_scene(pf, a.plan, scene, scene_path.string());

  sim::ReplayOptions opt;
  if (!a.frames.empty()) {
    opt.frames_dir = a.frames;
    opt.frame_interval_s = 1.0 / a.fps;
  }
  opt.strobe_file = a.strobe;
  opt.physics.strict_hold = a.strict;
  const sim::Verdict v = sim::replay(scene, pf.plan, opt);

  std::cout << "plan: " << a.plan << "  (" << pf.plan.phases.size() << " phases, " << pf.plan.duration()
            << " s)\nscene: " << scene.name << "  (" << scene_path.string() << ")\n"
            << sim::describe(v);
  if (!a.frames.empty()) std::cout << "frames: " << v.frames_written << " PNG files in " << a.frames << "\n";
  if (!a.strobe.empty()) std::cout << "strobe: " << a.strobe << "\n";
  if (!a.json.empty()) {
    nlohmann::json j = sim::to_json(v);
    j["plan"] = a.plan;
    j["scene"] = scene_path.string();
    j["scene_name"] = scene.name;
    std::ofstream out(a.json);
    if (!out) throw InputError(a.json + ": cannot write the verdict JSON (is the folder writable?)");
    out << j.dump(2) << "\n";
    if (!out) throw InputError(a.json + ": writing the verdict JSON failed");
  }
  exit_code = v.validated ? 0 : 1;
}

}  // namespace

std::filesystem::path plan_scene_path(const PlanFile& pf, const std::string& plan_path) {
  if (pf.scene.empty())
    throw InputError(plan_path + ": scene: empty; pass the scene with --scene SCENE");
  const std::filesystem::path given = pf.scene;
  if (std::filesystem::exists(given)) return given;
  const std::filesystem::path beside = std::filesystem::path(plan_path).parent_path() / given;
  if (given.is_relative() && std::filesystem::exists(beside)) return beside;
  throw InputError(plan_path + ": scene: '" + pf.scene +
                   "' not found (neither from the current folder nor beside the plan); pass --scene SCENE");
}

void add_replay_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Replay PLAN.json in Bullet physics: the URDF agent's joint motors track the planned path, each\n"
      "transfer holds the object with a fixed constraint. Prints the verdict (validated: true|false).\n"
      "Exit 0 if validated, 1 if not, 2 on bad input (malformed plan, plan for another scene).");
  cmd->add_option("PLAN", args->plan, "plan file written by `regrasp plan -o`")->required();
  cmd->add_option("--scene", args->scene, "scene file (default: the plan's `scene` field)");
  cmd->add_option("--json", args->json, "write the verdict as JSON to this file");
  cmd->add_flag("--strict-replay", args->strict,
                "strict replay: the held object keeps its floor contact and friction (the agent drags it)");
  cmd->add_option("--frames", args->frames, "write PNG frames of the replay into this folder");
  cmd->add_option("--fps", args->fps, "frames per simulated second with --frames (default 25)")
      ->check(CLI::Range(0.1, 240.0));
  cmd->add_option("--strobe", args->strobe,
                  "write one picture (.png or .svg) of the whole replay: object and agent every 0.5 s overlaid");
  cmd->callback([args, &exit_code] { run_replay(*args, exit_code); });
}

}  // namespace regrasp::cli
