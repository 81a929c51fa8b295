/// \file Scene families that need orientation (see orientation_families.h).
#include "bench/orientation_families.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bench/manifest_lines.h"
#include "bench/orientation_reference.h"
#include "bench/rng.h"
#include "bench/scene_emit.h"
#include "bench/yawed_families.h"
#include "core/error.h"

namespace regrasp::bench {
namespace {

namespace fs = std::filesystem;

constexpr double kWall = 0.1;       ///< thickness of the generated walls (m)
constexpr double kBarHeight = 0.1;  ///< m
constexpr double kWallHeight = 0.3; ///< m

double r3(double v) { return std::round(v * 1000.0) / 1000.0; }

/// The box [x0, x1] x [y0, y1]; nothing if it is empty.
void add_wall(std::vector<WallBox>& w, double x0, double y0, double x1, double y1) {
  if (x1 - x0 > 1e-6 && y1 - y0 > 1e-6) w.push_back({r3(0.5 * (x0 + x1)), r3(0.5 * (y0 + y1)), r3(x1 - x0), r3(y1 - y0)});
}

std::uint64_t mix(const std::string& family, std::uint64_t seed) {
  std::uint64_t h = 1469598103934665603ull;
  for (char ch : "orientation/" + family) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
  // Consecutive seeds spread by the golden gamma and one round discarded: with `h ^ seed` alone the
  // fourth draw of seeds 1-8 spanned only 0.36-0.61 of [0, 1).
  SplitMix64 g(h ^ (seed * 0x9E3779B97F4A7C15ull));
  g.next();
  return g.next();
}

/// piano: the corner room (or bend) centred on the origin, of half side h; the horizontal leg (width w)
/// comes in from the left, the vertical leg (width w) leaves upwards; the bar lies along the horizontal
/// leg against one of its walls, the agent behind it, the goal deep in the vertical leg.
void make_piano(const OrientationFamilyOptions& o, Rng& rng, OrientationProblem& p) {
  const double r = p.agent_radius;
  const double aspect = rng.uniform(4.0, 10.0), g = rng.uniform(0.08, 0.16);
  const double lmin = std::max(0.6, (2 * r + g + 0.1) / (1.0 - 1.0 / aspect));
  const double len = r3(rng.uniform(lmin, std::max(1.2, lmin + 0.1))), t = r3(len / aspect);
  const double w = r3(2 * r + t + g);
  p.kind = o.kind ? *o.kind : (rng.below(3) == 0 ? "bend" : "room");
  const bool room = p.kind == "room";
  const double pivot = std::hypot(0.5 * len, r + t);  // the farthest point of agent and bar from the agent's centre
  const double h = room ? r3(pivot + 0.5 * rng.uniform(0.1, 0.3)) : 0.5 * w, a = 0.5 * w;
  const double lh = r3(len + 2 * r + 0.5 + rng.uniform(0.0, 0.5)), lv = r3(len + 0.6 + rng.uniform(0.0, 0.4));
  auto& W = p.walls;
  add_wall(W, -h - lh - kWall, -a - kWall, -h, -a);          // the horizontal leg's lower wall
  add_wall(W, -h - lh - kWall, a, -h, a + kWall);            // its upper wall
  add_wall(W, -h - lh - kWall, -a, -h - lh, a);              // its end
  add_wall(W, -h - kWall, -h - kWall, -h, -a);               // the room's left wall, below the leg
  add_wall(W, -h - kWall, a, -h, h + kWall);                 // and above it
  add_wall(W, -h - kWall, -h - kWall, h + kWall, -h);        // the room's floor
  add_wall(W, h, -h - kWall, h + kWall, h + kWall);          // its right wall
  add_wall(W, -h - kWall, h, -a, h + kWall);                 // its top, left of the vertical leg
  add_wall(W, a, h, h + kWall, h + kWall);                   // and right of it
  add_wall(W, -a - kWall, h, -a, h + lv);                    // the vertical leg's left wall
  add_wall(W, a, h, a + kWall, h + lv);                      // its right wall
  add_wall(W, -a - kWall, h + lv, a + kWall, h + lv + kWall);  // its end
  const double side = rng.coin() ? 1.0 : -1.0;  // the bar against the upper (+1) or lower wall
  p.bar_length = len, p.bar_width = t;
  p.bar_start = {r3(-h - lh + 2 * r + 0.25 + 0.5 * len), r3(side * (a - 0.5 * t - 0.02)), 0.0};
  p.agent_start = {r3(-h - lh + r + 0.08), 0.0};
  const double gy = r3(h + 0.5 * len + 0.3);
  p.goal = {0.0, gy, r3(w - 0.02), 0.3};
  p.bounds = {r3(-h - lh - kWall - 0.05), r3(-h - kWall - 0.05), r3(h + kWall + 0.05), r3(h + lv + kWall + 0.05)};
  p.params = "kind=" + p.kind + " bar=" + emit::num(len) + "x" + emit::num(t) + " aspect=" + emit::num(len / t) + " corridor=" + emit::num(w) +
             (room ? " room=" + emit::num(2 * h) : std::string(" bend"));
  p.needs_turn = true;
  p.turn_why = "the goal's centre band lies above the corner (y >= " + emit::num(gy - 0.15 - h) + " m past it), where a bar at "
               "its start yaw (along x, " + emit::num(len) + " m long) overlaps the walls of the " + emit::num(w) + " m leg: no "
               "placement unturned is in the goal";
  if (room) {
    p.label_by = "construction";
    p.why = "the agent (r) walks past the bar on its free side (2r + " + emit::num(g - 0.02) + " m), holds it by the middle of "
            "that side (agent and bar 2r + t across, the corridor 2r + t + " + emit::num(g) + " m), carries it into the room "
            "(half side " + emit::num(h) + " m >= " + emit::num(pivot) + " m, the reach of agent and bar about the agent's centre), "
            "turns 90 deg there and carries it up the other leg into the goal";
  } else {
    p.label_by = "reference";
  }
}

/// turned-slot: a square room whose top wall holds a slot (a pocket t + 2p wide) along y; the stick
/// starts in the room turned 0-65 deg from the wall (so at least 25 deg off the slot's axis), the goal
/// band lies just inside the slot.
void make_turned_slot(Rng& rng, OrientationProblem& p) {
  constexpr double kPi = 3.14159265358979323846;
  const double r = p.agent_radius;
  // The play first: the second draw of consecutive seeds clusters (0.23-0.68 over seeds 1-12), see mix().
  const double play = r3(rng.uniform(0.015, 0.03));
  const double aspect = rng.uniform(4.0, 10.0), len = r3(rng.uniform(0.6, 1.2)), t = r3(len / aspect);
  const double ws = r3(t + 2 * play);
  const double hx = r3(len + r + 0.5 * t + rng.uniform(0.3, 0.6)), hy = hx;
  const double band = r3(0.5 * t + 0.03), depth = r3(band + 0.1 + 0.5 * len + 0.05);
  const double xs = r3(rng.uniform(-0.5 * hx, 0.5 * hx));
  auto& W = p.walls;
  add_wall(W, -hx - kWall, -hy - kWall, hx + kWall, -hy);                   // floor
  add_wall(W, -hx - kWall, -hy, -hx, hy);                                   // left
  add_wall(W, hx, -hy, hx + kWall, hy);                                     // right
  add_wall(W, -hx - kWall, hy, xs - 0.5 * ws, hy + depth + kWall);          // the top wall, left of the slot
  add_wall(W, xs + 0.5 * ws, hy, hx + kWall, hy + depth + kWall);           // right of it
  add_wall(W, xs - 0.5 * ws, hy + depth, xs + 0.5 * ws, hy + depth + kWall);  // the slot's end
  const double yaw = r3((rng.coin() ? 1.0 : -1.0) * rng.uniform(0.0, 65.0) * kPi / 180.0);
  const double ex = 0.5 * len * std::abs(std::cos(yaw)) + 0.5 * t * std::abs(std::sin(yaw));
  const double ey = 0.5 * len * std::abs(std::sin(yaw)) + 0.5 * t * std::abs(std::cos(yaw));
  p.bar_length = len, p.bar_width = t;
  p.bar_start = {r3(rng.uniform(-hx + ex + 0.1, hx - ex - 0.1)), r3(rng.uniform(-hy + ey + 0.1, hy - ey - 0.4)), yaw};
  for (int attempt = 0;; ++attempt) {
    if (attempt == 1000) throw InputError("turned-slot: no room for the agent (internal)");
    const double ax = rng.uniform(-hx + r + 0.05, hx - r - 0.05), ay = rng.uniform(-hy + r + 0.05, hy - r - 0.05);
    if (std::hypot(ax - p.bar_start[0], ay - p.bar_start[1]) < 0.5 * len + r + 0.05) continue;
    p.agent_start = {r3(ax), r3(ay)};
    break;
  }
  p.goal = {xs, r3(hy + band + 0.05), ws, 0.1};
  p.bounds = {r3(-hx - kWall - 0.05), r3(-hy - kWall - 0.05), r3(hx + kWall + 0.05), r3(hy + depth + kWall + 0.05)};
  p.kind = "slot";
  p.params = "bar=" + emit::num(len) + "x" + emit::num(t) + " aspect=" + emit::num(len / t) + " slot=" + emit::num(ws) + "x" + emit::num(depth) +
             " yaw=" + emit::num(yaw) + " room=" + emit::num(2 * hx);
  p.needs_turn = true;
  p.turn_why = "a stick whose centre is in the goal (" + emit::num(band) + " m or more inside the slot) has its upper half "
               "inside the slot, which fits the slot's width t + " + emit::num(2 * play) + " m only near its axis (the half's "
               "width across it, L/2 sin(phi) + t cos(phi), exceeds it for phi >= 25 deg); the stick starts " +
               emit::num(std::abs(yaw) * 180.0 / kPi) + " deg from the wall, >= 25 deg off the axis";
  p.label_by = "reference";
}

/// sofa: two rooms side by side, the wall between them (0.1-0.3 m thick) with a doorway narrower than
/// the box is long; the box starts in the left room with its long side across the doorway (along y,
/// within 0.3 rad), the goal lies in the right room: the box passes only turned.
void make_sofa(Rng& rng, OrientationProblem& p) {
  constexpr double kPi = 3.14159265358979323846;
  const double r = p.agent_radius;
  const double play = rng.uniform(0.02, 0.05), b = r3(rng.uniform(0.15, 0.35)), aspect = rng.uniform(1.5, 3.0);
  const double w = r3(std::max(b + 2 * play, 2 * r + 0.04)), a = r3(std::max(b * aspect, w + 0.1));
  const double thick = r3(rng.uniform(0.1, 0.3));
  const double h = r3(std::max(std::hypot(0.5 * a, r + b) + 0.25, 0.5 * a + 0.4)), la = r3(2 * h);
  const double lb = r3(a + 0.9), yd = r3(rng.uniform(-h + 0.5 * w + 0.1, h - 0.5 * w - 0.1));
  auto& W = p.walls;
  add_wall(W, -la - kWall, -h - kWall, thick + lb + kWall, -h);  // floor
  add_wall(W, -la - kWall, h, thick + lb + kWall, h + kWall);    // ceiling
  add_wall(W, -la - kWall, -h, -la, h);                          // left
  add_wall(W, thick + lb, -h, thick + lb + kWall, h);            // right
  add_wall(W, 0.0, -h, thick, yd - 0.5 * w);                     // the dividing wall below the doorway
  add_wall(W, 0.0, yd + 0.5 * w, thick, h);                      // and above it
  const double yaw = r3(0.5 * kPi + rng.uniform(-0.3, 0.3));
  p.bar_length = a, p.bar_width = b;
  const double ey = 0.5 * a * std::abs(std::sin(yaw)) + 0.5 * b * std::abs(std::cos(yaw));
  p.bar_start = {r3(-0.5 * la), r3(rng.uniform(-h + ey + 0.05, h - ey - 0.05)), yaw};
  for (int attempt = 0;; ++attempt) {
    if (attempt == 1000) throw InputError("sofa: no room for the agent (internal)");
    const double ax = rng.uniform(-la + r + 0.05, -r - 0.05), ay = rng.uniform(-h + r + 0.05, h - r - 0.05);
    if (std::hypot(ax - p.bar_start[0], ay - p.bar_start[1]) < 0.5 * std::hypot(a, b) + r + 0.05) continue;
    p.agent_start = {r3(ax), r3(ay)};
    break;
  }
  p.goal = {r3(thick + 0.5 * a + 0.35), yd, 0.3, 0.3};
  p.bounds = {r3(-la - kWall - 0.05), r3(-h - kWall - 0.05), r3(thick + lb + kWall + 0.05), r3(h + kWall + 0.05)};
  p.kind = "sofa";
  p.params = "box=" + emit::num(a) + "x" + emit::num(b) + " doorway=" + emit::num(w) + " wall=" + emit::num(thick) + " yaw=" + emit::num(yaw) +
             " rooms=" + emit::num(la) + "+" + emit::num(lb) + "x" + emit::num(2 * h);
  p.needs_turn = true;
  p.turn_why = "at its start yaw the box spans a|sin| + b|cos| >= " + emit::num(0.955 * a) + " m along y, more than the " +
               emit::num(w) + " m doorway, at every position: its x-range cannot cross the dividing wall, and the goal (box "
               "centre >= " + emit::num(thick + 0.5 * a + 0.2) + " m) puts it wholly past the wall";
  p.label_by = "reference";
}

/// Mirrors the problem in x and/or y (about the origin, the corner's centre).
void mirror(OrientationProblem& p, bool fx, bool fy) {
  const double sx = fx ? -1.0 : 1.0, sy = fy ? -1.0 : 1.0;
  for (WallBox& w : p.walls) w.cx = r3(sx * w.cx), w.cy = r3(sy * w.cy);
  p.agent_start = {r3(sx * p.agent_start[0]), r3(sy * p.agent_start[1])};
  p.bar_start = {r3(sx * p.bar_start[0]), r3(sy * p.bar_start[1]), sx * sy * p.bar_start[2]};
  p.goal[0] = r3(sx * p.goal[0]), p.goal[1] = r3(sy * p.goal[1]);
  auto lo = [](double s, double a, double b) { return s > 0 ? a : -b; };
  p.bounds = {lo(sx, p.bounds[0], p.bounds[2]), lo(sy, p.bounds[1], p.bounds[3]), lo(sx, p.bounds[2], p.bounds[0]),
              lo(sy, p.bounds[3], p.bounds[1])};
}

}  // namespace

OrientationQuery orientation_query(const OrientationProblem& p) {
  OrientationQuery q;
  q.bounds = p.bounds;
  q.walls = p.walls;
  q.agent_radius = p.agent_radius;
  q.agent_start = p.agent_start;
  q.bar_length = p.bar_length, q.bar_width = p.bar_width;
  q.bar_start = p.bar_start;
  q.goal = p.goal;
  return q;
}

namespace {

void write_text(const fs::path& file, const std::string& text) {
  if (!file.parent_path().empty()) fs::create_directories(file.parent_path());
  std::ofstream f(file, std::ios::binary);
  f << text;
  if (!f) throw InputError(file.string() + ": cannot write; check --out and its permissions");
}

void remove_stale(const fs::path& dir, const std::vector<std::string>& families, const std::string& set) {
  if (!fs::is_directory(dir)) return;
  for (const auto& e : fs::directory_iterator(dir))
    for (const auto& f : families)
      if (e.path().filename().string().rfind(f + "_" + set + "_", 0) == 0 && e.path().extension() == ".yaml")
        fs::remove(e.path());
  if (fs::is_directory(dir / "meshes"))  // the slot walls of yawed-slot problems
    for (const auto& e : fs::directory_iterator(dir / "meshes"))
      for (const auto& f : families)
        if (is_yawed_family(f) && e.path().filename().string().rfind(f + "_" + set + "_", 0) == 0) fs::remove(e.path());
}

/// The lines of `file` (a MANIFEST) of families other than `families`, to keep when those are regenerated.
std::vector<std::string> other_lines(const fs::path& file, const std::vector<std::string>& families) {
  std::vector<std::string> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string n, f;
    if (line.empty() || line[0] == '#' || !(ls >> n >> f)) continue;
    if (std::find(families.begin(), families.end(), f) == families.end()) out.push_back(line);
  }
  return out;
}

std::string manifest_text(const std::string& set, const std::string& what, const std::vector<std::string>& others,
                          const std::vector<OrientationEntry>& es) {
  const SeedRange range = seed_range(set);
  std::ostringstream m;
  m << "# Orientation " << set << " set of `regrasp scenes --family orientation --set " << set << "`" << what
    << ": candidate seeds " << range.first << ".." << range.last << " per family, in order; label feasible|infeasible "
    << "by construction or by the reference flood (experiments/bench/orientation_reference.h; a candidate it cannot "
    << "decide is skipped); needs_turn yes|no (no placement at the start yaw is in the goal).\n"
    << kOrientationManifestColumns << "\n";
  for (const auto& line : others) m << line << "\n";
  for (const auto& e : es)
    m << e.name << " " << e.family << " " << (e.feasible ? "feasible" : "infeasible") << " "
      << (e.needs_turn ? "yes" : "no") << " " << e.seed << " " << e.label_by << " " << e.params << "\n";
  return m.str();
}

/// A yawed candidate (yawed_families.h): written as out/<name>.yaml (and its 2-DoF twin under 2dof/ if
/// it needs a turn) when the reference proves it, else nothing (undecided).
std::optional<OrientationEntry> yawed_candidate(const std::string& f, std::uint64_t seed, const std::string& name,
                                                const std::string& set, std::optional<double> radius,
                                                const fs::path& out, const std::function<void(const std::string&)>& log) {
  const YawedProblem y = make_yawed_problem(f, radius, seed);
  if (log)
    log(f + " seed " + std::to_string(seed) + ": " + (y.feasible ? "feasible" : "undecided, skipped") + " (" +
        y.problem.params + "; reference: " + y.reference + ")");
  if (!y.feasible) return std::nullopt;
  const std::string what = name + ": orientation " + set + " problem of `regrasp scenes --family " + f + " --set " +
                           set + "` (the " + f.substr(6) + " family at random yaw, the yaw disc agent).";
  const std::string label = "feasible by reference: " + y.reference + "\nneeds a turn: " +
                            (y.needs_turn ? y.turn_why : "no");
  write_problem(y.problem, name, out, what + "\n" + label);
  if (y.needs_turn) {
    FamilyProblem twin = y.problem;
    twin.robot_name.clear(), twin.robot_text.clear();
    write_problem(twin, name + "_2dof", out / "2dof",
                  what + " The 2-DoF twin.\nINFEASIBLE by construction for this 2-DoF disc: " + y.turn_why);
  }
  return OrientationEntry{name, f, true, y.needs_turn, seed, "reference", y.problem.params};
}

}  // namespace

