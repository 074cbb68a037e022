#pragma once
/// Per-channel counts of messages that failed validation, for the subscriber's status message
/// (controller_status_t, planner_status_t, mapper_status_t carry the same reject block), and a
/// log throttle: the first rejection on a channel and then one in every `log_every` are logged.

#include <cstdint>
#include <map>
#include <string>

namespace orchard::lcm_adapt {

class RejectCounters {
 public:
  explicit RejectCounters(int64_t log_every = 100) : log_every_(log_every < 1 ? 1 : log_every) {}

  /// Counts one rejection; true when this one should be logged.
  bool count(const std::string& channel, const std::string& reason);
  int64_t on(const std::string& channel) const;
  int64_t total() const { return total_; }
  /// "CHANNEL: reason" of the latest rejection ("" before the first).
  const std::string& last() const { return last_; }
  const std::map<std::string, int64_t>& by_channel() const { return counts_; }

  /// Fills num_reject_channels, reject_channel, reject_count and last_reject of a status message.
  template <class Status>
  void fill(Status& s) const {
    s.num_reject_channels = static_cast<int32_t>(counts_.size());
    s.reject_channel.clear();
    s.reject_count.clear();
    for (const auto& [channel, n] : counts_) {
      s.reject_channel.push_back(channel);
      s.reject_count.push_back(n);
    }
    s.last_reject = last_;
  }

 private:
  int64_t log_every_;
  std::map<std::string, int64_t> counts_;
  int64_t total_ = 0;
  std::string last_;
};

}  // namespace orchard::lcm_adapt
