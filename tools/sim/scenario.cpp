#include "tools/sim/scenario.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace orchard::sim {
namespace {

struct Name {
  EventKind kind;
  const char* text;
};
constexpr Name kNames[] = {
    {EventKind::kRtkFloat, "rtk_float"},     {EventKind::kRtkNoFix, "rtk_no_fix"},
    {EventKind::kRtkSilence, "rtk_silence"}, {EventKind::kRtkGarbage, "rtk_garbage"},
    {EventKind::kEstop, "estop"},            {EventKind::kChassisLinkLoss, "chassis_link_loss"},
    {EventKind::kHeadingLoss, "heading_loss"},
};

double parse_number(const std::string& text, const std::string& whole) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v) || v < 0.0) {
    throw std::invalid_argument("event '" + whole + "': '" + text +
                                "' is not a non-negative number of seconds");
  }
  return v;
}

}  // namespace

const char* to_string(EventKind kind) {
  for (const Name& n : kNames) {
    if (n.kind == kind) return n.text;
  }
  return "unknown";
}

std::optional<EventKind> event_kind_from_string(const std::string& name) {
  for (const Name& n : kNames) {
    if (name == n.text) return n.kind;
  }
  return std::nullopt;
}

SimEvent parse_event(const std::string& text) {
  const auto at = text.find('@');
  if (at == std::string::npos) {
    throw std::invalid_argument("event '" + text + "': expected KIND@START[+DURATION]");
  }
  const auto kind = event_kind_from_string(text.substr(0, at));
  if (!kind) {
    throw std::invalid_argument("event '" + text + "': unknown kind '" + text.substr(0, at) +
                                "' (rtk_float, rtk_no_fix, rtk_silence, rtk_garbage, estop, "
                                "chassis_link_loss, heading_loss)");
  }
  SimEvent e;
  e.kind = *kind;
  const std::string rest = text.substr(at + 1);
  const auto plus = rest.find('+');
  e.start_s = parse_number(rest.substr(0, plus), text);
  if (plus != std::string::npos) e.duration_s = parse_number(rest.substr(plus + 1), text);
  return e;
}

bool Scenario::active(EventKind kind, double t_s) const {
  for (const SimEvent& e : events_) {
    if (e.kind == kind && t_s >= e.start_s && t_s < e.end_s()) return true;
  }
  return false;
}

}  // namespace orchard::sim
