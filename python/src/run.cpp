// run_released (common.h): C++ work off the GIL, one solver at a time, Ctrl-C honoured.
#include <chrono>
#include <exception>
#include <future>
#include <mutex>
#include <thread>

#include "common.h"

namespace regrasp::python {

namespace {
/// Ipopt 3.11 (MUMPS) is not thread-safe: every solve in this process runs under this lock.
std::mutex& solver_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

void run_released(const std::function<void(const std::atomic<bool>& cancel)>& work, bool solver_lock) {
  std::atomic<bool> cancel{false};
  std::packaged_task<void()> task([&] {
    std::unique_lock<std::mutex> lock(solver_mutex(), std::defer_lock);
    if (solver_lock) lock.lock();
    work(cancel);
  });
  std::future<void> done = task.get_future();
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    std::thread worker(std::move(task));
    while (done.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
      if (interrupted) continue;
      py::gil_scoped_acquire acquire;
      // Runs the Python signal handlers (main thread only); KeyboardInterrupt leaves the error set.
      if (PyErr_CheckSignals() != 0) {
        interrupted = true;
        cancel = true;
      }
    }
    worker.join();
  }
  if (interrupted) throw py::error_already_set();
  done.get();  // rethrows an exception of work
}

}  // namespace regrasp::python
