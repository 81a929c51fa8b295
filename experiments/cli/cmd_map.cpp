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
#include "map/se2/se2_map.h"
#include "viz/map_pictures.h"
#include "viz/se2_picture.h"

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
  std::string path_picture;  ///< --path-picture: the SE(2) map's path (agents with a yaw joint)
  bool no_esdf = false;
  bool no_grasp_cache = false;
  std::string clearance = "comfort";  ///< --clearance: comfort | contact (core/clearance.h)
  Se2MapOptions se2;                  ///< --yaw-bins, --turn-checks, --turn-weight (agents with a yaw joint)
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

const char* kind_name(Se2EdgeKind k) {
  return k == Se2EdgeKind::regrasp ? "regrasp" : k == Se2EdgeKind::turn ? "turn" : "transport";
}

nlohmann::json se2_json(const MapArgs& args, const Se2Map& m, const std::vector<double>& times) {
  nlohmann::json j;
  long long cells = 0, free_cells = 0, areas = 0;
  for (const RegraspMap& b : m.bins) {
    cells += b.grid.cells();
    free_cells += b.stats.free_cells;
    areas += static_cast<long long>(b.areas.size());
  }
  j["scene"] = args.scene;
  j["grasps"] = m.grasps.anchors.size();
  j["voxel"] = m.voxel();
  j["cells"] = cells;            // summed over the yaw bins
  j["free_cells"] = free_cells;
  j["areas"] = areas;
  j["nodes"] = m.nodes.size();
  j["edges"] = m.edges.size();  // regrasp, transport and turn
  j["min_regrasps"] = m.min_regrasps;
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(se2_map_fingerprint(m)));
  j["map_hash"] = hash;
  j["time_s"] = median(times);
  j["grasps_s"] = m.grasps_s;
  j["esdf_s"] = m.esdf_s;
  j["repeat"] = times.size();
  j["threads"] = args.map.threads;
  j["seed"] = args.seed;
  j["alpha"] = args.map.alpha;
  j["found"] = m.found();
  j["yaw_bins"] = m.bins.size();
  j["turn_checks"] = args.se2.turn_checks;
  j["turn_weight"] = args.se2.turn_weight;
  j["turn_links"] = m.turn_links;
  j["bin_yaws"] = m.bin_yaw;
  std::vector<int> turns_up(m.bins.size(), 0);  // turn links from bin b to b + 1
  for (const Se2Edge& e : m.edges)
    if (e.kind == Se2EdgeKind::turn) ++turns_up[m.nodes[e.a].bin];
  nlohmann::json per_bin = nlohmann::json::array();  // what each yaw bin holds
  for (size_t i = 0; i < m.bins.size(); ++i) {
    const RegraspMap& b = m.bins[i];
    per_bin.push_back({{"cells", b.grid.cells()}, {"free_cells", b.stats.free_cells}, {"areas", b.areas.size()},
                       {"nodes", b.nodes.size()}, {"goal_nodes", b.goal_nodes.size()}, {"turn_links_up", turns_up[i]}});
  }
  j["bins"] = per_bin;
  nlohmann::json goal_bins = nlohmann::json::array();
  for (size_t b = 0; b < m.goal_bin.size(); ++b)
    if (m.goal_bin[b]) goal_bins.push_back(b);
  j["goal_bins"] = goal_bins;
  j["path_regrasps"] = m.found() ? m.path_count(Se2EdgeKind::regrasp) : -1;
  j["path_turns"] = m.found() ? m.path_count(Se2EdgeKind::turn) : -1;
  j["path_cost"] = m.found() ? m.distance[m.path.front()] : -1.0;
  nlohmann::json anchors = nlohmann::json::array();
  for (const Vec2& u : m.grasps.anchors) anchors.push_back(vec(u));
  j["anchors"] = anchors;
  if (!m.grasps.yaws.empty()) j["grasp_yaws"] = m.grasps.yaws;  // optional extension: a box or several-shape agent
  nlohmann::json path = nlohmann::json::array();
  for (int n : m.path) path.push_back({{"bin", m.nodes[n].bin}, {"area", m.nodes[n].area}, {"grasp", m.nodes[n].grasp}});
  j["path"] = path;
  nlohmann::json steps = nlohmann::json::array();
  for (const Se2Step& s : m.steps) {
    nlohmann::json poses = nlohmann::json::array();
    for (const Pose2& p : s.object) poses.push_back({p.x, p.y, p.yaw});
    steps.push_back({{"kind", kind_name(s.kind)}, {"grasp", s.grasp}, {"from_bin", m.nodes[s.from].bin},
                     {"to_bin", m.nodes[s.to].bin}, {"object", poses}});
  }
  j["steps"] = steps;
  nlohmann::json levels = nlohmann::json::array();
  for (const Se2Level& l : m.levels)
    levels.push_back({{"voxel", l.voxel}, {"yaw_bins", l.bins}, {"nodes", l.nodes}, {"edges", l.edges}, {"turn_links", l.turn_links},
                      {"path", l.path}, {"bins_s", l.bins_s}, {"turns_s", l.turns_s}});
  j["levels"] = levels;
  return j;
}

