#include "mapping/io/pcap_udp_reader.hpp"

#include <pcap/pcap.h>

#include <algorithm>
#include <stdexcept>

namespace orchard::mapping::io {
namespace {

constexpr int kLinkNull = 0;        // DLT_NULL: 4-byte host-order family
constexpr int kLinkEthernet = 1;    // DLT_EN10MB
constexpr int kLinkRaw = 101;       // LINKTYPE_RAW
constexpr int kLinkRawDlt = 12;     // DLT_RAW on some systems
constexpr int kLinkSll = 113;       // DLT_LINUX_SLL
constexpr int kLinkIpv4 = 228;      // LINKTYPE_IPV4
constexpr std::size_t kMaxFragmentSets = 64;  // bound memory on captures full of lost fragments

std::uint16_t be16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] << 8 | p[1]); }
std::uint32_t be32(const std::uint8_t* p) {
  return static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
         static_cast<std::uint32_t>(p[2]) << 8 | p[3];
}

bool covers(std::vector<std::pair<std::size_t, std::size_t>> pieces, std::size_t total) {
  std::sort(pieces.begin(), pieces.end());
  std::size_t reached = 0;
  for (const auto& [b, e] : pieces) {
    if (b > reached) return false;
    reached = std::max(reached, e);
  }
  return reached >= total;
}

}  // namespace

PcapUdpReader::PcapUdpReader(const std::string& path) : path_(path) {
  char errbuf[PCAP_ERRBUF_SIZE] = {};
  pcap_t* p = pcap_open_offline(path.c_str(), errbuf);
  if (p == nullptr) {
    throw std::runtime_error(path + ": cannot read as a pcap capture: " + errbuf);
  }
  pcap_ = p;
  link_type_ = pcap_datalink(p);
}

PcapUdpReader::~PcapUdpReader() {
  if (pcap_ != nullptr) pcap_close(static_cast<pcap_t*>(pcap_));
}

std::optional<UdpDatagram> PcapUdpReader::next() {
  if (pcap_ == nullptr) return std::nullopt;
  auto* p = static_cast<pcap_t*>(pcap_);
  for (;;) {
    pcap_pkthdr* header = nullptr;
    const u_char* data = nullptr;
    const int rc = pcap_next_ex(p, &header, &data);
    if (rc == PCAP_ERROR_BREAK) {  // end of file
      stats_.incomplete_fragments += static_cast<std::int64_t>(fragments_.size());
      fragments_.clear();
      return std::nullopt;
    }
    if (rc < 0) {
      error_ = path_ + ": after record " + std::to_string(stats_.records) + ": " +
               pcap_geterr(p);
      stats_.incomplete_fragments += static_cast<std::int64_t>(fragments_.size());
      fragments_.clear();
      pcap_close(p);
      pcap_ = nullptr;
      return std::nullopt;
    }
    if (rc == 0) continue;
    ++stats_.records;
    const std::int64_t utime = static_cast<std::int64_t>(header->ts.tv_sec) * 1000000 +
                               static_cast<std::int64_t>(header->ts.tv_usec);
    if (auto d = parse_record(data, header->caplen, utime)) {
      ++stats_.datagrams;
      return d;
    }
  }
}

std::optional<UdpDatagram> PcapUdpReader::parse_record(const std::uint8_t* data, std::size_t len,
                                                       std::int64_t utime_us) {
  switch (link_type_) {
    case kLinkEthernet: {
      std::size_t off = 12;
      if (len < off + 2) break;
      std::uint16_t type = be16(data + off);
      while ((type == 0x8100 || type == 0x88a8) && len >= off + 6) {  // VLAN tags
        off += 4;
        type = be16(data + off);
      }
      off += 2;
      if (type != 0x0800 && type != 0x86dd) {
        ++stats_.non_udp;
        return std::nullopt;
      }
      return parse_ip(data + off, len - off, utime_us);
    }
    case kLinkSll:
      if (len < 16) break;
      return parse_ip(data + 16, len - 16, utime_us);
    case kLinkNull:
      if (len < 4) break;
      return parse_ip(data + 4, len - 4, utime_us);
    case kLinkRaw:
    case kLinkRawDlt:
    case kLinkIpv4:
      return parse_ip(data, len, utime_us);
    default:
      ++stats_.non_udp;
      return std::nullopt;
  }
  ++stats_.malformed;
  return std::nullopt;
}

