#include "firmware_host/app/sim_clock_link.hpp"

#include <orchard/sim_clock_ack_t.hpp>
#include <orchard/sim_clock_t.hpp>
#include <orchard_lcm/channels.hpp>

#include <stdexcept>

#include "lcm_adapt/decode.hpp"
#include "lcm_adapt/sim_time.hpp"

namespace orchard::firmware {

std::optional<std::string> sim_clock_refusal(const std::string& url) {
  return lcm_adapt::sim_time_refusal(url);  // one rule for every process on the sim clock
}

SimClockLink::SimClockLink(const std::string& lcm_url, LockstepClock& clock,
                           std::function<int64_t()> can_frames_tx)
    : lcm_(lcm_url), clock_(clock), can_frames_tx_(std::move(can_frames_tx)) {
  if (!lcm_.good()) throw std::runtime_error("LCM: cannot open '" + lcm_url + "' for SIM_CLOCK");
}

SimClockLink::~SimClockLink() { stop(); }

void SimClockLink::start() {
  rx_ = std::thread([this] { receive_loop(); });
  tx_ = std::thread([this] { ack_loop(); });
}

void SimClockLink::stop() {
  stop_.store(true, std::memory_order_release);
  if (rx_.joinable()) rx_.join();
  if (tx_.joinable()) tx_.join();
}

void SimClockLink::receive_loop() {
  struct Handler {
    SimClockLink& self;
    void on(const lcm::ReceiveBuffer* rbuf, const std::string&) {
      const auto d = lcm_adapt::decode_sim_clock(rbuf->data, rbuf->data_size, {});
      if (!d) {
        self.bad_.fetch_add(1, std::memory_order_relaxed);
        return;
      }
      const orchard::sim_clock_t& m = *d.value;
      if (m.tick <= 0 || m.utime <= 0 || m.serial_bytes < 0 || m.can_frames < 0) return;
      self.ticks_.fetch_add(1, std::memory_order_relaxed);
      self.tick_utime_[m.tick & 1].store(m.utime, std::memory_order_release);
      self.clock_.announce({m.tick, m.utime * 1000, m.serial_bytes, m.can_frames});
    }
    static void dispatch(const lcm::ReceiveBuffer* rbuf, const std::string& ch, Handler* h) {
      h->on(rbuf, ch);
    }
  } handler{*this};
  // Raw subscription: lcm_adapt's validated decode counts a hostile packet instead of throwing.
  lcm_.subscribeFunction(channels::kSimClock, &Handler::dispatch, &handler);
  while (!stop_.load(std::memory_order_acquire)) lcm_.handleTimeout(50);
}

void SimClockLink::ack_loop() {
  while (!stop_.load(std::memory_order_acquire)) {
    const auto tick = clock_.wait_ack(0.1);
    if (!tick) continue;
    orchard::sim_clock_ack_t a{};
    a.tick = *tick;
    a.utime = tick_utime_[*tick & 1].load(std::memory_order_acquire);
    a.client = "orchard-controller";
    a.can_frames = can_frames_tx_();
    lcm_.publish(channels::kSimClockAck, &a);
  }
}

}  // namespace orchard::firmware
