#include "firmware_host/app/bringup_stats.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <variant>

#include "firmware_host/drivers/agilex_protocol.hpp"

namespace orchard::firmware {
namespace {

constexpr std::size_t kExampleChars = 100;

std::string printable(std::string_view s) {
  std::string out;
  for (const char c : s.substr(0, kExampleChars)) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out += c;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02x", u);
      out += buf;
    }
  }
  return out;
}

const char* type_name(NmeaType t) {
  switch (t) {
    case NmeaType::kGga: return "GGA";
    case NmeaType::kGns: return "GNS";
    case NmeaType::kRmc: return "RMC";
    case NmeaType::kVtg: return "VTG";
    case NmeaType::kGst: return "GST";
    case NmeaType::kHdt: return "HDT";
    case NmeaType::kThs: return "THS";
    case NmeaType::kCount: break;
  }
  return "?";
}

/// "GSV" of "$GPGSV,...", "PUBX" of "$PUBX,...": the address field without the talker.
std::string address_of(std::string_view line) {
  const std::size_t comma = line.find(',');
  std::string_view a = line.substr(1, comma == std::string_view::npos ? 5 : comma - 1);
  if (a.size() > 8) a = a.substr(0, 8);
  if (!a.empty() && a[0] == 'P') return printable(a);  // proprietary: keep the maker
  return printable(a.size() > 3 ? a.substr(a.size() - 3) : a);
}

const GgaSentence* position_of(const NmeaSentence& s) {
  if (const auto* g = std::get_if<GgaSentence>(&s)) return g;
  if (const auto* n = std::get_if<GnsSentence>(&s)) return n;
  return nullptr;
}

std::string fmt(const char* f, double a, double b = 0.0) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), f, a, b);
  return buf;
}

}  // namespace

void Arrivals::add(double t_s) {
  if (count == 0) first_s = t_s;
  else max_gap_s = std::max(max_gap_s, t_s - last_s);
  last_s = t_s;
  ++count;
}

std::string nmea_error_name(NmeaError e) {
  switch (e) {
    case NmeaError::kNone: return "none";
    case NmeaError::kNoChecksum: return "no checksum";
    case NmeaError::kBadChecksum: return "bad checksum";
    case NmeaError::kMalformed: return "malformed";
    case NmeaError::kUnsupported: return "not decoded";
    case NmeaError::kOverlong: return "overlong";
    case NmeaError::kTruncated: return "truncated";
    case NmeaError::kCount: break;
  }
  return "?";
}

// The framing mirrors NmeaStreamParser::push / finish_line, so the counters agree with it.
void GnssCheck::feed(std::string_view bytes, double t_s) {
  for (const char c : bytes) {
    if (c == '$') {
      if (in_sentence_ && !line_.empty()) error(overlong_ ? NmeaError::kOverlong : NmeaError::kTruncated, line_);
      in_sentence_ = true;
      overlong_ = false;
      line_.assign(1, c);
    } else if (!in_sentence_) {
      if (c != '\r' && c != '\n') ++r_.garbage_bytes;
    } else if (c == '\r' || c == '\n') {
      finish_line(t_s);
    } else if (line_.size() >= NmeaStreamParser::kMaxLine) {
      overlong_ = true;
    } else {
      line_ += c;
    }
  }
}

void GnssCheck::error(NmeaError e, std::string_view line) {
  ++r_.counters.errors[static_cast<std::size_t>(e)];
  if (e == NmeaError::kUnsupported) {
    ++r_.not_decoded[address_of(line)];
    return;
  }
  ErrorExample& x = r_.errors[nmea_error_name(e)];
  if (x.count++ == 0) x.example = printable(line);
}