const std::vector<std::string>& orientation_family_names() {
  static const std::vector<std::string> f{"piano", "turned-slot", "sofa"};
  return f;
}

bool is_orientation_family(const std::string& family) {
  const auto& f = orientation_family_names();
  return std::find(f.begin(), f.end(), family) != f.end();
}

void check_orientation_options(const OrientationFamilyOptions& o) {
  if (!is_orientation_family(o.family))
    throw InputError("--family: unknown orientation family `" + o.family + "`; use piano, turned-slot, sofa or orientation (all)");
  if (o.agent_radius && !(*o.agent_radius >= 0.1 && *o.agent_radius <= 0.25))
    throw InputError("--agent-radius " + emit::num(*o.agent_radius) + ": must be in [0.1, 0.25] m");
  if (o.kind && o.family != "piano")
    throw InputError("--kind: applies to --family piano, not " + o.family + "; drop it");
  if (o.kind && *o.kind != "room" && *o.kind != "bend")
    throw InputError("--kind " + *o.kind + ": piano kinds are room (a corner room to turn in) or bend; pass one");
}

OrientationProblem make_orientation_problem(const OrientationFamilyOptions& o, std::uint64_t seed) {
  check_orientation_options(o);
  Rng rng(mix(o.family, seed));
  OrientationProblem p;
  p.family = o.family;
  p.seed = seed;
  p.agent_radius = r3(o.agent_radius ? *o.agent_radius : 0.10 + 0.01 * rng.below(16));
  if (o.family == "piano") make_piano(o, rng, p);
  else if (o.family == "turned-slot") make_turned_slot(rng, p);
  else make_sofa(rng, p);
  p.params = "agent_radius=" + emit::num(p.agent_radius) + " " + p.params;
  mirror(p, rng.coin(), rng.coin());
  const OrientationReferenceResult ref = orientation_reference(orientation_query(p));
  p.reference_found = ref.found;
  p.reference = ref.why;
  if (p.label_by == "reference") {
    p.feasible = ref.found;
    p.why = "reference: " + ref.why;
  }
  return p;
}

