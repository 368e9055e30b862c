// URDF input limits (ow/estimator/input_limits.hpp): what is refused before TinyXML or urdfdom
// sees it (not a regular file, empty, too large, nested too deep), the link-count limit, the
// nesting scan itself, and the warnings on values no rigid body has.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "ow/estimator/input_limits.hpp"
#include "ow/estimator/kinematics/urdf_loader.hpp"
#include "scratch_dir.hpp"

namespace ow {
namespace {

namespace fs = std::filesystem;

/// A fresh folder under the temp folder, removed at the end of the test.
struct Scratch : ow::test::ScratchDir {
  Scratch() : ScratchDir("owcomm-urdf-limits") {}
};

/// what() of the ModelLoadError that loading `path` throws ("" if none)
std::string fileError(const fs::path& path) {
  try {
    loadUrdfFile(path.string());
  } catch (const ModelLoadError& e) {
    return e.what();
  }
  return "";
}

/// A <robot> whose single link nests `depth` <origin> elements: as deep as it gets in a 350 KB
/// file with 50 000 (SIGSEGV in TinyXML's recursive parser before the limit).
std::string deeplyNested(int depth) {
  std::string xml =
      "<?xml version=\"1.0\"?>\n<robot name=\"deep\">\n<link name=\"a\"><inertial><mass "
      "value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" "
      "iyz=\"0\"/></inertial>\n";
  for (int i = 0; i < depth; ++i) xml += "<origin>";
  for (int i = 0; i < depth; ++i) xml += "</origin>";
  return xml + "\n</link>\n</robot>\n";
}

/// A valid serial chain of `links` links (one revolute joint each after the root).
std::string chain(int links) {
  std::string xml = "<robot name=\"chain\">\n";
  for (int k = 0; k < links; ++k) {
    xml += "<link name=\"l" + std::to_string(k) +
           "\"><inertial><mass value=\"1\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" "
           "ixz=\"0\" iyz=\"0\"/></inertial></link>\n";
  }
  for (int k = 1; k < links; ++k) {
    xml += "<joint name=\"j" + std::to_string(k) + "\" type=\"revolute\"><parent link=\"l" +
           std::to_string(k - 1) + "\"/><child link=\"l" + std::to_string(k) +
           "\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" "
           "velocity=\"1\"/></joint>\n";
  }
  return xml + "</robot>\n";
}

TEST(UrdfLimits, NotARegularFileEmptyOrTooLargeIsRefusedBeforeReading) {
  const Scratch scratch;
  // a directory, a device that never ends, no bytes: named, with what was expected
  EXPECT_NE(fileError(scratch.path()).find(": expected a URDF file, got a directory"),
            std::string::npos);
  EXPECT_NE(fileError("/dev/zero").find("/dev/zero: expected a URDF file, got a character device"),
            std::string::npos);
  EXPECT_NE(fileError(scratch.file("empty.urdf", "")).find("got an empty file (0 bytes)"),
            std::string::npos);
  EXPECT_NE(fileError("/nonexistent/robot.urdf")
                .find("/nonexistent/robot.urdf: expected a URDF "
                      "file, got no such file"),
            std::string::npos);
  // one byte over the limit: a sparse file, refused by its size without being read
  const fs::path big = scratch.file("big.urdf", "<robot/>");
  fs::resize_file(big, kMaxRobotFileBytes + 1);
  const auto start = std::chrono::steady_clock::now();
  const std::string msg = fileError(big);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(100));
  EXPECT_NE(msg.find("big.urdf: expected a URDF file of at most 16777216 bytes (16 MiB)"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("got 16777217 bytes"), std::string::npos) << msg;
}

TEST(UrdfLimits, DeepNestingIsRefusedWithItsLineBeforeTinyXmlRecurses) {
  try {
    loadUrdfString(deeplyNested(50000), "deep.urdf");
    FAIL() << "no error for 50 000 nested elements";
  } catch (const ModelLoadError& e) {
    // <robot> and <link> are levels 1 and 2: the first <origin> too deep is on line 4
    EXPECT_EQ(e.line(), 4) << e.what();
    EXPECT_NE(std::string(e.what()).find("deep.urdf:4: <origin>: elements nested more than " +
                                         std::to_string(kMaxXmlDepth) + " deep"),
              std::string::npos)
        << e.what();
  }
  // at the limit, the file is TinyXML's and urdfdom's to judge (and they accept it)
  EXPECT_NO_THROW(loadUrdfString(deeplyNested(kMaxXmlDepth - 2), "deep.urdf"));
}

TEST(UrdfLimits, MoreLinksThanTheLimitAreRefused) {
  try {
    loadUrdfString(chain(kMaxLinks + 1), "long.urdf");
    FAIL() << "no error for " << kMaxLinks + 1 << " links";
  } catch (const ModelLoadError& e) {
    EXPECT_EQ(e.line(), kMaxLinks + 2) << e.what();  // the first link over the limit
    EXPECT_NE(
        std::string(e.what()).find("more than " + std::to_string(kMaxLinks) + " <link> elements"),
        std::string::npos)
        << e.what();
  }
}

TEST(UrdfLimits, NestingScanSkipsCommentsCdataDeclarationsAndQuotedBrackets) {
  const std::string xml =
      "<?xml version=\"1.0\"?>\n<!DOCTYPE robot>\n<!-- <a><a><a> -->\n"
      "<robot name=\"x > y\" note='<b>'>\n<![CDATA[<c><c><c>]]>\n<link/><link><x/></link>\n"
      "</robot>\n";
  const XmlOutline o = scanXmlNesting(xml, "scan.xml", 3);
  EXPECT_EQ(o.root, "robot");
  EXPECT_EQ(o.root_line, 4);
  EXPECT_EQ(o.depth, 3);  // robot > link > x
  EXPECT_THROW(scanXmlNesting(xml, "scan.xml", 2), InputFileError);
}

// Found by fuzz/urdf_loader (full mode): a URDF ending in an entity followed by 0xFF bytes made
// TinyXML 2.6 (urdfdom's parser) read past the end of its buffer (AddressSanitizer:
// heap-buffer-overflow in TiXmlBase::GetEntity). The text is now checked to be UTF-8 first.
TEST(UrdfLimits, TextThatIsNotUtf8IsRefusedWithLineAndColumnBeforeTinyXmlSeesIt) {
  std::string xml = chain(2);
  const std::size_t at = xml.find("<link name=\"l1\"");
  xml.insert(at, "&\xff\xff\xff");
  const int line = 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + at, '\n'));
  const int column = static_cast<int>(at - xml.rfind('\n', at));
  try {
    loadUrdfString(xml, "latin.urdf");
    ADD_FAILURE() << "loaded";
  } catch (const ModelLoadError& e) {
    EXPECT_EQ(e.line(), line);
    EXPECT_NE(std::string(e.what()).find("byte 0xFF at column " + std::to_string(column + 1) +
                                         " is not valid UTF-8"),
              std::string::npos)
        << e.what();
  }
  // a NUL byte, and valid multi-byte text (a comment in Japanese, an accented name) loads
  std::string nul = chain(2);
  nul.insert(nul.find("<link"), std::string(1, '\0'));
  EXPECT_THROW(loadUrdfString(nul, "nul.urdf"), ModelLoadError);
  std::string utf8 = chain(2);
  utf8.insert(utf8.find("<link"), "<!-- \u811a \u00e9 -->");
  EXPECT_NO_THROW(loadUrdfString(utf8, "utf8.urdf"));
}

