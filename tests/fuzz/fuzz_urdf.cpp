// libFuzzer target: the agent URDF (load_agent_urdf: urdfdom plus our checks). Bad input must be an
// InputError; anything else is a finding.
#include "core/error.h"
#include "core/scene.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = regrasp::fuzz::write_input("fuzz.urdf", data, size);
  try {
    (void)regrasp::load_agent_urdf(file);
  } catch (const regrasp::InputError&) {
  }
  return 0;
}
