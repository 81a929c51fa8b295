#include "viz/canvas.h"

#include <cairo-svg.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace regrasp::viz {

Color palette(int index) {
  // 12 well-separated hues (Tableau/Paul Tol inspired), then darker and lighter variants.
  static const Color base[] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17},
                               {0.84, 0.15, 0.16}, {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29},
                               {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50}, {0.74, 0.74, 0.13},
                               {0.09, 0.75, 0.81}, {0.40, 0.76, 0.65}, {0.99, 0.55, 0.38}};
  const int n = sizeof(base) / sizeof(base[0]);
  const int i = ((index % n) + n) % n;
  const int round = std::abs(index) / n;
  Color c = base[i];
  const double f = (round % 3 == 0) ? 1.0 : (round % 3 == 1 ? 0.65 : 1.35);
  c.r = std::clamp(c.r * f, 0.0, 1.0);
  c.g = std::clamp(c.g * f, 0.0, 1.0);
  c.b = std::clamp(c.b * f, 0.0, 1.0);
  return c;
}

Color heat(double v) {
  // Piecewise-linear approximation of viridis.
  static const double k[5][3] = {{0.267, 0.005, 0.329}, {0.230, 0.322, 0.546}, {0.128, 0.567, 0.551},
                                 {0.369, 0.789, 0.383}, {0.993, 0.906, 0.144}};
  v = std::clamp(std::isfinite(v) ? v : 0.0, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(v));
  const double t = v - i;
  return {k[i][0] + t * (k[i + 1][0] - k[i][0]), k[i][1] + t * (k[i + 1][1] - k[i][1]),
          k[i][2] + t * (k[i + 1][2] - k[i][2]), 1.0};
}

Canvas::Canvas(const Rect& view, int width_px, const std::filesystem::path& path)
    : view_(view), path_(path) {
  const std::string ext = path.extension().string();
  if (ext != ".png" && ext != ".svg")
    throw InputError(path.string() + ": picture must end in .png or .svg (got '" + ext + "')");
  svg_ = ext == ".svg";
  width_ = std::max(16, width_px);
  scale_ = width_ / std::max(1e-9, view.size().x());
  height_ = std::max(16, static_cast<int>(std::lround(view.size().y() * scale_)));
  surface_ = svg_ ? cairo_svg_surface_create(path.c_str(), width_, height_)
                  : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width_, height_);
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS)
    throw InputError(path.string() + ": cannot create the picture (is the folder writable?)");
  cr_ = cairo_create(surface_);
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
}

Canvas::~Canvas() {
  if (cr_) cairo_destroy(cr_);
  if (surface_) cairo_surface_destroy(surface_);
}

void Canvas::to_px(const Vec2& p, double& x, double& y) const {
  x = (p.x() - view_.lo.x()) * scale_;
  y = (view_.hi.y() - p.y()) * scale_;
}

static void set(cairo_t* cr, Color c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void Canvas::fill_rect(const Rect& r, Color c) {
  fill_polygon({r.lo, {r.hi.x(), r.lo.y()}, r.hi, {r.lo.x(), r.hi.y()}}, c);
}
void Canvas::stroke_rect(const Rect& r, Color c, double w) {
  stroke_polygon({r.lo, {r.hi.x(), r.lo.y()}, r.hi, {r.lo.x(), r.hi.y()}}, c, w);
}
void Canvas::trace_path(const std::vector<Vec2>& pts, bool closed) {
  double x, y;
  for (size_t i = 0; i < pts.size(); ++i) {
    to_px(pts[i], x, y);
    i == 0 ? cairo_move_to(cr_, x, y) : cairo_line_to(cr_, x, y);
  }
  if (closed) cairo_close_path(cr_);
}
void Canvas::fill_polygon(const std::vector<Vec2>& pts, Color c) {
  if (pts.empty()) return;
  trace_path(pts, true);
  set(cr_, c);
  cairo_fill(cr_);
}
void Canvas::stroke_polygon(const std::vector<Vec2>& pts, Color c, double w) {
  if (pts.empty()) return;
  trace_path(pts, true);
  set(cr_, c);
  cairo_set_line_width(cr_, std::max(0.5, w * scale_));
  cairo_stroke(cr_);
}
void Canvas::fill_disc(const Vec2& p, double r, Color c) {
  double x, y;
  to_px(p, x, y);
  cairo_new_sub_path(cr_);
  cairo_arc(cr_, x, y, r * scale_, 0, 2 * M_PI);
  set(cr_, c);
  cairo_fill(cr_);
}
void Canvas::stroke_disc(const Vec2& p, double r, Color c, double w) {
  double x, y;
  to_px(p, x, y);
  cairo_new_sub_path(cr_);
  cairo_arc(cr_, x, y, r * scale_, 0, 2 * M_PI);
  set(cr_, c);
  cairo_set_line_width(cr_, std::max(0.5, w * scale_));
  cairo_stroke(cr_);
}
void Canvas::line(const Vec2& a, const Vec2& b, Color c, double w) { polyline({a, b}, c, w); }
void Canvas::polyline(const std::vector<Vec2>& pts, Color c, double w) {
  if (pts.size() < 2) return;
  trace_path(pts, false);
  set(cr_, c);
  cairo_set_line_width(cr_, std::max(0.5, w * scale_));
  cairo_stroke(cr_);
}
void Canvas::text(const Vec2& p, const std::string& s, Color c, double size_px) {
  double x, y;
  to_px(p, x, y);
  cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size_px);
  cairo_move_to(cr_, x, y);
  set(cr_, c);
  cairo_show_text(cr_, s.c_str());
}
void Canvas::fill_footprint(const Footprint& f, Color c) {
  for (const auto& poly : f.polygons) fill_polygon(poly, c);
  for (const auto& [centre, r] : f.discs) fill_disc(centre, r, c);
}

