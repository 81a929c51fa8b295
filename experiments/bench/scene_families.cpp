/// \file Scene families for the generality sets (see scene_families.h): options, the shared helpers,
/// files and sets; the generators of the families are in family_grids.cpp and family_slot.cpp.
#include "bench/scene_families.h"

#include <algorithm>
#include <limits>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <utility>

#include "bench/family_generators.h"
#include "bench/regrasp_reference.h"
#include "bench/scene_emit.h"
#include "bench/rng.h"
#include "core/error.h"
#include "core/geometry.h"

namespace regrasp::bench {

namespace detail {

std::string fmt(const char* f, double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
std::string f3(double v) { return emit::num(v); }

double draw_radius(const FamilyOptions& o, Rng& rng) {
  return o.agent_radius ? *o.agent_radius : 0.10 + 0.01 * rng.below(16);
}

}  // namespace detail

namespace {

namespace fs = std::filesystem;
using detail::f3;
using detail::fmt;

// ---------------------------------------------------------------------------------------------
// Small helpers


std::string family_list() {
  std::string s;
  for (const auto& f : family_names()) s += f + ", ";
  return s + "all";
}

void check_range(const char* option, double v, double lo, double hi, const std::string& why = "") {
  if (!(v >= lo && v <= hi))
    throw InputError(std::string(option) + " " + fmt("%g", v) + ": must be in [" + fmt("%g", lo) + ", " +
                     fmt("%g", hi) + "]" + (why.empty() ? "" : " (" + why + ")"));
}

// ---------------------------------------------------------------------------------------------
// Files

void write_file(const fs::path& file, const std::string& text) {
  if (!file.parent_path().empty()) fs::create_directories(file.parent_path());
  std::ofstream f(file, std::ios::binary);
  f << text;
  if (!f) throw InputError(file.string() + ": cannot write; check --out and its permissions");
}

/// ASCII STL (millimetres) of an axis-aligned box centred at the origin, sizes in metres.
std::string box_stl_mm(const std::string& name, double sx, double sy, double sz) {
  const double hx = 500.0 * sx, hy = 500.0 * sy;
  const double v[8][3] = {{-hx, -hy, 0}, {hx, -hy, 0}, {hx, hy, 0}, {-hx, hy, 0},
                          {-hx, -hy, 1000.0 * sz}, {hx, -hy, 1000.0 * sz}, {hx, hy, 1000.0 * sz}, {-hx, hy, 1000.0 * sz}};
  const int faces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                            {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  std::ostringstream out;
  out << "solid " << name << "\n";
  for (const auto& f : faces) {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for (int k : f) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "      vertex %.1f %.1f %.1f\n", v[k][0], v[k][1], v[k][2]);
      out << buf;
    }
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << name << "\n";
  return out.str();
}

/// The object of `p` unturned, as the scene file's shape has it (the ell mesh as its two boxes).
Shape object_shape(const FamilyProblem& p) {
  if (p.shape == "cylinder") return CylinderShape{0.5 * p.object_x, p.object_h};
  if (p.shape != "ell") return BoxShape{Vec3(p.object_x, p.object_y, p.object_h)};
  const double k = p.object_x / 0.6;  // ell_mesh_obj(): boxes 0.6 x 0.1 at (0, -0.25), 0.1 x 0.5 at (-0.25, 0.05)
  return CompoundShape{{CompoundPart{BoxShape{Vec3(0.6 * k, 0.1 * k, p.object_h)}, Pose2{0.0, -0.25 * k, 0.0}},
                        CompoundPart{BoxShape{Vec3(0.1 * k, 0.5 * k, p.object_h)}, Pose2{-0.25 * k, 0.05 * k, 0.0}}}};
}

/// True iff the object of `p` turned by `yaw` starts free of the walls and the agent, inside the
/// bounds, and its centre can still reach the goal (what the scene loader checks).
bool turned_start_fits(const FamilyProblem& p, double yaw) {
  const Shape shape = turned(object_shape(p), yaw);
  const Vec2 start(p.object_start[0], p.object_start[1]);
  const Footprint object = footprint(shape, Pose2{start.x(), start.y(), 0.0});
  Rect box{start, start};  // the turned footprint's extent about its centre
  for (const auto& poly : object.polygons)
    for (const Vec2& v : poly) box = {box.lo.cwiseMin(v), box.hi.cwiseMax(v)};
  for (const auto& [c, r] : object.discs) box = {box.lo.cwiseMin(c - Vec2(r, r)), box.hi.cwiseMax(c + Vec2(r, r))};
  const Rect centres{Vec2(p.bounds[0], p.bounds[1]) + (start - box.lo), Vec2(p.bounds[2], p.bounds[3]) - (box.hi - start)};
  const Vec2 g(p.goal_center[0], p.goal_center[1]);
  const double h = 0.5 * p.goal_size;
  if (!centres.contains(start) || g.x() + h < centres.lo.x() || g.x() - h > centres.hi.x() ||
      g.y() + h < centres.lo.y() || g.y() - h > centres.hi.y())
    return false;
  Footprint agent;
  agent.discs.emplace_back(Vec2(p.agent_start[0], p.agent_start[1]), p.agent_radius);
  if (overlaps(object, agent)) return false;
  for (const auto* walls : {&p.walls, &p.mesh_walls})
    for (const WallBox& w : *walls)
      if (overlaps(object, footprint(BoxShape{Vec3(w.sx, w.sy, 0.4)}, Pose2{w.cx, w.cy, 0.0}))) return false;
  return true;
}

/// FamilyOptions::yaw "random": the first of kYawDraws uniform yaws (3 decimals) that fits.
void draw_start_yaw(FamilyProblem& p, Rng rng) {
  for (int i = 0; i < kYawDraws; ++i) {
    const double yaw = std::round(rng.uniform(-M_PI, M_PI) * 1000.0) / 1000.0;
    if (turned_start_fits(p, yaw)) {
      p.object_yaw = yaw;
      p.params += " yaw=" + fmt("%.3f", yaw);
      return;
    }
  }
  p.params += " yaw=none-fits";
}

}  // namespace

std::uint64_t family_seed(const std::string& family, std::uint64_t seed) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a of the family name, mixed with the seed
  for (char ch : family) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
  SplitMix64 g(h ^ seed);
  return g.next();
}

const std::vector<std::string>& family_names() {
  static const std::vector<std::string> f{"maze", "staircase", "serpentine", "slot"};
  return f;
}

const std::vector<std::string>& object_shapes() {
  static const std::vector<std::string> s{"box", "stick", "cylinder", "ell"};
  return s;
}

void check_family_options(const FamilyOptions& o) {
  const auto& fams = family_names();
  if (std::find(fams.begin(), fams.end(), o.family) == fams.end())
    throw InputError("--family: unknown family `" + o.family + "`; use one of " + family_list());
  if (o.yaw != "none" && o.yaw != "random")
    throw InputError("--yaw: unknown `" + o.yaw + "`; use none (unturned objects, the committed sets) or random "
                     "(start yaw uniform in [-pi, pi))");
  if (o.agent_radius) check_range("--agent-radius", *o.agent_radius, 0.1, 0.25, "m");
  if (o.corridor)
    check_range("--corridor", *o.corridor, 1.1, 3.0,
                "corridor width / agent diameter; below 1.1 the agent fits nowhere in the corridors");
  if (o.shape) {
    const auto& s = object_shapes();
    if (std::find(s.begin(), s.end(), *o.shape) == s.end())
      throw InputError("--shape: unknown shape `" + *o.shape + "`; use box, stick, cylinder or ell");
    if (o.family == "slot" && *o.shape != "stick")
      throw InputError("--shape " + *o.shape + ": the slot family pushes a stick through its slots; pass --shape stick");
  }
  if (o.aspect) check_range("--aspect", *o.aspect, 2.0, 5.0, "stick length / width");
  if (o.object_size) check_range("--object-size", *o.object_size, 0.2, 0.8, "longest object side / corridor width");
  if (o.size) check_range("--size", *o.size, 7, 40, "maze cells per side");
  if (o.corners) check_range("--corners", *o.corners, 1, 60);
  if (o.run) {
    if (o.family == "serpentine")
      check_range("--run", *o.run, 2, 40, "corridor cells of a serpentine's long runs");
    else
      check_range("--run", *o.run, 1, 8, "corridor cells between two staircase rooms");
  }
  if (o.walls) check_range("--walls", *o.walls, 1, 8);
  if (o.clearance) check_range("--clearance", *o.clearance, 0.01, 0.1, "m per side of the agent's detour gaps");
}

FamilyProblem make_problem(const FamilyOptions& o, std::uint64_t seed) {
  check_family_options(o);
  Rng rng(family_seed(o.family, seed));
  FamilyProblem p;
  p.family = o.family;
  p.seed = seed;
  if (o.family == "slot")
    detail::make_slot(o, rng, p);
  else
    detail::make_grid_family(o, rng, p);
  if (o.yaw == "random") draw_start_yaw(p, Rng(family_seed(o.family + "/yaw", seed)));
  return p;
}

std::string agent_urdf_name(double radius) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "robots/disc_agent_r%03d.urdf", static_cast<int>(std::lround(radius * 1000.0)));
  return buf;
}

