#pragma once
/// Ouster frames from a pcap capture and its metadata JSON.

#include "common/ouster_metadata.hpp"
#include "mapping/io/ouster_frame.hpp"
#include "mapping/io/pcap_udp_reader.hpp"
#include "mapping/io/scan_source.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace orchard::mapping::io {

struct OusterPcapConfig {
  int lidar_port = 7502;   ///< UDP destination port of lidar packets (0: any port)
  /// Frames with fewer valid columns than this fraction of the column window are skipped
  /// (still reported); the rest are used even with missing packets.
  double min_column_fraction = 0.5;
};

class OusterPcapSource final : public ScanSource {
 public:
  /// Opens both files; throws std::runtime_error naming the file (unreadable pcap, metadata
  /// error, unsupported profile).
  OusterPcapSource(const std::string& pcap_path, const std::string& metadata_path,
                   OusterPcapConfig cfg = {});
  /// As above with metadata already parsed.
  OusterPcapSource(const std::string& pcap_path, const common::OusterMetadata& meta,
                   OusterPcapConfig cfg = {});

  /// The next frame as a LidarFrame. Throws std::runtime_error when the capture holds lidar
  /// packets but none matches the metadata's packet layout (the metadata belongs to another
  /// sensor or profile).
  std::optional<LidarFrame> next() override;
  /// The next frame before conversion (for tests and tools that want the image channels).
  std::optional<OusterFrame> next_frame();
  double progress() const override;
  std::string describe() const override;

  const OusterFrameAssembler& assembler() const { return assembler_; }
  const PcapUdpReader& reader() const { return reader_; }

 private:
  void check_layout_matches() const;

  std::string pcap_path_;
  OusterPcapConfig cfg_;
  PcapUdpReader reader_;
  OusterFrameAssembler assembler_;
  std::int64_t file_bytes_ = 0;
  std::int64_t bytes_read_ = 0;
  bool ended_ = false;
};

}  // namespace orchard::mapping::io
