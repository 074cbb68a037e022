// An Ouster capture: sensor metadata JSON and a pcap (split2: metadata first), through the
// mapper's pcap source (pcap framing, UDP, packet layout, column assembly, XYZ).
#include <stdexcept>

#include "common/ouster_metadata.hpp"
#include "mapping/io/ouster_pcap_source.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto [json, pcap] = orchard::fuzz::split2(data, size);
  try {
    const orchard::common::OusterMetadata meta =
        orchard::common::parse_ouster_metadata(std::string(json), "meta.json");
    orchard::mapping::io::OusterPcapSource src(orchard::fuzz::write_scratch("c.pcap", pcap), meta,
                                               {.lidar_port = 0});
    for (int frames = 0; frames < 64; ++frames) {
      const auto f = src.next();
      if (!f) break;
      (void)src.take_warnings();
    }
  } catch (const std::runtime_error&) {  // OusterMetadataError, unreadable pcap, wrong layout
  }
  return 0;
}
