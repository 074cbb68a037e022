#include "mapping/io/pcd_header.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>

namespace orchard::mapping::io {
namespace {

/// The header lines in the order of the PCD v0.7 specification (the order PCL writes).
struct Key {
  std::string_view name;
  bool required;
};
constexpr std::array<Key, 10> kOrder{{{"VERSION", false},
                                      {"FIELDS", true},
                                      {"SIZE", true},
                                      {"TYPE", true},
                                      {"COUNT", false},
                                      {"WIDTH", true},
                                      {"HEIGHT", true},
                                      {"VIEWPOINT", false},
                                      {"POINTS", true},
                                      {"DATA", true}}};
enum KeyIndex { kVersion, kFields, kSize, kType, kCount, kWidth, kHeight, kViewpoint, kPoints, kData };

/// PCL splits on space, tab and CR; any other control byte would make its two tokenizers
/// (boost::split and operator>>) disagree, so a header line may hold only printable ASCII.
bool printable(std::string_view line) {
  return std::all_of(line.begin(), line.end(), [](char ch) {
    const auto c = static_cast<unsigned char>(ch);
    return (c >= 0x20 && c < 0x7f) || c == '\t' || c == '\r';
  });
}

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    const std::size_t b = line.find_first_not_of(" \t\r", i);
    if (b == std::string_view::npos) break;
    const std::size_t e = std::min(line.find_first_of(" \t\r", b), line.size());
    out.push_back(line.substr(b, e - b));
    i = e;
  }
  return out;
}

/// A whole token as an unsigned integer no larger than `max`.
std::optional<std::uint64_t> to_uint(std::string_view t, std::uint64_t max) {
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size() || v > max) return std::nullopt;
  return v;
}

bool finite_number(std::string_view t) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  return ec == std::errc() && end == t.data() + t.size() && std::isfinite(v);
}

