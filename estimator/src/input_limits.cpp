#include "ow/estimator/input_limits.hpp"

#include <utf8.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <system_error>

namespace ow {
namespace {

namespace fs = std::filesystem;

/// what a file that is not a regular one is, for "expected …, got WHAT"
std::string describeType(fs::file_type type) {
  switch (type) {
    case fs::file_type::not_found:
      return "no such file";
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::fifo:
      return "a named pipe";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "something that is not a regular file";
  }
}

/// "N bytes", with the size in MiB or KiB when it is a whole number of them
std::string bytesText(std::uintmax_t n) {
  std::string text = std::to_string(n) + " bytes";
  if (n >= (1u << 20) && n % (1u << 20) == 0) {
    text += " (" + std::to_string(n >> 20) + " MiB)";
  } else if (n >= (1u << 10) && n % (1u << 10) == 0) {
    text += " (" + std::to_string(n >> 10) + " KiB)";
  }
  return text;
}

InputFileError tooLarge(const fs::path& path, std::string_view kind, std::uintmax_t max_bytes,
                        const std::string& got) {
  return InputFileError(path.string(), 0,
                        "expected " + std::string(kind) + " of at most " + bytesText(max_bytes) +
                            " (the limit, docs/scenarios.md \"Input limits\"), got " + got);
}

/// Advances `i` past the next `end` (to the end of `xml` if there is none), counting the newlines
/// it passes in `line`.
void skipPast(std::string_view xml, std::size_t& i, std::string_view end, int& line) {
  const std::size_t at = xml.find(end, i);
  const std::size_t stop = at == std::string_view::npos ? xml.size() : at + end.size();
  line += static_cast<int>(std::count(xml.begin() + static_cast<std::ptrdiff_t>(i),
                                      xml.begin() + static_cast<std::ptrdiff_t>(stop), '\n'));
  i = stop;
}

/// Advances `i` (inside a start tag) past its '>', skipping quoted attribute values; true if the
/// tag is an empty element "<… />".
bool skipStartTag(std::string_view xml, std::size_t& i, int& line) {
  char quote = 0;
  char last = 0;  // the last character outside quotes
  for (; i < xml.size(); ++i) {
    const char c = xml[i];
    if (c == '\n') ++line;
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '>') {
      ++i;
      return last == '/';
    } else {
      last = c;
    }
  }
  return false;
}

/// The element name starting at `i`, which it advances past the name.
std::string_view elementName(std::string_view xml, std::size_t& i) {
  const std::size_t start = i;
  while (i < xml.size() && xml[i] != '>' && xml[i] != '/' && xml[i] != ' ' && xml[i] != '\t' &&
         xml[i] != '\n' && xml[i] != '\r') {
    ++i;
  }
  return xml.substr(start, i - start);
}

/// Skips what is not an element at `i` (a '<'): comment, CDATA, processing instruction,
/// declaration or end tag (which closes one level of `depth`); false if it is a start tag.
bool skipNonElement(std::string_view xml, std::size_t& i, int& line, int& depth) {
  const std::string_view rest = xml.substr(i);
  if (rest.starts_with("<!--")) {
    skipPast(xml, i, "-->", line);
  } else if (rest.starts_with("<![CDATA[")) {
    skipPast(xml, i, "]]>", line);
  } else if (rest.starts_with("<?")) {
    skipPast(xml, i, "?>", line);
  } else if (rest.starts_with("<!")) {
    skipPast(xml, i, ">", line);  // as TinyXML does: a declaration ends at the first '>'
  } else if (rest.starts_with("</")) {
    depth = std::max(0, depth - 1);
    skipPast(xml, i, ">", line);
  } else {
    return false;
  }
  return true;
}

}  // namespace

InputFileError::InputFileError(std::string file, int line, const std::string& reason)
    : std::runtime_error(file + ":" + (line > 0 ? std::to_string(line) + ":" : "") + " " + reason),
      file_(std::move(file)),
      line_(line),
      reason_(reason) {}