std::string yaw_agent_urdf_name(double radius) {
  char b[64];
  std::snprintf(b, sizeof b, "robots/disc_agent_yaw_r%03d.urdf", static_cast<int>(std::lround(radius * 1000.0)));
  return b;
}

std::string yaw_agent_urdf(double radius, double limit) {
  // The 2-DoF disc's text (scene_families.h) with a `slider_y` link and the yaw joint inserted after y.
  std::string u = agent_urdf(radius, limit);
  auto replace = [&u](const std::string& from, const std::string& to) {
    const auto at = u.find(from);
    if (at == std::string::npos) throw std::logic_error("yaw_agent_urdf: `" + from + "` not in the disc URDF");
    u.replace(at, from.size(), to);
  };
  const auto c0 = u.find("<!--"), c1 = u.find("-->");
  if (c0 == std::string::npos || c1 == std::string::npos) throw std::logic_error("yaw_agent_urdf: no comment");
  char head[400];
  std::snprintf(head, sizeof head,
                "<!-- The regrasp yaw disc agent of radius %.3f m (written by `regrasp scenes`): a cylinder on x and y\n"
                "     prismatic joints (+-%.1f m) and a yaw joint (revolute about z, +-pi), like\n"
                "     robots/disc_agent_yaw.urdf; what it carries turns with it. -->",
                radius, limit);
  u.replace(c0, c1 + 3 - c0, head);
  replace("<robot name=\"disc_agent_r", "<robot name=\"disc_agent_yaw_r");
  const std::string inertial =
      "    <inertial><mass value=\"0.5\"/><inertia ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.001\" iyz=\"0\" izz=\"0.001\"/></inertial>\n";
  replace("  <link name=\"agent\">", "  <link name=\"slider_y\">\n" + inertial + "  </link>\n  <link name=\"agent\">");
  replace("<parent link=\"slider_x\"/><child link=\"agent\"/>", "<parent link=\"slider_x\"/><child link=\"slider_y\"/>");
  replace("</robot>",
          "  <joint name=\"yaw\" type=\"revolute\">\n"
          "    <parent link=\"slider_y\"/><child link=\"agent\"/>\n"
          "    <axis xyz=\"0 0 1\"/><limit lower=\"-3.14159\" upper=\"3.14159\" effort=\"50\" velocity=\"2.0\"/>\n"
          "  </joint>\n</robot>");
  return u;
}

