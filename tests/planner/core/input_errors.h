#pragma once
// Test helpers for bad input: the one-line InputError of loading a scene file, and text edits.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/error.h"
#include "core/scene.h"
#include "test_files.h"

namespace regrasp::test {

/// A valid YAML scene (agent radius 0.15 m, a wall and a post); tests replace or add one piece of it.
inline std::string base_scene_yaml() {
  return "name: t\n"                         // line 1
         "bounds: [-1.0, -1.0, 1.0, 1.0]\n"  // line 2
         "robot: " +
         test::source("robots/disc_agent.urdf").string() +
         "\n"
         "agent_start: [-0.6, -0.6]\n"  // line 4
         "object:\n"
         "  shape: {box: [0.4, 0.1, 0.1]}\n"               // line 6
         "  start: [0.0, -0.5]\n"                          // line 7
         "goal: {center: [0.5, 0.6], size: [0.2, 0.2]}\n"  // line 8
         "obstacles:\n"
         "  - {shape: {box: [1.2, 0.1, 0.3]}, pose: [-0.4, 0.0]}\n"    // line 10
         "  - {shape: {cylinder: [0.05, 0.3]}, pose: [0.5, -0.3]}\n";  // line 11
}

/// `text` with its first `from` replaced by `to` (which must occur).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

/// The message of the InputError that loading the scene `file` throws, checked to name the file, to be
/// one line and to give a fix after "; ". Fails the test if the scene loads.
inline std::string scene_error(const std::filesystem::path& file) {
  try {
    (void)load_scene(file);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    CHECK_THAT(msg, Catch::Matchers::Contains(file.parent_path().string()));  // names the file
    CHECK(msg.find('\n') == std::string::npos);                               // one line
    CHECK(msg.find("; ") != std::string::npos);                               // and a fix after the problem
    return msg;
  }
  FAIL("the scene loaded, expected an InputError");
  return {};
}

/// The bytes of a file.
inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace regrasp::test
