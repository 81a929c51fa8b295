// The `.g` reader (rai_g.h): a character cursor with line numbers and a recursive-descent parser
// of items, values and sub-graphs; Includes are read in place.
#include "core/rai_g.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace regrasp::rai {
namespace {

/// Deepest nesting of `{ }` sub-graphs.
constexpr int kMaxNesting = 32;
/// Most numbers in one `[ ]` list.
constexpr std::size_t kMaxListLength = 1024;

bool name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
         c == '.' || c == '/';
}

bool number_start(char c) { return (c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.'; }

/// What a character is, for messages.
std::string shown(char c) {
  if (c == '\n') return "the end of the line";
  if (c == '\0') return "the end of the file";
  return std::string("'") + c + "'";
}

std::vector<Item> read_file(const std::filesystem::path& file, int depth, std::size_t& count);

class Parser {
 public:
  /// `count`: top-level items read so far by this read, over all its files (kMaxItems).
  Parser(const std::string& text, const std::filesystem::path& file, int depth, std::size_t& count)
      : text_(text), file_(file), depth_(depth), count_(count) {}

  /// Items up to the end of the text (nesting 0) or up to the `}` closing a sub-graph.
  std::vector<Item> items(int nesting) {
    std::vector<Item> out;
    for (;;) {
      skip_separators();
      const char c = peek();
      if (c == '\0') {
        if (nesting > 0) fail(line_, "", "the file ends inside a { } block", "close it with '}'");
        return out;
      }
      if (c == '}') {
        if (nesting == 0) fail(line_, "", "found '}' without an opening '{'", "remove it or add the '{'");
        ++pos_;
        return out;
      }
      Item it = item(nesting);
      if (nesting == 0 && it.key == "Include") {
        for (auto& inc : include(it)) out.push_back(std::move(inc));
      } else {
        if (nesting == 0 && ++count_ > kMaxItems)
          fail(it.line, it.key,
               "more than " + std::to_string(kMaxItems) + " frames, counted over the file and its Includes",
               "merge walls into fewer, larger boxes, or include a file once");
        out.push_back(std::move(it));
      }
    }
  }

 private:
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  char next() {
    const char c = peek();
    if (c != '\0') ++pos_;
    if (c == '\n') ++line_;
    return c;
  }

  [[noreturn]] void fail(int line, const std::string& key, const std::string& what, const std::string& fix) const {
    throw InputError(file_.string() + ":" + std::to_string(line) + ": " + (key.empty() ? "" : key + ": ") + what +
                     "; " + fix);
  }

  /// Spaces, tabs, line ends, comments and the separators `,` and `;`.
  void skip_separators() {
    for (;;) {
      const char c = peek();
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == ',' || c == ';') {
        next();
      } else if (c == '#') {
        while (peek() != '\n' && peek() != '\0') next();
      } else {
        return;
      }
    }
  }
  void skip_blanks() {
    while (peek() == ' ' || peek() == '\t' || peek() == '\r') next();
  }

  std::string name(const char* what) {
    std::string s;
    while (name_char(peek())) s += next();
    if (s.empty())
      fail(line_, "", "found " + shown(peek()) + " where " + what + " belongs",
           "write names of letters, digits, '_', '-' and '.' (frames: name (parent) { key:value ... })");
    return s;
  }

  Item item(int nesting) {
    Item it;
    it.file = file_;
    it.line = line_;
    it.key = name("a name");
    skip_blanks();
    if (peek() == '(') {
      next();
      skip_blanks();
      it.parent = name("the parent frame's name");
      skip_blanks();
      if (peek() != ')')
        fail(line_, it.key, "found " + shown(peek()) + " in the parent list", "name exactly one parent: name (parent)");
      next();
      skip_blanks();
    }
    const char c = peek();
    if (c == ':' || c == '=') {
      next();
      skip_blanks();
      it.value = value(it.key, nesting);
    } else if (c == '{' || c == '[' || c == '<' || c == '"' || c == '\'') {
      it.value = value(it.key, nesting);
    }
    if (!it.parent.empty() && it.value.kind != Value::Kind::kGraph)
      fail(it.line, it.key, "a frame with a parent needs a { } block",
           "write " + it.key + " (" + it.parent + ") { ... }");
    return it;
  }

  Value value(const std::string& key, int nesting) {
    Value v;
    const char c = peek();
    const int line = line_;
    if (c == '{') {
      if (nesting + 1 > kMaxNesting)
        fail(line, key, "{ } blocks nest deeper than " + std::to_string(kMaxNesting), "flatten the file");
      next();
      v.kind = Value::Kind::kGraph;
      v.items = items(nesting + 1);
    } else if (c == '[') {
      v.kind = Value::Kind::kNumbers;
      v.numbers = list(key);
    } else if (c == '"' || c == '\'' || c == '<') {
      v.kind = Value::Kind::kText;
      v.text = quoted(key, c == '<' ? '>' : c);
    } else if (number_start(c)) {
      v.kind = Value::Kind::kNumber;
      v.number = number(key);
    } else if (name_char(c)) {
      v.kind = Value::Kind::kWord;
      v.text = name("a word");
    } else {
      fail(line, key, "found " + shown(c) + " where a value belongs",
           "write a number, [numbers], a word, \"text\", <text> or { ... }");
    }
    return v;
  }

  double number(const std::string& key) {
    const int line = line_;
    std::string s;
    while (number_start(peek()) || (peek() >= '0' && peek() <= '9') || peek() == 'e' || peek() == 'E') s += next();
    char* end = nullptr;
    errno = 0;
    const double d = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(d))
      fail(line, key, "found '" + s + "', not a finite number", "write a number such as 0.25, -1 or 1e-3");
    return d;
  }

  std::vector<double> list(const std::string& key) {
    const int line = line_;
    next();  // '['
    std::vector<double> out;
    for (;;) {
      while (peek() == ' ' || peek() == '\t' || peek() == ',' || peek() == '\r' || peek() == '\n') next();
      if (peek() == ']') {
        next();
        while (peek() == ']') next();  // `]]`: rai reads the stray `]` as a flag without meaning
        return out;
      }
      if (!number_start(peek()))
        fail(line_, key, "found " + shown(peek()) + " in a list", "lists hold numbers only: [1 2 3] or [1, 2, 3]");
      if (out.size() >= kMaxListLength)
        fail(line, key, "a list of more than " + std::to_string(kMaxListLength) + " numbers", "shorten it");
      out.push_back(number(key));
    }
  }

  std::string quoted(const std::string& key, char close) {
    const int line = line_;
    next();  // the opening quote or '<'
    std::string s;
    while (peek() != close) {
      if (peek() == '\0')
        fail(line, key, std::string("the file ends inside a text opened here"), std::string("close it with ") + close);
      s += next();
    }
    next();
    return s;
  }

  /// The items of the file an Include names (read relative to this file).
  std::vector<Item> include(const Item& it) {
    if (it.value.kind != Value::Kind::kText && it.value.kind != Value::Kind::kWord)
      fail(it.line, "Include", "found " + describe(it.value) + ", expected a file name",
           "write Include: <file.g> or Include 'file.g'");
    if (depth_ + 1 > kMaxIncludeDepth)
      fail(it.line, "Include", "Includes nest deeper than " + std::to_string(kMaxIncludeDepth) + " files",
           "check for a file that includes itself");
    const std::filesystem::path target = (file_.parent_path() / it.value.text).lexically_normal();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(target, ec))
      fail(it.line, "Include", "file '" + it.value.text + "' not found (looked for " + target.string() + ")",
           "fix the path; it is relative to the including file");
    return read_file(target, depth_ + 1, count_);
  }

  const std::string& text_;
  std::filesystem::path file_;
  int depth_ = 0;
  std::size_t& count_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

