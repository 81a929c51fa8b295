#pragma once
/// \file Reading a MANIFEST (the problem lists `regrasp mazes` and `regrasp scenes` write): one
/// whitespace-separated record per line, `#` lines and empty lines skipped. The readers of the
/// generality, movables and orientation MANIFESTs share it.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/error.h"

namespace regrasp::bench {

/// Calls `parse(fields, where)` for every record line of `file`: `fields` reads the line, `where` is
/// "FILE: line N" for the caller's error messages. Throws InputError "FILE: cannot open the MANIFEST; `fix`" if
/// the file cannot be opened, and whatever `parse` throws.
template <class Parse>
void for_each_manifest_line(const std::filesystem::path& file, const std::string& fix, Parse&& parse) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open the MANIFEST; " + fix);
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    parse(fields, file.string() + ": line " + std::to_string(line_no));
  }
}

}  // namespace regrasp::bench
