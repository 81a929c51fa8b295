// libFuzzer target: plan JSON (parse_plan_text, the parser behind read_plan_file). Bad input must be an
// InputError; anything else is a finding.
#include <string>

#include "core/error.h"
#include "core/plan.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const regrasp::PlanFile f =
        regrasp::parse_plan_text(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
    (void)f.plan.duration();
  } catch (const regrasp::InputError&) {
  }
  return 0;
}
