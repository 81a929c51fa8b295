#pragma once
/// \file 64-bit FNV-1a, the hash of map fingerprints and grasp cache keys: tiny, portable and the
/// same on every platform (unlike std::hash).
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace regrasp {

class Fnv1a final {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 0x100000001b3ull;
  }
  /// The object representation of a trivially copyable value.
  template <class T>
  void value(const T& v) { bytes(&v, sizeof v); }
  void text(std::string_view s) { bytes(s.data(), s.size()); }
  [[nodiscard]] std::uint64_t digest() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ull;
};

}  // namespace regrasp
