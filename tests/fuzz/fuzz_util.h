#pragma once
// Helpers of the libFuzzer targets: a per-process scratch folder for the inputs that the loaders read
// from files (scene YAML, URDF, mesh), laid out so that the project's own relative paths resolve.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace regrasp::fuzz {

/// Scratch folder /tmp/regrasp-fuzz-<pid>: <root>/a/scenes/ holds the input, and robots/ and meshes/
/// link to the source tree at the places the scene files expect them (../robots, meshes/, ../meshes,
/// ../../robots).
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path root = [] {
    namespace fs = std::filesystem;
    const fs::path r = fs::temp_directory_path() / ("regrasp-fuzz-" + std::to_string(::getpid()));
    const fs::path src(REGRASP_SOURCE_DIR);
    fs::create_directories(r / "a" / "scenes" / "test");
    std::error_code ec;
    fs::create_directory_symlink(src / "robots", r / "robots", ec);
    fs::create_directory_symlink(src / "robots", r / "a" / "robots", ec);
    fs::create_directory_symlink(src / "scenes" / "meshes", r / "a" / "meshes", ec);
    fs::create_directory_symlink(src / "scenes" / "meshes", r / "a" / "scenes" / "meshes", ec);
    return r / "a" / "scenes";
  }();
  return root;
}

/// Writes the fuzzer input to `name` in the scratch folder and returns its path.
inline std::filesystem::path write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path p = scratch() / name;
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                            static_cast<std::streamsize>(size));
  return p;
}

}  // namespace regrasp::fuzz
