#include "firmware_host/drivers/nmea_parser.hpp"

#include <charconv>
#include <cmath>

namespace orchard::firmware {
namespace {

constexpr double kKnotsToMps = 1852.0 / 3600.0;
constexpr double kKmhToMps = 1.0 / 3.6;
constexpr std::size_t kMaxFields = 32;

struct Fields {
  std::array<std::string_view, kMaxFields> f{};
  std::size_t n = 0;
  std::string_view operator[](std::size_t i) const { return i < n ? f[i] : std::string_view{}; }
};

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

bool parse_double(std::string_view s, double& out) {
  if (s.empty()) return false;
  if (s.front() == '+') s.remove_prefix(1);
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(out);
}

bool parse_int(std::string_view s, int& out) {
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

/// Optional number: empty is fine (stays unset), present but bad is an error.
enum class Opt { kAbsent, kOk, kBad };
Opt opt_double(std::string_view s, double& out) {
  if (s.empty()) return Opt::kAbsent;
  return parse_double(s, out) ? Opt::kOk : Opt::kBad;
}

/// hhmmss.sss -> seconds of day.
bool parse_time(std::string_view s, NmeaTime& t) {
  if (s.empty()) return true;
  if (s.size() < 6) return false;
  int hh = 0, mm = 0;
  double ss = 0.0;
  if (!parse_int(s.substr(0, 2), hh) || !parse_int(s.substr(2, 2), mm) ||
      !parse_double(s.substr(4), ss) || hh > 23 || mm > 59 || ss < 0.0 || ss >= 61.0) {
    return false;
  }
  t.valid = true;
  t.seconds_of_day = hh * 3600.0 + mm * 60.0 + ss;
  return true;
}

/// (d)ddmm.mmmm + hemisphere -> signed degrees.
bool parse_coord(std::string_view value, std::string_view hemi, bool latitude, double& deg) {
  double v = 0.0;
  if (!parse_double(value, v) || v < 0.0) return false;
  const double whole = std::floor(v / 100.0);
  const double minutes = v - whole * 100.0;
  if (minutes >= 60.0) return false;
  deg = whole + minutes / 60.0;
  if (deg > (latitude ? 90.0 : 180.0)) return false;
  if (hemi == (latitude ? "S" : "W")) {
    deg = -deg;
  } else if (hemi != (latitude ? "N" : "E")) {
    return false;
  }
  return true;
}

/// Position fields at [i, i+3]; all empty = no position (valid sentence, no fix).
bool parse_position(const Fields& f, std::size_t i, bool& valid, double& lat, double& lon) {
  if (f[i].empty() && f[i + 2].empty()) {
    valid = false;
    return true;
  }
  valid = parse_coord(f[i], f[i + 1], true, lat) && parse_coord(f[i + 2], f[i + 3], false, lon);
  return valid;
}

/// GNS mode string, one character per constellation: the best one sets the GGA-equivalent
/// quality (R RTK fixed > F float > P precise > D differential > A autonomous > E estimated).
bool parse_gns_mode(std::string_view mode, int& quality) {
  quality = 0;
  const auto rank = [](int q) {
    switch (q) {
      case 4: return 6;
      case 5: return 5;
      case 3: return 4;
      case 2: return 3;
      case 1: return 2;
      case 6: return 1;
      default: return 0;
    }
  };
  for (const char c : mode) {
    int q = 0;
    switch (c) {
      case 'R': q = 4; break;
      case 'F': q = 5; break;
      case 'P': q = 3; break;
      case 'D': q = 2; break;
      case 'A': q = 1; break;
      case 'E': q = 6; break;
      case 'N': case 'M': case 'S': q = 0; break;  // no fix, manual, simulator: no position
      default: return false;
    }
    if (rank(q) > rank(quality)) quality = q;
  }
  return true;
}

/// GGA: 1 time, 2-5 position, 6 quality | 7 sats, 8 hdop, 9-10 altitude, 11-12 separation,
/// 13 age, 14 station. GNS: 1 time, 2-5 position, 6 mode | 7 sats, 8 hdop, 9 altitude,
/// 10 separation, 11 age, 12 station, 13 status. Fields after the bar may be empty or absent.
bool parse_gga_like(const Fields& f, GgaSentence& g, bool gns) {
  if (f.n < 7u) return false;
  if (!parse_time(f[1], g.time)) return false;
  if (!parse_position(f, 2, g.position_valid, g.latitude_deg, g.longitude_deg)) return false;
  if (gns) {
    if (!parse_gns_mode(f[6], g.quality)) return false;
  } else if (!f[6].empty() && !parse_int(f[6], g.quality)) {
    return false;
  }
  if (g.quality < 0 || g.quality > 9) return false;
  if (!f[7].empty() && (!parse_int(f[7], g.satellites) || g.satellites < 0)) return false;
  if (opt_double(f[8], g.hdop) == Opt::kBad) return false;
  const Opt alt = opt_double(f[9], g.altitude_msl_m);
  const Opt sep = opt_double(f[gns ? 10 : 11], g.geoid_separation_m);
  if (alt == Opt::kBad || sep == Opt::kBad) return false;
  g.altitude_valid = alt == Opt::kOk;
  g.geoid_separation_valid = sep == Opt::kOk;
  if (!gns) {
    // The unit fields, where present, must say metres.
    if ((!f[10].empty() && f[10] != "M") || (!f[12].empty() && f[12] != "M")) return false;
  }
  if (opt_double(f[gns ? 11 : 13], g.age_of_corrections_s) == Opt::kBad) return false;
  return true;
}

/// RMC: 1 time, 2 status, 3-6 position | 7 speed, 8 course, 9 date, ... (later: optional).
bool parse_rmc(const Fields& f, RmcSentence& r) {
  if (f.n < 7) return false;
  if (!parse_time(f[1], r.time)) return false;
  if (f[2] != "A" && f[2] != "V" && !f[2].empty()) return false;
  r.valid = f[2] == "A";
  if (!parse_position(f, 3, r.position_valid, r.latitude_deg, r.longitude_deg)) return false;
  double knots = 0.0;
  const Opt sp = opt_double(f[7], knots);
  if (sp == Opt::kBad) return false;
  r.speed_valid = sp == Opt::kOk;
  r.speed_mps = knots * kKnotsToMps;
  const Opt co = opt_double(f[8], r.course_true_deg);
  if (co == Opt::kBad) return false;
  r.course_valid = co == Opt::kOk;
  if (!f[9].empty()) {
    int dd = 0, mo = 0, yy = 0;
    if (f[9].size() != 6 || !parse_int(f[9].substr(0, 2), dd) ||
        !parse_int(f[9].substr(2, 2), mo) || !parse_int(f[9].substr(4, 2), yy) || dd < 1 ||
        dd > 31 || mo < 1 || mo > 12) {
      return false;
    }
    r.date_valid = true;
    r.day = dd;
    r.month = mo;
    r.year = 2000 + yy;
  }
  return true;
}

bool parse_vtg(const Fields& f, VtgSentence& v) {
  if (f.n < 2) return false;
  const Opt co = opt_double(f[1], v.course_true_deg);
  if (co == Opt::kBad) return false;
  v.course_valid = co == Opt::kOk;
  double knots = 0.0, kmh = 0.0;
  const Opt kn = opt_double(f[5], knots);
  const Opt km = opt_double(f[7], kmh);
  if (kn == Opt::kBad || km == Opt::kBad) return false;
  v.speed_valid = kn == Opt::kOk || km == Opt::kOk;
  v.speed_mps = kn == Opt::kOk ? knots * kKnotsToMps : kmh * kKmhToMps;
  return true;
}

bool parse_gst(const Fields& f, GstSentence& g) {
  if (f.n < 2) return false;
  if (!parse_time(f[1], g.time)) return false;
  if (opt_double(f[2], g.rms) == Opt::kBad) return false;
  const Opt a = opt_double(f[6], g.std_latitude_m);
  const Opt b = opt_double(f[7], g.std_longitude_m);
  const Opt c = opt_double(f[8], g.std_altitude_m);
  if (a == Opt::kBad || b == Opt::kBad || c == Opt::kBad) return false;
  g.std_valid = a == Opt::kOk && b == Opt::kOk;
  return true;
}

bool parse_heading(const Fields& f, HeadingSentence& h, bool ths) {
  if (f.n < 2) return false;
  const Opt o = opt_double(f[1], h.heading_true_deg);
  if (o == Opt::kBad) return false;
  if (o == Opt::kOk && (h.heading_true_deg < 0.0 || h.heading_true_deg > 360.0)) return false;
  h.from_ths = ths;
  h.valid = o == Opt::kOk && (!ths || f[2] == "A" || f[2] == "D" || f[2] == "E");
  return true;
}

/// Splits "$TTSSS,a,b,c" (no checksum part) into fields; field 0 is the address.
bool split(std::string_view body, Fields& out) {
  out.n = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= body.size(); ++i) {
    if (i == body.size() || body[i] == ',') {
      if (out.n == kMaxFields) return false;
      out.f[out.n++] = body.substr(start, i - start);
      start = i + 1;
    }
  }
  return true;
}

template <class T, class Fn>
ParseResult decode(const Fields& f, Fn fn) {
  T s{};
  if (!fn(f, s)) return {std::nullopt, NmeaError::kMalformed};
  return {NmeaSentence{s}, NmeaError::kNone};
}

}  // namespace

int64_t NmeaCounters::total_ok() const {
  int64_t n = 0;
  for (const auto v : ok) n += v;
  return n;
}

int64_t NmeaCounters::total_bad() const {
  int64_t n = 0;
  for (std::size_t i = 0; i < errors.size(); ++i) {
    if (i != static_cast<std::size_t>(NmeaError::kUnsupported)) n += errors[i];
  }
  return n;
}

ParseResult parse_nmea_line(std::string_view line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == '\n')) line.remove_suffix(1);
  if (line.size() < 6 || line.front() != '$') return {std::nullopt, NmeaError::kMalformed};
  const std::size_t star = line.rfind('*');
  if (star == std::string_view::npos || star + 3 != line.size()) {
    return {std::nullopt, NmeaError::kNoChecksum};
  }
  const int hi = hex_value(line[star + 1]);
  const int lo = hex_value(line[star + 2]);
  if (hi < 0 || lo < 0) return {std::nullopt, NmeaError::kNoChecksum};
  uint8_t sum = 0;
  for (std::size_t i = 1; i < star; ++i) {
    const char c = line[i];
    if (c < 0x20 || c > 0x7E || c == '$' || c == '*') return {std::nullopt, NmeaError::kMalformed};
    sum ^= static_cast<uint8_t>(c);
  }
  if (sum != ((hi << 4) | lo)) return {std::nullopt, NmeaError::kBadChecksum};

  Fields f;
  if (!split(line.substr(1, star - 1), f)) return {std::nullopt, NmeaError::kMalformed};
  const std::string_view address = f[0];
  if (address.size() != 5 || address.front() == 'P') return {std::nullopt, NmeaError::kUnsupported};
  const std::string_view type = address.substr(2);
  if (type == "GGA") return decode<GgaSentence>(f, [](auto& x, auto& s) { return parse_gga_like(x, s, false); });
  if (type == "GNS") {
    return decode<GnsSentence>(f, [](auto& x, auto& s) { return parse_gga_like(x, s, true); });
  }
  if (type == "RMC") return decode<RmcSentence>(f, parse_rmc);
  if (type == "VTG") return decode<VtgSentence>(f, parse_vtg);
  if (type == "GST") return decode<GstSentence>(f, parse_gst);
  if (type == "HDT") return decode<HeadingSentence>(f, [](auto& x, auto& s) { return parse_heading(x, s, false); });
  if (type == "THS") return decode<HeadingSentence>(f, [](auto& x, auto& s) { return parse_heading(x, s, true); });
  return {std::nullopt, NmeaError::kUnsupported};
}

