/// \file Pictures of the regrasp map (see map_pictures.h).
#include "viz/map_pictures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace regrasp::viz {
namespace {

const Color kWall{0.55, 0.35, 0.20};
const Color kObject{0.15, 0.35, 0.85};
const Color kText{0.1, 0.1, 0.1};

Color with_alpha(Color c, double a) {
  c.a = a;
  return c;
}

void draw_walls(Canvas& cv, const Scene& scene) {
  for (const auto& o : scene.obstacles) cv.fill_footprint(footprint(o.shape, o.pose), kWall);
  cv.stroke_rect(scene.bounds, {0.2, 0.2, 0.2}, 0.01);
}

void draw_goal(Canvas& cv, const Scene& scene) {
  cv.fill_rect(scene.goal, {0.90, 0.10, 0.10, 0.30});
  cv.stroke_rect(scene.goal, {0.85, 0.05, 0.05}, 0.012);
}

void draw_object(Canvas& cv, const Scene& scene, const Vec2& p, double alpha) {
  cv.fill_footprint(footprint(scene.object.shape, {p.x(), p.y(), 0.0}), with_alpha(kObject, alpha));
}

/// Background (margins grey, floor white) and the caption in the top margin.
void begin(Canvas& cv, const Scene& scene, const std::string& caption) {
  cv.fill_rect(scene_view(scene), {0.93, 0.93, 0.93});
  cv.fill_rect(scene.bounds, {1, 1, 1});
  const double m = scene.bounds.lo.y() - scene_view(scene).lo.y();
  const double font = std::clamp(0.45 * m * cv.pixels_per_metre(), 8.0, 16.0);
  cv.text({scene.bounds.lo.x(), scene.bounds.hi.y() + 0.3 * m}, caption, kText, font);
}

double font_px(Canvas& cv, const Scene& scene) {
  const double m = scene.bounds.lo.y() - scene_view(scene).lo.y();
  return std::clamp(0.4 * m * cv.pixels_per_metre(), 8.0, 14.0);
}

std::string fmt(const char* f, double a) {
  char buf[96];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

/// Fill colour of an area: palette cycled by id, light enough that walls and markers stand out.
Color area_color(int area) {
  Color c = palette(area * 7 + 3);  // stride 7: neighbouring ids get far-apart hues
  c.r = 0.35 + 0.65 * c.r;
  c.g = 0.35 + 0.65 * c.g;
  c.b = 0.35 + 0.65 * c.b;
  return c;
}

}  // namespace

Color grasp_color(int k, int count) {
  const double h = 6.0 * std::fmod(static_cast<double>(k) / std::max(1, count), 1.0);
  const double s = 0.85, v = (k % 2 == 0) ? 0.92 : 0.72;  // alternate brightness: neighbours differ
  const double c = v * s, x = c * (1.0 - std::abs(std::fmod(h, 2.0) - 1.0)), m = v - c;
  double r = 0, g = 0, b = 0;
  if (h < 1) { r = c; g = x; } else if (h < 2) { r = x; g = c; } else if (h < 3) { g = c; b = x; }
  else if (h < 4) { g = x; b = c; } else if (h < 5) { r = x; b = c; } else { r = c; b = x; }
  return {r + m, g + m, b + m, 1.0};
}

void write_grasps_picture(const Scene& scene, const GraspSet& grasps, const std::filesystem::path& path,
                          int width_px) {
  const double reach = circumradius(scene.object.shape) + 2.5 * scene.agent.radius;
  const Rect view{{-reach, -reach}, {reach, reach}};
  Canvas cv(view, width_px, path);
  cv.fill_rect(view, {1, 1, 1});
  const int K = grasps.size();
  cv.fill_footprint(footprint(scene.object.shape, Pose2{}), kObject);
  const double dot = 0.006 * reach;
  for (size_t i = 0; i < grasps.solutions.size(); ++i)
    cv.fill_disc(grasps.solutions[i], dot, with_alpha(grasp_color(grasps.cluster[i], K), 0.8));
  for (int k = 0; k < K; ++k) {
    if (grasps.yaws.empty())
      cv.stroke_disc(grasps.anchors[k], scene.agent.radius, with_alpha(grasp_color(k, K), 0.35), 0.002 * reach);
    else  // a box or several-shape agent: its body at the grasp's pose
      draw_agent(cv, scene.agent, {grasps.anchors[k].x(), grasps.anchors[k].y(), grasps.yaws[k]}, {0, 0, 0, 0},
                 with_alpha(grasp_color(k, K), 0.5));
    cv.fill_disc(grasps.anchors[k], 4 * dot, grasp_color(k, K));
    cv.stroke_disc(grasps.anchors[k], 4 * dot, kText, 0.6 * dot);
    const Vec2 label = grasps.anchors[k] * (1.0 + 0.12 * reach / std::max(1e-9, grasps.anchors[k].norm()));
    cv.text(label, std::to_string(k), kText, 11);
  }
  cv.text({-0.97 * reach, 0.92 * reach},
          grasps.yaws.empty() ? "K = " + std::to_string(K) + " anchors from " + std::to_string(grasps.solutions.size()) +
                                    " grasp NLP solutions (" + std::to_string(grasps.failed_solves) + " failed)"
                              : "K = " + std::to_string(K) + " grasp poses of the agent's body (body_grasps, no NLP)",
          kText, 13);
  cv.save();
}

void write_esdf_picture(const Scene& scene, const Esdf& esdf, const std::filesystem::path& path, int width_px) {
  Canvas cv(scene_view(scene), width_px, path);
  begin(cv, scene, scene.name + ": ESDF, distance to the nearest obstacle");
  double dmax = 0.0;
  for (double d : esdf.values()) dmax = std::max(dmax, d);
  dmax = std::max(dmax, 1e-6);
  const double v = esdf.voxel();
  for (int j = 0; j < esdf.ny(); ++j) {
    for (int i = 0; i < esdf.nx(); ++i) {
      const Vec2 lo = esdf.origin() + v * Vec2(i, j);
      const Rect cell{lo.cwiseMax(scene.bounds.lo), (lo + Vec2(v, v)).cwiseMin(scene.bounds.hi)};
      if (cell.empty()) continue;
      const double d = esdf.at(i, j);
      // Slight overdraw (half a pixel) hides seams between cells.
      const double pad = 0.5 / cv.pixels_per_metre();
      cv.fill_rect({cell.lo, cell.hi + Vec2(pad, pad)}, d < 0.0 ? kWall : heat(std::sqrt(d / dmax)));
    }
  }
  cv.stroke_rect(scene.bounds, {0.2, 0.2, 0.2}, 0.01);
  // Colour bar (square-root scale) along the bottom margin.
  const double m = scene.bounds.lo.y() - scene_view(scene).lo.y();
  const double x0 = scene.bounds.lo.x(), w = 0.4 * scene.bounds.size().x(), y0 = scene.bounds.lo.y() - 0.8 * m;
  for (int s = 0; s < 100; ++s)
    cv.fill_rect({{x0 + w * s / 100.0, y0}, {x0 + w * (s + 1) / 100.0 + 1e-3, y0 + 0.4 * m}}, heat(std::sqrt(s / 99.0)));
  const double font = font_px(cv, scene);
  cv.text({x0 + w + 0.05 * m, y0}, "0 .. " + fmt("%.2f m", dmax) + " (sqrt scale), voxel " + fmt("%.3f m", v),
          kText, font);
  cv.save();
}

void write_segmentation_picture(const Scene& scene, const RegraspMap& map, const std::filesystem::path& path,
                                int width_px) {
  Canvas cv(scene_view(scene), width_px, path);
  begin(cv, scene,
        scene.name + ": " + std::to_string(map.areas.size()) + " areas at voxel " + fmt("%.4f m", map.grid.voxel) +
            ", K = " + std::to_string(map.grasps()) + " (black: no grasp, grey: object collides)");
  const double pad = 0.5 / cv.pixels_per_metre();
  for (int c = 0; c < map.grid.cells(); ++c) {
    const int a = map.cell_area[c];
    const Rect r = map.grid.cell_rect(c);
    const Color col = a >= 0 ? area_color(a) : (a == kCellNoGrasp ? Color{0, 0, 0} : Color{0.82, 0.82, 0.82});
    cv.fill_rect({r.lo, r.hi + Vec2(pad, pad)}, col);
  }
  draw_walls(cv, scene);
  draw_goal(cv, scene);
  draw_object(cv, scene, scene.object.start, 0.85);
  cv.save();
}

void write_graph_picture(const Scene& scene, const RegraspMap& map, const std::vector<int>& path,
                         const std::filesystem::path& file, int width_px) {
  Canvas cv(scene_view(scene), width_px, file);
  const int K = map.grasps();
  const int regrasps = count_regrasps(map, path);
  begin(cv, scene,
        scene.name + ": regrasp sequence, " +
            (path.empty() ? std::string("no start-to-goal path") : std::to_string(regrasps) + " regrasp(s)") +
            ", voxel " + fmt("%.4f m", map.grid.voxel));
  const double pad = 0.5 / cv.pixels_per_metre();
  // Faint segmentation, then the areas on the path in the colour of the grasp carried through them.
  std::vector<int> area_grasp(map.areas.size(), -1);
  for (size_t i = 0; i < path.size(); ++i) {
    const MapNode& n = map.nodes[path[i]];
    const bool regrasp_next = i + 1 < path.size() && map.nodes[path[i + 1]].area == n.area;
    if (!regrasp_next || area_grasp[n.area] < 0) area_grasp[n.area] = n.grasp;
  }
  for (int c = 0; c < map.grid.cells(); ++c) {
    const int a = map.cell_area[c];
    const Rect r = map.grid.cell_rect(c);
    Color col = a >= 0 ? with_alpha(area_color(a), 0.22) : (a == kCellNoGrasp ? Color{0, 0, 0, 0.35} : Color{0.85, 0.85, 0.85});
    if (a >= 0 && area_grasp[a] >= 0) col = with_alpha(grasp_color(area_grasp[a], K), 0.55);
    cv.fill_rect({r.lo, r.hi + Vec2(pad, pad)}, col);
  }
  draw_walls(cv, scene);
  draw_goal(cv, scene);
  // The rest of the graph, faint: area centres joined where a transport edge exists.
  const double unit = std::max(scene.bounds.size().x(), scene.bounds.size().y()) / 400.0;
  std::vector<Vec2> centre(map.areas.size());  // the area's cell nearest its centroid
  for (size_t a = 0; a < map.areas.size(); ++a) {
    double best = 1e300;
    for (int c : map.areas[a].cells)
      if (const double d = (map.grid.center(c) - map.areas[a].centroid).squaredNorm(); d < best) {
        best = d;
        centre[a] = map.grid.center(c);
      }
  }
  for (size_t a = 0; a < map.areas.size(); ++a) {
    for (int b : map.areas[a].neighbours)
      if (b > static_cast<int>(a) && (map.areas[a].signature & map.areas[b].signature))
        cv.line(centre[a], centre[b], {0.3, 0.3, 0.3, 0.18}, 0.5 * unit);
    cv.fill_disc(centre[a], 0.9 * unit, {0.3, 0.3, 0.3, 0.45});
  }
  // Placements: start, every regrasp, goal; each with the anchors around the object.
  struct Stop {
    Vec2 p_WO;
    int area, before, after;  // grasps (before == -1 at the start, after == -1 at the goal)
  };
  std::vector<Stop> stops;
  const std::vector<RegraspLeg> legs = regrasp_legs(map, path, scene.goal);
  stops.push_back({scene.object.start, map.start_area, -1, legs.empty() ? -1 : legs.front().grasp});
  for (size_t l = 0; l < legs.size(); ++l)
    stops.push_back({legs[l].place, legs[l].areas.back(), legs[l].grasp, l + 1 < legs.size() ? legs[l + 1].grasp : -1});
  // Route of the object on each leg (cell path through the leg's areas), in the leg's grasp colour.
  for (size_t l = 0; l < legs.size(); ++l) {
    const std::vector<Vec2> route = leg_route(map, legs[l], stops[l].p_WO);
    cv.polyline(route, {1, 1, 1, 0.9}, 4.0 * unit);
    cv.polyline(route, grasp_color(legs[l].grasp, K), 2.2 * unit);
  }
  const double font = font_px(cv, scene);
  std::string legend;
  for (size_t s = 0; s < stops.size(); ++s) {
    const Stop& st = stops[s];
    draw_object(cv, scene, st.p_WO, 0.75);
    const std::uint64_t sig = st.area >= 0 ? map.areas[st.area].signature : 0;
    for (int k = 0; k < K; ++k) {
      const Vec2 p = st.p_WO + map.anchors[k];
      if (k == st.before || k == st.after) {
        cv.stroke_disc(p, scene.agent.radius, with_alpha(grasp_color(k, K), 0.9), 1.2 * unit);
        cv.fill_disc(p, 4.0 * unit, grasp_color(k, K));
        cv.stroke_disc(p, 4.0 * unit, kText, 0.8 * unit);
      } else if ((sig >> k) & 1u) {
        cv.fill_disc(p, 2.0 * unit, grasp_color(k, K));
      } else {
        cv.fill_disc(p, 1.3 * unit, {0.45, 0.45, 0.45, 0.8});
      }
    }
    const std::string tag = s == 0 ? "S" : (st.after < 0 ? "G" : std::to_string(s));
    const Vec2 at = st.p_WO + Vec2(0.35 * scene.agent.radius, 0.35 * scene.agent.radius);
    cv.fill_disc(at + Vec2(0.25 * font / cv.pixels_per_metre(), 0.35 * font / cv.pixels_per_metre()),
                 0.75 * font / cv.pixels_per_metre(), {1, 1, 1, 0.85});
    cv.text(at, tag, kText, font);
    if (!legend.empty()) legend += "   ";
    if (s == 0) legend += "S: start" + (st.after >= 0 ? ", u" + std::to_string(st.after) : std::string());
    else if (st.after < 0) legend += "G: goal";
    else legend += tag + ": u" + std::to_string(st.before) + " -> u" + std::to_string(st.after);
  }
  const double m = scene.bounds.lo.y() - scene_view(scene).lo.y();
  cv.text({scene.bounds.lo.x(), scene.bounds.lo.y() - 0.75 * m}, legend, kText, font);
  cv.save();
}

}  // namespace regrasp::viz