std::string agent_urdf(double radius, double limit) {
  const int mm = static_cast<int>(std::lround(radius * 1000.0));
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "<?xml version=\"1.0\"?>\n"
                "<!-- The regrasp disc agent of radius %.3f m (written by `regrasp scenes`): a cylinder translating\n"
                "     in the plane through two prismatic joints (x, then y), joint limits +-%.1f m. -->\n"
                "<robot name=\"disc_agent_r%03d\">\n"
                "  <link name=\"world\"/>\n"
                "  <link name=\"slider_x\">\n"
                "    <inertial><mass value=\"0.5\"/><inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/></inertial>\n"
                "  </link>\n"
                "  <link name=\"agent\">\n"
                "    <inertial><mass value=\"1.0\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.0113\"/></inertial>\n"
                "    <visual><geometry><cylinder radius=\"%.3f\" length=\"0.2\"/></geometry></visual>\n"
                "    <collision><geometry><cylinder radius=\"%.3f\" length=\"0.2\"/></geometry></collision>\n"
                "  </link>\n"
                "  <joint name=\"x\" type=\"prismatic\">\n"
                "    <parent link=\"world\"/><child link=\"slider_x\"/><origin xyz=\"0 0 0.1\"/>\n"
                "    <axis xyz=\"1 0 0\"/><limit lower=\"%.1f\" upper=\"%.1f\" effort=\"100\" velocity=\"2.0\"/>\n"
                "  </joint>\n"
                "  <joint name=\"y\" type=\"prismatic\">\n"
                "    <parent link=\"slider_x\"/><child link=\"agent\"/>\n"
                "    <axis xyz=\"0 1 0\"/><limit lower=\"%.1f\" upper=\"%.1f\" effort=\"100\" velocity=\"2.0\"/>\n"
                "  </joint>\n"
                "</robot>\n",
                radius, limit, mm, radius, radius, -limit, limit, -limit, limit);
  return buf;
}

