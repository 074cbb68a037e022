// NMEA 0183 from a receiver: the byte-stream framer, every sentence through the line parser,
// and the decoded sentences into a GNSS fix as the controller's reader does.
#include "firmware_host/drivers/gnss_fix.hpp"
#include "firmware_host/drivers/nmea_parser.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace orchard::firmware;
  const std::string_view bytes = orchard::fuzz::as_text(data, size);
  NmeaStreamParser stream;
  GnssFixBuilder fix;
  std::size_t sentences = 0;
  int64_t now_ns = 0;
  stream.feed(bytes, [&](const NmeaSentence& s) {
    ++sentences;
    (void)type_of(s);
    fix.apply(s, now_ns += 50'000'000);
  });
  std::size_t start = 0;
  while (start < bytes.size()) {  // each line on its own, as a log replay would
    std::size_t end = bytes.find('\n', start);
    if (end == std::string_view::npos) end = bytes.size();
    (void)parse_nmea_line(bytes.substr(start, end - start));
    start = end + 1;
  }
  if (stream.counters().total_ok() < 0 || sentences > size) __builtin_trap();
  return 0;
}
