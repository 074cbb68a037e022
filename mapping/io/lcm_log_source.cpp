#include "mapping/io/lcm_log_source.hpp"

#include <algorithm>
#include <stdexcept>

#include "lcm_adapt/decode.hpp"
#include "lcm_log/event_log.hpp"
#include "mapping/io/lcm_convert.hpp"

namespace orchard::mapping::io {

LcmLogSource::LcmLogSource(const std::string& path, LcmLogConfig cfg)
    : path_(path), cfg_(std::move(cfg)) {
  log_ = std::make_unique<lcm_log::EventLogReader>(path);
}

LcmLogSource::~LcmLogSource() = default;

std::optional<LidarFrame> LcmLogSource::next() {
  while (!ended_) {
    const std::optional<lcm_log::EventView> ev = log_->next();
    for (; errors_reported_ < log_->errors().size(); ++errors_reported_) {
      warn(path_ + ": " + log_->errors()[errors_reported_].message);
      ++stats_.skipped["log_damage"];
    }
    if (!ev) {
      ended_ = true;
      if (rejects_.total() > 0) warn(path_ + ": " + rejects_summary());
      const auto it = channels_.find(cfg_.lidar_channel);
      if (it == channels_.end()) {
        std::string seen;
        for (const auto& [name, n] : channels_) {
          seen += (seen.empty() ? "" : ", ") + name + " (" + std::to_string(n) + ")";
        }
        throw std::runtime_error(path_ + ": the log has no " + cfg_.lidar_channel +
                                 " messages (channels: " + (seen.empty() ? "none" : seen) + ")");
      }
      return std::nullopt;
    }
    const std::string channel(ev->channel);
    ++channels_[channel];
    const std::string where = path_ + ": event " + std::to_string(ev->event_number) + " at byte " +
                              std::to_string(ev->offset_bytes) + " on " + channel;
    // A message that does not decode (lcm_adapt's validated decode: sizes against the limits
    // before any allocation, then finiteness) is counted on its channel and skipped.
    const auto rejected = [&](const std::string& error) {
      if (rejects_.count(channel, error)) warn(where + ": " + error + "; skipped");
    };
    const lcm_adapt::Limits limits;
    if (channel == cfg_.gnss_channel) {
      const auto fix = lcm_adapt::decode_gnss_fix(ev->data.data(), ev->data.size(), limits);
      if (!fix) {
        rejected(fix.error);
        continue;
      }
      gnss_.push_back(to_gnss(*fix.value));
      ++stats_.gnss_fixes;
      if (!datum_) datum_ = datum_of_fix(*fix.value);
    } else if (channel == cfg_.truth_channel) {
      const auto p = lcm_adapt::decode_robot_pose(ev->data.data(), ev->data.size(), limits);
      if (!p) {
        rejected(p.error);
        continue;
      }
      truth_.push_back({p.value->utime, p.value->x_m, p.value->y_m, p.value->z_m, p.value->yaw_rad});
    } else if (channel == cfg_.lidar_channel) {
      const auto msg = lcm_adapt::decode_point_cloud(ev->data.data(), ev->data.size(), limits);
      if (!msg) {
        rejected(msg.error);
        ++stats_.frames_skipped;
        ++stats_.skipped["decode_error"];
        continue;
      }
      LidarFrame f;
      try {
        f = to_frame(*msg.value);
      } catch (const std::invalid_argument& e) {
        skip("malformed_message", where + ": " + e.what());
        continue;
      }
      if (f.empty()) {
        skip("empty_scan", where + ": no points");
        continue;
      }
      ++stats_.frames;
      return f;
    }
  }
  return std::nullopt;
}

double LcmLogSource::progress() const {
  if (ended_) return 1.0;
  if (log_->file_bytes() == 0) return 0.0;
  return std::min(1.0, static_cast<double>(log_->position_bytes()) /
                           static_cast<double>(log_->file_bytes()));
}

std::string LcmLogSource::describe() const { return "LCM log " + path_; }

std::string LcmLogSource::rejects_summary() const {
  std::string s = std::to_string(rejects_.total()) + " message(s) did not decode and were skipped:";
  for (const auto& [channel, n] : rejects_.by_channel()) s += " " + channel + " " + std::to_string(n);
  return s + " (last: " + rejects_.last() + ")";
}

}  // namespace orchard::mapping::io