std::string ell_mesh_obj() {
  // Two boxes: 0.6 x 0.1 (the long leg, along x at the bottom) and 0.1 x 0.5 (the short leg, up the
  // left side); footprint [-0.3, 0.3]^2, height 0.4 m, as scenes/meshes/ell.obj.
  const double parts[2][4] = {{-0.3, -0.3, 0.3, -0.2}, {-0.3, -0.2, -0.2, 0.3}};
  const char* names[2] = {"long", "short"};
  std::ostringstream out;
  out << "# An L-shaped object (written by `regrasp scenes`): boxes 0.6 x 0.1 and 0.1 x 0.5 m, height 0.4 m,\n"
         "# footprint [-0.3, 0.3]^2, in metres. Two parts, each convex.\n";
  for (int k = 0; k < 2; ++k) {
    const auto& b = parts[k];
    out << "o " << names[k] << "\n";
    for (double z : {0.0, 0.4})
      for (const auto& [x, y] : {std::pair(b[0], b[1]), std::pair(b[2], b[1]), std::pair(b[2], b[3]), std::pair(b[0], b[3])})
        out << "v " << fmt("%g", x) << " " << fmt("%g", y) << " " << fmt("%g", z) << "\n";
    const int o8 = 8 * k;
    const int faces[12][3] = {{1, 3, 2}, {1, 4, 3}, {5, 6, 7}, {5, 7, 8}, {1, 2, 6}, {1, 6, 5},
                              {2, 3, 7}, {2, 7, 6}, {3, 4, 8}, {3, 8, 7}, {4, 1, 5}, {4, 5, 8}};
    for (const auto& f : faces) out << "f " << f[0] + o8 << " " << f[1] + o8 << " " << f[2] + o8 << "\n";
  }
  return out.str();
}

