#pragma once
/// \file Number formatting for error messages of the loaders (internal to regrasp::core).
#include <sstream>
#include <string>

namespace regrasp::detail {

/// Shortest natural text of a number, as the user wrote it where possible ("0.15", "-3", "1e-05").
inline std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace regrasp::detail
