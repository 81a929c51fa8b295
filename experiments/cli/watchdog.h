#pragma once
/// \file A hard time limit for a command: the planners check their deadline between Ipopt iterations,
/// and one iteration of a long trajectory NLP (a MUMPS factorisation that regrows its workspace) or a
/// long physics replay can run past it. The watchdog ends the process at its time point instead.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>

namespace regrasp::cli {

class Watchdog final {
 public:
  using Clock = std::chrono::steady_clock;
  /// At `at`, unless finish() came first, calls `on_overrun` (which writes the command's timeout
  /// record) and ends the process with std::_Exit(exit_code). `on_overrun` runs on the watchdog's
  /// thread while the main thread keeps running: it may read only what the main thread does not
  /// modify (arguments, the loaded scene).
  Watchdog(Clock::time_point at, std::function<void()> on_overrun, int exit_code = 1);
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;
  /// Called by the main thread before it writes its own results: from then on the watchdog never
  /// fires. If it is firing already, blocks until the process ends, so the two never both write.
  void finish();

 private:
  void watch(Clock::time_point at, int exit_code);

  std::mutex mutex_;
  std::condition_variable wake_;
  bool finished_ = false;
  std::function<void()> on_overrun_;
  std::thread thread_;
};

}  // namespace regrasp::cli
