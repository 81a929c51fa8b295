// libFuzzer target: rai .g worlds spread over several files that Include each other (the reader's
// Include rules: relative paths, the depth limit, the frame count over all files as they are read,
// then the mapping to a Scene). The input is split at lines "---" into main.g, a.g, b.g and c.g (the
// files left out are empty); main.g is loaded. Bad input must be an InputError; anything else (a
// crash, a sanitizer report, another exception, a timeout) is a finding.
#include <array>
#include <fstream>
#include <string>
#include <string_view>

#include "core/error.h"
#include "core/rai_g.h"
#include "core/scene.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::array<const char*, 4> kFiles{"main.g", "a.g", "b.g", "c.g"};
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::size_t from = 0;
  for (std::size_t k = 0; k < kFiles.size(); ++k) {
    std::size_t to = k + 1 < kFiles.size() ? input.find("\n---\n", from) : std::string_view::npos;
    if (from > input.size()) from = input.size();
    const std::string_view part = input.substr(from, to == std::string_view::npos ? std::string_view::npos : to - from);
    std::ofstream(regrasp::fuzz::scratch() / kFiles[k], std::ios::binary | std::ios::trunc)
        .write(part.data(), static_cast<std::streamsize>(part.size()));
    from = to == std::string_view::npos ? input.size() + 1 : to + 5;
  }
  const auto main = regrasp::fuzz::scratch() / kFiles[0];
  try {
    (void)regrasp::rai::read_g_file(main);
    (void)regrasp::load_scene(main);
  } catch (const regrasp::InputError&) {
  }
  return 0;
}
