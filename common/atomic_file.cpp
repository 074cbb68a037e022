#include "common/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace orchard::common {
namespace fs = std::filesystem;
namespace {

std::runtime_error io_error(const std::string& what, const std::string& path, int err) {
  return std::runtime_error(path + ": " + what + ": " + std::strerror(err));
}

/// Closes a descriptor on scope exit unless released.
class Fd {
 public:
  explicit Fd(int fd) : fd_(fd) {}
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }

 private:
  int fd_;
};

fs::path directory_of(const fs::path& p) {
  const fs::path dir = p.parent_path();
  return dir.empty() ? fs::path(".") : dir;
}

/// The temporary: `.tmp-XXXXXX-NAME` beside the target, created exclusively (mkstemps), so two
/// writers of one path never share a temporary and a writer by file name sees the extension.
std::string make_temporary(const fs::path& target, int& fd_out) {
  const std::string name = target.filename().string();
  std::string templ = (directory_of(target) / (".tmp-XXXXXX-" + name)).string();
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  const int fd = ::mkstemps(buf.data(), static_cast<int>(name.size() + 1));
  if (fd < 0) throw io_error("cannot create a temporary file beside it", target.string(), errno);
  // mkstemps makes 0600; give the file the target's mode, or the usual 0644 for a new one.
  struct stat st {};
  const mode_t mode = ::stat(target.c_str(), &st) == 0 ? (st.st_mode & 07777) : 0644;
  ::fchmod(fd, mode);
  fd_out = fd;
  return std::string(buf.data());
}

void write_all(int fd, std::string_view bytes, const std::string& path) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw io_error("write failed", path, errno);
    }
    done += static_cast<std::size_t>(n);
  }
}

void fsync_fd(int fd, const std::string& path) {
  while (::fsync(fd) != 0) {
    if (errno == EINTR) continue;
    // A directory on a file system without directory fsync (some FUSE, tmpfs): not an error.
    if (errno == EINVAL || errno == EROFS) return;
    throw io_error("fsync failed", path, errno);
  }
}

/// Renames `tmp` over `target` and makes the rename durable; removes `tmp` on failure.
void publish(const std::string& tmp, const fs::path& target) {
  if (std::rename(tmp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    std::error_code ec;
    fs::remove(tmp, ec);
    throw io_error("cannot rename the finished file into place", target.string(), err);
  }
  fsync_path(directory_of(target));
}

void remove_quietly(const std::string& path) {
  std::error_code ec;
  fs::remove(path, ec);
}

}  // namespace

void fsync_path(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw io_error("cannot open to fsync", path.string(), errno);
  Fd guard(fd);
  fsync_fd(fd, path.string());
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
  int raw = -1;
  const std::string tmp = make_temporary(path, raw);
  Fd fd(raw);
  try {
    write_all(fd.get(), bytes, path);
    fsync_fd(fd.get(), path);
    if (::close(fd.release()) != 0) throw io_error("close failed", path, errno);
  } catch (...) {
    remove_quietly(tmp);
    throw;
  }
  publish(tmp, path);
}

void write_file_atomically(const std::string& path, std::span<const std::uint8_t> bytes) {
  write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  std::ostringstream os;
  write(os);
  if (!os) throw std::runtime_error(path + ": formatting the output failed");
  write_file_atomically(path, std::string_view(os.view()));
}

void write_file_atomically_via(const std::string& path,
                               const std::function<void(const std::string& tmp_path)>& write) {
  int raw = -1;
  const std::string tmp = make_temporary(path, raw);
  ::close(raw);
  try {
    write(tmp);
    fsync_path(tmp);
  } catch (...) {
    remove_quietly(tmp);
    throw;
  }
  publish(tmp, path);
}

AtomicDir::AtomicDir(fs::path out, bool overwrite) {
  if (out.empty()) throw std::runtime_error("output folder: empty path");
  out = fs::absolute(out).lexically_normal();
  if (out.filename().empty()) out = out.parent_path();  // "maps/run1/" -> "maps/run1"
  // The folder is replaced as a whole: never the working directory or one of its parents
  // (`--out .` would otherwise delete whatever else lives there).
  std::error_code ec;
  const fs::path cwd = fs::weakly_canonical(fs::current_path(ec), ec);
  const fs::path canon = fs::weakly_canonical(out, ec);
  const bool holds_cwd =
      std::mismatch(canon.begin(), canon.end(), cwd.begin(), cwd.end()).first == canon.end();
  if (holds_cwd || out == out.root_path()) {
    throw std::runtime_error(out.string() +
                             ": an output folder is replaced as a whole; give a new sub-folder, "
                             "not the working directory or a parent of it");
  }
  out_ = out;
  partial_ = out_.string() + ".partial";
  if (!overwrite && fs::exists(out_, ec)) {
    throw std::runtime_error(out_.string() + ": already exists (use --force to replace it)");
  }
  fs::remove_all(partial_, ec);  // a killed run's leftovers: never mixed into this one
  if (ec) throw std::runtime_error(partial_.string() + ": cannot remove: " + ec.message());
  fs::create_directories(partial_, ec);
  if (ec) throw std::runtime_error(partial_.string() + ": cannot create: " + ec.message());
}

AtomicDir::~AtomicDir() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(partial_, ec);
}

std::string AtomicDir::published(const std::string& path_in_partial) const {
  const std::string prefix = partial_.string();
  if (path_in_partial.rfind(prefix, 0) != 0) return path_in_partial;
  const std::string rest = path_in_partial.substr(prefix.size());
  if (!rest.empty() && rest.front() != '/') return path_in_partial;
  return out_.string() + rest;
}

void AtomicDir::commit() {
  if (committed_) throw std::logic_error(out_.string() + ": AtomicDir committed twice");
  for (const auto& entry : fs::recursive_directory_iterator(partial_)) {
    if (entry.is_regular_file() || entry.is_directory()) fsync_path(entry.path());
  }
  fsync_path(partial_);
  std::error_code ec;
  if (fs::exists(fs::symlink_status(out_, ec))) {
    // One atomic swap: a reader (or a crash) sees the old folder or the new, never neither.
    if (::renameat2(AT_FDCWD, partial_.c_str(), AT_FDCWD, out_.c_str(), RENAME_EXCHANGE) != 0) {
      if (errno != EINVAL && errno != ENOSYS) {
        throw io_error("cannot swap the finished folder into place", out_.string(), errno);
      }
      // No RENAME_EXCHANGE on this file system: move the old one aside first.
      const fs::path old = out_.string() + ".old";
      fs::remove_all(old, ec);
      fs::rename(out_, old);
      fs::rename(partial_, out_);
      fs::remove_all(old, ec);
    } else {
      fs::remove_all(partial_, ec);  // it now holds the previous run
    }
  } else {
    fs::rename(partial_, out_);
  }
  fsync_path(directory_of(out_));
  committed_ = true;
}

}  // namespace orchard::common
