// The agent model from URDF: values of the shipped robots and precise errors for broken ones.
#include <catch2/catch.hpp>

#include <fstream>
#include <regex>

#include "core/scene.h"
#include "core/urdf_file.h"
#include "test_files.h"

using namespace regrasp;
using Catch::Matchers::Contains;

namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// disc_agent.urdf with `from` (a regex) replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  const std::string text = read(test::source("robots/disc_agent.urdf"));
  const std::string out = std::regex_replace(text, std::regex(from), to);
  REQUIRE(out != text);
  return out;
}

std::string error_of(const std::string& urdf_text) {
  test::TempDir dir;
  const auto file = dir.write("agent.urdf", urdf_text);
  try {
    (void)load_agent_urdf(file);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Contains(file.string() + ": "));
    CHECK(msg.find('\n') == std::string::npos);
    CHECK(msg.find("; ") != std::string::npos);
    return msg;
  }
  FAIL("URDF loaded, expected an InputError");
  return {};
}

}  // namespace

TEST_CASE("disc_agent.urdf: radius 0.15, limits +-3, mass of the moving links", "[urdf]") {
  const AgentModel a = load_agent_urdf(test::source("robots/disc_agent.urdf"));
  CHECK(a.name == "disc_agent");
  CHECK(a.radius == Approx(0.15));
  CHECK(a.height == Approx(0.2));
  CHECK(a.joint_limits.lo == Vec2(-3.0, -3.0));
  CHECK(a.joint_limits.hi == Vec2(3.0, 3.0));
  CHECK(a.max_velocity == Approx(2.0));
  CHECK(a.max_effort == Approx(100.0));
  CHECK(a.mass == Approx(1.5));  // slider_x 0.5 + agent 1.0
  CHECK(a.urdf == test::source("robots/disc_agent.urdf"));
}

TEST_CASE("disc_agent_r20.urdf has radius 0.2", "[urdf]") {
  CHECK(load_agent_urdf(test::source("robots/disc_agent_r20.urdf")).radius == Approx(0.2));
}

TEST_CASE("joint order and limits are read by axis, not by name", "[urdf]") {
  // Swap the axes: joint "x" now moves along y with limits [-1, 1]; joint "y" along x with [-2, 2.5].
  std::string t = read(test::source("robots/disc_agent.urdf"));
  t = std::regex_replace(t, std::regex("<axis xyz=\"1 0 0\"/><limit lower=\"-3.0\" upper=\"3.0\""),
                         "<axis xyz=\"0 1 0\"/><limit lower=\"-1.0\" upper=\"1.0\"");
  t = std::regex_replace(t, std::regex("<axis xyz=\"0 1 0\"/><limit lower=\"-3.0\" upper=\"3.0\""),
                         "<axis xyz=\"1 0 0\"/><limit lower=\"-2.0\" upper=\"2.5\"");
  test::TempDir dir;
  const AgentModel a = load_agent_urdf(dir.write("swapped.urdf", t));
  CHECK(a.joint_limits.lo.x() == Approx(-2.0));
  CHECK(a.joint_limits.hi.x() == Approx(2.5));
  CHECK(a.joint_limits.lo.y() == Approx(-1.0));
  CHECK(a.joint_limits.hi.y() == Approx(1.0));
}

