#include "lcm_adapt/reject_counters.hpp"

namespace orchard::lcm_adapt {

bool RejectCounters::count(const std::string& channel, const std::string& reason) {
  const int64_t n = ++counts_[channel];
  ++total_;
  last_ = channel + ": " + reason;
  if (last_.size() > 1024) last_.resize(1024);
  return (n - 1) % log_every_ == 0;
}

int64_t RejectCounters::on(const std::string& channel) const {
  const auto it = counts_.find(channel);
  return it == counts_.end() ? 0 : it->second;
}

}  // namespace orchard::lcm_adapt