bool valid_name(std::string_view n) {
  return std::all_of(n.begin(), n.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

std::uint32_t le32(std::string_view b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

/// One header line's values into `h`; "" or why not.
std::string take(KeyIndex key, const std::vector<std::string_view>& t, PcdHeader& h,
                 const PcdHeaderLimits& lim) {
  const std::size_t n = t.size() - 1;
  const std::string name(kOrder[key].name);
  if (key >= kSize && key <= kCount && n != h.fields.size()) {
    return name + " has " + std::to_string(n) + " values for " + std::to_string(h.fields.size()) +
           " FIELDS";
  }
  switch (key) {
    case kVersion:
      return n == 1 ? "" : "VERSION takes one value";
    case kFields:
      if (n == 0 || n > lim.max_fields) {
        return "FIELDS lists " + std::to_string(n) + " fields (1.." + std::to_string(lim.max_fields) + ")";
      }
      for (std::size_t i = 1; i <= n; ++i) {
        if (!valid_name(t[i])) return "field name '" + std::string(t[i]) + "' is not [A-Za-z0-9_]+";
        for (const PcdField& f : h.fields) {
          if (f.name == t[i] && f.name != "_") return "field '" + f.name + "' appears twice";
        }
        h.fields.push_back({std::string(t[i])});
      }
      return "";
    case kSize:
      for (std::size_t i = 0; i < n; ++i) {
        const auto s = to_uint(t[i + 1], 8);
        if (!s || (*s != 1 && *s != 2 && *s != 4 && *s != 8)) {
          return "SIZE '" + std::string(t[i + 1]) + "' of field '" + h.fields[i].name + "' is not 1, 2, 4 or 8";
        }
        h.fields[i].size_bytes = static_cast<unsigned>(*s);
      }
      return "";
    case kType:
      for (std::size_t i = 0; i < n; ++i) {
        PcdField& f = h.fields[i];
        if (t[i + 1].size() != 1 || std::strchr("IUF", t[i + 1][0]) == nullptr) {
          return "TYPE '" + std::string(t[i + 1]) + "' of field '" + f.name + "' is not I, U or F";
        }
        f.type = t[i + 1][0];
        if (f.type == 'F' && f.size_bytes != 4 && f.size_bytes != 8) {
          return "field '" + f.name + "' is F of " + std::to_string(f.size_bytes) + " bytes";
        }
      }
      return "";
    case kCount:
      for (std::size_t i = 0; i < n; ++i) {
        const auto c = to_uint(t[i + 1], lim.max_point_bytes);
        if (!c || *c == 0) return "COUNT '" + std::string(t[i + 1]) + "' of field '" + h.fields[i].name + "'";
        h.fields[i].count = static_cast<std::uint32_t>(*c);
      }
      return "";
    case kWidth:
    case kHeight: {
      if (h.point_bytes() > lim.max_point_bytes) {
        return "a point of " + std::to_string(h.point_bytes()) + " bytes (at most " +
               std::to_string(lim.max_point_bytes) + ")";
      }
      const auto v = n == 1 ? to_uint(t[1], lim.max_points) : std::nullopt;
      if (!v) return name + " is not one integer 0.." + std::to_string(lim.max_points);
      (key == kWidth ? h.width : h.height) = *v;
      if (key == kHeight && *v == 0) return "HEIGHT 0 (an unorganized cloud has HEIGHT 1)";
      return "";
    }
    case kViewpoint:
      if (n != 7 || !std::all_of(t.begin() + 1, t.end(), finite_number)) {
        return "VIEWPOINT is not 7 finite numbers (tx ty tz qw qx qy qz)";
      }
      return "";
    case kPoints: {
      const auto v = n == 1 ? to_uint(t[1], lim.max_points) : std::nullopt;
      if (!v) return "POINTS is not one integer 0.." + std::to_string(lim.max_points);
      if (*v != h.width * h.height) {
        return "POINTS " + std::to_string(*v) + " is not WIDTH x HEIGHT = " +
               std::to_string(h.width) + " x " + std::to_string(h.height);
      }
      h.points = *v;
      return "";
    }
    case kData:
      if (n == 1 && t[1] == "ascii") {
        h.data = PcdData::kAscii;
      } else if (n == 1 && t[1] == "binary") {
        h.data = PcdData::kBinary;
      } else if (n == 1 && t[1] == "binary_compressed") {
        h.data = PcdData::kBinaryCompressed;
      } else {
        return "DATA is not ascii, binary or binary_compressed";
      }
      return "";
  }
  return "unhandled keyword";
}

/// Whether the bytes after the header can hold what it declares; "" or why not.
std::string data_problem(const PcdHeader& h, std::string_view head, std::uint64_t file_bytes) {
  const std::uint64_t have = file_bytes - h.data_offset_bytes;
  const std::uint64_t need = h.points * h.point_bytes();
  const std::string pts = std::to_string(h.points) + " points of " + std::to_string(h.point_bytes()) + " bytes";
  if (h.points == 0) return "";
  switch (h.data) {
    case PcdData::kBinary:
      if (have < need) return std::to_string(have) + " bytes of binary data for " + pts;
      return "";
    case PcdData::kBinaryCompressed: {
      if (have < 8 || head.size() < h.data_offset_bytes + 8) {
        return "compressed data has no 8-byte size prefix";
      }
      const std::uint32_t packed = le32(head, h.data_offset_bytes);
      const std::uint32_t unpacked = le32(head, h.data_offset_bytes + 4);
      if (unpacked != need) {
        return "compressed data unpacks to " + std::to_string(unpacked) + " bytes, not " +
               std::to_string(need) + " for " + pts;
      }
      if (packed == 0 || packed > have - 8) {
        return "compressed size " + std::to_string(packed) + " with " + std::to_string(have - 8) +
               " bytes after it";
      }
      return "";
    }
    case PcdData::kAscii: {
      // Each value takes a character and a separator (the last one may lack its separator).
      const std::uint64_t values = h.points * h.values_per_point();
      if (values > have / 2 + 1) {
        return std::to_string(have) + " bytes of ASCII data cannot hold " + std::to_string(values) +
               " values (" + pts + ")";
      }
      return "";
    }
  }
  return "unknown DATA kind";
}

/// PCL's readHeader does not stop at DATA: it reads on while the next line is empty, a comment
/// or starts with a keyword (by prefix, COLUMNS included), so data that begins like a header
/// line is parsed as one (a fuzzed "COLUMNS" there crashed PCL). "" when the data is safe.
std::string data_reads_as_header(std::string_view head, std::size_t at, std::uint64_t file_bytes) {
  const auto space = [](char c) { return c == ' ' || (c >= '\t' && c <= '\r'); };
  while (at < head.size() && head[at] == '\n') ++at;  // empty lines: PCL reads on
  std::size_t b = at;
  while (b < head.size() && head[b] != '\n' && space(head[b])) ++b;
  constexpr std::size_t kLongestKeyword = 9;  // VIEWPOINT
  if (b + kLongestKeyword > head.size() && head.size() < file_bytes) {
    return "its first line cannot be checked within the header's bytes";
  }
  std::size_t e = b;
  while (e < head.size() && !space(head[e])) ++e;
  const std::string_view first = head.substr(b, e - b);
  if (!first.empty() && first.front() == '#') return "its first line reads as a comment to PCL";
  for (const std::string_view key : {"VERSION", "FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT", "WIDTH",
                                     "HEIGHT", "VIEWPOINT", "POINTS", "DATA"}) {
    if (first.substr(0, key.size()) == key) {
      return "its first line reads as a " + std::string(key) + " header line to PCL";
    }
  }
  return "";
}

}  // namespace

std::uint64_t PcdHeader::point_bytes() const {
  std::uint64_t b = 0;
  for (const PcdField& f : fields) b += static_cast<std::uint64_t>(f.size_bytes) * f.count;
  return b;
}

std::uint64_t PcdHeader::values_per_point() const {
  std::uint64_t v = 0;
  for (const PcdField& f : fields) v += f.count;
  return v;
}

PcdHeaderCheck check_pcd_header(std::string_view head, std::uint64_t file_bytes,
                                const PcdHeaderLimits& limits) {
  const auto fail = [](std::string why) { return PcdHeaderCheck{std::nullopt, std::move(why)}; };
  if (head.size() > file_bytes) return fail("more header bytes than the file holds");
  PcdHeader h;
  std::size_t pos = 0;
  std::size_t next_key = 0;
  for (int line_no = 1;; ++line_no) {
    const std::size_t nl = head.find('\n', pos);
    const std::size_t end = nl == std::string_view::npos ? head.size() : nl;
    if (end > limits.max_header_bytes || (nl == std::string_view::npos && head.size() < file_bytes)) {
      return fail("no DATA line within the first " + std::to_string(limits.max_header_bytes) + " bytes");
    }
    if (pos >= head.size()) return fail("the header ends before its DATA line");
    const std::string_view line = head.substr(pos, end - pos);
    const std::string at = "line " + std::to_string(line_no) + ": ";
    pos = nl == std::string_view::npos ? head.size() : nl + 1;
    if (line.empty()) continue;  // PCL skips empty lines (not blank ones)
    if (line.front() == '#') continue;
    if (!printable(line)) return fail(at + "a control or non-ASCII byte in the header");
    const std::vector<std::string_view> t = tokens(line);
    if (t.empty()) return fail(at + "a blank line inside the header");
    if (t[0].front() == '#') continue;
    const auto it = std::find_if(kOrder.begin(), kOrder.end(),
                                 [&](const Key& k) { return k.name == t[0]; });
    if (it == kOrder.end()) return fail(at + "unknown header keyword '" + std::string(t[0]) + "'");
    const auto key = static_cast<std::size_t>(it - kOrder.begin());
    if (key < next_key) return fail(at + std::string(t[0]) + " repeated or out of order");
    for (std::size_t k = next_key; k < key; ++k) {
      if (kOrder[k].required) {
        return fail(at + std::string(t[0]) + " before " + std::string(kOrder[k].name));
      }
    }
    next_key = key + 1;
    if (const std::string why = take(static_cast<KeyIndex>(key), t, h, limits); !why.empty()) {
      return fail(at + why);
    }
    if (key == kData) break;
  }
  h.data_offset_bytes = pos;
  if (const std::string why = data_reads_as_header(head, pos, file_bytes); !why.empty()) {
    return fail("data: " + why);
  }
  if (const std::string why = data_problem(h, head, file_bytes); !why.empty()) {
    return fail("data: " + why);
  }
  return PcdHeaderCheck{std::move(h), {}};
}

}  // namespace orchard::mapping::io
