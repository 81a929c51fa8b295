#pragma once
/// \file The YAML scene reader behind load_scene() (core/scene.h); internal to regrasp::core.
#include <filesystem>

#include "core/scene.h"

namespace regrasp::detail {

/// Reads and checks the YAML scene `file` (DESIGN.md section 2). Throws InputError naming the file,
/// line, key path and fix for malformed YAML, an empty file or any invalid field.
[[nodiscard]] Scene read_yaml_scene(const std::filesystem::path& file);

}  // namespace regrasp::detail
