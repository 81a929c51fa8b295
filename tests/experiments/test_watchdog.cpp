// cli::Watchdog: the command's hard time limit. Each case runs the watchdog in a forked child, since
// firing ends the process.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "../planner/core/test_files.h"
#include "cli/watchdog.h"

namespace {

using regrasp::cli::Watchdog;
using namespace std::chrono_literals;

/// Forks; the child runs `body` and exits 0 if it returns. Returns the child's exit code (-1 if it
/// did not exit normally).
template <class F>
int in_child(F body) {
  const pid_t pid = fork();
  if (pid == 0) {
    body();
    std::_Exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("watchdog: an overrun writes the record and ends the process with the exit code", "[cli][watchdog]") {
  regrasp::test::TempDir dir;
  const auto record = dir.path() / "timeout.txt";
  const auto after = dir.path() / "after.txt";
  const auto t0 = std::chrono::steady_clock::now();
  const int code = in_child([&] {
    Watchdog dog(Watchdog::Clock::now() + 100ms, [&] { std::ofstream(record) << "timeout"; }, 7);
    std::this_thread::sleep_for(10s);  // the stuck solve
    std::ofstream(after) << "not reached";
  });
  CHECK(code == 7);
  CHECK(std::filesystem::exists(record));
  CHECK_FALSE(std::filesystem::exists(after));
  CHECK(std::chrono::steady_clock::now() - t0 < 8s);
}

TEST_CASE("watchdog: finish() before the time point means it never fires", "[cli][watchdog]") {
  regrasp::test::TempDir dir;
  const auto record = dir.path() / "timeout.txt";
  const int code = in_child([&] {
    Watchdog dog(Watchdog::Clock::now() + 300ms, [&] { std::ofstream(record) << "timeout"; }, 7);
    dog.finish();
    std::this_thread::sleep_for(600ms);  // past the time point: finished, so nothing happens
  });
  CHECK(code == 0);
  CHECK_FALSE(std::filesystem::exists(record));
}
