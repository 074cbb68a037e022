#include "firmware_host/app/io_threads.hpp"


namespace orchard::firmware {

GnssReader::GnssReader(const SerialConfig& serial, const common::Datum& datum,
                       Seqlock<GnssFix>& out, LoopClock* clock,
                       std::optional<double> site_geoid_separation_m)
    : port_(serial), builder_(datum, site_geoid_separation_m), out_(out),
      clock_(clock != nullptr ? *clock : monotonic_) {}

void GnssReader::run(const std::atomic<bool>& stop) {
  char buf[512];
  int64_t bytes_read = 0;
  while (!stop.load(std::memory_order_acquire)) {
    const std::size_t n = port_.read(buf, sizeof(buf), 50);
    if (n == 0) continue;
    bytes_read += static_cast<int64_t>(n);
    const int64_t now = clock_.receipt_ns(InputStream::kSerial, bytes_read);
    parser_.feed(std::string_view(buf, n), [&](const NmeaSentence& s) {
      if (builder_.apply(s, now)) out_.write(builder_.fix());
    });
    clock_.consumed(InputStream::kSerial, bytes_read);
    ok_.store(parser_.counters().total_ok(), std::memory_order_relaxed);
    bad_.store(parser_.counters().total_bad(), std::memory_order_relaxed);
  }
}

ChassisReceiver::ChassisReceiver(CanTransport& can, const ChassisProtocol& protocol,
                                 Seqlock<ChassisFeedback>& out, LoopClock* clock)
    : can_(can), protocol_(protocol), out_(out), clock_(clock != nullptr ? *clock : monotonic_) {}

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
  int64_t frames_read = 0;
  while (!stop.load(std::memory_order_acquire)) {
    const auto frame = can_.read(20);
    if (frame) ++frames_read;
    const int64_t now = frame ? clock_.receipt_ns(InputStream::kCan, frames_read) : clock_.now_ns();
    if (frame && protocol_.apply(*frame, now, fb_)) {
      out_.write(fb_);
    } else if (frame) {
      out_.write(fb_);  // a rejected frame still moves the counters
    }
    maybe_enable(now);
    if (frame) clock_.consumed(InputStream::kCan, frames_read);
  }
}

}  // namespace orchard::firmware
