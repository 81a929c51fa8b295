// `regrasp scenes`: the seeded generator of the generality scene families (dev and test sets).
#include <algorithm>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench/movable_families.h"
#include "bench/orientation_families.h"
#include "bench/scene_families.h"
#include "bench/yawed_families.h"
#include "cli/commands.h"
#include "core/error.h"

namespace regrasp::cli {

void add_scenes_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand(
      "scenes",
      "Generate generality problems (issue 12): scene families with random parameters, each problem a\n"
      "scene file classified by min_regrasps of a regrasp map (a problem whose map has no start-to-goal\n"
      "path is skipped). Writes OUT/<family>_<set>_<NNN>.yaml, the agent URDFs (OUT/robots/) and meshes\n"
      "(OUT/meshes/) they use, and OUT/MANIFEST (name family min_regrasps seed params).\n"
      "Families:\n"
      "  maze        random spanning-tree (depth-first) maze of N x N cells; corridors one cell wide,\n"
      "              a 2 x 2 room at every corner, junction and dead end\n"
      "  staircase   corridors alternately along +x and +y, a 2 x 2 room at each of K corners\n"
      "  serpentine  long corridors along +x and -x joined northwards, a room at each of K corners\n"
      "  slot        M walls with a slot the stick passes and the agent does not; the agent detours\n"
      "              through gaps of 2r + 2c above the chambers (c down to 0.01 m)\n"
      "Families with movables (issue 29; MANIFEST: name family label movables seed label_by params,\n"
      "label feasible|infeasible by construction or by a reference search without the planner):\n"
      "  doorways    rooms in a row, 1-6 doorways each plugged by a bar (in it or in front of it)\n"
      "  corridor    two rooms and a narrow corridor holding 1-6 boxes one behind the other\n"
      "  shutin      the agent in a closet (a plugged door), a corner behind two bars, or behind a lid\n"
      "              and a door\n"
      "  clutter     an open room with 5-20 movables (bars, boxes, cylinders, L compounds)\n"
      "  nested      a plugged doorway whose nearest parking places hold further movables\n"
      "  movables    all five in turn\n"
      "  doorways and corridor are infeasible by construction for one seed in five (a plug trapped in\n"
      "  a chamber of its passage); the planner must report those unsolved.\n"
      "Orientation families (issue 30; the yaw disc agent, which turns what it carries; MANIFEST: name\n"
      "family label needs_turn seed label_by params; a problem that needs a turn also gets a 2-DoF twin\n"
      "under OUT/2dof/, infeasible by construction):\n"
      "  piano       a bar of aspect 4:1 to 10:1 round the corner of a corridor narrower than it\n"
      "  turned-slot a stick that enters a slot only turned to the slot's axis\n"
      "  sofa        a box that passes a doorway narrower than it only turned\n"
      "  yawed-maze, yawed-staircase, yawed-serpentine, yawed-slot: the generality families with the\n"
      "              object started and the goal set at random yaw (uniform in [-pi, pi), goal\n"
      "              yaw_tolerance 0.2 rad), sizes capped so the reference decides them in seconds\n"
      "              (maze N <= 25, staircase K <= 16, serpentine K <= 16; runs and slot walls as\n"
      "              in the plain families)\n"
      "  yawed       the four yawed families in turn; orientation: all seven\n"
      "  Labelled by a reference flood over (x, y, yaw) that carries with one grasp (no map, no\n"
      "  regrasp); a candidate it cannot prove is skipped (counted on stderr).\n"
      "Sets: dev draws candidate seeds 1, 2, ... (tune on it), test 1000001, 1000002, ... (only report\n"
      "it), test2 2000001, 2000002, ... (the fresh range once a test set has been run and read: a used\n"
      "test set is development data), test3 3000001, ... (once test2 is spent); no two share a seed. Unset parameters are drawn per problem from\n"
      "the seed.\n"
      "Deterministic: the same options write the same files.\n"
      "Example: regrasp scenes --family all --set test2 --count 50 --out scenes/generality/test2");
  struct Args {
    std::string family = "all";
    std::string set = "dev";
    int count = 10;
    std::string out;
    double agent_radius = 0, corridor = 0, aspect = 0, object_size = 0, clearance = 0, voxel = 0.025;
    std::string shape;
    int size = 0, corners = 0, run = 0, walls = 0, grasps = 24, max_candidates = 1000;
    bool mesh_walls = false, quiet = false, infeasible = false;
    int movables = 0;
    std::string yaw = "none";
    std::string kind;
  };
  auto a = std::make_shared<Args>();
  cmd->add_option("--family", a->family,
                  "maze | staircase | serpentine | slot | all (each family in turn) | doorways | corridor | "
                  "shutin | clutter | nested | movables (the five movable families) | piano | turned-slot | sofa | yawed-maze | "
                  "yawed-staircase | yawed-serpentine | yawed-slot | yawed (those four) | orientation (all seven)")
      ->capture_default_str();
  cmd->add_option("--set", a->set, "dev (seeds from 1) | test (seeds from 1000001) | test2 (seeds from 2000001) | test3 (seeds from 3000001)")->capture_default_str();
  cmd->add_option("--count", a->count, "problems kept per family, >= 1")->capture_default_str();
  cmd->add_option("--out", a->out, "output folder (created)")->required();
  auto* o_radius = cmd->add_option("--agent-radius", a->agent_radius,
                                   "agent radius (m), [0.1, 0.25]; default: 0.10, 0.11, ..., 0.25 at random");
  auto* o_corridor = cmd->add_option("--corridor", a->corridor,
                                     "corridor (cell) width / agent diameter, [1.1, 3] (grid families); "
                                     "default: uniform in [1.15, 1.5]");
  auto* o_shape = cmd->add_option("--shape", a->shape,
                                  "object: box | stick | cylinder | ell (L-shaped mesh); default: at random "
                                  "(slot: stick only)");
  auto* o_aspect = cmd->add_option("--aspect", a->aspect, "stick length / width, [2, 5]; default: 2, 3, 4 or 5");
  auto* o_object = cmd->add_option("--object-size", a->object_size,
                                   "longest object side / corridor width, [0.2, 0.8] (grid families); default: "
                                   "uniform in [0.4, 0.7]");
  auto* o_size = cmd->add_option("--size", a->size, "maze: cells per side N, [7, 40]; default: uniform in [7, 40]");
  auto* o_corners = cmd->add_option("--corners", a->corners,
                                    "staircase / serpentine: corners K, [1, 60]; default: staircase [1, 32], "
                                    "serpentine [2, 32]");
  auto* o_run = cmd->add_option("--run", a->run,
                                "corridor cells between rooms: staircase [1, 8] (default [1, 3]), serpentine long "
                                "runs [2, 40] (default [3, 12])");
  auto* o_walls = cmd->add_option("--walls", a->walls, "slot: dividing walls M, [1, 8]; default: [1, 4]");
  auto* o_clear = cmd->add_option("--clearance", a->clearance,
                                  "slot: clearance per side of the agent's detour gaps (m), [0.01, 0.1]; default: "
                                  "uniform in [0.01, 0.05]");
  auto* o_mesh = cmd->add_flag("--mesh-walls", a->mesh_walls,
                               "slot: dividing walls as STL meshes in millimetres (default: a third of the problems)");
  auto* o_yaw = cmd->add_option("--yaw", a->yaw,
                  "object start yaw: none (unturned, as the committed sets) | random (uniform in [-pi, pi), drawn\n"
                  "apart from the rest of the problem; redrawn up to 16 times if the turned object would start in a\n"
                  "wall, then unturned with params yaw=none-fits). The 2-DoF agent carries it as turned; no goal yaw")
      ->capture_default_str();
  cmd->add_option("--voxel", a->voxel, "voxel of the classifying regrasp map (m), > 0")->capture_default_str();
  cmd->add_option("--grasps", a->grasps, "grasp anchors K of the classifying map, [1, 64]")->capture_default_str();
  cmd->add_option("--max-candidates", a->max_candidates, "give up on a family after this many candidates")
      ->capture_default_str();
  cmd->add_flag("--quiet", a->quiet, "no per-candidate lines on stderr");
  auto* o_movables = cmd->add_option("--movables", a->movables,
                                     "doorways: doors [1, 6]; corridor: boxes [1, 6]; clutter: movables [5, 20]; "
                                     "default: at random in those ranges");
  auto* o_infeasible = cmd->add_option("--infeasible", a->infeasible,
                                       "doorways, corridor: true = every problem has a trapped plug (infeasible), "
                                       "false = none; default: one seed in five");
  auto* o_kind = cmd->add_option("--kind", a->kind, "piano: room (a corner room to turn in) | bend; default: room for "
                                 "two seeds in three");
  cmd->callback([=, &exit_code] {
    if (bench::is_orientation_family(a->family) || bench::is_yawed_family(a->family) || a->family == "orientation" ||
        a->family == "yawed") {
      for (const auto& [opt, name] : {std::pair(o_corridor, "--corridor"), std::pair(o_shape, "--shape"),
                                      std::pair(o_aspect, "--aspect"), std::pair(o_object, "--object-size"),
                                      std::pair(o_size, "--size"), std::pair(o_corners, "--corners"),
                                      std::pair(o_run, "--run"), std::pair(o_walls, "--walls"),
                                      std::pair(o_clear, "--clearance"), std::pair(o_mesh, "--mesh-walls"),
                                      std::pair(o_yaw, "--yaw"), std::pair(o_movables, "--movables"),
                                      std::pair(o_infeasible, "--infeasible")})
        if (opt->count())
          throw InputError(std::string(name) + ": does not apply to --family " + a->family + "; drop it");
      bench::OrientationFamilyOptions oo;
      if (o_radius->count()) oo.agent_radius = a->agent_radius;
      if (o_kind->count()) oo.kind = a->kind;
      std::vector<std::string> families{a->family};
      if (a->family == "orientation" || a->family == "yawed") {
        families = a->family == "yawed" ? std::vector<std::string>{} : bench::orientation_family_names();
        for (const auto& f : bench::yawed_family_names()) families.push_back(f);
      }
      const auto entries = bench::generate_orientation_set(a->out, families, a->set, a->count, oo, elapsed_log(a->quiet));
      std::cout << "wrote " << entries.size() << " problems to " << a->out << " (MANIFEST beside)\n";
      exit_code = 0;
      return;
    }
    if (o_kind->count()) throw InputError("--kind: applies to --family piano, not " + a->family + "; drop it");
    if (bench::is_movable_family(a->family) || a->family == "movables") {
      for (const auto& [opt, name] : {std::pair(o_corridor, "--corridor"), std::pair(o_shape, "--shape"),
                                      std::pair(o_aspect, "--aspect"), std::pair(o_object, "--object-size"),
                                      std::pair(o_size, "--size"), std::pair(o_corners, "--corners"),
                                      std::pair(o_run, "--run"), std::pair(o_walls, "--walls"),
                                      std::pair(o_clear, "--clearance"), std::pair(o_mesh, "--mesh-walls"),
                                      std::pair(o_yaw, "--yaw")})
        if (opt->count())
          throw InputError(std::string(name) + ": applies to the generality families, not --family " + a->family +
                           "; drop it");
      bench::MovableFamilyOptions mo;
      if (o_radius->count()) mo.agent_radius = a->agent_radius;
      if (o_movables->count()) mo.count = a->movables;
      if (o_infeasible->count()) mo.infeasible = a->infeasible;
      const auto families = a->family == "movables" ? bench::movable_family_names() : std::vector<std::string>{a->family};
      const auto entries = bench::generate_movable_set(a->out, families, a->set, a->count, mo, elapsed_log(a->quiet));
      std::cout << "wrote " << entries.size() << " problems to " << a->out << " (MANIFEST beside)\n";
      exit_code = 0;
      return;
    }
    for (const auto& [opt, name] : {std::pair(o_movables, "--movables"), std::pair(o_infeasible, "--infeasible")})
      if (opt->count())
        throw InputError(std::string(name) + ": applies to the movable families (doorways, corridor, clutter), not " +
                         a->family + "; drop it");
    bench::FamilySetOptions o;
    o.set = a->set;
    o.count = a->count;
    o.max_candidates = a->max_candidates;
    if (a->family == "all") {
      o.families = bench::family_names();
    } else {
      o.families = {a->family};
    }
    bench::FamilyOptions& f = o.family;
    if (o_radius->count()) f.agent_radius = a->agent_radius;
    if (o_corridor->count()) f.corridor = a->corridor;
    if (o_shape->count()) f.shape = a->shape;
    if (o_aspect->count()) f.aspect = a->aspect;
    if (o_object->count()) f.object_size = a->object_size;
    if (o_size->count()) f.size = a->size;
    if (o_corners->count()) f.corners = a->corners;
    if (o_run->count()) f.run = a->run;
    if (o_walls->count()) f.walls = a->walls;
    if (o_clear->count()) f.clearance = a->clearance;
    if (o_mesh->count()) f.mesh_walls = true;
    f.yaw = a->yaw;
    // Options of one family with another single family are mistakes, not silently ignored.
    const std::map<std::string, std::vector<std::pair<CLI::Option*, std::string>>> only{
        {"maze", {{o_size, "--size"}}},
        {"staircase", {{o_corners, "--corners"}, {o_run, "--run"}}},
        {"slot", {{o_walls, "--walls"}, {o_clear, "--clearance"}, {o_mesh, "--mesh-walls"}}}};
    if (a->family != "all") {
      const auto& names = bench::family_names();
      if (std::find(names.begin(), names.end(), a->family) == names.end())
        throw InputError("--family: unknown family `" + a->family + "`; use maze, staircase, serpentine, slot, all, doorways, corridor, shutin, clutter, nested, movables, piano, turned-slot, sofa, yawed-maze, yawed-staircase, yawed-serpentine, yawed-slot, yawed or orientation");
      for (const auto& [fam, opts] : only)
        for (const auto& [opt, name] : opts) {
          const bool shared = fam == "staircase" && a->family == "serpentine";
          if (opt->count() && a->family != fam && !shared)
            throw InputError(name + ": applies to --family " + fam + (fam == "staircase" ? " or serpentine" : "") +
                             ", not " + a->family + "; drop it or pass --family " + fam);
        }
      if (a->family == "slot")
        for (const auto& [opt, name] : {std::pair(o_corridor, "--corridor"), std::pair(o_object, "--object-size")})
          if (opt->count())
            throw InputError(std::string(name) + ": applies to the grid families (maze, staircase, serpentine), "
                             "not slot; drop it");
    }
    if (!(a->voxel > 0.0)) throw InputError("--voxel: must be a positive length (m); pass 0.025");
    if (a->grasps < 1 || a->grasps > 64) throw InputError("--grasps: must be in [1, 64]; pass 24");
    if (a->max_candidates < 1) throw InputError("--max-candidates: must be >= 1");
    o.classify.voxel = a->voxel;
    o.classify.grasps.count = a->grasps;
    const auto entries = bench::generate_family_set(a->out, o, elapsed_log(a->quiet));
    std::cout << "wrote " << entries.size() << " problems to " << a->out << " (MANIFEST beside)\n";
    exit_code = 0;
  });
}

}  // namespace regrasp::cli
