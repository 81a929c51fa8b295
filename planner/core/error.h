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

}  // namespace regrasp