std::string describe(const Value& v) {
  switch (v.kind) {
    case Value::Kind::kFlag:
      return "no value";
    case Value::Kind::kNumber: {
      std::ostringstream s;
      s << v.number;
      return "the number " + s.str();
    }
    case Value::Kind::kNumbers:
      return "a list of " + std::to_string(v.numbers.size()) + " numbers";
    case Value::Kind::kWord:
      return "the word '" + v.text + "'";
    case Value::Kind::kText:
      return "the text '" + v.text.substr(0, 40) + "'";
    case Value::Kind::kGraph:
      return "a { } block of " + std::to_string(v.items.size()) + " items";
  }
  return "a value";
}

namespace {

std::vector<Item> parse(const std::string& text, const std::filesystem::path& file, int depth, std::size_t& count) {
  if (text.find('\0') != std::string::npos)
    throw InputError(file.string() + ": holds a NUL byte, not a text file; name a .g text file");
  return Parser(text, file, depth, count).items(0);
}

std::vector<Item> read_file(const std::filesystem::path& file, int depth, std::size_t& count) {
  const std::string f = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(f + ": file not found; check the path");
  const auto bytes = std::filesystem::file_size(file, ec);
  if (ec) throw InputError(f + ": cannot read the file (" + ec.message() + "); name a .g text file");
  if (bytes > kMaxFileBytes)
    throw InputError(f + ": " + std::to_string(bytes) + " bytes, more than the limit " + std::to_string(kMaxFileBytes) +
                     "; a scene file is a few kilobytes");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(f + ": cannot read the file; check its permissions");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse(buffer.str(), file, depth, count);
}

}  // namespace

std::vector<Item> parse_g(const std::string& text, const std::filesystem::path& file, int depth) {
  std::size_t count = 0;
  return parse(text, file, depth, count);
}

std::vector<Item> read_g_file(const std::filesystem::path& file, int depth) {
  std::size_t count = 0;
  return read_file(file, depth, count);
}

}  // namespace regrasp::rai
