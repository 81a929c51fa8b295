#pragma once
// Test helpers: a fresh temporary folder per test and files written into it.
#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace regrasp::test {

/// An empty folder `regrasp-test-NAME-PID` under the system temp dir (emptied if it exists), kept after
/// the test for inspection. The process id keeps suites that run at once (several build trees, CTest
/// -j) out of each other's folders.
inline std::filesystem::path named_temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("regrasp-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// A new empty folder under the system temp dir, removed when the object goes out of scope.
class TempDir final {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("regrasp-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  /// Writes `text` to `name` inside the folder and returns its path.
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Path of a file in the source tree.
inline std::filesystem::path source(const std::string& relative) {
  return std::filesystem::path(REGRASP_SOURCE_DIR) / relative;
}

}  // namespace regrasp::test
