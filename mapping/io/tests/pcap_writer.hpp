#pragma once
// Test helper: writes pcap files (Ethernet / IPv4 / UDP) byte by byte, following the libpcap
// file format and RFC 791/768, independently of the reader under test.

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace orchard::mapping::io::testing {

using Bytes = std::vector<std::uint8_t>;

inline void put_le(Bytes& b, std::uint64_t v, int n) {
  for (int i = 0; i < n; ++i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
inline void put_be(Bytes& b, std::uint64_t v, int n) {
  for (int i = n - 1; i >= 0; --i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

class PcapWriter {
 public:
  PcapWriter() {
    put_le(file_, 0xa1b2c3d4, 4);
    put_le(file_, 2, 2);
    put_le(file_, 4, 2);
    put_le(file_, 0, 4);
    put_le(file_, 0, 4);
    put_le(file_, 65535, 4);
    put_le(file_, 1, 4);  // Ethernet
  }
  /// One UDP datagram; `fragment_bytes` > 0 splits it into IPv4 fragments of that payload size
  /// (a multiple of 8).
  void udp(std::uint16_t dst_port, const Bytes& payload, std::size_t fragment_bytes = 0) {
    Bytes udp;
    put_be(udp, 40000, 2);
    put_be(udp, dst_port, 2);
    put_be(udp, payload.size() + 8, 2);
    put_be(udp, 0, 2);
    udp.insert(udp.end(), payload.begin(), payload.end());
    if (fragment_bytes == 0) fragment_bytes = udp.size();
    ++ip_id_;
    for (std::size_t off = 0; off < udp.size(); off += fragment_bytes) {
      const std::size_t n = std::min(fragment_bytes, udp.size() - off);
      const bool more = off + n < udp.size();
      Bytes frame(12, 0xee);
      put_be(frame, 0x0800, 2);
      put_be(frame, 0x45, 1);
      put_be(frame, 0, 1);
      put_be(frame, 20 + n, 2);
      put_be(frame, ip_id_, 2);
      put_be(frame, (more ? 0x2000 : 0) | (off / 8), 2);
      put_be(frame, 64, 1);
      put_be(frame, 17, 1);
      put_be(frame, 0, 2);
      put_be(frame, 0xc0a80101, 4);
      put_be(frame, 0xc0a80102, 4);
      frame.insert(frame.end(), udp.begin() + static_cast<std::ptrdiff_t>(off),
                   udp.begin() + static_cast<std::ptrdiff_t>(off + n));
      record(frame);
    }
  }
  void record(const Bytes& frame) {
    ++t_us_;
    put_le(file_, t_us_ / 1000000, 4);
    put_le(file_, t_us_ % 1000000, 4);
    put_le(file_, frame.size(), 4);
    put_le(file_, frame.size(), 4);
    file_.insert(file_.end(), frame.begin(), frame.end());
  }
  void save(const std::string& path, std::size_t keep_bytes = 0) const {
    std::ofstream out(path, std::ios::binary);
    const std::size_t n = keep_bytes ? std::min(keep_bytes, file_.size()) : file_.size();
    out.write(reinterpret_cast<const char*>(file_.data()), static_cast<std::streamsize>(n));
  }
  const Bytes& bytes() const { return file_; }

 private:
  Bytes file_;
  std::uint64_t t_us_ = 1000000;
  std::uint16_t ip_id_ = 0;
};

}  // namespace orchard::mapping::io::testing
