// libFuzzer target: mesh files (load_mesh: assimp plus our checks), then the footprint that every
// later stage uses. The extension follows the content (assimp picks the importer by it): "solid" or
// binary data is an STL, the rest an OBJ. Bad input must be an InputError; anything else is a finding.
// Throughput: about 25 inputs/s, set by assimp's OBJ importer, which allocates and zeroes a 16 MiB read
// buffer per file (perf: 70% of the time in libassimp's memset and page faults, not in our code).
#include <algorithm>

#include "core/error.h"
#include "core/scene.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool stl = (size >= 5 && std::equal(data, data + 5, "solid")) || std::find(data, data + size, 0) != data + size;
  const auto file = regrasp::fuzz::write_input(stl ? "fuzz.stl" : "fuzz.obj", data, size);
  try {
    const regrasp::MeshShape mesh = regrasp::load_mesh(file, 1.0);
    (void)regrasp::footprint(mesh, regrasp::Pose2{});
  } catch (const regrasp::InputError&) {
  }
  return 0;
}
