// The plan picture draws a carried object turned as a yaw agent turned it (issue 30).
#include <catch2/catch.hpp>

#include <cairo.h>

#include <cmath>
#include <filesystem>

#include "core/scene.h"
#include "viz/canvas.h"
#include "viz/plan_picture.h"

using namespace regrasp;

namespace {

/// The bar of scenes/test/bar_corner_side.yaml (1.0 x 0.1 m), held by its long side (grasp (0, -0.2)
/// in its frame), carried from its start (-1.2, 0.14) to (-0.1, 1.5) while the agent turns by pi/2.
Plan turning_plan() {
  Plan plan;
  plan.with_yaw = true;
  plan.phases.push_back({PhaseKind::kTransit, std::nullopt, {{0.0, -2.0, -0.07, 0.0}, {1.0, -1.2, -0.06, 0.0}}});
  plan.phases.push_back({PhaseKind::kTransfer, Vec2(0.0, -0.2),
                         {{1.0, -1.2, -0.06, 0.0}, {3.0, 0.1, 1.5, M_PI / 2}}});
  return plan;
}

}  // namespace

TEST_CASE("carried_pose turns the grasp by the object's yaw at the pick plus the agent's turn", "[viz]") {
  const Plan plan = turning_plan();
  const Phase& ph = plan.phases[1];
  const Pose2 pick = viz::carried_pose(ph, 0.0, ph.path.front());
  CHECK(pick.x == Approx(-1.2));
  CHECK(pick.y == Approx(0.14));
  CHECK(pick.yaw == Approx(0.0).margin(1e-12));
  const Pose2 place = viz::carried_pose(ph, 0.0, ph.path.back());
  CHECK(place.x == Approx(-0.1));
  CHECK(place.y == Approx(1.5));
  CHECK(place.yaw == Approx(M_PI / 2));
  // An object already turned by 0.3 rad at the pick: the grasp in its frame turns with it.
  const Pose2 again = viz::carried_pose(ph, 0.3, ph.path.back());
  CHECK(again.yaw == Approx(M_PI / 2 + 0.3));
  CHECK(again.x == Approx(0.1 - 0.2 * std::sin(M_PI / 2 + 0.3)));
  CHECK(again.y == Approx(1.5 + 0.2 * std::cos(M_PI / 2 + 0.3)));
}

TEST_CASE("write_plan_picture draws the placed object at the agent's turn since the pick", "[viz]") {
  const Scene scene = load_scene(std::string(REGRASP_SOURCE_DIR) + "/scenes/test/bar_corner_side.yaml");
  const auto file = std::filesystem::temp_directory_path() / "regrasp_test_plan_picture_turned.png";
  const int width = 600;
  viz::write_plan_picture(scene, turning_plan(), file, width);
  cairo_surface_t* png = cairo_image_surface_create_from_png(file.c_str());
  REQUIRE(cairo_surface_status(png) == CAIRO_STATUS_SUCCESS);
  const Rect view = viz::scene_view(scene);
  const double scale = width / view.size().x();
  const unsigned char* data = cairo_image_surface_get_data(png);
  const int stride = cairo_image_surface_get_stride(png);
  // Solid target blue (0.15, 0.35, 0.85) at world point p (ARGB32, little-endian: B G R A).
  const auto blue_at = [&](double x, double y) {
    const int px = static_cast<int>((x - view.lo.x()) * scale), py = static_cast<int>((view.hi.y() - y) * scale);
    const unsigned char* q = data + py * stride + 4 * px;
    return std::abs(q[0] - 217) < 12 && std::abs(q[1] - 89) < 12 && std::abs(q[2] - 38) < 12;
  };
  // The bar ends vertical, x in [-0.15, -0.05], y in [1.0, 2.0]; drawn unturned it would lie
  // along y = 1.7, x in [-0.4, 0.6].
  CHECK(blue_at(-0.1, 1.9));
  CHECK(blue_at(-0.1, 1.1));
  CHECK_FALSE(blue_at(0.15, 1.7));
  cairo_surface_destroy(png);
  std::filesystem::remove(file);
}
