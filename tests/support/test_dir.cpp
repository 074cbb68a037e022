#include "tests/support/test_dir.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace orchard::test_support {
namespace {

namespace fs = std::filesystem;

/// Characters safe in a file name; parametrised test names carry '/'.
std::string sanitized(std::string_view s) {
  std::string out;
  for (const char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '-') ? c : '_';
  return out;
}

fs::path temp_root() {
  const char* tmp = std::getenv("TMPDIR");
  return (tmp != nullptr && *tmp != '\0') ? fs::path(tmp) : fs::path("/tmp");
}

}  // namespace

TestDir::TestDir(std::string_view tag) {
  std::string name = "orchard";
  if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info()) {
    name += "_" + sanitized(info->test_suite_name()) + "." + sanitized(info->name());
  }
  if (!tag.empty()) name += "_" + sanitized(tag);
  // mkdtemp: unique even for the same test in two processes at once, and never reused.
  std::string templ = (temp_root() / (name + "_XXXXXX")).string();
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  if (::mkdtemp(buf.data()) == nullptr) {
    throw std::runtime_error("TestDir: cannot create " + templ + ": " + std::strerror(errno));
  }
  path_ = buf.data();
}

TestDir::~TestDir() {
  const char* keep = std::getenv("ORCHARD_KEEP_TEST_DIRS");
  if (keep != nullptr && std::string(keep) == "1") {
    std::fprintf(stderr, "kept test directory %s\n", path_.c_str());
    return;
  }
  std::error_code ec;
  fs::remove_all(path_, ec);
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace orchard::test_support
