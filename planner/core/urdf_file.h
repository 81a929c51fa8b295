#pragma once
/// \file Reading a URDF file with urdfdom, every problem turned into one InputError (urdfdom itself
/// prints through console_bridge and returns null). Include only where urdfdom's headers are found.
#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <filesystem>
#include <string>

namespace regrasp {

/// Parses the URDF at `urdf_path` (non-null, with a root link). Throws InputError naming the file,
/// urdfdom's reason and the fix if the file is missing, unreadable, empty or not a valid URDF.
/// Thread-safe (urdfdom's messages are captured under a lock).
[[nodiscard]] urdf::ModelInterfaceSharedPtr parse_urdf_file(const std::filesystem::path& urdf_path);
/// Parses URDF text (a file's contents, or a document built in memory); `source` names it in messages.
/// Throws InputError as parse_urdf_file does.
[[nodiscard]] urdf::ModelInterfaceSharedPtr parse_urdf_text(const std::string& xml, const std::string& source);

}  // namespace regrasp
