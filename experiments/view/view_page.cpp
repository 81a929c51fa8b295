#include "view/view_page.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/error.h"
#include "view/assets.h"

namespace regrasp::view {
namespace {

/// `text` with each marker replaced by its text, all found in `text` itself (never in what is put in).
/// Throws std::logic_error if the template lacks one.
std::string fill(const std::string& text, std::vector<std::pair<std::string, std::string>> parts) {
  std::vector<std::pair<size_t, size_t>> at;  // (position, index into parts)
  for (size_t i = 0; i < parts.size(); ++i) {
    const size_t p = text.find(parts[i].first);
    if (p == std::string::npos) throw std::logic_error("viewer template: marker " + parts[i].first + " missing");
    at.emplace_back(p, i);
  }
  std::sort(at.begin(), at.end());
  std::string out;
  size_t done = 0;
  for (const auto& [p, i] : at) {
    out.append(text, done, p - done);
    out += parts[i].second;
    done = p + parts[i].first.size();
  }
  out.append(text, done, std::string::npos);
  return out;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

std::string page_html(const nlohmann::json& data) {
  // Inside <script>, "</script>" or "<!--" in a string would end or confuse the element: JSON may
  // write every '<' as \u003c.
  std::string json = data.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string safe;
  safe.reserve(json.size());
  for (const char c : json) {
    if (c == '<') safe += "\\u003c";
    else safe += c;
  }
  return fill(assets::html, {{"@REGRASP_TITLE@", html_escape(data.value("title", std::string("regrasp view")))},
                             {"/*@REGRASP_CSS@*/", assets::css},
                             {"/*@REGRASP_JS@*/", assets::js},
                             {"@REGRASP_DATA@", safe}});
}

void write_page(const nlohmann::json& data, const std::filesystem::path& file) {
  const std::string page = page_html(data);
  std::ofstream out(file, std::ios::binary);
  if (!out) throw InputError(file.string() + ": cannot write the viewer page (is the folder writable?)");
  out << page;
  if (!out) throw InputError(file.string() + ": writing the viewer page failed (disk full?)");
}

}  // namespace regrasp::view