NmeaType type_of(const NmeaSentence& s) {
  switch (s.index()) {
    case 0: return NmeaType::kGga;
    case 1: return NmeaType::kGns;
    case 2: return NmeaType::kRmc;
    case 3: return NmeaType::kVtg;
    case 4: return NmeaType::kGst;
    default: return std::get<HeadingSentence>(s).from_ths ? NmeaType::kThs : NmeaType::kHdt;
  }
}

std::optional<NmeaSentence> NmeaStreamParser::push(char c) {
  if (c == '$') {
    if (in_sentence_ && length_ > 0) count(overlong_ ? NmeaError::kOverlong : NmeaError::kTruncated);
    in_sentence_ = true;
    overlong_ = false;
    line_[0] = c;
    length_ = 1;
    return std::nullopt;
  }
  if (!in_sentence_) {
    if (c != '\r' && c != '\n') ++counters_.garbage_bytes;
    return std::nullopt;
  }
  if (c == '\r' || c == '\n') return finish_line();
  if (length_ >= kMaxLine) {
    overlong_ = true;
    return std::nullopt;
  }
  line_[length_++] = c;
  return std::nullopt;
}

std::optional<NmeaSentence> NmeaStreamParser::finish_line() {
  in_sentence_ = false;
  if (overlong_) {
    count(NmeaError::kOverlong);
    overlong_ = false;
    return std::nullopt;
  }
  ParseResult r = parse_nmea_line(std::string_view(line_.data(), length_));
  length_ = 0;
  if (!r.sentence) {
    count(r.error);
    return std::nullopt;
  }
  ++counters_.ok[static_cast<std::size_t>(type_of(*r.sentence))];
  return r.sentence;
}

}  // namespace orchard::firmware
