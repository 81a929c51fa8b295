#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>

namespace {

/// Grasp anchor caches (planner/map/grasp_cache.h) of the tests and of the commands they run go to a
/// temporary folder, never beside the scenes of the source tree, also when a test binary runs by hand
/// (CTest sets a folder in the build tree; an existing setting wins).
const bool kGraspCacheElsewhere = [] {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "regrasp-test-grasp-cache";
  return ::setenv("REGRASP_GRASP_CACHE", dir.c_str(), 0) == 0;
}();

}  // namespace