void GnssCheck::finish_line(double t_s) {
  in_sentence_ = false;
  if (overlong_) {
    overlong_ = false;
    error(NmeaError::kOverlong, line_);
    line_.clear();
    return;
  }
  const ParseResult p = parse_nmea_line(line_);
  if (!p.sentence) {
    error(p.error, line_);
    line_.clear();
    return;
  }
  line_.clear();
  const NmeaType type = type_of(*p.sentence);
  ++r_.counters.ok[static_cast<std::size_t>(type)];
  r_.sentences[type_name(type)].add(t_s);
  if (const GgaSentence* g = position_of(*p.sentence)) {
    ++r_.quality_histogram[g->quality];
    r_.last_quality = g->quality;
    if (g->position_valid && g->quality > 0) r_.position.add(t_s);
  } else if (const auto* h = std::get_if<HeadingSentence>(&*p.sentence)) {
    if (h->valid) r_.heading.add(t_s);
  }
}

GnssReport GnssCheck::report(double start_s, double end_s) const {
  GnssReport r = r_;
  r.duration_s = end_s - start_s;
  const auto age = [&](const Arrivals& a) { return a.count > 0 ? end_s - a.last_s : -1.0; };
  r.position_age_s = age(r.position);
  r.heading_age_s = age(r.heading);
  // The controller's localisation check at start (safety.cpp check_localisation, starting).
  const auto gaps = [&](const Arrivals& a, double timeout_s, const char* what) {
    if (a.count == 0) {
      r.problems.push_back(std::string("no ") + what + " in " + fmt("%.1f s", r.duration_s));
    } else if (std::max(a.max_gap_s, end_s - a.last_s) > timeout_s) {
      r.problems.push_back(std::string(what) + fmt(": a gap of %.2f s, more than the %.2f s "
                                                   "timeout", std::max(a.max_gap_s, end_s - a.last_s),
                                                   timeout_s));
    }
  };
  gaps(r.position, safety_.gnss_timeout_s, "position (GGA/GNS with a fix)");
  gaps(r.heading, safety_.heading_timeout_s, "heading (HDT/THS)");
  if (r.last_quality >= 0 && !fix_quality_ok(r.last_quality, safety_)) {
    r.problems.push_back("fix quality " + std::to_string(r.last_quality) + " is below the " +
                         std::to_string(safety_.min_fix_quality) + " the controller needs" +
                         (safety_.allow_rtk_float ? "" : " (safety.allow_rtk_float: false)"));
  }
  r.would_run = r.problems.empty();
  return r;
}

std::string format_gnss_report(const GnssReport& r) {
  std::ostringstream o;
  o << fmt("observed %.1f s\n", r.duration_s) << "sentences decoded:\n";
  for (const auto& [type, a] : r.sentences) {
    o << "  " << type << ": " << a.count << fmt(" (%.1f Hz, longest gap %.2f s)\n",
                                                 a.rate_hz(r.duration_s), a.max_gap_s);
  }
  if (r.sentences.empty()) o << "  none\n";
  for (const auto& [type, n] : r.not_decoded) o << "  " << type << ": " << n << " (not used)\n";
  o << "decode errors:" << (r.errors.empty() ? " none\n" : "\n");
  for (const auto& [why, x] : r.errors) o << "  " << why << ": " << x.count << ", e.g. " << x.example << "\n";
  if (r.garbage_bytes > 0) o << "  bytes outside sentences: " << r.garbage_bytes << "\n";
  o << "fix quality:";
  for (const auto& [q, n] : r.quality_histogram) o << " " << q << "=" << n;
  o << (r.quality_histogram.empty() ? " none\n" : "\n");
  o << "position: " << r.position.count << fmt(" epochs, %.1f Hz, age %.2f s\n",
                                               r.position.rate_hz(r.duration_s), r.position_age_s);
  o << "heading: " << (r.heading.count > 0 ? "available, " : "NOT available, ") << r.heading.count
    << fmt(" epochs, %.1f Hz, age %.2f s\n", r.heading.rate_hz(r.duration_s), r.heading_age_s);
  o << "verdict: " << (r.would_run ? "the controller would run on this receiver\n"
                                   : "the controller would NOT run on this receiver:\n");
  for (const std::string& p : r.problems) o << "  - " << p << "\n";
  return o.str();
}

