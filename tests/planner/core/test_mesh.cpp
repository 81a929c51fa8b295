// Mesh shapes loaded with assimp: parts, scale to metres, resting on the floor.
#include <catch2/catch.hpp>

#include <limits>

#include "core/scene.h"
#include "test_files.h"

using namespace regrasp;
using Catch::Matchers::Contains;

namespace {

struct Extent {
  Vec3 lo, hi;
};
Extent extent(const MeshShape& m) {
  Extent e{Vec3::Constant(std::numeric_limits<double>::infinity()),
           Vec3::Constant(-std::numeric_limits<double>::infinity())};
  for (const auto& part : m.parts)
    for (const auto& v : part) {
      e.lo = e.lo.cwiseMin(v);
      e.hi = e.hi.cwiseMax(v);
    }
  return e;
}

}  // namespace

TEST_CASE("ASCII STL in millimetres, scaled to metres", "[mesh]") {
  const MeshShape m = load_mesh(test::source("scenes/meshes/rock.stl"), 0.001);
  REQUIRE(m.parts.size() == 1);
  CHECK(m.parts[0].size() == 12);  // hexagonal frustum: 12 distinct vertices
  const Extent e = extent(m);
  CHECK(e.lo.z() == Approx(0.0).margin(1e-12));
  CHECK(e.hi.z() == Approx(0.2));
  CHECK(e.hi.x() == Approx(0.150));
  CHECK(e.lo.x() == Approx(-0.145));
  CHECK(m.scale == 0.001);
  CHECK(height(Shape{m}) == Approx(0.2));
}

TEST_CASE("OBJ with two objects gives two parts", "[mesh]") {
  const MeshShape m = load_mesh(test::source("scenes/meshes/ell.obj"), 1.0);
  REQUIRE(m.parts.size() == 2);
  for (const auto& p : m.parts) CHECK(p.size() == 8);
  const Extent e = extent(m);
  CHECK(e.lo.x() == Approx(-0.3));
  CHECK(e.hi.x() == Approx(0.3));
  CHECK(e.lo.y() == Approx(-0.3));
  CHECK(e.hi.y() == Approx(0.3));
  CHECK(e.hi.z() == Approx(0.4));
}

TEST_CASE("a mesh floating above the floor is put on the floor, scale applies", "[mesh]") {
  test::TempDir dir;
  const auto f = dir.write("up.obj", "v 0 0 5\nv 10 0 5\nv 0 10 5\nv 0 0 15\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n");
  const MeshShape m = load_mesh(f, 0.1);
  const Extent e = extent(m);
  CHECK(e.lo.z() == Approx(0.0).margin(1e-12));
  CHECK(e.hi.z() == Approx(1.0));
  CHECK(e.hi.x() == Approx(1.0));
}

TEST_CASE("mesh errors name the file and the fix", "[mesh][errors]") {
  test::TempDir dir;
  SECTION("missing") {
    CHECK_THROWS_WITH(load_mesh(dir.path() / "nope.stl", 1.0), Contains("nope.stl: mesh file not found"));
  }
  SECTION("no faces") {
    const auto f = dir.write("empty.stl", "solid e\nendsolid e\n");
    CHECK_THROWS_WITH(load_mesh(f, 1.0), Contains(f.string() + ": ") && Contains("triangle"));
  }
  SECTION("garbage") {
    const auto f = dir.write("junk.obj", "this is not a mesh\n");
    CHECK_THROWS_WITH(load_mesh(f, 1.0), Contains(f.string() + ": ") && Contains("triangle"));
  }
  SECTION("flat") {
    const auto f = dir.write("flat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    CHECK_THROWS_WITH(load_mesh(f, 1.0), Contains("the mesh is flat"));
  }
  SECTION("bad scale") {
    CHECK_THROWS_WITH(load_mesh(test::source("scenes/meshes/rock.stl"), -1.0), Contains("scale -1"));
  }
}