void Canvas::save() {
  cairo_surface_flush(surface_);
  if (svg_) {
    cairo_surface_finish(surface_);
  } else if (cairo_surface_write_to_png(surface_, path_.c_str()) != CAIRO_STATUS_SUCCESS) {
    throw InputError(path_.string() + ": cannot write the PNG (is the folder writable?)");
  }
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS)
    throw InputError(path_.string() + ": cannot write the picture");
}

Rect scene_view(const Scene& scene) {
  const double m = 0.05 * std::max(scene.bounds.size().x(), scene.bounds.size().y());
  return {scene.bounds.lo - Vec2(m, m), scene.bounds.hi + Vec2(m, m)};
}

void draw_agent(Canvas& cv, const AgentModel& agent, const Pose2& X_WA, Color fill, Color edge) {
  if (agent.round()) {
    if (fill.a > 0.0) cv.fill_disc(X_WA.position(), agent.radius, fill);
    if (edge.a > 0.0) cv.stroke_disc(X_WA.position(), agent.radius, edge, 0.006);
    return;
  }
  const Footprint f = footprint(*agent.body, X_WA);
  if (fill.a > 0.0) cv.fill_footprint(f, fill);
  if (edge.a > 0.0) {
    for (const auto& poly : f.polygons) cv.stroke_polygon(poly, edge, 0.006);
    for (const auto& [c, r] : f.discs) cv.stroke_disc(c, r, edge, 0.006);
    // Its forward (+x) from the centre, so that the yaw shows.
    const double c = std::cos(X_WA.yaw), s = std::sin(X_WA.yaw), l = 0.6 * agent.radius;
    cv.line(X_WA.position(), X_WA.position() + l * Vec2(c, s), edge, 0.006);
  }
}

void draw_scene(Canvas& cv, const Scene& scene, bool draw_object, bool draw_agent, bool draw_movables) {
  const Color wall{0.55, 0.35, 0.20};
  cv.fill_rect(scene_view(scene), {0.93, 0.93, 0.93});
  cv.fill_rect(scene.bounds, {1, 1, 1});
  cv.stroke_rect(scene.bounds, {0.2, 0.2, 0.2}, 0.01);
  // Scene name (top margin) and a scale bar with its length (bottom margin, right).
  const double m = scene.bounds.lo.y() - scene_view(scene).lo.y(), ppm = cv.pixels_per_metre();
  const double font = std::clamp(0.5 * m * ppm, 8.0, 18.0);
  cv.text({scene.bounds.lo.x(), scene.bounds.hi.y() + 0.3 * m}, scene.name, {0.1, 0.1, 0.1}, font);
  const double w = scene.bounds.size().x(), bar = w >= 2.5 ? 1.0 : (w >= 1.2 ? 0.5 : 0.1);
  const Vec2 b0{scene.bounds.hi.x() - bar, scene.bounds.lo.y() - 0.55 * m};
  cv.line(b0, b0 + Vec2(bar, 0), {0.1, 0.1, 0.1}, 0.12 * m);
  const std::string label = bar >= 1.0 ? "1 m" : (bar >= 0.5 ? "50 cm" : "10 cm");
  cv.text(b0 + Vec2(-(0.6 * font * label.size() + 0.4 * font) / ppm, -0.3 * font / ppm), label, {0.1, 0.1, 0.1}, font);
  // A movable other than the target, at rest: grey with its name centred on its origin.
  auto resting = [&](const Shape& shape, const Pose2& pose, const std::string& name) {
    cv.fill_footprint(footprint(shape, pose), {0.55, 0.58, 0.65});
    const double size = 0.8 * font;
    cv.text(pose.position() + Vec2(-0.3 * size * name.size(), -0.35 * size) / ppm, name, {0.1, 0.1, 0.1}, size);
  };
  for (const auto& o : scene.obstacles) {
    if (o.movable.empty()) cv.fill_footprint(footprint(o.shape, o.pose), wall);
    else resting(o.shape, o.pose, o.movable);
  }
  if (draw_movables)
    for (const auto& mv : scene.movables) resting(mv.shape, {mv.start.x(), mv.start.y(), 0}, mv.name);
  const std::vector<Goal> goals = scene.targets();
  for (std::size_t i = 0; i < goals.size(); ++i) {  // every goal; with several, each labelled by its object
    const Goal& g = goals[i];
    cv.fill_rect(g.region, {0.90, 0.10, 0.10, 0.35 / static_cast<double>(std::max<std::size_t>(1, scene.goals.size()))});
    cv.stroke_rect(g.region, {0.85, 0.05, 0.05}, 0.008);
    if (!scene.goals.empty())
      cv.text(Vec2(g.region.lo.x(), g.region.hi.y()) + Vec2(0.2 * font, -(1.1 + 0.9 * static_cast<double>(i)) * font) / ppm,
              "goal " + g.object,
              {0.6, 0.0, 0.0}, 0.8 * font);
  }
  if (draw_object)
    cv.fill_footprint(footprint(scene.object.shape, {scene.object.start.x(), scene.object.start.y(), 0}),
                      {0.15, 0.35, 0.85});
  if (draw_agent) {
    viz::draw_agent(cv, scene.agent, Pose2{scene.agent_start.x(), scene.agent_start.y(), 0.0}, {1.0, 0.82, 0.10},
                    {0.45, 0.35, 0.0});
  }
}

}  // namespace regrasp::viz