fs::path write_orientation_problem(const OrientationProblem& p, const std::string& name, const fs::path& out,
                                   const std::string& comment, bool two_dof) {
  const std::string robot = two_dof ? agent_urdf_name(p.agent_radius) : yaw_agent_urdf_name(p.agent_radius);
  write_text(out / robot, two_dof ? agent_urdf(p.agent_radius, kAgentJointLimit)
                                  : yaw_agent_urdf(p.agent_radius, kAgentJointLimit));
  using emit::nums;
  std::string more = p.family + " seed " + std::to_string(p.seed) + ": " + p.params + "\n";
  if (two_dof)
    more += "INFEASIBLE by construction for this 2-DoF disc (it cannot turn what it carries): " + p.turn_why + "\n";
  else
    more += std::string(p.feasible ? "feasible" : "INFEASIBLE") + " by " + p.label_by + ": " + p.why + "\n" +
            "needs a turn: " + (p.needs_turn ? p.turn_why : "no") + "\n" + "reference: " + p.reference + "\n";
  YAML::Emitter y;
  emit::begin_scene(y, {comment, more, name, {p.bounds[0], p.bounds[1], p.bounds[2], p.bounds[3]}, robot,
                        {p.agent_start[0], p.agent_start[1]}});
  y << YAML::Key << "object" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "name" << YAML::Value
    << "bar" << YAML::Key << "shape" << YAML::Value;
  emit::box(y, p.bar_length, p.bar_width, kBarHeight);
  y << YAML::Key << "start" << YAML::Value
    << (p.bar_start[2] == 0.0 ? nums({p.bar_start[0], p.bar_start[1]})
                              : nums({p.bar_start[0], p.bar_start[1], p.bar_start[2]}))
    << YAML::Key << "mass" << YAML::Value << "0.3" << YAML::EndMap;
  y << YAML::Key << "goal" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "center" << YAML::Value
    << nums({p.goal[0], p.goal[1]}) << YAML::Key << "size" << YAML::Value << nums({p.goal[2], p.goal[3]})
    << YAML::EndMap;
  y << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const WallBox& w : p.walls) {
    emit::wall(y, w.sx, w.sy, emit::num(kWallHeight), w.cx, w.cy);
  }
  y << YAML::EndSeq;
  const fs::path file = out / (name + ".yaml");
  write_text(file, emit::end_scene(y));
  return file;
}