void CanCheck::add(const can_frame& f, double t_s) {
  const DecodeResult d = decode_feedback(f);
  if (!d.ok()) {
    const char* why = d.error == DecodeError::kUnknownId ? "unknown id"
                      : d.error == DecodeError::kWrongDlc ? "wrong length"
                                                          : "bad frame type";
    ErrorExample& x = r_.errors[why];
    if (x.count++ == 0) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "id 0x%03x dlc %u", f.can_id & CAN_EFF_MASK, static_cast<unsigned>(f.can_dlc));
      x.example = buf;
    }
    return;
  }
  r_.frames[f.can_id & CAN_SFF_MASK].add(t_s);
  if (const auto* s = std::get_if<SystemState>(&*d.feedback)) {
    ++r_.system_state_frames;
    r_.last_vehicle_state = s->vehicle_state;
    r_.last_control_mode = s->control_mode;
    r_.error_bits_seen |= s->error_bits;
    r_.battery_v = s->battery_v;
  }
}

CanReport CanCheck::report(double start_s, double end_s) const {
  CanReport r = r_;
  r.duration_s = end_s - start_s;
  for (const canid_t id : {agilex::kSystemStateId, agilex::kMotionStateId}) {
    const auto it = r.frames.find(id);
    char name[48];
    std::snprintf(name, sizeof(name), "0x%03x (%s)", id, id == agilex::kSystemStateId ? "system state" : "motion state");
    if (it == r.frames.end()) {
      r.problems.push_back(std::string("no ") + name + " frames");
    } else if (std::max(it->second.max_gap_s, end_s - it->second.last_s) > safety_.chassis_timeout_s) {
      r.problems.push_back(std::string(name) + fmt(": a gap of %.2f s, more than the %.2f s timeout",
                                                   std::max(it->second.max_gap_s, end_s - it->second.last_s),
                                                   safety_.chassis_timeout_s));
    }
  }
  if (r.last_vehicle_state > 0) {
    r.problems.push_back(r.last_vehicle_state == 1 ? "the chassis reports its e-stop"
                                                   : "the chassis reports an exception");
  }
  r.feedback_ok = r.problems.empty();
  return r;
}

std::string format_can_report(const CanReport& r) {
  std::ostringstream o;
  o << fmt("observed %.1f s\nfeedback frames:\n", r.duration_s);
  for (const auto& [id, a] : r.frames) {
    char buf[96];
    std::snprintf(buf, sizeof(buf), "  0x%03x: %lld (%.1f Hz, longest gap %.3f s)\n", id,
                  static_cast<long long>(a.count), a.rate_hz(r.duration_s), a.max_gap_s);
    o << buf;
  }
  if (r.frames.empty()) o << "  none\n";
  o << "undecodable frames:" << (r.errors.empty() ? " none\n" : "\n");
  for (const auto& [why, x] : r.errors) o << "  " << why << ": " << x.count << ", e.g. " << x.example << "\n";
  if (r.system_state_frames > 0) {
    char buf[128];
    std::snprintf(buf, sizeof(buf), "system state: vehicle %d, control mode %d, battery %.1f V, error bits 0x%04x\n",
                  r.last_vehicle_state, r.last_control_mode, r.battery_v, r.error_bits_seen);
    o << buf;
  }
  o << "verdict: " << (r.feedback_ok ? "chassis feedback OK\n" : "chassis feedback NOT OK:\n");
  for (const std::string& p : r.problems) o << "  - " << p << "\n";
  return o.str();
}

void EstopCheck::add(bool pressed) {
  if (r_.samples == 0) r_.first_pressed = pressed;
  else if (pressed != r_.last_pressed) ++r_.changes;
  r_.last_pressed = pressed;
  ++r_.samples;
  r_.pressed_samples += pressed ? 1 : 0;
}

std::string format_estop_report(const EstopReport& r, const std::string& line_name) {
  std::ostringstream o;
  o << "e-stop " << line_name << ": " << (r.last_pressed ? "PRESSED" : "released") << " ("
    << r.samples << " samples, " << r.pressed_samples << " pressed, " << r.changes << " changes)\n";
  return o.str();
}

}  // namespace orchard::firmware
