// Mesh shapes loaded with assimp: parts, scale to metres, resting on the floor.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <sstream>

#include "core/limits.h"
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

/// OBJ text of `parts` prisms (one `o` object each) over a regular `corners`-gon of radius 0.1 m, side
/// by side along x; `corners` distinct vertices at z = 0 and at z = 0.1 per part.
std::string prisms_obj(int parts, int corners) {
  std::ostringstream o;
  o.precision(17);  // the outline keeps every corner (rounding would make some collinear or concave)
  int base = 1;
  for (int k = 0; k < parts; ++k) {
    o << "o p" << k << "\n";
    for (double z : {0.0, 0.1})
      for (int j = 0; j < corners; ++j) {
        const double a = 2.0 * M_PI * j / corners;
        o << "v " << 0.25 * k + 0.1 * std::cos(a) << " " << 0.1 * std::sin(a) << " " << z << "\n";
      }
    for (int j = 0; j < corners; ++j) {  // the side walls
      const int a = base + j, b = base + (j + 1) % corners;
      o << "f " << a << " " << b << " " << b + corners << "\nf " << a << " " << b + corners << " " << a + corners << "\n";
    }
    for (int j = 1; j + 1 < corners; ++j)  // bottom and top fans
      o << "f " << base << " " << base + j + 1 << " " << base + j << "\nf " << base + corners << " "
        << base + corners + j << " " << base + corners + j + 1 << "\n";
    base += 2 * corners;
  }
  return o.str();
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

TEST_CASE("a mesh beyond the size limits is refused before the map sees it", "[mesh][errors][limits]") {
  // Limits on the work a mesh costs later: a 50,000-corner outline took 26 s of map scores, an object
  // of 100 parts 18 s of grasp NLPs; each part is a Bullet hull in the replay.
  test::TempDir dir;
  SECTION("a part that is not a solid (one stray triangle): the replay's Bullet hull needs 4 vertices") {
    const auto f = dir.write("stray.obj", prisms_obj(1, 4) + "o stray\nv 1 1 0\nv 2 1 0\nv 1 2 0.1\nf 9 10 11\n");
    CHECK_THROWS_WITH(load_mesh(f, 1.0), Contains(f.string() + ": mesh part 1 has only 3 distinct vertices"));
  }
  SECTION("parts") {
    CHECK_NOTHROW(load_mesh(dir.write("ok.obj", prisms_obj(limits::kMaxMeshParts, 4)), 1.0));
    const auto f = dir.write("parts.obj", prisms_obj(limits::kMaxMeshParts + 1, 4));
    CHECK_THROWS_WITH(load_mesh(f, 1.0), Contains(f.string() + ": the mesh has 257 parts, more than the limit 256"));
  }
  SECTION("outline corners") {
    CHECK_NOTHROW(load_mesh(dir.write("ok.obj", prisms_obj(1, limits::kMaxMeshCorners)), 1.0));
    const auto f = dir.write("round.obj", prisms_obj(1, limits::kMaxMeshCorners + 4));
    CHECK_THROWS_WITH(load_mesh(f, 1.0),
                      Contains(f.string() + ": the mesh's outline in the plane has 4100 corners, more than the limit 4096"));
  }
  SECTION("vertices") {
    const auto f = dir.write("dense.obj", prisms_obj(13, 4000));  // 104,000 vertices, 4,000 corners per part
    CHECK_THROWS_WITH(load_mesh(f, 1.0), Contains(f.string() + ": the mesh has 104000 distinct vertices, more than the "
                                                               "limit 100000"));
  }
  SECTION("file size, before assimp reads it") {
    const auto f = dir.write("huge.stl", "solid huge\n");
    std::filesystem::resize_file(f, limits::kMaxMeshFileBytes + 1);  // sparse: no 64 MiB written
    CHECK_THROWS_WITH(load_mesh(f, 1.0), Contains(f.string() + ": the mesh file has 67108865 bytes, more than the limit"));
  }
}
