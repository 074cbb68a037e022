// An Ouster capture: sensor metadata JSON and a pcap (split2: metadata first), through the
// mapper's pcap source (pcap framing, UDP, packet layout, column assembly, XYZ).
//
// Cost per input: the metadata is parsed and validated in full, but the frame the assembler
// builds is clipped to two packets' worth of columns (32 for 16-column packets) instead of
// 512..2048. A full-width frame made every input rebuild a 64x1024 XYZ table and allocate and
// zero 64x1024 x 4 pixel images for each frame id the pcap names (about 21 inputs/s under
// ASan). The packet layout (pixels_per_column, columns_per_packet, profile) is untouched, so every
// packet is still parsed as the sensor sends it; columns whose measurement id falls past the
// clipped width take the reader's own "bad measurement id" path.
#include <algorithm>
#include <stdexcept>

#include "common/ouster_metadata.hpp"
#include "mapping/io/ouster_pcap_source.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

void clip_frame_width(orchard::common::OusterMetadata& meta) {
  const int cols = 2 * meta.columns_per_packet;
  if (meta.columns_per_packet <= 0 || cols >= meta.columns_per_frame) return;
  meta.columns_per_frame = cols;
  for (int& c : meta.column_window) c = std::clamp(c, 0, cols - 1);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [json, pcap] = orchard::fuzz::split2(data, size);
  try {
    orchard::common::OusterMetadata meta =
        orchard::common::parse_ouster_metadata(std::string(json), "meta.json");
    clip_frame_width(meta);
    orchard::mapping::io::OusterPcapSource src(orchard::fuzz::write_scratch("c.pcap", pcap), meta,
                                               {.lidar_port = 0});
    for (int frames = 0; frames < 8; ++frames) {
      const auto f = src.next();
      if (!f) break;
      (void)src.take_warnings();
    }
  } catch (const std::runtime_error&) {  // OusterMetadataError, unreadable pcap, wrong layout
  }
  return 0;
}