std::vector<OrientationEntry> generate_orientation_set(const fs::path& out, const std::vector<std::string>& families,
                                                       const std::string& set, int count,
                                                       const OrientationFamilyOptions& options,
                                                       const std::function<void(const std::string&)>& log) {
  if (count < 1) throw InputError("--count " + std::to_string(count) + ": must be >= 1 problem per family");
  const SeedRange range = seed_range(set);
  for (const auto& f : families) {
    OrientationFamilyOptions fo = options;
    fo.family = f;
    if (!is_yawed_family(f)) check_orientation_options(fo);
    else if (options.kind) throw InputError("--kind: applies to --family piano, not " + f + "; drop it");
  }
  const auto others = other_lines(out / "MANIFEST", families);  // families not generated now
  const auto twin_others = other_lines(out / "2dof" / "MANIFEST", families);
  remove_stale(out, families, set);
  remove_stale(out / "2dof", families, set);
  std::vector<OrientationEntry> entries, twins;
  int skipped = 0;
  for (const auto& f : families) {
    OrientationFamilyOptions fo = options;
    fo.family = f;
    int kept = 0;
    for (std::uint64_t seed = range.first; kept < count; ++seed) {
      if (seed - range.first >= static_cast<std::uint64_t>(50 * count + 100))
        throw InputError(f + ": only " + std::to_string(kept) + " decided problems after " +
                         std::to_string(seed - range.first) + " candidates; change the family options");
      if (is_yawed_family(f)) {
        char name[64];
        std::snprintf(name, sizeof name, "%s_%s_%03d", f.c_str(), set.c_str(), kept + 1);
        if (auto e = yawed_candidate(f, seed, name, set, options.agent_radius, out, log)) {
          entries.push_back(*e);
          if (e->needs_turn) twins.push_back({e->name + "_2dof", f, false, true, seed, "construction", e->params});
          ++kept;
        } else {
          ++skipped;
        }
        continue;
      }
      const OrientationProblem p = make_orientation_problem(fo, seed);
      const bool undecided = p.label_by == "reference" && !p.feasible;
      if (log)
        log(f + " seed " + std::to_string(seed) + ": " + (undecided ? "undecided, skipped" : "feasible") + " (" +
            p.params + "; " + p.why + (p.label_by == "reference" ? "" : "; reference: " + p.reference) + ")");
      if (undecided) {
        ++skipped;
        continue;
      }
      char name[64];
      std::snprintf(name, sizeof name, "%s_%s_%03d", f.c_str(), set.c_str(), kept + 1);
      const std::string what = std::string(name) + ": orientation " + set + " problem of `regrasp scenes --family " +
                               f + " --set " + set + "`.";
      write_orientation_problem(p, name, out, what);
      const std::string params = p.params + " reference=" + (p.reference_found ? "found" : "none");
      entries.push_back({name, f, p.feasible, p.needs_turn, seed, p.label_by, params});
      if (p.needs_turn) {
        write_orientation_problem(p, std::string(name) + "_2dof", out / "2dof", what + " The 2-DoF twin.", true);
        twins.push_back({std::string(name) + "_2dof", f, false, true, seed, "construction", params});
      }
      ++kept;
    }
  }
  if (log) log("orientation " + set + ": " + std::to_string(entries.size()) + " problems kept, " +
               std::to_string(skipped) + " candidates undecided by the reference and skipped");
  write_text(out / "MANIFEST", manifest_text(set, "", others, entries));
  if (!twins.empty() || !twin_others.empty())
    write_text(out / "2dof" / "MANIFEST", manifest_text(set, " (2-DoF twins)", twin_others, twins));
  return entries;
}

std::vector<OrientationEntry> read_orientation_manifest(const fs::path& file) {
  std::vector<OrientationEntry> out;
  for_each_manifest_line(file, "generate it with `regrasp scenes`", [&](std::istringstream& ls, const std::string& where) {
    OrientationEntry e;
    std::string label, turn;
    if (!(ls >> e.name >> e.family >> label >> turn >> e.seed >> e.label_by) ||
        (label != "feasible" && label != "infeasible") || (turn != "yes" && turn != "no"))
      throw InputError(where + ": expected `" + std::string(kOrientationManifestColumns + 2) +
                       "` with label feasible or infeasible and needs_turn yes or no");
    e.feasible = label == "feasible";
    e.needs_turn = turn == "yes";
    std::getline(ls >> std::ws, e.params);
    out.push_back(std::move(e));
  });
  return out;
}

}  // namespace regrasp::bench
