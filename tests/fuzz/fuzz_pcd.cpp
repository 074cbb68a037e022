// A PCD point cloud as the mapper's PCD source reads it (PCL's reader underneath).
#include <stdexcept>

#include "mapping/io/pcd_io.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto f = orchard::mapping::io::read_pcd(
        orchard::fuzz::write_scratch("cloud.pcd", orchard::fuzz::as_text(data, size)));
    (void)f.points_m.size();
  } catch (const std::exception&) {  // runtime_error from us; PCL's own exceptions
  }
  return 0;
}
