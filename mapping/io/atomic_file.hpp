#pragma once
/// Writes a file through a temporary beside it and a rename, so a reader never sees a partial
/// file under the final name.

#include <functional>
#include <iosfwd>
#include <string>

namespace orchard::mapping::io {

/// Calls `write` with a stream on `<path>.tmp`, then renames it to `path`. Throws
/// std::runtime_error naming the file when it cannot be written (the temporary is removed).
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

/// As above for writers that take a file name (PCL): `write(tmp_path)` must create it.
void write_atomically_to_path(const std::string& path,
                              const std::function<void(const std::string&)>& write);

}  // namespace orchard::mapping::io
