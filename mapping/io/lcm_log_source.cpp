#include "mapping/io/lcm_log_source.hpp"

#include <algorithm>
#include <stdexcept>

#include "lcm_log/event_log.hpp"
#include "mapping/io/lcm_convert.hpp"

namespace orchard::mapping::io {

LcmLogSource::LcmLogSource(const std::string& path, LcmLogConfig cfg)
    : path_(path), cfg_(std::move(cfg)) {
  log_ = std::make_unique<lcm_log::EventLogReader>(path);
}

namespace {

/// lcm-gen's decode returns < 0 on a short buffer and throws (length_error, bad_alloc) on a
/// hostile array size: both mean the message does not decode.
template <class Msg>
bool decode(const lcm_log::EventView& ev, Msg& m) {
  try {
    return m.decode(ev.data.data(), 0, static_cast<int>(ev.data.size())) >= 0;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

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
    if (channel == cfg_.gnss_channel) {
      orchard::gnss_fix_t fix;
      if (!decode(*ev, fix)) {
        warn(where + ": does not decode as gnss_fix_t; skipped");
        continue;
      }
      gnss_.push_back(to_gnss(fix));
      ++stats_.gnss_fixes;
      if (!datum_) datum_ = datum_of_fix(fix);
    } else if (channel == cfg_.truth_channel) {
      orchard::robot_pose_t p;
      if (!decode(*ev, p)) continue;
      truth_.push_back({p.utime, p.x_m, p.y_m, p.z_m, p.yaw_rad});
    } else if (channel == cfg_.lidar_channel) {
      orchard::point_cloud_t msg;
      if (!decode(*ev, msg)) {
        skip("decode_error", where + ": does not decode as point_cloud_t; skipped");
        continue;
      }
      LidarFrame f;
      try {
        f = to_frame(msg);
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

}  // namespace orchard::mapping::io
