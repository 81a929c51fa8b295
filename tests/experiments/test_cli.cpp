// The `regrasp` binary: info and render on valid scenes, exit code 2 and one stderr message on bad input.
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "../planner/core/test_files.h"

using Catch::Matchers::Contains;

namespace {

struct Run {
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Runs `regrasp ARGS` from the source root, capturing exit code, stdout and stderr.
Run run(const std::string& args) {
  regrasp::test::TempDir dir;
  const auto out = dir.path() / "out.txt", err = dir.path() / "err.txt";
  const std::string cmd = "cd '" + std::string(REGRASP_SOURCE_DIR) + "' && '" + REGRASP_BIN + "' " + args + " > '" +
                          out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace

TEST_CASE("info prints a summary of a valid scene", "[cli]") {
  const Run r = run("info scenes/test/mesh_obstacle.yaml");
  CHECK(r.code == 0);
  CHECK(r.err.empty());
  CHECK_THAT(r.out, Contains("mesh_obstacle"));
  CHECK_THAT(r.out, Contains("disc r 0.150 m"));
  CHECK_THAT(r.out, Contains("robots/disc_agent.urdf"));
  CHECK_THAT(r.out, Contains("4 (1 box, 1 cylinder, 2 mesh)"));
  CHECK_THAT(r.out, Contains("rock.stl"));
}

TEST_CASE("render writes a PNG and an SVG", "[cli]") {
  regrasp::test::TempDir dir;
  const auto png = dir.path() / "scene.png";
  Run r = run("render scenes/test/mesh_obstacle.yaml -o '" + png.string() + "' --width 400");
  CHECK(r.code == 0);
  const std::string bytes = slurp(png);
  REQUIRE(bytes.size() > 1000);
  CHECK(bytes.substr(1, 3) == "PNG");
  const auto svg = dir.path() / "scene.svg";
  r = run("render scenes/test/basic.yaml -o '" + svg.string() + "'");
  CHECK(r.code == 0);
  CHECK_THAT(slurp(svg), Contains("<svg"));
}

TEST_CASE("bad input exits 2 with one message naming the file and key", "[cli]") {
  regrasp::test::TempDir dir;
  const auto scene = dir.write("typo.yaml", "name: t\nbounds: [-1, -1, 1, 1]\nrobots: x.urdf\n");
  const Run r = run("info '" + scene.string() + "'");
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Contains(scene.string() + ":3: robots: unknown key 'robots'; did you mean 'robot'?"));
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);

  const auto urdf = dir.write("bad.urdf", "<robot name='a'>");
  const auto scene2 = dir.write("bad_robot.yaml", "name: t\nbounds: [-1, -1, 1, 1]\nrobot: bad.urdf\n"
                                                  "agent_start: [0, 0]\nobject: {shape: {box: [0.1, 0.1, 0.1]}, "
                                                  "start: [0.5, 0.5]}\ngoal: {center: [0, 0.5], size: [0.1, 0.1]}\n");
  const Run r2 = run("render '" + scene2.string() + "' -o '" + (dir.path() / "x.png").string() + "'");
  CHECK(r2.code == 2);
  CHECK_THAT(r2.err, Contains("robot: " + urdf.string() + ": not a valid URDF"));
  CHECK(std::count(r2.err.begin(), r2.err.end(), '\n') == 1);  // urdfdom's own logging is captured
}

TEST_CASE("usage errors exit 2, --help exits 0", "[cli]") {
  CHECK(run("info").code == 2);
  CHECK(run("render scenes/test/basic.yaml").code == 2);                  // no -o
  const Run bad_ext = run("render scenes/test/basic.yaml -o /tmp/regrasp-cli-test.jpg");
  CHECK(bad_ext.code == 2);
  CHECK_THAT(bad_ext.err, Contains(".png or .svg"));
  CHECK(run("info /nonexistent.yaml").code == 2);
  const Run help = run("render --help");
  CHECK(help.code == 0);
  CHECK_THAT(help.out, Contains("--width"));
  CHECK_THAT(help.out, Contains(".png or .svg"));
}
