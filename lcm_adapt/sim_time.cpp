#include "lcm_adapt/sim_time.hpp"

#include "lcm_adapt/decode.hpp"

#include <orchard_lcm/channels.hpp>

#include <chrono>
#include <stdexcept>

namespace orchard::lcm_adapt {

std::optional<std::string> sim_time_refusal(const std::string& url) {
  if (url.rfind("memq://", 0) == 0) return std::nullopt;
  if (url.rfind("udpm://", 0) != 0) {
    return "the simulated clock needs a udpm:// URL with ttl=0 or memq:// (got '" + url + "')";
  }
  const auto q = url.find('?');
  const std::string opts = q == std::string::npos ? "" : url.substr(q + 1);
  std::size_t pos = 0;
  while (pos <= opts.size()) {
    const auto amp = opts.find('&', pos);
    const std::string kv = opts.substr(pos, amp == std::string::npos ? std::string::npos : amp - pos);
    if (kv == "ttl=0") return std::nullopt;
    if (amp == std::string::npos) break;
    pos = amp + 1;
  }
  return "the simulated clock is for simulation on one host: '" + url +
         "' may leave it (add ttl=0); the robot always runs on the real clock";
}

void SimTime::follow(lcm::LCM& lcm, const std::string& lcm_url) {
  if (auto why = sim_time_refusal(lcm_url)) throw std::invalid_argument(*why);
  following_ = true;
  struct Handler {
    static void on(const lcm::ReceiveBuffer* rb, const std::string&, SimTime* self) {
      const auto m = decode_sim_clock(rb->data, rb->data_size, Limits{});
      if (m) self->on_tick(*m.value);  // a malformed tick moves nothing
    }
  };
  lcm.subscribeFunction(channels::kSimClock, &Handler::on, this);
}

void SimTime::on_tick(const orchard::sim_clock_t& t) {
  if (t.utime <= 0 || t.utime < utime_us_) return;
  utime_us_ = t.utime;
  ++ticks_;
}

int64_t SimTime::utime_us() const {
  if (following_) return utime_us_;
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace orchard::lcm_adapt