TEST(UrdfLimits, ImpossibleInertiaAndInvertedLimitsAreWarnedAboutByName) {
  std::string xml = chain(3);
  // l1: a negative principal moment; l2: izz larger than ixx + iyy; j2: lower > upper
  xml.replace(xml.find("ixx=\"1\"", xml.find("\"l1\"")), 7, "ixx=\"-1\"");
  xml.replace(xml.find("izz=\"1\"", xml.find("\"l2\"")), 7, "izz=\"3\"");
  xml.replace(xml.find("lower=\"-1\" upper=\"1\"", xml.find("\"j2\"")), 20,
              "lower=\"1\" upper=\"-1\"");
  const RobotModel model = loadUrdfString(xml, "bad_values.urdf");
  std::string notes;
  for (const std::string& n : model.notes) notes += n + "\n";
  EXPECT_NE(notes.find("WARNING 2 links have an inertia no rigid body has"), std::string::npos)
      << notes;
  EXPECT_NE(notes.find("l1 (principal moments -1"), std::string::npos) << notes;
  EXPECT_NE(notes.find("l2 (principal moments 1, 1, 3)"), std::string::npos) << notes;
  EXPECT_NE(notes.find("WARNING 1 joints have inverted position limits: j2 (lower 1 > upper -1)"),
            std::string::npos)
      << notes;
  // the valid chain has neither warning
  for (const std::string& n : loadUrdfString(chain(3), "chain.urdf").notes) {
    EXPECT_EQ(n.find("WARNING"), std::string::npos) << n;
  }
}

}  // namespace
}  // namespace ow
