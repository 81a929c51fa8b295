#pragma once
/// \file The one clock of the library (steady, monotonic) and the seconds since a time point: what
/// every stage reports its wall time with. Wall time is reported, never a budget that changes a result
/// where an NLP-solve or expansion budget can serve instead (DESIGN.md, determinism).
#include <chrono>

namespace regrasp {

using Clock = std::chrono::steady_clock;

/// Seconds (s) from `t0` to now.
[[nodiscard]] inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace regrasp
