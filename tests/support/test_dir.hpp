#pragma once
/// A directory of one test's own: unique per test and per process (so tests of one binary, the
/// same test in parallel ctest runs, and several build trees never share a folder), created
/// under $TMPDIR (else /tmp) and removed with everything in it when the TestDir goes away.
/// ORCHARD_KEEP_TEST_DIRS=1 keeps it for a post-mortem (its path is printed).

#include <filesystem>
#include <string>
#include <string_view>

namespace orchard::test_support {

class TestDir {
 public:
  /// `tag` is added to the name (e.g. "sim"); the current gtest's suite and name always are.
  explicit TestDir(std::string_view tag = {});
  ~TestDir();
  TestDir(const TestDir&) = delete;
  TestDir& operator=(const TestDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// A path inside the directory (nothing is created).
  std::filesystem::path operator/(std::string_view name) const { return path_ / name; }
  /// Same, as a string (for argv and C APIs).
  std::string file(std::string_view name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// The whole content of a file ("" when it cannot be read).
std::string read_text(const std::filesystem::path& path);

}  // namespace orchard::test_support
