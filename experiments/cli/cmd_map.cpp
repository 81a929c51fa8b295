// `regrasp map SCENE ...`: grasp anchors, the regrasp map (Algorithms 1-2), JSON and pictures.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "collision/collision_world.h"
#include "collision/esdf.h"
#include "core/error.h"
#include "core/limits.h"
#include "core/scene.h"
#include "map/graph_search.h"
#include "map/regrasp_plans.h"
#include "viz/map_pictures.h"

namespace regrasp::cli {
namespace {

struct MapArgs {
  std::string scene;
  GraspOptions grasps;
  MapOptions map;
  std::uint64_t seed = 1;
  int repeat = 1;
  double time_limit = 120.0;
  std::string json, picture, esdf_picture, graph_picture, grasps_picture;
  bool no_esdf = false;
  bool no_grasp_cache = false;
  std::string clearance = "comfort";  ///< --clearance: comfort | contact (core/clearance.h)
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

nlohmann::json vec(const Vec2& p) { return nlohmann::json::array({p.x(), p.y()}); }

nlohmann::json to_json(const MapArgs& args, const Scene& scene, const RegraspPlans& r,
                       const std::vector<MapTimings>& runs) {
  auto med = [&](double MapTimings::*field) {
    std::vector<double> v;
    for (const auto& t : runs) v.push_back(t.*field);
    return median(v);
  };
  const RegraspMap& m = r.map;
  nlohmann::json j;
  j["scene"] = args.scene;
  j["grasps"] = m.grasps();
  j["voxel"] = m.grid.voxel;
  j["cells"] = m.grid.cells();
  j["free_cells"] = m.stats.free_cells;
  j["areas"] = m.areas.size();
  j["nodes"] = m.nodes.size();
  j["edges"] = m.edges.size();
  j["min_regrasps"] = r.min_regrasps;
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(map_fingerprint(m)));
  j["map_hash"] = hash;
  j["time_s"] = med(&MapTimings::total_s);
  j["grasps_s"] = med(&MapTimings::grasps_s);
  j["esdf_s"] = med(&MapTimings::esdf_s);
  j["scores_s"] = med(&MapTimings::scores_s);
  j["segment_s"] = med(&MapTimings::segment_s);
  j["graph_s"] = med(&MapTimings::graph_s);
  j["search_s"] = med(&MapTimings::search_s);
  j["final_level_s"] = med(&MapTimings::final_level_s);
  j["repeat"] = runs.size();
  j["threads"] = args.map.threads;
  j["seed"] = args.seed;
  j["alpha"] = args.map.alpha;
  j["regrasp_weight"] = args.map.regrasp_weight;
  j["samples"] = args.map.feasibility.samples;
  j["epsilon"] = args.map.feasibility.epsilon;
  j["esdf_voxel"] = args.map.use_esdf ? nlohmann::json(map_esdf_voxel(scene, args.map)) : nlohmann::json(nullptr);
  j["found"] = r.found();
  j["path_regrasps"] = r.found() ? count_regrasps(m, r.path) : -1;
  j["path_cost"] = r.found() ? r.state.distance[r.path.front()] : -1.0;
  nlohmann::json anchors = nlohmann::json::array();
  for (const Vec2& u : m.anchors) anchors.push_back(vec(u));
  j["anchors"] = anchors;
  nlohmann::json path = nlohmann::json::array();
  for (int n : r.path) path.push_back({{"area", m.nodes[n].area}, {"grasp", m.nodes[n].grasp}});
  j["path"] = path;
  nlohmann::json legs = nlohmann::json::array();
  for (const RegraspLeg& leg : regrasp_legs(m, r.path, scene.goal))
    legs.push_back({{"grasp", leg.grasp}, {"u", vec(m.anchors[leg.grasp])}, {"areas", leg.areas},
                    {"place", vec(leg.place)}});
  j["regrasp_sequence"] = legs;
  nlohmann::json levels = nlohmann::json::array();
  for (const MapLevel& l : r.levels)
    levels.push_back({{"voxel", l.voxel}, {"cells", l.cells}, {"free_cells", l.free_cells}, {"areas", l.areas},
                      {"nodes", l.nodes}, {"edges", l.edges}, {"path", l.path}, {"min_regrasps", l.min_regrasps}, {"scores_s", l.stats.scores_s},
                      {"segment_s", l.stats.segment_s}, {"graph_s", l.stats.graph_s},
                      {"esdf_decided", l.stats.checks.esdf_decided}, {"bullet_calls", l.stats.checks.bullet_calls}});
  j["levels"] = levels;
  j["failed_grasp_solves"] = r.grasps.failed_solves;
  return j;
}

int run_map(const MapArgs& in) {
  const auto t0 = std::chrono::steady_clock::now();
  MapArgs args = in;
  if (!(args.time_limit > 0.0) || !std::isfinite(args.time_limit))
    throw InputError("map: --time-limit: must be a positive number of seconds");
  const auto deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(std::min(args.time_limit, limits::kMaxTimeLimit)));
  args.grasps.deadline = args.map.deadline = deadline;
  args.grasps.seed = args.seed;
  args.map.feasibility.seed = args.seed;
  args.map.use_esdf = !args.no_esdf;
  if (args.clearance == "contact") args.map.feasibility.clearance_m = 0.0;  // clearance.h, the contact model
  args.grasps.cache = !args.no_grasp_cache;
  if (args.repeat < 1) throw InputError("map: --repeat " + std::to_string(args.repeat) + " must be >= 1");
  if (args.map.threads < 0) throw InputError("map: --threads must be >= 0 (0: all cores)");
  for (const std::string* picture : {&args.picture, &args.esdf_picture, &args.graph_picture, &args.grasps_picture}) {
    const std::string ext = std::filesystem::path(*picture).extension().string();
    if (!picture->empty() && ext != ".png" && ext != ".svg")
      throw InputError(*picture + ": picture must end in .png or .svg (got '" + ext + "')");
  }
  const Scene loaded = load_scene(args.scene);
  const Scene scene = movables_as_obstacles(loaded);  // the target's map among the resting movables
  if (!loaded.movables.empty())
    std::printf("%s: %zu movables besides the object '%s' are fixed obstacles in this map\n", loaded.name.c_str(),
                loaded.movables.size(), loaded.object.name.c_str());
  if (loaded.goals.size() > 1)
    std::printf("%s: %zu goals; this map is the first goal's: '%s' into its goal (regrasp plan plans every goal)\n",
                loaded.name.c_str(), loaded.goals.size(), loaded.object.name.c_str());
  const CollisionWorld world(scene);
  std::optional<RegraspPlans> result;
  std::vector<MapTimings> runs;
  try {
    for (int i = 0; i < args.repeat; ++i) {
      result = find_regrasp_plans(world, args.grasps, args.map);
      runs.push_back(result->timings);
    }
  } catch (const TimeLimitReached& e) {
    std::fprintf(stderr, "%s: %s (--time-limit %g s)\n", args.scene.c_str(), e.what(), args.time_limit);
    return 1;
  }
  const RegraspPlans& r = *result;
  nlohmann::json j = to_json(args, scene, r, runs);
  if (loaded.goals.size() > 1) j["target"] = loaded.object.name;  // optional extension: whose map this is
  if (!loaded.movables.empty()) {  // optional extension: which movables stood still as obstacles
    j["fixed_movables"] = nlohmann::json::array();
    for (const auto& m : loaded.movables) j["fixed_movables"].push_back(m.name);
  }

