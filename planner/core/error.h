#pragma once
/// \file Errors for bad input. Every InputError maps to exit code 2 in the `regrasp` command.
#include <stdexcept>
#include <string>

namespace regrasp {

/// Bad input: a malformed or inconsistent file or argument. The message names the file, the key
/// path or line (e.g. `obstacles[3].shape.box`), what was found and how to fix it, in one line.
class InputError final : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A wall-clock limit ran out before a command finished its work (exit code 1: it ran but did not
/// finish). The message says which stage was running and how to give it more time.
class TimeLimitReached final : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace regrasp
