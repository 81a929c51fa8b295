#pragma once
/// \file The viewer page: one self-contained HTML file (style, script and data inlined; it loads
/// nothing when opened) built from the templates in experiments/view/assets/, which the build embeds.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace regrasp::view {

/// The page for `data` ({kind: scene|map|plan|bench, title, scene?, map?, plan?, replay?, attempts?,
/// bench?}; view_data.h builds the parts).
[[nodiscard]] std::string page_html(const nlohmann::json& data);

/// Writes page_html(data) to `file`. Throws InputError naming the file if it cannot be written.
void write_page(const nlohmann::json& data, const std::filesystem::path& file);

}  // namespace regrasp::view