std::optional<UdpDatagram> PcapUdpReader::parse_ip(const std::uint8_t* ip, std::size_t len,
                                                   std::int64_t utime_us) {
  if (len < 1) {
    ++stats_.malformed;
    return std::nullopt;
  }
  const int version = ip[0] >> 4;
  if (version == 4) return parse_ipv4(ip, len, utime_us);
  if (version == 6) {
    if (len < 40) {
      ++stats_.malformed;
      return std::nullopt;
    }
    if (ip[6] != 17) {  // no extension headers handled: Ouster sends plain UDP
      ++stats_.non_udp;
      return std::nullopt;
    }
    return parse_udp(ip + 40, std::min<std::size_t>(len - 40, be16(ip + 4)), utime_us);
  }
  ++stats_.non_udp;
  return std::nullopt;
}

std::optional<UdpDatagram> PcapUdpReader::parse_ipv4(const std::uint8_t* ip, std::size_t len,
                                                     std::int64_t utime_us) {
  const std::size_t ihl = static_cast<std::size_t>(ip[0] & 0x0f) * 4;
  if (ihl < 20 || len < ihl) {
    ++stats_.malformed;
    return std::nullopt;
  }
  if (ip[9] != 17) {
    ++stats_.non_udp;
    return std::nullopt;
  }
  const std::size_t total = std::min<std::size_t>(len, be16(ip + 2));
  if (total < ihl) {
    ++stats_.malformed;
    return std::nullopt;
  }
  const std::uint16_t flags_offset = be16(ip + 6);
  const bool more = (flags_offset & 0x2000) != 0;
  const std::size_t frag_offset = static_cast<std::size_t>(flags_offset & 0x1fff) * 8;
  if (!more && frag_offset == 0) return parse_udp(ip + ihl, total - ihl, utime_us);
  ++stats_.fragments;
  const FragmentKey key{be32(ip + 12), be32(ip + 16), be16(ip + 4), ip[9]};
  return add_fragment(key, frag_offset, more, ip + ihl, total - ihl, utime_us);
}

std::optional<UdpDatagram> PcapUdpReader::add_fragment(const FragmentKey& key,
                                                       std::size_t offset, bool more,
                                                       const std::uint8_t* data,
                                                       std::size_t len, std::int64_t utime_us) {
  if (fragments_.size() >= kMaxFragmentSets && fragments_.find(key) == fragments_.end()) {
    fragments_.erase(fragments_.begin());
    ++stats_.incomplete_fragments;
  }
  Fragments& f = fragments_[key];
  if (f.pieces.empty()) f.utime_us = utime_us;
  if (f.data.size() < offset + len) f.data.resize(offset + len);
  std::copy(data, data + len, f.data.begin() + static_cast<std::ptrdiff_t>(offset));
  f.pieces.emplace_back(offset, offset + len);
  if (!more) f.total = offset + len;
  if (f.total == 0 || !covers(f.pieces, f.total)) return std::nullopt;
  std::vector<std::uint8_t> whole(f.data.begin(),
                                  f.data.begin() + static_cast<std::ptrdiff_t>(f.total));
  const std::int64_t first_utime = f.utime_us;
  fragments_.erase(key);
  return parse_udp(whole.data(), whole.size(), first_utime);
}

std::optional<UdpDatagram> PcapUdpReader::parse_udp(const std::uint8_t* udp, std::size_t len,
                                                    std::int64_t utime_us) {
  if (len < 8) {
    ++stats_.malformed;
    return std::nullopt;
  }
  const std::size_t udp_len = be16(udp + 4);
  if (udp_len < 8 || udp_len > len) {  // snapped or inconsistent record
    ++stats_.malformed;
    return std::nullopt;
  }
  UdpDatagram d;
  d.capture_utime_us = utime_us;
  d.src_port = be16(udp);
  d.dst_port = be16(udp + 2);
  d.payload.assign(udp + 8, udp + udp_len);
  return d;
}

}  // namespace orchard::mapping::io
