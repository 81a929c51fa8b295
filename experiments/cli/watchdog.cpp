#include "cli/watchdog.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>

namespace regrasp::cli {

Watchdog::Watchdog(Clock::time_point at, std::function<void()> on_overrun, int exit_code)
    : on_overrun_(std::move(on_overrun)), thread_([this, at, exit_code] { watch(at, exit_code); }) {}

Watchdog::~Watchdog() {
  finish();
  thread_.join();
}

void Watchdog::finish() {
  const std::lock_guard<std::mutex> lock(mutex_);  // blocks for good if the watchdog is firing
  finished_ = true;
  wake_.notify_all();
}

void Watchdog::watch(Clock::time_point at, int exit_code) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (wake_.wait_until(lock, at, [this] { return finished_; })) return;
  // Keep the mutex: the main thread's finish() now waits until the process is gone.
  on_overrun_();
  std::cout.flush();
  std::fflush(nullptr);
  std::_Exit(exit_code);
}

}  // namespace regrasp::cli
