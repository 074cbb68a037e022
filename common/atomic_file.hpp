#pragma once
/// The one way this project writes files and output folders so that a crash, a SIGKILL or a
/// power cut leaves either the old content or the new, never a mixture or a truncated file.
///
/// A file: written to a unique temporary name in the same directory (so two writers of the same
/// path never share a temporary), fsynced, renamed over the target, then the directory is fsynced
/// so the rename itself survives power loss.
///
/// A folder: written as `OUT.partial`, every file and directory in it fsynced, then swapped into
/// place with one rename; the previous `OUT` is removed only after the swap.

#include <filesystem>
#include <functional>
#include <cstdint>
#include <iosfwd>
#include <span>
#include <string>
#include <string_view>

namespace orchard::common {

/// Writes `bytes` to `path` atomically and durably; throws std::runtime_error naming the path.
void write_file_atomically(const std::string& path, std::string_view bytes);
/// The same for binary data.
void write_file_atomically(const std::string& path, std::span<const std::uint8_t> bytes);

/// Calls `write` with a stream on a temporary file beside `path`, then publishes it as above.
/// An exception from `write` removes the temporary and propagates.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// For libraries that write by file name (PCL, MRPT, libpng, Cairo): `write` is given the
/// temporary path (an existing empty file ending in the target's own name, so extension-driven
/// writers pick the right format); the result is fsynced and renamed into place.
void write_file_atomically_via(const std::string& path,
                               const std::function<void(const std::string& tmp_path)>& write);

/// fsyncs one file or directory; throws std::runtime_error naming it.
void fsync_path(const std::filesystem::path& path);

/// An output folder built as `OUT.partial` and published by commit(). A stale `OUT.partial` left
/// by a killed run is removed first; `OUT` is untouched until commit(). If the object is destroyed
/// without commit() (an exception), the partial folder is removed.
class AtomicDir {
 public:
  /// `overwrite` false: refuses (std::runtime_error) when `out` already exists.
  explicit AtomicDir(std::filesystem::path out, bool overwrite = true);
  AtomicDir(const AtomicDir&) = delete;
  AtomicDir& operator=(const AtomicDir&) = delete;
  ~AtomicDir();

  /// Where to write: `OUT.partial`.
  const std::filesystem::path& partial() const { return partial_; }
  /// The final folder, `OUT`.
  const std::filesystem::path& out() const { return out_; }
  /// `name` inside the partial folder (for writing).
  std::string path(const std::string& name) const { return (partial_ / name).string(); }
  /// A path under partial() rewritten to where it will be after commit() (for summaries that
  /// name their files); other paths are returned unchanged.
  std::string published(const std::string& path_in_partial) const;

  /// fsyncs everything under partial(), swaps it into place as out(), removes the old out().
  void commit();

 private:
  std::filesystem::path out_;
  std::filesystem::path partial_;
  bool committed_ = false;
};

}  // namespace orchard::common
