// Limits on input files, checked before anything reads or parses them: a file must be a regular,
// non-empty file no larger than its limit, and an XML file must not nest its elements deeper than
// kMaxXmlDepth (a linear scan, before a recursive parser such as TinyXML or MuJoCo's sees it).
// The limits themselves are described once, in docs/scenarios.md ("Input limits").
#pragma once

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ow {

/// largest URDF or MJCF file (bytes); the project humanoid's MJCF has 13 KB, Unitree G1's URDF
/// 34 KB
inline constexpr std::uintmax_t kMaxRobotFileBytes = std::uintmax_t{16} << 20;
/// deepest nesting of XML elements in a URDF or MJCF (an MJCF nests one level per body of a
/// chain: a humanoid's deepest is some 15)
inline constexpr int kMaxXmlDepth = 256;
/// most links of a URDF (bodies of an MJCF in `owcomm inspect`); a humanoid has 30 to 60
inline constexpr int kMaxLinks = 10000;
/// heaviest link of a URDF (kg) and farthest origin (inertial or joint, m, per component): far
/// beyond any robot's, so that sums of mass × position over kMaxLinks links stay finite
inline constexpr double kMaxLinkMass = 1e6;
inline constexpr double kMaxModelLength = 1e3;

/// An input file refused before it was parsed: not a regular file, empty, larger than its limit,
/// or nested deeper than kMaxXmlDepth. what() is "FILE: reason" or "FILE:LINE: reason".
class InputFileError : public std::runtime_error {
 public:
  InputFileError(std::string file, int line, const std::string& reason);
  /// the file refused
  const std::string& file() const { return file_; }
  /// 1-based line of the offending element, 0 when the whole file is refused
  int line() const { return line_; }
  /// what() without the "FILE:LINE: " prefix
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  int line_;
  std::string reason_;
};

/// Checks, without reading it, that `path` is a regular file of 1 to max_bytes bytes; `kind`
/// ("a scenario YAML file") names what was expected in the error. Returns the size; throws
/// InputFileError naming the file, what it is (directory, device, …) or its size and the limit.
std::uintmax_t checkInputFile(const std::filesystem::path& path, std::string_view kind,
                              std::uintmax_t max_bytes);

/// checkInputFile(), then the file's bytes; reads at most max_bytes + 1, so a file that grows
/// after the check is refused too. Throws InputFileError.
std::string readInputFile(const std::filesystem::path& path, std::string_view kind,
                          std::uintmax_t max_bytes);

/// What the nesting scan saw of an XML text.
struct XmlOutline {
  /// name of the first (root) element, "" if there is none
  std::string root;
  /// its 1-based line
  int root_line = 0;
  /// deepest nesting of elements (the root alone is 1)
  int depth = 0;
};

/// Throws InputFileError "FILE:LINE: byte 0xFF at column C is not UTF-8 …" unless `text` is valid
/// UTF-8 without NUL bytes (XML without an encoding declaration must be UTF-8; TinyXML 2.6, which
/// urdfdom uses, reads past the end of a buffer that ends in a truncated sequence).
void checkUtf8Text(std::string_view text, const std::string& file);

/// Scans `xml` once, without recursion or allocation per element, for the nesting of its
/// elements (comments, CDATA, processing instructions, declarations and quoted attribute values
/// are skipped; a malformed text is left to the parser to report), after checkUtf8Text(). Throws
/// InputFileError "FILE:LINE: <tag>: elements nested deeper than max_depth …" at the first
/// element too deep.
XmlOutline scanXmlNesting(std::string_view xml, const std::string& file,
                          int max_depth = kMaxXmlDepth);

/// readInputFile() with kMaxRobotFileBytes, then scanXmlNesting(); throws InputFileError also
/// when the root element is not <`root`> (e.g. a URDF given where an MJCF is expected). Returns
/// the text.
std::string readRobotXmlFile(const std::filesystem::path& path, std::string_view kind,
                             std::string_view root);

/// readRobotXmlFile() accepting any of the root elements `roots` (the first alternative named
/// first in the error). Returns the text.
std::string readRobotXmlFile(const std::filesystem::path& path, std::string_view kind,
                             std::initializer_list<std::string_view> roots);

}  // namespace ow