TEST_CASE("URDF problems give precise errors", "[urdf][errors]") {
  SECTION("file not found") {
    try {
      (void)load_agent_urdf("/nonexistent/agent.urdf");
      FAIL("loaded");
    } catch (const InputError& e) {
      CHECK_THAT(e.what(), Contains("/nonexistent/agent.urdf: URDF file not found"));
    }
  }
  SECTION("empty file") { CHECK_THAT(error_of("  \n"), Contains("URDF file is empty")); }
  SECTION("bad XML") {
    const auto msg = error_of("<robot name=\"a\"><link name=\"b\"></robot>");
    CHECK_THAT(msg, Contains("not a valid URDF (urdfdom: "));
    CHECK_THAT(msg, Contains("see robots/disc_agent.urdf"));
  }
  SECTION("not a robot") { CHECK_THAT(error_of("<hello/>"), Contains("not a valid URDF")); }
  SECTION("not UTF-8") {
    // fuzz_urdf's input (robots/disc_agent_r20.urdf mutated): a UTF-8 lead byte cut off by the end of
    // the file made TinyXML read past the text (a heap overflow under ASan); refused before parsing.
    const std::string crash = read(test::source("tests/data/urdf/fuzz_truncated_utf8.urdf"));
    CHECK_THAT(error_of(crash), Contains("not UTF-8 text (byte ") && Contains("save the URDF as UTF-8"));
    const std::string at = "byte " + std::to_string(read(test::source("robots/disc_agent.urdf")).find("<robot") + 5) + " ";
    CHECK_THAT(error_of(edited("<robot", "<!-- \xff --><robot")), Contains(at + "is not part of"));
    CHECK_THAT(error_of(edited("<robot", "<!-- \xc3 --><robot")), Contains(at));              // cut short
    CHECK_THAT(error_of(edited("<robot", "<!-- \xc0\xaf --><robot")), Contains(at));         // overlong '/'
    CHECK_THAT(error_of(edited("<robot", "<!-- \xed\xa0\x80 --><robot")), Contains(at));    // a surrogate
    CHECK_THAT(error_of(read(test::source("robots/disc_agent.urdf")) + "\xe2\x82"), Contains("not UTF-8"));
    // Well-formed UTF-8 (2, 3 and 4 bytes) is text like any other.
    CHECK_NOTHROW(parse_urdf_text(edited("<robot", "<!-- \xc3\xa9 \xe2\x82\xac \xf0\x9f\xa4\x96 --><robot"), "ok.urdf"));
  }
  SECTION("only one prismatic joint") {
    const auto msg = error_of(edited("<joint name=\"y\" type=\"prismatic\">", "<joint name=\"y\" type=\"fixed\">"));
    CHECK_THAT(msg, Contains("found 1 prismatic joint(s), need exactly 2"));
  }
  SECTION("a revolute joint") {
    const auto msg = error_of(edited("<joint name=\"y\" type=\"prismatic\">", "<joint name=\"y\" type=\"revolute\">"));
    CHECK_THAT(msg, Contains("joint 'y' is revolute"));
  }
  SECTION("two joints along x") {
    const auto msg = error_of(edited("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"1 0 0\"/>"));
    CHECK_THAT(msg, Contains("joints 'x' and 'y' both move along x"));
  }
  SECTION("a diagonal axis") {
    const auto msg = error_of(edited("<axis xyz=\"0 1 0\"/>", "<axis xyz=\"1 1 0\"/>"));
    CHECK_THAT(msg, Contains("prismatic joint 'y' moves along"));
    CHECK_THAT(msg, Contains("axis xyz=\"0 1 0\""));
  }
  SECTION("no collision geometry") {
    const auto msg = error_of(edited("<collision>.*</collision>", ""));
    CHECK_THAT(msg, Contains("no link has a <collision> geometry"));
    CHECK_THAT(msg, Contains("<cylinder radius="));
  }
  SECTION("box instead of cylinder") {
    const auto msg = error_of(edited("<collision><geometry><cylinder radius=\"0.15\" length=\"0.2\"/>",
                                     "<collision><geometry><box size=\"0.3 0.3 0.2\"/>"));
    CHECK_THAT(msg, Contains("link 'agent' has a box collision geometry"));
  }
  SECTION("empty limits") {
    const auto msg = error_of(edited("<axis xyz=\"1 0 0\"/><limit lower=\"-3.0\" upper=\"3.0\"",
                                     "<axis xyz=\"1 0 0\"/><limit lower=\"1.0\" upper=\"1.0\""));
    CHECK_THAT(msg, Contains("joint 'x' limits [1, 1] are empty"));
  }
  SECTION("no mass") {
    const auto msg = error_of(edited("<inertial>.*?</inertial>", ""));
    CHECK_THAT(msg, Contains("the moving links have total mass 0"));
  }
}

TEST_CASE("URDF values outside their physical range are rejected", "[urdf][errors][limits]") {
  CHECK_THAT(error_of(edited("velocity=\"2.0\"", "velocity=\"1e308\"")),
             Contains("velocity limit 1e+308 is outside [0.001, 1000] m/s"));
  CHECK_THAT(error_of(edited("velocity=\"2.0\"", "velocity=\"1e-9\"")), Contains("is outside [0.001, 1000] m/s"));
  CHECK_THAT(error_of(edited("effort=\"100\"", "effort=\"1e300\"")), Contains("effort limit 1e+300 is outside (0, 1e+09] N"));
  CHECK_THAT(error_of(edited("radius=\"0.15\"", "radius=\"1e18\"")), Contains("is outside (0, 20000] m"));
  CHECK_THAT(error_of(edited("<mass value=\"1.0\"/>", "<mass value=\"1e300\"/>")),
             Contains("total mass 1e+300 kg, outside (0, 1e+06]"));
}
