#pragma once
/// Helpers shared by the libFuzzer targets: a private scratch folder for readers that take a
/// path, and a split of one input into two parts (e.g. a map YAML and its image).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

namespace orchard::fuzz {

/// A folder private to this process (created on first use under /dev/shm, else /tmp;
/// removed at exit).
const std::string& scratch_dir();

/// Writes bytes to scratch_dir()/name and returns the path.
std::string write_scratch(const std::string& name, std::string_view bytes);

/// Splits an input into two parts: the first two bytes (little-endian) give the first part's
/// length, clipped to what is there; the rest is the second part.
std::pair<std::string_view, std::string_view> split2(const std::uint8_t* data, std::size_t size);

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace orchard::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
