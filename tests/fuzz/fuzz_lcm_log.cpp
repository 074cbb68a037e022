// An LCM event log: the in-memory parser and the streaming reader must agree, event for
// event and error for error (the same property the unit test checks on random damage).
#include "lcm_log/event_log.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orchard::lcm_log;
  const EventLogLimits limits{.max_data_bytes = 1u << 20, .resync = size % 2 == 0};
  const EventLog whole = parse_event_log(std::vector<uint8_t>(data, data + size), limits);
  EventLogReader reader(orchard::fuzz::write_scratch("run.lcm", orchard::fuzz::as_text(data, size)),
                        limits);
  std::size_t i = 0;
  while (const auto ev = reader.next()) {
    if (i >= whole.events.size()) __builtin_trap();
    const EventView& w = whole.events[i++];
    if (ev->offset_bytes != w.offset_bytes || ev->channel != w.channel ||
        ev->data.size() != w.data.size() || ev->timestamp_us != w.timestamp_us) {
      __builtin_trap();
    }
  }
  if (i != whole.events.size() || reader.errors().size() != whole.errors.size() ||
      reader.truncated() != whole.truncated || reader.bytes_skipped() != whole.bytes_skipped) {
    __builtin_trap();
  }
  return 0;
}
