#include "tests/fuzz/fuzz_support.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace orchard::fuzz {
namespace {

struct Scratch {
  std::string dir;
  Scratch() {
    // tmpfs when there is one: a file written per input on a disk-backed /tmp costs ~2 ms of
    // waiting, which would cap fuzzing at a few hundred inputs per second.
    std::string base = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
    std::string tmpl = base + "/orchard_fuzz_XXXXXX";
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed in " + base);
    dir = tmpl;
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

}  // namespace

const std::string& scratch_dir() {
  static const Scratch scratch;  // a harness's only state: one folder per fuzzing process
  return scratch.dir;
}

std::string write_scratch(const std::string& name, std::string_view bytes) {
  const std::string path = scratch_dir() + "/" + name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) std::abort();
  std::fclose(f);
  return path;
}

std::pair<std::string_view, std::string_view> split2(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return {{}, {}};
  std::size_t n = static_cast<std::size_t>(data[0]) | (static_cast<std::size_t>(data[1]) << 8);
  const std::string_view rest = as_text(data + 2, size - 2);
  if (n > rest.size()) n = rest.size();
  return {rest.substr(0, n), rest.substr(n)};
}

}  // namespace orchard::fuzz
