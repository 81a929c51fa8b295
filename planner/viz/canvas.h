#pragma once
/// \file A small drawing surface in world coordinates (m) over cairo, writing PNG or SVG.
/// The y axis points up as in the world; colours are RGB(A) in [0, 1].
#include <cairo.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/scene.h"

namespace regrasp::viz {

struct Color final {
  double r = 0, g = 0, b = 0, a = 1;
};

/// Distinct colours for categories (areas, grasps): a fixed palette, cycled with varying lightness.
[[nodiscard]] Color palette(int index);
/// Colour map for scalar fields: value in [0, 1] -> blue ... yellow (viridis-like).
[[nodiscard]] Color heat(double value);

/// Canvas mapping the world rectangle `view` to an image `width_px` wide (height from the aspect).
/// The file type follows the extension of the path passed to save(): .png or .svg.
class Canvas final {
 public:
  Canvas(const Rect& view, int width_px, const std::filesystem::path& path);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  void fill_rect(const Rect& r, Color c);
  void stroke_rect(const Rect& r, Color c, double width_m);
  void fill_polygon(const std::vector<Vec2>& pts, Color c);
  void stroke_polygon(const std::vector<Vec2>& pts, Color c, double width_m);
  void fill_disc(const Vec2& centre, double radius, Color c);
  void stroke_disc(const Vec2& centre, double radius, Color c, double width_m);
  void line(const Vec2& a, const Vec2& b, Color c, double width_m);
  void polyline(const std::vector<Vec2>& pts, Color c, double width_m);
  /// Text with its lower-left corner at p, size in pixels.
  void text(const Vec2& p, const std::string& s, Color c, double size_px = 12);
  /// Draws a footprint filled.
  void fill_footprint(const Footprint& f, Color c);
  /// Writes the image. Throws InputError if the extension is not .png or .svg or writing fails.
  void save();

  [[nodiscard]] double pixels_per_metre() const { return scale_; }
  [[nodiscard]] cairo_t* context() { return cr_; }

 private:
  void to_px(const Vec2& p, double& x, double& y) const;
  void trace_path(const std::vector<Vec2>& pts, bool closed);
  Rect view_;
  double scale_ = 1;
  int width_ = 0, height_ = 0;
  std::filesystem::path path_;
  bool svg_ = false;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

/// Standard look of a scene: floor white, bounds outline, obstacles brown, the other movables grey
/// (named, at their starts; also obstacles that stand for a resting movable), goal red (translucent),
/// object blue at its start, agent yellow at its start. Drawn to scale. Without `draw_movables` the
/// movables besides the target are left out (a replay frame draws them where the physics has them).
/// The agent at pose X_WA: its disc, or its body (AgentModel::body) turned by X_WA.yaw, filled with
/// `fill` and outlined in `edge` (alpha of either 0: not drawn).
void draw_agent(Canvas& canvas, const AgentModel& agent, const Pose2& X_WA, Color fill, Color edge);
void draw_scene(Canvas& canvas, const Scene& scene, bool draw_object = true, bool draw_agent = true,
                bool draw_movables = true);
/// The view rectangle used for a scene (bounds with a small margin).
[[nodiscard]] Rect scene_view(const Scene& scene);

}  // namespace regrasp::viz