  std::printf("%s: K %d, voxel %.4f m (%zu level%s), %d cells, %d free, %zu areas, %zu nodes, %zu edges\n",
              scene.name.c_str(), r.map.grasps(), r.map.grid.voxel, r.levels.size(), r.levels.size() == 1 ? "" : "s",
              r.map.grid.cells(), r.map.stats.free_cells, r.map.areas.size(), r.map.nodes.size(), r.map.edges.size());
  std::printf("min_regrasps %d; best path: %s\n", r.min_regrasps,
              r.found() ? (std::to_string(j["path_regrasps"].get<int>()) + " regrasp(s), " +
                           std::to_string(r.path.size()) + " nodes").c_str()
                        : "none");
  if (!r.found()) {  // which end the map cannot hold the object at, at its finest voxel
    const char* why = r.map.start_nodes.empty()
                          ? "the object's start has no feasible grasp (no agent pose touching it is free)"
                      : r.map.goal_nodes.empty()
                          ? "no object position in the goal has a feasible grasp (the agent cannot hold it there)"
                          : "no chain of transfers and regrasps joins the start's grasps to the goal's";
    std::printf("why no path (at the first level, voxel %.4f m): %s\n", r.map.grid.voxel, why);
  }
  std::printf("time %.4f s%s: grasps %.4f, esdf %.4f, scores %.4f, segment %.4f, graph %.4f, search %.4f "
              "(final level %.4f)\n",
              j["time_s"].get<double>(), args.repeat > 1 ? (" (median of " + std::to_string(args.repeat) + ")").c_str() : "",
              j["grasps_s"].get<double>(), j["esdf_s"].get<double>(), j["scores_s"].get<double>(),
              j["segment_s"].get<double>(), j["graph_s"].get<double>(), j["search_s"].get<double>(),
              j["final_level_s"].get<double>());
  if (!args.json.empty()) {
    std::ofstream out(args.json);
    if (!out) throw InputError(args.json + ": cannot write the JSON file (is the folder writable?)");
    out << j.dump(2) << "\n";
  }
  if (!args.picture.empty()) viz::write_segmentation_picture(scene, r.map, args.picture);
  if (!args.graph_picture.empty()) viz::write_graph_picture(scene, r.map, r.path, args.graph_picture);
  if (!args.grasps_picture.empty()) viz::write_grasps_picture(scene, r.grasps, args.grasps_picture);
  if (!args.esdf_picture.empty()) {
    const Esdf esdf(scene, map_esdf_voxel(scene, args.map));
    viz::write_esdf_picture(scene, esdf, args.esdf_picture);
  }
  return r.min_regrasps >= 0 ? 0 : 1;
}

}  // namespace

