#include "mapping/io/ouster_pcap_source.hpp"

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace orchard::mapping::io {
namespace {

common::OusterMetadata load_metadata(const std::string& path) {
  try {
    return common::read_ouster_metadata(path);
  } catch (const std::exception& e) {
    throw std::runtime_error(e.what());
  }
}

OusterFrameAssembler make_assembler(const common::OusterMetadata& meta) {
  try {
    return OusterFrameAssembler(meta);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(e.what());
  }
}

}  // namespace

OusterPcapSource::OusterPcapSource(const std::string& pcap_path,
                                   const std::string& metadata_path, OusterPcapConfig cfg)
    : OusterPcapSource(pcap_path, load_metadata(metadata_path), cfg) {}

OusterPcapSource::OusterPcapSource(const std::string& pcap_path,
                                   const common::OusterMetadata& meta, OusterPcapConfig cfg)
    : pcap_path_(pcap_path), cfg_(cfg), reader_(pcap_path), assembler_(make_assembler(meta)) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(pcap_path, ec);
  file_bytes_ = ec ? 0 : static_cast<std::int64_t>(size);
}

void OusterPcapSource::check_layout_matches() const {
  const OusterDecodeStats& s = assembler_.stats();
  if (s.packets == 0 && s.packets_wrong_size > 0) {
    throw std::runtime_error(
        pcap_path_ + ": metadata '" + assembler_.metadata().source + "' does not match the " +
        "capture: it describes " + assembler_.format().describe() + " packets, but the " +
        std::to_string(s.packets_wrong_size) + " packets on port " +
        std::to_string(cfg_.lidar_port) + " are " + std::to_string(s.last_wrong_size) +
        " bytes");
  }
}

std::optional<OusterFrame> OusterPcapSource::next_frame() {
  while (!ended_) {
    std::optional<UdpDatagram> d = reader_.next();
    if (!d) {
      ended_ = true;
      if (!reader_.error().empty()) warn(reader_.error());
      check_layout_matches();
      return assembler_.flush();
    }
    bytes_read_ += static_cast<std::int64_t>(d->payload.size()) + 58;  // + pcap/eth/ip/udp
    if (cfg_.lidar_port != 0 && d->dst_port != cfg_.lidar_port) continue;
    if (auto f = assembler_.add_packet(d->payload.data(), d->payload.size())) return f;
    if (assembler_.stats().packets == 0 && assembler_.stats().packets_wrong_size >= 64) {
      check_layout_matches();  // a whole frame's worth of foreign packets: stop early
    }
  }
  return std::nullopt;
}

std::optional<LidarFrame> OusterPcapSource::next() {
  while (std::optional<OusterFrame> f = next_frame()) {
    const std::string where = pcap_path_ + ": frame " + std::to_string(f->frame_id);
    if (!f->complete()) {
      warn(where + ": " + std::to_string(f->columns_received) + " of " +
           std::to_string(f->columns_expected) + " columns (" +
           std::to_string(f->packets_received) + " of " + std::to_string(f->packets_expected) +
           " packets)");
    }
    if (f->columns_received < cfg_.min_column_fraction * f->columns_expected) {
      skip("missing_packets", where + ": skipped, too few columns");
      continue;
    }
    LidarFrame scan = assembler_.to_scan(*f);
    if (scan.empty()) {
      skip("empty_scan", where + ": skipped, no returning pixel");
      continue;
    }
    if (!f->complete()) ++stats_.frames_incomplete;
    ++stats_.frames;
    return scan;
  }
  return std::nullopt;
}

double OusterPcapSource::progress() const {
  if (ended_) return 1.0;
  if (file_bytes_ <= 0) return 0.0;
  return std::min(1.0, static_cast<double>(bytes_read_) / static_cast<double>(file_bytes_));
}

std::string OusterPcapSource::describe() const {
  return "Ouster pcap " + pcap_path_ + " (" + assembler_.format().describe() + ")";
}

}  // namespace orchard::mapping::io
