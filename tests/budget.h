#pragma once
// The wall-time safety net of the tests. A test's verdict never depends on wall time: work budgets
// (NLP solves, iterations, a passed deadline, a cancelled Termination) end its runs, and the deadline
// below only stops a run that hangs. A correct run never comes near it, also on a loaded machine or
// under the sanitizers (the slowest solve of the suite takes ~35 s in Release on an idle machine).
#include <chrono>

namespace regrasp::test {

/// Seconds of the safety net (ctest's per-test TIMEOUT, tests/CMakeLists.txt, ends a hung test first).
inline constexpr double kSafetyNetS = 3600.0;

/// kSafetyNetS from now.
inline std::chrono::steady_clock::time_point safety_deadline() {
  return std::chrono::steady_clock::now() +
         std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(kSafetyNetS));
}

}  // namespace regrasp::test
