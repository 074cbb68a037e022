#pragma once
/// Scripted events on the simulated time line: RTK faults, e-stop presses, chassis link loss.

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace orchard::sim {

enum class EventKind {
  kRtkFloat,         ///< receiver drops to RTK float (quality 5, decimetre noise)
  kRtkNoFix,         ///< receiver reports no fix (quality 0, empty position)
  kRtkSilence,       ///< receiver sends nothing at all
  kRtkGarbage,       ///< random bytes and torn sentences among the valid ones
  kEstop,            ///< e-stop button pressed (released when the event ends)
  kChassisLinkLoss,  ///< the chassis neither hears commands nor sends feedback
  kHeadingLoss,      ///< the dual-antenna heading is lost (no HDT; the position stays)
};

/// Names used in YAML and on the command line ("rtk_float", "rtk_no_fix", "rtk_silence",
/// "rtk_garbage", "estop", "chassis_link_loss", "heading_loss").
const char* to_string(EventKind kind);
std::optional<EventKind> event_kind_from_string(const std::string& name);

struct SimEvent {
  EventKind kind = EventKind::kRtkFloat;
  double start_s = 0.0;  ///< simulated time at which it begins [s]
  /// How long it lasts [s]; infinity = until the end of the run.
  double duration_s = std::numeric_limits<double>::infinity();
  double end_s() const { return start_s + duration_s; }
};

/// Parses "KIND@START[+DURATION]", e.g. "rtk_float@20+5" or "estop@12.5". Throws
/// std::invalid_argument with the offending text.
SimEvent parse_event(const std::string& text);

class Scenario {
 public:
  Scenario() = default;
  explicit Scenario(std::vector<SimEvent> events) : events_(std::move(events)) {}
  void add(const SimEvent& e) { events_.push_back(e); }
  /// True when an event of this kind covers time t: start <= t < start + duration.
  bool active(EventKind kind, double t_s) const;
  const std::vector<SimEvent>& events() const { return events_; }

 private:
  std::vector<SimEvent> events_;
};

}  // namespace orchard::sim
