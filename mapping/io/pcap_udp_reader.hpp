#pragma once
/// UDP datagrams out of a pcap capture file (libpcap offline reader). Handles Ethernet (with
/// VLAN tags), Linux cooked (SLL), raw IP and BSD loopback link layers, IPv4 (with fragment
/// reassembly) and IPv6. Anything else is counted and skipped; a truncated file ends the
/// stream with the error kept in `error()`.

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

namespace orchard::mapping::io {

struct UdpDatagram {
  std::int64_t capture_utime_us = 0;  ///< pcap record time [us]
  std::uint16_t src_port = 0;
  std::uint16_t dst_port = 0;
  std::vector<std::uint8_t> payload;
};

/// Counters of what the reader saw.
struct PcapStats {
  std::int64_t records = 0;          ///< pcap records read
  std::int64_t datagrams = 0;        ///< complete UDP datagrams handed out
  std::int64_t non_udp = 0;          ///< records that were not UDP (ARP, TCP, ...)
  std::int64_t malformed = 0;        ///< records too short or inconsistent for their headers
  std::int64_t fragments = 0;        ///< IPv4 fragments received
  std::int64_t incomplete_fragments = 0;  ///< fragmented datagrams never completed
};

class PcapUdpReader {
 public:
  /// Opens a capture; throws std::runtime_error naming the file when libpcap cannot read it.
  explicit PcapUdpReader(const std::string& path);
  ~PcapUdpReader();
  PcapUdpReader(const PcapUdpReader&) = delete;
  PcapUdpReader& operator=(const PcapUdpReader&) = delete;

  /// The next UDP datagram, or nothing at the end of the capture (or at a read error).
  std::optional<UdpDatagram> next();
  /// Empty unless reading stopped on an error (e.g. "truncated dump file ...").
  const std::string& error() const { return error_; }
  const PcapStats& stats() const { return stats_; }
  const std::string& path() const { return path_; }

 private:
  struct Fragments {
    std::vector<std::uint8_t> data;
    std::vector<std::pair<std::size_t, std::size_t>> pieces;  // [begin, end) bytes
    std::size_t total = 0;                                     // known once the last arrives
    std::int64_t utime_us = 0;
  };
  using FragmentKey = std::tuple<std::uint32_t, std::uint32_t, std::uint16_t, std::uint8_t>;

  std::optional<UdpDatagram> parse_record(const std::uint8_t* data, std::size_t len,
                                          std::int64_t utime_us);
  std::optional<UdpDatagram> parse_ip(const std::uint8_t* ip, std::size_t len,
                                      std::int64_t utime_us);
  std::optional<UdpDatagram> parse_ipv4(const std::uint8_t* ip, std::size_t len,
                                        std::int64_t utime_us);
  std::optional<UdpDatagram> add_fragment(const FragmentKey& key, std::size_t offset,
                                          bool more, const std::uint8_t* data, std::size_t len,
                                          std::int64_t utime_us);
  std::optional<UdpDatagram> parse_udp(const std::uint8_t* udp, std::size_t len,
                                       std::int64_t utime_us);

  std::string path_;
  void* pcap_ = nullptr;  // pcap_t*, kept out of the header
  int link_type_ = 0;
  std::string error_;
  PcapStats stats_;
  std::map<FragmentKey, Fragments> fragments_;
};

}  // namespace orchard::mapping::io