void add_map_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "map",
      "Build the regrasp map of a scene (paper Alg. 1-2): K grasp anchors from Ipopt grasp NLPs and k-means,\n"
      "feasibility scores phi (Eq. 2) on a grid of object positions, areas of equal grasp signatures, the\n"
      "graph of (area, grasp) states with Eq. 4 weights, and Dijkstra to the goal. The voxel starts at\n"
      "--voxel and is halved until a start-to-goal path exists or it falls below --min-voxel.\n"
      "Prints a summary; --json writes grasps, voxel, cells, free_cells, areas, nodes, edges, min_regrasps,\n"
      "time_s and the per-stage times, the path and the regrasp sequence. Exit 0 if a path exists, 1 if not\n"
      "(or if --time-limit runs out).\n"
      "Example: regrasp map scenes/tunnel.yaml --json m.json -o m.png --graph-picture g.png");
  auto a = std::make_shared<MapArgs>();
  cmd->add_option("SCENE", a->scene,
                  "scene file (YAML, DESIGN.md section 2, or rai .g); movables besides the object are obstacles")
      ->required();
  cmd->add_option("--grasps", a->grasps.count, "K, number of grasp anchors (1..64)")->capture_default_str();
  cmd->add_option("--grasp-samples", a->grasps.samples, "grasp NLPs solved before clustering (>= K)")
      ->capture_default_str();
  cmd->add_option("--voxel", a->map.voxel, "first (coarsest) voxel v0 of Alg. 1 (m)")->capture_default_str();
  cmd->add_option("--min-voxel", a->map.min_voxel, "gamma: smallest voxel tried (m); >= --voxel: one level")
      ->capture_default_str();
  cmd->add_flag("--finer-while-fewer", a->map.finer_while_fewer,
                "after the first level with a path, halve the voxel again while the finer map needs fewer "
                "regrasps (what the planners do; Alg. 1 stops at the first path)");
  cmd->add_option("--alpha", a->map.alpha, "feasibility threshold: grasp valid iff phi >= alpha, in (0, 1]")
      ->capture_default_str();
  cmd->add_option("--samples", a->map.feasibility.samples, "B, perturbed grasps per score (1..255)")
      ->capture_default_str();
  cmd->add_option("--epsilon", a->map.feasibility.epsilon, "perturbation radius of the grasps (m)")
      ->capture_default_str();
  cmd->add_option("--regrasp-weight", a->map.regrasp_weight,
                  "added to every regrasp edge weight (0: the paper's Eq. 4 weights)")
      ->capture_default_str();
  auto* esdf_voxel = cmd->add_option("--esdf-voxel", a->map.esdf_voxel,
                                     "voxel of the ESDF pre-filter (m), used as given; without this option 0.02, coarser where "
                                     "the ESDF grid would exceed 1.5M cells (any ESDF voxel gives the same map)")
                         ->capture_default_str();
  cmd->add_option("--clearance", a->clearance,
                  "clearance model of the map's feasibility: comfort (4 mm, the default) or contact (0 mm)")
      ->check(CLI::IsMember({"comfort", "contact"}))
      ->capture_default_str();
  cmd->add_flag("--no-esdf", a->no_esdf, "ask Bullet for every check (no ESDF pre-filter)");
  cmd->add_flag("--no-grasp-cache", a->no_grasp_cache, kNoGraspCacheHelp);
  cmd->add_option("--seed", a->seed, "seed of the grasp starts, k-means++ and the perturbations")
      ->check(non_negative_integer())
      ->capture_default_str();
  cmd->add_option("--threads", a->map.threads, "threads of the ESDF and the scores, 0 = all cores")->capture_default_str();
  cmd->add_option("--repeat", a->repeat, "build N times and report median times")->capture_default_str();
  cmd->add_option("--time-limit", a->time_limit,
                  "wall-clock limit of the map construction, grasps included (s); exit 1 when it runs out")
      ->capture_default_str();
  cmd->add_option("--json", a->json, "write the map summary as JSON");
  cmd->add_option("-o,--picture", a->picture, "segmentation picture (.png or .svg)");
  cmd->add_option("--esdf-picture", a->esdf_picture, "ESDF heat map picture (.png or .svg)");
  cmd->add_option("--graph-picture", a->graph_picture, "regrasp sequence over the scene (.png or .svg)");
  cmd->add_option("--grasps-picture", a->grasps_picture, "grasp NLP solutions and anchors (.png or .svg)");
  cmd->callback([a, esdf_voxel, &exit_code] {
    if (esdf_voxel->count() > 0) a->map.esdf_max_cells = std::numeric_limits<double>::infinity();  // exactly that voxel
    exit_code = run_map(*a);
  });
}

}  // namespace regrasp::cli