/// `regrasp map` for an agent with a yaw joint: the SE(2) map (map/se2/se2_map.h).
int run_se2_map(const MapArgs& args, const Scene& scene, const CollisionWorld& world) {
  std::optional<Se2Map> result;
  std::vector<double> times;
  Se2MapOptions options = args.se2;
  options.map = args.map;
  try {
    for (int i = 0; i < args.repeat; ++i) {
      result = build_se2_map(world, args.grasps, options);
      times.push_back(result->total_s);
    }
  } catch (const TimeLimitReached& e) {
    std::fprintf(stderr, "%s: %s (--time-limit %g s)\n", args.scene.c_str(), e.what(), args.time_limit);
    return 1;
  }
  const Se2Map& m = *result;
  const nlohmann::json j = se2_json(args, m, times);
  std::printf("%s: SE(2) map, %zu yaw bins of %.1f deg, K %zu, voxel %.4f m (%zu level%s), %lld cells, %lld free, "
              "%lld areas, %zu nodes, %zu edges, %d turn links\n",
              scene.name.c_str(), m.bins.size(), 360.0 / static_cast<double>(m.bins.size()), m.grasps.anchors.size(),
              m.voxel(), m.levels.size(), m.levels.size() == 1 ? "" : "s", j["cells"].get<long long>(),
              j["free_cells"].get<long long>(), j["areas"].get<long long>(), m.nodes.size(), m.edges.size(),
              m.turn_links);
  if (m.found())
    std::printf("min_regrasps %d; best path: %d regrasp(s), %d turn(s) (%+.1f deg in all), %zu nodes\n", m.min_regrasps,
                j["path_regrasps"].get<int>(), j["path_turns"].get<int>(),
                (m.steps.back().object.back().yaw - m.start_yaw) * 180.0 / M_PI, m.path.size());
  else
    std::printf("min_regrasps -1; best path: none\nwhy no path (at the first level, voxel %.4f m): %s\n", m.voxel(),
                m.start_nodes.empty()  ? "the object's start has no feasible grasp (no agent pose touching it is free)"
                : m.goal_nodes.empty() ? "no object position in the goal has a feasible grasp at a goal yaw"
                                       : "no chain of transfers, turns and regrasps joins the start's grasps to the goal's");
  std::printf("time %.4f s%s: grasps %.4f, esdf %.4f, bins %.4f, turn links %.4f (last level)\n", j["time_s"].get<double>(),
              args.repeat > 1 ? (" (median of " + std::to_string(args.repeat) + ")").c_str() : "", m.grasps_s, m.esdf_s,
              m.levels.back().bins_s, m.levels.back().turns_s);
  if (!args.json.empty()) {
    std::ofstream out(args.json);
    if (!out) throw InputError(args.json + ": cannot write the JSON file (is the folder writable?)");
    out << j.dump(2) << "\n";
  }
  if (!args.picture.empty() || !args.graph_picture.empty())
    std::printf("pictures: bin 0 (the start yaw) only; the path's other bins are not drawn\n");
  if (!args.path_picture.empty()) viz::write_se2_path_picture(scene, m, args.path_picture);
  if (!args.picture.empty()) viz::write_segmentation_picture(scene, m.bins[0], args.picture);
  if (!args.graph_picture.empty()) viz::write_graph_picture(scene, m.bins[0], {}, args.graph_picture);
  if (!args.grasps_picture.empty()) viz::write_grasps_picture(scene, m.grasps, args.grasps_picture);
  if (!args.esdf_picture.empty()) {
    const Esdf esdf(scene, map_esdf_voxel(scene, args.map));
    viz::write_esdf_picture(scene, esdf, args.esdf_picture);
  }
  return m.found() ? 0 : 1;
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
  for (const std::string* picture :
       {&args.picture, &args.esdf_picture, &args.graph_picture, &args.grasps_picture, &args.path_picture}) {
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
  if (scene.agent.yaw) return run_se2_map(args, scene, world);
  if (!args.path_picture.empty())
    throw InputError(args.scene + ": robot: --path-picture draws an SE(2) map, and this agent has no yaw joint; "
                     "drop the option or use --graph-picture");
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
      "An agent with a yaw joint (DESIGN.md 2b) gets the SE(2) map: one such map per yaw bin (--yaw-bins,\n"
      "16, doubled with each finer voxel up to --max-yaw-bins), the object turned with the agent about its\n"
      "centre, turn links between neighbouring bins (a conservative swept check), Dijkstra over (bin, area,\n"
      "grasp); the summary and --json add yaw_bins, turn_links, path_regrasps, path_turns and the path's\n"
      "steps (object x, y, yaw). --path-picture draws that path; the other pictures show bin 0 (the start yaw).\n"
      "A box or several-shape agent (its body below the yaw joint) grasps with a fixed relative pose instead:\n"
      "--grasps K poses touching the object from K directions, facing it (no NLPs; --grasp-samples unused);\n"
      "its body is checked at each grasp's yaw and turns with the object; --json adds grasp_yaws (rad).\n"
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
  cmd->add_option("--yaw-bins", a->se2.bins,
                  "an agent with a yaw joint: yaw bins of the SE(2) map (1..1024; 1: no turns); ignored without one")
      ->capture_default_str();
  cmd->add_option("--max-yaw-bins", a->se2.max_bins,
                  "each voxel level without a path doubles the yaw bins up to this many (0: twice --yaw-bins)")
      ->capture_default_str();
  cmd->add_option("--turn-checks", a->se2.turn_checks,
                  "yaws checked per turn of one bin besides its start (1..64), each widened by the arc between two")
      ->capture_default_str();
  cmd->add_option("--turn-weight", a->se2.turn_weight, "added to the Eq. 4 weight of every turn link (>= 0)")
      ->capture_default_str();
  cmd->add_option("--json", a->json, "write the map summary as JSON");
  cmd->add_option("-o,--picture", a->picture, "segmentation picture (.png or .svg)");
  cmd->add_option("--esdf-picture", a->esdf_picture, "ESDF heat map picture (.png or .svg)");
  cmd->add_option("--graph-picture", a->graph_picture, "regrasp sequence over the scene (.png or .svg)");
  cmd->add_option("--grasps-picture", a->grasps_picture, "grasp NLP solutions and anchors (.png or .svg)");
  cmd->add_option("--path-picture", a->path_picture,
                  "an agent with a yaw joint: the SE(2) path, the object outlined along it as it turns (.png or .svg)");
  cmd->callback([a, esdf_voxel, &exit_code] {
    if (esdf_voxel->count() > 0) a->map.esdf_max_cells = std::numeric_limits<double>::infinity();  // exactly that voxel
    exit_code = run_map(*a);
  });
}

}  // namespace regrasp::cli
