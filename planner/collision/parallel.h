#pragma once
/// \file A tiny work-sharing loop on std::threads for the grid computations (ESDF, map scores). The
/// work must be safe to run concurrently: no Ipopt inside (Ipopt 3.11 / MUMPS is not thread-safe).
#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace regrasp {

/// `requested` threads (0: std::thread::hardware_concurrency()), at least 1 and at most `items`.
[[nodiscard]] inline int resolve_threads(int requested, int items) {
  const int t = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
  return std::clamp(t, 1, std::max(1, items));
}

/// Runs work(item, worker) for every item 0..items-1 on `threads` workers (worker in [0, threads)),
/// items handed out in order one at a time, so that uneven items balance. threads <= 1: inline.
template <class Work>
void parallel_items(int items, int threads, const Work& work) {
  std::atomic<int> next{0};
  auto run = [&](int w) {
    for (int i = next++; i < items; i = next++) work(i, w);
  };
  if (threads <= 1 || items <= 1) {
    run(0);
    return;
  }
  std::vector<std::thread> pool;
  for (int w = 1; w < threads; ++w) pool.emplace_back(run, w);
  run(0);  // the calling thread is worker 0
  for (auto& t : pool) t.join();
}

}  // namespace regrasp
