#include "firmware_host/app/io_threads.hpp"

#include "common/clock.hpp"

namespace orchard::firmware {

GnssReader::GnssReader(const SerialConfig& serial, const common::Datum& datum,
                       Seqlock<GnssFix>& out)
    : port_(serial), builder_(datum), out_(out) {}

void GnssReader::run(const std::atomic<bool>& stop) {
  common::SteadyClock clock;
  char buf[512];
  while (!stop.load(std::memory_order_acquire)) {
    const std::size_t n = port_.read(buf, sizeof(buf), 50);
    if (n == 0) continue;
    const int64_t now = clock.now_ns();
    parser_.feed(std::string_view(buf, n), [&](const NmeaSentence& s) {
      if (builder_.apply(s, now)) out_.write(builder_.fix());
    });
    ok_.store(parser_.counters().total_ok(), std::memory_order_relaxed);
    bad_.store(parser_.counters().total_bad(), std::memory_order_relaxed);
  }
}

ChassisReceiver::ChassisReceiver(CanTransport& can, const ChassisProtocol& protocol,
                                 Seqlock<ChassisFeedback>& out)
    : can_(can), protocol_(protocol), out_(out) {}

void ChassisReceiver::maybe_enable(int64_t now_ns) {
  const int64_t reconnects = can_.counters().reconnects;
  const bool reconnected = reconnects != seen_reconnects_ && can_.connected();
  const bool wrong_mode = fb_.system_time_ns != 0 && fb_.control_mode != 1 &&
                          fb_.vehicle_state == 0 && now_ns - last_enable_ns_ > 1'000'000'000;
  const bool first = last_enable_ns_ == 0 && can_.connected();
  if (!reconnected && !wrong_mode && !first) return;
  can_frame frames[4];
  const int n = protocol_.enable_frames(frames, 4);
  for (int i = 0; i < n; ++i) can_.try_write(frames[i]);
  last_enable_ns_ = now_ns;
  seen_reconnects_ = reconnects;
}

void ChassisReceiver::run(const std::atomic<bool>& stop) {
  common::SteadyClock clock;
  while (!stop.load(std::memory_order_acquire)) {
    const auto frame = can_.read(20);
    const int64_t now = clock.now_ns();
    if (frame && protocol_.apply(*frame, now, fb_)) {
      out_.write(fb_);
    } else if (frame) {
      out_.write(fb_);  // a rejected frame still moves the counters
    }
    maybe_enable(now);
  }
}

}  // namespace orchard::firmware
