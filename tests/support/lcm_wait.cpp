#include "tests/support/lcm_wait.hpp"

namespace orchard::test_support {

std::string lcm_url(int port) {
  return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
}

LcmListener::LcmListener(const std::string& url) : url_(url), lcm_(url) {
  thread_ = std::thread([this] {
    while (!stop_) {
      std::unique_lock<std::mutex> lock(handle_mu_);
      handle_cv_.wait(lock, [this] { return pausing_ == 0 || stop_; });
      lcm_.handleTimeout(10);
    }
  });
}

LcmListener::~LcmListener() {
  stop_ = true;
  handle_cv_.notify_all();
  thread_.join();
}

void LcmListener::count_channel(const std::string& channel) {
  Paused p(*this);
  lcm_.subscribeFunction(channel, &LcmListener::on_any_raw, this);
}

int64_t LcmListener::count(const std::string& channel) {
  std::lock_guard<std::mutex> lock(mu_);
  return counts_[channel];
}

void LcmListener::on_any_raw(const lcm::ReceiveBuffer*, const std::string& channel,
                             LcmListener* self) {
  std::lock_guard<std::mutex> lock(self->mu_);
  ++self->counts_[channel];
}

}  // namespace orchard::test_support