fs::path write_problem(const FamilyProblem& p, const std::string& name, const fs::path& out, const std::string& comment) {
  const std::string robot = p.robot_name.empty() ? agent_urdf_name(p.agent_radius) : p.robot_name;
  // One URDF per radius, shared by every scene of the folder: its joint limits must not depend on
  // the scene, so they are wider than any scene's bounds (which then bound the agent alone).
  if (std::max({-p.bounds[0], -p.bounds[1], p.bounds[2], p.bounds[3]}) > kAgentJointLimit)
    throw InputError("the scene is wider than the agent's joint limits (+-" + fmt("%g", kAgentJointLimit) +
                     " m); lower --size, --corners or --run");
  write_file(out / robot, p.robot_name.empty() ? agent_urdf(p.agent_radius, kAgentJointLimit) : p.robot_text);
  using emit::nums;
  std::string more = p.family + " seed " + std::to_string(p.seed) + ": " + p.params + "\n";
  if (!p.layout.empty()) {
    more += "Layout ('#' wall cell, '.' free):\n";
    for (const auto& row : p.layout) more += "  " + row + "\n";
  }
  YAML::Emitter y;
  emit::begin_scene(y, {comment, more, name, {p.bounds[0], p.bounds[1], p.bounds[2], p.bounds[3]}, robot,
                        {p.agent_start[0], p.agent_start[1]}});
  y << YAML::Key << "object" << YAML::Value << YAML::BeginMap << YAML::Key << "shape" << YAML::Value;
  if (p.shape == "cylinder") {
    y << YAML::Flow << YAML::BeginMap << YAML::Key << "cylinder" << YAML::Value
      << nums({0.5 * p.object_x, p.object_h}) << YAML::EndMap;
  } else if (p.shape == "ell") {
    write_file(out / kEllMeshName, ell_mesh_obj());
    y << YAML::Flow << YAML::BeginMap << YAML::Key << "mesh" << YAML::Value << YAML::BeginMap << YAML::Key << "file"
      << YAML::Value << kEllMeshName << YAML::Key << "scale" << YAML::Value << fmt("%.6g", p.object_x / 0.6)
      << YAML::EndMap << YAML::EndMap;
  } else {
    emit::box(y, p.object_x, p.object_y, p.object_h);
  }
  y << YAML::Key << "start" << YAML::Value
    << (p.object_yaw == 0.0 ? nums({p.object_start[0], p.object_start[1]})
                            : nums({p.object_start[0], p.object_start[1], p.object_yaw}))
    << YAML::EndMap;
  y << YAML::Key << "goal" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "center" << YAML::Value
    << nums({p.goal_center[0], p.goal_center[1]}) << YAML::Key << "size" << YAML::Value
    << nums({p.goal_size, p.goal_size});
  if (p.goal_yaw)
    y << YAML::Key << "yaw" << YAML::Value << emit::num(*p.goal_yaw) << YAML::Key << "yaw_tolerance" << YAML::Value
      << emit::num(p.goal_yaw_tolerance);
  y << YAML::EndMap;
  y << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const WallBox& w : p.walls) {
    emit::wall(y, w.sx, w.sy, "0.4", w.cx, w.cy);
  }
  for (size_t k = 0; k < p.mesh_walls.size(); ++k) {
    const WallBox& w = p.mesh_walls[k];
    const std::string mesh = "meshes/" + name + "_wall" + std::to_string(k + 1) + ".stl";
    write_file(out / mesh, box_stl_mm(name + "_wall" + std::to_string(k + 1), w.sx, w.sy, 0.4));
    y << YAML::Flow << YAML::BeginMap << YAML::Key << "shape" << YAML::Value << YAML::BeginMap << YAML::Key << "mesh"
      << YAML::Value << YAML::BeginMap << YAML::Key << "file" << YAML::Value << mesh << YAML::Key << "scale"
      << YAML::Value << "0.001" << YAML::EndMap << YAML::EndMap << YAML::Key << "pose" << YAML::Value
      << nums({w.cx, w.cy}) << YAML::EndMap << YAML::Comment("STL in mm");
  }
  y << YAML::EndSeq;
  const fs::path file = out / (name + ".yaml");
  write_file(file, emit::end_scene(y));
  return file;
}

