#include "common/atomic_file.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "tests/support/test_dir.hpp"

namespace orchard::common {
namespace {
namespace fs = std::filesystem;

using test_support::read_text;

std::size_t entries(const fs::path& d) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++n;
  return n;
}

TEST(AtomicFile, WritesReplacesAndLeavesNoTemporary) {
  const test_support::TestDir d_dir("file");
  const fs::path& d = d_dir.path();
  const std::string f = (d / "a.yaml").string();
  write_file_atomically(f, std::string_view("one\n"));
  EXPECT_EQ(read_text(f), "one\n");
  struct stat st {};
  ASSERT_EQ(::stat(f.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);  // not mkstemp's 0600
  ::chmod(f.c_str(), 0600);
  write_file_atomically(f, [](std::ostream& os) { os << "two\n"; });
  EXPECT_EQ(read_text(f), "two\n");
  ASSERT_EQ(::stat(f.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);  // an existing file keeps its mode
  EXPECT_EQ(entries(d), 1u);
  fs::remove_all(d);
}

TEST(AtomicFile, AFailedWriteKeepsTheOldContent) {
  const test_support::TestDir d_dir("fail");
  const fs::path& d = d_dir.path();
  const std::string f = (d / "path.csv").string();
  write_file_atomically(f, std::string_view("old"));
  EXPECT_THROW(write_file_atomically(f, [](std::ostream& os) {
                 os << "half";
                 throw std::runtime_error("disk on fire");
               }),
               std::runtime_error);
  EXPECT_THROW(write_file_atomically_via(f, [](const std::string& tmp) {
                 std::ofstream(tmp) << "half";
                 throw std::runtime_error("library failed");
               }),
               std::runtime_error);
  EXPECT_EQ(read_text(f), "old");
  EXPECT_EQ(entries(d), 1u);
  EXPECT_THROW(write_file_atomically((d / "no_such_dir" / "x").string(), std::string_view("x")),
               std::runtime_error);
  fs::remove_all(d);
}

TEST(AtomicFile, WritersByNameGetAUniqueTemporaryEndingInTheName) {
  const test_support::TestDir d_dir("via");
  const fs::path& d = d_dir.path();
  const std::string f = (d / "map.pcd").string();
  std::string seen1, seen2;
  write_file_atomically_via(f, [&](const std::string& tmp) {
    seen1 = tmp;
    EXPECT_TRUE(fs::exists(tmp));
    std::ofstream(tmp) << "pcd";
  });
  write_file_atomically_via(f, [&](const std::string& tmp) {
    seen2 = tmp;
    std::ofstream(tmp) << "pcd2";
  });
  EXPECT_EQ(fs::path(seen1).parent_path(), d);
  EXPECT_NE(seen1.find(".tmp-"), std::string::npos);
  EXPECT_EQ(seen1.substr(seen1.size() - 8), "-map.pcd");
  EXPECT_EQ(read_text(f), "pcd2");
  EXPECT_EQ(entries(d), 1u);
  fs::remove_all(d);
}

TEST(AtomicDir, OutIsReplacedWholeOnlyAtCommit) {
  const test_support::TestDir d_dir("dir");
  const fs::path& d = d_dir.path();
  const fs::path out = d / "run";
  fs::create_directories(out);
  std::ofstream(out / "from_old_run.txt") << "old";
  std::ofstream(out / "summary.json") << "old";
  fs::create_directories(d / "run.partial");
  std::ofstream(d / "run.partial" / "stale.txt") << "killed run";
  {
    AtomicDir dir(out.string() + "/");
    EXPECT_EQ(dir.partial(), d / "run.partial");
    EXPECT_FALSE(fs::exists(dir.partial() / "stale.txt"));  // never mixed in
    write_file_atomically(dir.path("summary.json"), std::string_view("new"));
    fs::create_directories(dir.partial() / "kitti");
    std::ofstream(dir.partial() / "kitti" / "times.txt") << "0.0\n";
    EXPECT_EQ(dir.published(dir.path("kitti")), (out / "kitti").string());
    EXPECT_EQ(dir.published("/elsewhere/x"), "/elsewhere/x");
    EXPECT_EQ(read_text(out / "summary.json"), "old");  // untouched until commit
    dir.commit();
  }
  EXPECT_EQ(read_text(out / "summary.json"), "new");
  EXPECT_EQ(read_text(out / "kitti" / "times.txt"), "0.0\n");
  EXPECT_FALSE(fs::exists(out / "from_old_run.txt"));
  EXPECT_FALSE(fs::exists(d / "run.partial"));
  EXPECT_EQ(entries(d), 1u);
  EXPECT_THROW(AtomicDir(out, /*overwrite=*/false), std::runtime_error);
  fs::remove_all(d);
}

TEST(AtomicDir, AnAbandonedRunLeavesTheOldFolder) {
  const test_support::TestDir d_dir("abandon");
  const fs::path& d = d_dir.path();
  const fs::path out = d / "run";
  {
    AtomicDir first(out);
    write_file_atomically(first.path("a.txt"), std::string_view("first"));
    first.commit();
  }
  {
    AtomicDir second(out);  // an exception unwinds through here
    write_file_atomically(second.path("a.txt"), std::string_view("second"));
  }
  EXPECT_EQ(read_text(out / "a.txt"), "first");
  EXPECT_FALSE(fs::exists(d / "run.partial"));
  // SIGKILL mid-write: nothing runs, the partial folder stays, the old folder is intact and
  // the next run starts from a clean partial.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    AtomicDir killed(out);
    write_file_atomically(killed.path("a.txt"), std::string_view("killed"));
    std::ofstream(killed.path("b.txt")) << "half";
    ::kill(::getpid(), SIGKILL);
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(read_text(out / "a.txt"), "first");
  EXPECT_FALSE(fs::exists(out / "b.txt"));
  EXPECT_TRUE(fs::exists(d / "run.partial" / "b.txt"));
  {
    AtomicDir next(out);
    EXPECT_FALSE(fs::exists(next.path("b.txt")));
    next.commit();
  }
  EXPECT_FALSE(fs::exists(out / "a.txt"));
  fs::remove_all(d);
}

TEST(AtomicDir, RefusesToReplaceTheWorkingDirectoryOrAParent) {
  const test_support::TestDir d_dir("cwd");
  const fs::path& d = d_dir.path();
  const fs::path before = fs::current_path();
  fs::current_path(d);
  EXPECT_THROW(AtomicDir("."), std::runtime_error);
  EXPECT_THROW(AtomicDir(".."), std::runtime_error);
  EXPECT_THROW(AtomicDir("/"), std::runtime_error);
  EXPECT_THROW(AtomicDir(""), std::runtime_error);
  {
    AtomicDir sub("sub/");
    EXPECT_EQ(sub.out(), d / "sub");
    sub.commit();
  }
  fs::current_path(before);
  EXPECT_TRUE(fs::is_directory(d / "sub"));
  fs::remove_all(d);
}

}  // namespace
}  // namespace orchard::common
