#pragma once
/// Adapter: LCM event log -> RunLog (decodes the orchard message set by channel name), and the
/// check of which channels a replay task needs.

#include <string>
#include <vector>

#include "lcm_log/event_log.hpp"
#include "tools/replay/run_log.hpp"

namespace orchard::replay {

// The log reader is the project's one (orchard::lcm_log); replay code names it unqualified.
using lcm_log::append_event;
using lcm_log::EventLog;
using lcm_log::EventView;
using lcm_log::LogError;
using lcm_log::parse_event_log;
using lcm_log::read_event_log;

/// What the user asks the replay to do; each task needs its own channels.
enum class Task { kScore, kIdentify, kTune };

/// Channels `task` cannot do without (alternatives joined by '|', e.g. "SIM_TRUTH|GNSS_FIX").
std::vector<std::string> required_channels(Task task);

/// The required entries of `task` that the log lacks (empty: all there).
std::vector<std::string> missing_channels(const RunLog& run, Task task);

/// Decodes every event of the known channels; undecodable messages are counted in
/// run.decode_errors with their byte offset and skipped.
RunLog decode_run(const EventLog& log);

}  // namespace orchard::replay
