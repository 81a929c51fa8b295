#pragma once
/// \file Bounded integers and reals from SplitMix64 for the scene generators: the same numbers on
/// every platform (no std distributions; the tiny modulo bias does not matter here).
#include <cstdint>

#include "map/random.h"

namespace regrasp::bench {

class Rng final {
 public:
  explicit Rng(std::uint64_t seed) : g_(seed) {}
  /// Uniform in {0, ..., n - 1}, n >= 1.
  int below(int n) { return static_cast<int>(g_.next() % static_cast<std::uint64_t>(n)); }
  /// Uniform in {lo, ..., hi}.
  int between(int lo, int hi) { return lo + below(hi - lo + 1); }
  bool coin() { return (g_.next() >> 63) != 0; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return g_.uniform(lo, hi); }

 private:
  SplitMix64 g_;
};

}  // namespace regrasp::bench
