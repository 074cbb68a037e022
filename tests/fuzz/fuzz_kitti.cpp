// KITTI-style inputs: a velodyne .bin (float32 x, y, z, intensity), poses.txt, times.txt and
// sequence.yaml; the first byte picks which.
#include <stdexcept>

#include "mapping/io/kitti_source.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orchard::mapping::io;
  if (size < 1) return 0;
  const std::string_view body = orchard::fuzz::as_text(data + 1, size - 1);
  try {
    switch (data[0] % 4) {
      case 0: {
        const auto pts = read_kitti_bin(orchard::fuzz::write_scratch("000000.bin", body));
        if (pts.size() != body.size() / 16) __builtin_trap();
        break;
      }
      case 1: (void)read_kitti_poses(orchard::fuzz::write_scratch("poses.txt", body)); break;
      case 2: (void)read_times(orchard::fuzz::write_scratch("times.txt", body)); break;
      default: (void)read_sequence_yaml(orchard::fuzz::write_scratch("sequence.yaml", body)); break;
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
