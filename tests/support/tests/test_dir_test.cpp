#include "tests/support/test_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

namespace orchard::test_support {
namespace {

namespace fs = std::filesystem;

TEST(TestDir, IsCreatedEmptyAndNamedAfterTheTest) {
  const TestDir d("tag");
  ASSERT_TRUE(fs::is_directory(d.path()));
  EXPECT_TRUE(fs::is_empty(d.path()));
  const std::string name = d.path().filename().string();
  EXPECT_NE(name.find("TestDir.IsCreatedEmptyAndNamedAfterTheTest_tag_"), std::string::npos)
      << name;
  EXPECT_EQ(d.file("x.txt"), (d.path() / "x.txt").string());
}

TEST(TestDir, TwoDirectoriesOfOneTestDiffer) {
  // The race the issue names: two users of one fixed folder. Every TestDir is its own.
  std::set<fs::path> seen;
  std::vector<std::unique_ptr<TestDir>> dirs;
  for (int i = 0; i < 20; ++i) {
    dirs.push_back(std::make_unique<TestDir>());
    EXPECT_TRUE(seen.insert(dirs.back()->path()).second) << dirs.back()->path();
  }
}

TEST(TestDir, IsRemovedWithItsContent) {
  fs::path p;
  {
    const TestDir d;
    p = d.path();
    fs::create_directories(d / "a/b");
    std::ofstream(d / "a/b/c.txt") << "content";
    EXPECT_EQ(read_text(d / "a/b/c.txt"), "content");
  }
  EXPECT_FALSE(fs::exists(p));
}

TEST(TestDir, FollowsTmpdir) {
  const TestDir outer;
  const char* old = std::getenv("TMPDIR");
  const std::string saved = old ? old : "";
  ::setenv("TMPDIR", outer.path().c_str(), 1);
  {
    const TestDir inner;
    EXPECT_EQ(inner.path().parent_path(), outer.path());
  }
  if (old) {
    ::setenv("TMPDIR", saved.c_str(), 1);
  } else {
    ::unsetenv("TMPDIR");
  }
}

TEST(ReadText, AbsentFileIsEmpty) { EXPECT_EQ(read_text("/nonexistent/orchard/file"), ""); }

}  // namespace
}  // namespace orchard::test_support