RegraspReferenceOptions reference_options(const FamilyProblem& p, RegraspReferenceOptions o) {
  // A node lands in every interval at least one step wide: the agent's centre has 2 (play - clearance).
  const double interval = 2.0 * (p.agent_play - o.clearance);
  if (interval > 0.0 && interval < o.step) o.step = std::max(0.001, std::floor(interval * 1000.0) / 1000.0);
  // The slot family's regrasps need the agent's detour round a dividing wall: no bound on the walk.
  if (p.family == "slot") o.regrasp_cells = std::numeric_limits<long>::max();
  return o;
}

SeedRange seed_range(const std::string& set) {
  if (set == "dev") return {1, 999999};
  if (set == "test") return {1000001, 1999999};
  if (set == "test2") return {2000001, 2999999};
  if (set == "test3") return {3000001, 3999999};
  throw InputError("--set: unknown set `" + set + "`; use dev (seeds 1-999999, to tune on), test (seeds "
                   "1000001-1999999), test2 (seeds 2000001-2999999, the fresh range to report once test is spent) or test3 "
                   "(seeds 3000001-3999999, once test2 is spent too)");
}

std::vector<FamilyEntry> generate_family_set(const fs::path& out, const FamilySetOptions& options,
                                             const std::function<void(const std::string&)>& log) {
  if (options.count < 1) throw InputError("--count " + std::to_string(options.count) + ": must be >= 1 problem per family");
  const SeedRange range = seed_range(options.set);
  for (const auto& f : options.families) {
    FamilyOptions fo = options.family;
    fo.family = f;
    check_family_options(fo);
  }
  fs::create_directories(out);
  for (const auto& e : fs::directory_iterator(out)) {  // stale problems of an earlier run of this set
    const std::string n = e.path().filename().string();
    for (const auto& f : options.families)
      if (n.rfind(f + "_" + options.set + "_", 0) == 0 && e.path().extension() == ".yaml") fs::remove(e.path());
  }
  if (fs::is_directory(out / "meshes"))  // slot walls of an earlier run of this set
    for (const auto& e : fs::directory_iterator(out / "meshes"))
      if (e.path().filename().string().rfind("slot_" + options.set + "_", 0) == 0 &&
          std::find(options.families.begin(), options.families.end(), "slot") != options.families.end())
        fs::remove(e.path());
  std::vector<FamilyEntry> entries;
  GraspMemo grasps;
  // The 2-DoF sets are labelled by the reference search too (issue 33 item 2); the yawed ones by the map.
  const bool labelled = options.family.yaw == "none";
  for (const auto& f : options.families) {
    FamilyOptions fo = options.family;
    fo.family = f;
    int kept = 0;
    for (std::uint64_t seed = range.first; kept < options.count; ++seed) {
      if (static_cast<int>(seed - range.first) >= options.max_candidates || seed > range.last)
        throw InputError(f + ": only " + std::to_string(kept) + " problems with a map path after " +
                         std::to_string(seed - range.first) + " candidates; raise --max-candidates or change the "
                         "family options");
      const FamilyProblem p = make_problem(fo, seed);
      char name[64];
      std::snprintf(name, sizeof name, "%s_%s_%03d", f.c_str(), options.set.c_str(), kept + 1);
      const std::string comment = std::string(name) + ": generality " + options.set + " problem of `regrasp scenes " +
                                  "--family " + f + " --set " + options.set + "`.";
      const fs::path file = write_problem(p, name, out, comment);
      const auto t0 = std::chrono::steady_clock::now();
      const int k = classify_scene(file, options.classify, grasps);
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::optional<RegraspReferenceResult> ref;
      std::string ref_text;
      if (labelled) {
        const auto t1 = std::chrono::steady_clock::now();
        ref = regrasp_reference(p, reference_options(p, options.reference));
        ref_text = "; reference " + (ref->found ? "found, " + std::to_string(ref->regrasps) + " regrasp(s)" : "undecided: " + ref->why) +
                   " (" + fmt("%.1f", std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count()) + " s)";
      }
      const bool keep = k >= 0 || (ref && ref->found);
      if (log)
        log(f + " seed " + std::to_string(seed) + ": min_regrasps " + std::to_string(k) + " (" + fmt("%.1f", dt) +
            " s" + ref_text + "; " + p.params + ")" + (keep ? "" : " discarded"));
      if (!keep) {
        fs::remove(file);
        for (size_t w = 0; w < p.mesh_walls.size(); ++w)
          fs::remove(out / ("meshes/" + std::string(name) + "_wall" + std::to_string(w + 1) + ".stl"));
        continue;
      }
      FamilyEntry e{name, f, k, seed, p.params, dt, "", -1};
      if (ref) {
        e.label = ref->found ? "reference" : "map-only";
        e.ref_regrasps = ref->regrasps;
      }
      entries.push_back(e);
      ++kept;
    }
  }
  std::vector<std::string> others;  // MANIFEST lines of the families not generated now (kept)
  if (std::ifstream old(out / "MANIFEST"); old) {
    for (std::string line; std::getline(old, line);) {
      std::istringstream ls(line);
      std::string n, f;
      if (line.empty() || line[0] == '#' || !(ls >> n >> f)) continue;
      if (std::find(options.families.begin(), options.families.end(), f) == options.families.end() &&
          n.find("_" + options.set + "_") != std::string::npos)
        others.push_back(line);
    }
  }
  std::ostringstream m;
  m << "# Generality " << options.set << " set of `regrasp scenes --set " << options.set << "`: candidate seeds "
    << range.first << ".." << range.last << " per family, in order; "
    << (labelled ? "a candidate is kept if the reference search (experiments/bench/regrasp_reference.h, no planner "
                   "map) proves a way or its regrasp map (voxel "
                 : "a candidate whose regrasp map (voxel ")
    << f3(options.classify.voxel) << " m, " << options.classify.grasps.count << " grasps) "
    << (labelled ? "has a start-to-goal path (min_regrasps -1: the map has none; label reference: proven by the "
                   "reference, with its regrasps; map-only: the reference is undecided)."
                 : "has no start-to-goal path is skipped.")
    << "\n" << (labelled ? kLabelledFamilyManifestColumns : kFamilyManifestColumns) << "\n";
  for (const auto& line : others) m << line << "\n";
  for (const auto& e : entries) {
    m << e.name << " " << e.family << " " << e.min_regrasps << " " << e.seed << " ";
    if (labelled) m << e.label << " " << e.ref_regrasps << " ";
    m << e.params << "\n";
  }
  write_file(out / "MANIFEST", m.str());
  return entries;
}

}  // namespace regrasp::bench
