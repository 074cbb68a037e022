#include "mapping/io/pcd_header.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "mapping/io/pcd_io.hpp"
#include "tests/support/error_of.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::mapping::io {
namespace {

namespace fs = std::filesystem;
using test_support::error_of;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

PcdHeaderCheck check(const std::string& file) { return check_pcd_header(file, file.size()); }

// The example header of the PCD v0.7 specification (pointclouds.org), with its points.
const std::string kSpecHeader =
    "# .PCD v.7 - Point Cloud Data file format\nVERSION .7\nFIELDS x y z rgb\nSIZE 4 4 4 4\n"
    "TYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\n";
const std::string kSpecAscii = kSpecHeader + "DATA ascii\n0.93773 0.33763 0 4.2108e+06\n"
                                             "0.90805 0.35641 0 4.2108e+06\n0.81915 0.32 0 4.2108e+06\n";

std::string with_line(const std::string& file, const std::string& from, const std::string& to) {
  std::string s = file;
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(PcdHeader, TheSpecificationsExampleIsAcceptedAsWritten) {
  const PcdHeaderCheck c = check(kSpecAscii);
  ASSERT_TRUE(c) << c.error;
  const PcdHeader& h = *c.header;
  ASSERT_EQ(h.fields.size(), 4u);
  EXPECT_EQ(h.fields[3].name, "rgb");
  EXPECT_EQ(h.point_bytes(), 16u);
  EXPECT_EQ(h.width, 3u);
  EXPECT_EQ(h.height, 1u);
  EXPECT_EQ(h.points, 3u);
  EXPECT_EQ(h.data, PcdData::kAscii);
  EXPECT_EQ(h.data_offset_bytes, kSpecHeader.size() + std::strlen("DATA ascii\n"));
}

// PCL's own writer is the reference for binary files: what it writes must pass, with the data
// starting exactly POINTS x 16 bytes before the end of the file.
TEST(PcdHeader, PclsBinaryFilesAreAcceptedAndEveryTruncationIsRefused) {
  const test_support::TestDir dir;
  const std::vector<Eigen::Vector3f> pts{{1, 2, 3}, {-4, 5.5f, 6}, {0, 0, 0.25f}, {7, 8, 9}};
  write_pcd(dir.file("a.pcd"), pts, {10, 20, 30, 40});
  const std::string file = slurp(dir / "a.pcd");
  const PcdHeaderCheck c = check(file);
  ASSERT_TRUE(c) << c.error;
  EXPECT_EQ(c.header->data, PcdData::kBinary);
  EXPECT_EQ(c.header->points, pts.size());
  EXPECT_EQ(c.header->data_offset_bytes, file.size() - pts.size() * 16);
  for (std::size_t n = 0; n < file.size(); ++n) {
    const std::string cut = file.substr(0, n);
    EXPECT_FALSE(check(cut)) << "accepted the first " << n << " of " << file.size() << " bytes";
  }
}

TEST(PcdHeader, CompressedDataMustDeclareTheUnpackedSizeOfItsPoints) {
  const std::string header = kSpecHeader + "DATA binary_compressed\n";
  const auto sizes = [](std::uint32_t packed, std::uint32_t unpacked) {
    std::string b(8, '\0');
    std::memcpy(b.data(), &packed, 4);  // little-endian host, as PCL writes them
    std::memcpy(b.data() + 4, &unpacked, 4);
    return b;
  };
  const std::string payload(20, 'x');
  EXPECT_TRUE(check(header + sizes(20, 48) + payload));
  EXPECT_FALSE(check(header + sizes(21, 48) + payload));  // more than the file holds
  EXPECT_FALSE(check(header + sizes(20, 0xFFFFFFF0u) + payload));  // PCL would allocate 4 GB
  EXPECT_FALSE(check(header + sizes(20, 47) + payload));
  EXPECT_FALSE(check(header + sizes(0, 48)));
  EXPECT_FALSE(check(header + "1234"));  // no size prefix
}

struct Hostile {
  const char* what;
  std::string file;
  const char* error;  ///< a part of the expected reason
};

// Each of these is a header PCL 1.13's readHeader (or its reader after it) mishandles: a size
// list longer than FIELDS writes past the field vector, negative or overflowing counts size
// the data buffer wrongly.
TEST(PcdHeader, HostileHeadersAreRefusedNamingTheLine) {
  const std::string& s = kSpecAscii;
  // The specification's example with one line replaced.
  struct Edit {
    const char* what;
    std::string from, to;
    const char* error;
  };
  const std::vector<Edit> edits{
      {"SIZE longer than FIELDS", "SIZE 4 4 4 4", "SIZE 4 4 4 4 4 4 4 4", "line 4: SIZE has 8 values for 4"},
      {"COUNT shorter", "COUNT 1 1 1 1", "COUNT 1", "line 6: COUNT has 1 values"},
      {"TYPE before SIZE", "SIZE 4 4 4 4\nTYPE F F F F", "TYPE F F F F\nSIZE 4 4 4 4", "line 4: TYPE before SIZE"},
      {"SIZE twice", "TYPE F F F F", "SIZE 4 4 4 4", "line 5: SIZE repeated or out of order"},
      {"POINTS negative", "POINTS 3", "POINTS -1", "line 10: POINTS is not"},
      {"POINTS past the limit", "POINTS 3", "POINTS 4294967299", "POINTS is not"},
      {"POINTS is not WIDTH x HEIGHT", "POINTS 3", "POINTS 2", "POINTS 2 is not"},
      {"SIZE 0", "SIZE 4 4 4 4", "SIZE 4 0 0 0", "SIZE '0' of field 'y'"},
      {"SIZE 3", "SIZE 4 4 4 4", "SIZE 4 4 4 3", "is not 1, 2, 4 or 8"},
      {"a float of two bytes", "SIZE 4 4 4 4", "SIZE 4 4 4 2", "field 'rgb' is F of 2 bytes"},
      {"TYPE X", "TYPE F F F F", "TYPE F F F X", "TYPE 'X'"},
      {"COUNT 0", "COUNT 1 1 1 1", "COUNT 1 1 1 0", "COUNT '0'"},
      {"COUNT too large", "COUNT 1 1 1 1", "COUNT 1 1 1 100000", "COUNT '100000'"},
      {"a point too large", "COUNT 1 1 1 1", "COUNT 1 1 1 16384", "a point of 65548 bytes"},
      {"COUNT as a non-number", "COUNT 1 1 1 1", "COUNT 1 1 1 1x", "COUNT '1x'"},
      {"a field twice", "FIELDS x y z rgb", "FIELDS x y z x", "field 'x' appears twice"},
      {"a keyword PCL matches by prefix", "FIELDS", "FIELDSX", "unknown header keyword 'FIELDSX'"},
      {"no FIELDS", "FIELDS x y z rgb\n", "", "SIZE before FIELDS"},
      {"a NUL byte", "WIDTH 3", std::string("WIDTH 3\0", 8), "line 7: a control or non-ASCII byte"},
      {"a blank line (PCL stops reading the header there)", "HEIGHT 1\n", "HEIGHT 1\n \r\n", "line 9: a blank line"},
      {"VIEWPOINT with NaN", "VIEWPOINT 0 0 0 1 0 0 0", "VIEWPOINT 0 0 nan 1 0 0 0", "VIEWPOINT is not 7 finite"},
      {"DATA of another kind", "DATA ascii", "DATA binaryx", "DATA is not"},
  };
  std::vector<Hostile> cases;
  for (const Edit& e : edits) cases.push_back({e.what, with_line(s, e.from, e.to), e.error});
  // ... and with more than one line changed, or damaged after the header.
  cases.insert(cases.end(), {
      {"WIDTH x HEIGHT overflows 32 bits", with_line(with_line(s, "WIDTH 3", "WIDTH 65536"), "HEIGHT 1", "HEIGHT 65536"), "POINTS 3 is not WIDTH x HEIGHT = 65536 x 65536"},
      {"no DATA", s.substr(0, s.find("DATA")), "ends before its DATA line"},
      {"HEIGHT 0", with_line(with_line(s, "HEIGHT 1", "HEIGHT 0"), "POINTS 3", "POINTS 0"), "HEIGHT 0"},
      {"binary data too short", kSpecHeader + "DATA binary\n" + std::string(47, '\0'), "data: 47 bytes of binary data for 3 points of 16 bytes"},
      {"data PCL parses as COLUMNS (fuzz_pcd: a SEGV in PCDReader::read)", kSpecHeader + "DATA ascii\nCOLUMNS1\n1 2 3 4\n1 2 3 4\n1 2 3 4\n", "data: its first line reads as a COLUMNS header line"},
      {"data PCL parses as FIELDS after an empty line", kSpecHeader + "DATA ascii\n\n \vFIELDS x\n1 2 3 4\n1 2 3 4\n1 2 3 4\n", "reads as a FIELDS header line"},
      {"binary data PCL parses as a comment", kSpecHeader + "DATA binary\n#" + std::string(47, '\0'), "data: its first line reads as a comment"},
      {"ASCII data too short", kSpecHeader + "DATA ascii\n1 2 3 4\n", "data: 8 bytes of ASCII data cannot hold 12 values"},
  });
  for (const Hostile& h : cases) {
    const PcdHeaderCheck c = check(h.file);
    EXPECT_FALSE(c) << h.what;
    EXPECT_NE(c.error.find(h.error), std::string::npos) << h.what << ": " << c.error;
  }
}

TEST(PcdHeader, AHeaderWithoutDataWithinTheLimitIsRefused) {
  const std::string comments(70'000, '#');
  const PcdHeaderCheck c = check("# x\n" + comments + "\n" + kSpecAscii);
  EXPECT_FALSE(c);
  EXPECT_NE(c.error.find("no DATA line within the first 65536 bytes"), std::string::npos) << c.error;
}

// PCL's readHeader corrupted the heap on hostile headers (a SIZE line longer than FIELDS,
// counts that overflow); read_pcd now refuses them before PCL runs.
TEST(PcdHeader, ReadPcdRefusesHostileHeadersBeforePclSeesThem) {
  const test_support::TestDir dir;
  const std::string files[] = {
      with_line(kSpecAscii, "SIZE 4 4 4 4", "SIZE 4 4 4 4 4 4 4 4 4 4 4 4"),
      with_line(with_line(with_line(kSpecAscii, "WIDTH 3", "WIDTH 65536"), "HEIGHT 1", "HEIGHT 65536"),
                "POINTS 3", "POINTS 0"),
      with_line(kSpecAscii, "POINTS 3", "POINTS -2147483648"),
      // Found by tests/fuzz/fuzz_pcd (corpus/pcd/data_reads_as_columns.pcd): PCL went on
      // parsing the data as header lines and crashed in PCDReader::read.
      kSpecHeader + "DATA ascii\nCOLUMNS1" + std::string(20, '\0') + "\nTYPE F F F F\n0 1 2 3\n",
  };
  int i = 0;
  for (const std::string& f : files) {
    const std::string path = dir.file("h" + std::to_string(i++) + ".pcd");
    std::ofstream(path, std::ios::binary) << f;
    const std::string m = error_of<std::runtime_error>([&] { (void)read_pcd(path); });
    EXPECT_NE(m.find(path + ": not a readable PCD file: "), std::string::npos) << m;
  }
  // The same reader still reads the specification's file (its rgb field is not intensity).
  std::ofstream(dir.file("spec.pcd"), std::ios::binary) << kSpecAscii;
  const LidarFrame f = read_pcd(dir.file("spec.pcd"));
  ASSERT_EQ(f.size(), 3u);
  EXPECT_FLOAT_EQ(f.points_m[1].x(), 0.90805f);
  EXPECT_TRUE(f.intensity.empty());
}

}  // namespace
}  // namespace orchard::mapping::io
