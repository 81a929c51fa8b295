// libFuzzer target: scene YAML (load_scene), then the grid size checks that run before any map work.
// Bad input must be an InputError; anything else (a crash, a sanitizer report, another exception) is
// a finding.
#include "collision/esdf.h"
#include "core/error.h"
#include "core/scene.h"
#include "fuzz_util.h"
#include "map/regrasp_map.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = regrasp::fuzz::write_input("fuzz.yaml", data, size);
  try {
    const regrasp::Scene scene = regrasp::load_scene(file);
    (void)regrasp::make_grid(scene, 0.05);
    (void)regrasp::check_esdf_size(scene, 0.01);
  } catch (const regrasp::InputError&) {
  }
  return 0;
}
