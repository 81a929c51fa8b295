// libFuzzer target: rai .g worlds (load_scene of a .g file: the tokenizer, the Includes, the mapping to
// a Scene and its checks). tests/data/rai/base.g lies beside the input, so `Include 'base.g'` resolves.
// Bad input must be an InputError; anything else (a crash, a sanitizer report, another exception) is
// a finding.
#include <filesystem>

#include "core/error.h"
#include "core/scene.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool base = [] {
    std::error_code ec;
    std::filesystem::copy_file(std::filesystem::path(REGRASP_SOURCE_DIR) / "tests/data/rai/base.g",
                               regrasp::fuzz::scratch() / "base.g", std::filesystem::copy_options::overwrite_existing,
                               ec);
    return true;
  }();
  (void)base;
  const auto file = regrasp::fuzz::write_input("fuzz.g", data, size);
  try {
    (void)regrasp::load_scene(file);
  } catch (const regrasp::InputError&) {
  }
  return 0;
}
