// The grasp anchor cache: cached anchors equal computed ones bit for bit, bad files and folders fall
// back to computing, and the key follows what the anchors depend on. Caches go to temporary folders.
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "collision/collision_world.h"
#include "map/grasp_cache.h"
#include "map_fixtures.h"
#include "../core/test_files.h"

using namespace regrasp;
namespace fs = std::filesystem;

namespace {

Scene stick_scene(double agent_radius = 0.15) {
  return test::map_scene({}, BoxShape{{0.9, 0.1, 0.1}}, {0.0, 0.0}, {{1.0, 1.0}, {1.5, 1.5}},
                         {{-2.0, -2.0}, {2.0, 2.0}}, agent_radius);
}

GraspOptions small_options(const fs::path& dir) {
  GraspOptions o;
  o.count = 8;
  o.samples = 60;
  o.cache_dir = dir;
  return o;
}

/// Every field equal, doubles bit for bit (== on finite doubles).
void check_equal(const GraspSet& a, const GraspSet& b) {
  REQUIRE(a.anchors.size() == b.anchors.size());
  for (size_t k = 0; k < a.anchors.size(); ++k) CHECK(a.anchors[k] == b.anchors[k]);
  REQUIRE(a.solutions.size() == b.solutions.size());
  for (size_t i = 0; i < a.solutions.size(); ++i) CHECK(a.solutions[i] == b.solutions[i]);
  CHECK(a.cluster == b.cluster);
  CHECK(a.failed_solves == b.failed_solves);
  CHECK(a.iterations == b.iterations);
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_text(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

}  // namespace

TEST_CASE("cached grasp anchors equal freshly computed ones exactly", "[grasps][cache]") {
  const test::TempDir tmp;
  const Scene scene = stick_scene();
  const CollisionWorld world(scene);
  const GraspOptions opt = small_options(tmp.path());
  const GraspSet fresh = generate_grasps(world, opt);
  const fs::path file = grasp_cache_file(tmp.path(), grasp_cache_key(world, opt));
  REQUIRE_FALSE(fs::exists(file));
  check_equal(cached_grasps(world, opt), fresh);  // computed, then stored
  REQUIRE(fs::exists(file));
  const auto stored = read_grasp_cache(file, grasp_cache_key(world, opt), opt.count);
  REQUIRE(stored.has_value());
  check_equal(*stored, fresh);
  check_equal(cached_grasps(world, opt), fresh);  // read back
}

TEST_CASE("a corrupt grasp cache file is ignored and rewritten", "[grasps][cache]") {
  const test::TempDir tmp;
  const Scene scene = stick_scene();
  const CollisionWorld world(scene);
  const GraspOptions opt = small_options(tmp.path());
  const std::string key = grasp_cache_key(world, opt);
  const fs::path file = grasp_cache_file(tmp.path(), key);
  const GraspSet fresh = cached_grasps(world, opt);
  const std::string good = read_text(file);
  REQUIRE(good.size() > 100);

  std::string flipped = good;
  flipped[good.size() / 2] = flipped[good.size() / 2] == '0' ? '1' : '0';  // one digit of a bit pattern
  const std::string cases[] = {"", "garbage\n", good.substr(0, good.size() / 2), flipped, good + "anchors 1\n"};
  for (const std::string& bad : cases) {
    write_text(file, bad);
    CHECK_FALSE(read_grasp_cache(file, key, opt.count).has_value());
    check_equal(cached_grasps(world, opt), fresh);
    CHECK(read_text(file) == good);  // rewritten
  }
  // A file holding another key (e.g. a hash collision) is not used either.
  GraspOptions other = opt;
  other.seed = 7;
  CHECK_FALSE(read_grasp_cache(file, grasp_cache_key(world, other), opt.count).has_value());
}

TEST_CASE("an unusable grasp cache folder falls back to computing", "[grasps][cache]") {
  const test::TempDir tmp;
  const Scene scene = stick_scene();
  const CollisionWorld world(scene);
  GraspOptions opt = small_options(tmp.path());
  const GraspSet fresh = generate_grasps(world, opt);
  // A folder below a regular file can be neither created nor written, even by root.
  write_text(tmp.path() / "file", "x");
  opt.cache_dir = tmp.path() / "file" / "cache";
  check_equal(cached_grasps(world, opt), fresh);
  CHECK_FALSE(write_grasp_cache(opt.cache_dir / "grasps.txt", "key\n", fresh));
  // Off: no file anywhere.
  opt.cache_dir = tmp.path() / "off";
  opt.cache = false;
  CHECK_FALSE(grasp_cache_dir(scene, opt).has_value());
  check_equal(cached_grasps(world, opt), fresh);
  CHECK_FALSE(fs::exists(tmp.path() / "off"));
}

TEST_CASE("the grasp cache folder: options, then REGRASP_GRASP_CACHE, then beside the scene file", "[grasps][cache]") {
  const test::TempDir tmp;
  const char* suite = std::getenv("REGRASP_GRASP_CACHE");  // the suite's folder, restored at the end
  const std::string restore = suite ? suite : "";
  Scene scene = stick_scene();
  GraspOptions opt;
  ::setenv("REGRASP_GRASP_CACHE", "", 1);  // empty: as if unset
  CHECK_FALSE(grasp_cache_dir(scene, opt).has_value());  // built in code: no file, no cache
  write_text(tmp.path() / "scene.yaml", "name: x\n");
  scene.file = tmp.path() / "scene.yaml";
  CHECK(grasp_cache_dir(scene, opt) == tmp.path() / ".regrasp-cache");
  ::setenv("REGRASP_GRASP_CACHE", (tmp.path() / "env").c_str(), 1);
  CHECK(grasp_cache_dir(scene, opt) == tmp.path() / "env");
  opt.cache_dir = tmp.path() / "option";
  CHECK(grasp_cache_dir(scene, opt) == tmp.path() / "option");
  opt.cache_dir.clear();
  ::setenv("REGRASP_GRASP_CACHE", "off", 1);
  CHECK_FALSE(grasp_cache_dir(scene, opt).has_value());
  opt.cache_dir = tmp.path() / "option";
  opt.cache = false;
  CHECK_FALSE(grasp_cache_dir(scene, opt).has_value());
  if (suite) ::setenv("REGRASP_GRASP_CACHE", restore.c_str(), 1); else ::unsetenv("REGRASP_GRASP_CACHE");
}

TEST_CASE("the grasp cache key changes with what the anchors depend on", "[grasps][cache]") {
  const Scene scene = stick_scene(0.15), wider = stick_scene(0.16);
  const CollisionWorld world(scene), world_wider(wider);
  const GraspOptions opt = small_options("unused");
  const std::string key = grasp_cache_key(world, opt);
  CHECK(key == grasp_cache_key(world, opt));
  CHECK(key != grasp_cache_key(world_wider, opt));
  CHECK(grasp_cache_file("d", key) != grasp_cache_file("d", grasp_cache_key(world_wider, opt)));
  GraspOptions o = opt;
  o.count = 9;
  CHECK(key != grasp_cache_key(world, o));
  o = opt;
  o.seed = 2;
  CHECK(key != grasp_cache_key(world, o));
  o = opt;
  o.tolerance = 1e-8;
  CHECK(key != grasp_cache_key(world, o));
  o = opt;
  o.deadline = std::chrono::steady_clock::now();  // when to stop does not change the anchors
  o.cache_dir = "elsewhere";
  CHECK(key == grasp_cache_key(world, o));
  const Scene cylinder = test::map_scene({}, CylinderShape{0.12, 0.2}, {0.0, 0.0}, {{1.0, 1.0}, {1.5, 1.5}});
  CHECK(key != grasp_cache_key(CollisionWorld(cylinder), opt));
  const MeshShape ell = load_mesh(fs::path(REGRASP_SOURCE_DIR) / "scenes/meshes/ell.obj", 1.0);
  MeshShape ell2 = ell;
  ell2.parts.front().front().x() += 1e-12;  // the mesh content
  const Scene a = test::map_scene({}, ell, {0.0, 0.0}, {{1.0, 1.0}, {1.5, 1.5}});
  const Scene b = test::map_scene({}, ell2, {0.0, 0.0}, {{1.0, 1.0}, {1.5, 1.5}});
  CHECK(grasp_cache_key(CollisionWorld(a), opt) != grasp_cache_key(CollisionWorld(b), opt));
}

TEST_CASE("the cache key of a compound object names its parts (it threw bad_variant_access)", "[grasps][cache]") {
  const fs::path dir = fs::temp_directory_path();
  CompoundShape ell;
  ell.parts.push_back({BoxShape{{0.3, 0.1, 0.1}}, Pose2{0.0, 0.0, 0.0}});
  ell.parts.push_back({BoxShape{{0.1, 0.3, 0.1}}, Pose2{0.1, 0.1, 0.0}});
  const Scene a = test::map_scene({}, ell, {0.0, 0.0}, {{1.0, 1.0}, {1.5, 1.5}}, {{-2.0, -2.0}, {2.0, 2.0}}, 0.15);
  ell.parts[1].pose.x = 0.12;
  const Scene b = test::map_scene({}, ell, {0.0, 0.0}, {{1.0, 1.0}, {1.5, 1.5}}, {{-2.0, -2.0}, {2.0, 2.0}}, 0.15);
  const CollisionWorld wa(a), wb(b);
  const std::string key = grasp_cache_key(wa, small_options(dir));
  CHECK(key.find("object compound 2") != std::string::npos);
  CHECK(key != grasp_cache_key(wb, small_options(dir)));
}