std::uintmax_t checkInputFile(const fs::path& path, std::string_view kind,
                              std::uintmax_t max_bytes) {
  const std::string expected = "expected " + std::string(kind) + ", got ";
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec && status.type() != fs::file_type::not_found) {
    throw InputFileError(path.string(), 0, expected + "an error: " + ec.message());
  }
  if (status.type() != fs::file_type::regular) {
    throw InputFileError(path.string(), 0, expected + describeType(status.type()));
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputFileError(path.string(), 0, expected + "an error: " + ec.message());
  if (size == 0) throw InputFileError(path.string(), 0, expected + "an empty file (0 bytes)");
  if (size > max_bytes) throw tooLarge(path, kind, max_bytes, bytesText(size));
  return size;
}

std::string readInputFile(const fs::path& path, std::string_view kind, std::uintmax_t max_bytes) {
  const std::uintmax_t size = checkInputFile(path, kind, max_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputFileError(path.string(), 0,
                         "expected " + std::string(kind) +
                             " that can be read, got one that "
                             "cannot be opened");
  }
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  text.resize(static_cast<std::size_t>(in.gcount()));  // it may have shrunk since the check
  if (in && in.peek() != std::ifstream::traits_type::eof()) {
    throw tooLarge(path, kind, max_bytes, "a file that grew past it while being read");
  }
  if (text.empty()) {
    throw InputFileError(path.string(), 0,
                         "expected " + std::string(kind) + ", got an empty file (0 bytes)");
  }
  return text;
}

void checkUtf8Text(std::string_view text, const std::string& file) {
  // the first byte that is a NUL or not valid UTF-8
  const auto invalid = utf8::find_invalid(text.begin(), text.end());
  const auto bad = std::find(text.begin(), invalid, '\0');
  if (bad == text.end()) return;
  const auto line_start = std::find(std::make_reverse_iterator(bad), text.rend(), '\n').base();
  const int line = 1 + static_cast<int>(std::count(text.begin(), bad, '\n'));
  char what[160];
  std::snprintf(what, sizeof what,
                "byte 0x%02X at column %d is %s (an XML file without an encoding "
                "declaration must be UTF-8)",
                static_cast<unsigned>(static_cast<unsigned char>(*bad)),
                static_cast<int>(bad - line_start) + 1,
                *bad == '\0' ? "a NUL byte" : "not valid UTF-8");
  throw InputFileError(file, line, what);
}

XmlOutline scanXmlNesting(std::string_view xml, const std::string& file, int max_depth) {
  checkUtf8Text(xml, file);
  XmlOutline out;
  int depth = 0;
  int line = 1;
  std::size_t i = 0;
  while (i < xml.size()) {
    // text between tags: only its newlines count
    if (xml[i] != '<') {
      if (xml[i] == '\n') ++line;
      ++i;
      continue;
    }
    if (skipNonElement(xml, i, line, depth)) continue;
    // a start tag: one level deeper (an empty element closes it at once)
    const int tag_line = line;
    ++i;
    const std::string_view name = elementName(xml, i);
    const bool empty = skipStartTag(xml, i, line);
    if (depth == 0 && out.root.empty()) {
      out.root = std::string(name);
      out.root_line = tag_line;
    }
    const int level = depth + 1;
    out.depth = std::max(out.depth, level);
    if (level > max_depth) {
      throw InputFileError(file, tag_line,
                           "<" + std::string(name) + ">: elements nested more than " +
                               std::to_string(max_depth) +
                               " deep (the limit, docs/scenarios.md \"Input limits\")");
    }
    if (!empty) depth = level;
  }
  return out;
}

std::string readRobotXmlFile(const fs::path& path, std::string_view kind,
                             std::initializer_list<std::string_view> roots) {
  std::string text = readInputFile(path, kind, kMaxRobotFileBytes);
  const XmlOutline outline = scanXmlNesting(text, path.string());
  if (std::find(roots.begin(), roots.end(), outline.root) == roots.end()) {
    std::string expected;
    for (const std::string_view r : roots) {
      expected.append(expected.empty() ? "<" : " or <").append(r).append(">");
    }
    throw InputFileError(path.string(), outline.root_line,
                         "expected the root element " + expected + " of " + std::string(kind) +
                             ", found " +
                             (outline.root.empty() ? "no element" : "<" + outline.root + ">"));
  }
  return text;
}

std::string readRobotXmlFile(const fs::path& path, std::string_view kind, std::string_view root) {
  return readRobotXmlFile(path, kind, {root});
}

}  // namespace ow
