#include "mapping/io/lcm_log_source.hpp"

#include <lcm/lcm-cpp.hpp>

#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "mapping/io/lcm_convert.hpp"

namespace orchard::mapping::io {

LcmLogSource::LcmLogSource(const std::string& path, LcmLogConfig cfg)
    : path_(path), cfg_(std::move(cfg)) {
  if (!std::filesystem::is_regular_file(path)) {
    throw std::runtime_error(path + ": no such LCM log file");
  }
  log_ = std::make_unique<lcm::LogFile>(path, "r");
  if (!log_->good()) throw std::runtime_error(path + ": cannot open as an LCM log");
  std::error_code ec;
  file_bytes_ = static_cast<std::int64_t>(std::filesystem::file_size(path, ec));
}

LcmLogSource::~LcmLogSource() = default;

std::optional<LidarFrame> LcmLogSource::next() {
  while (!ended_) {
    const lcm::LogEvent* ev = log_->readNextEvent();
    if (ev == nullptr) {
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
    ++channels_[ev->channel];
    const std::string where = path_ + ": event " + std::to_string(ev->eventnum) + " on " +
                              ev->channel;
    if (ev->channel == cfg_.gnss_channel) {
      orchard::gnss_fix_t fix;
      if (fix.decode(ev->data, 0, ev->datalen) < 0) {
        warn(where + ": does not decode as gnss_fix_t; skipped");
        continue;
      }
      gnss_.push_back(to_gnss(fix));
      ++stats_.gnss_fixes;
    } else if (ev->channel == cfg_.truth_channel) {
      orchard::robot_pose_t p;
      if (p.decode(ev->data, 0, ev->datalen) < 0) continue;
      truth_.push_back({p.utime, p.x_m, p.y_m, p.z_m, p.yaw_rad});
    } else if (ev->channel == cfg_.lidar_channel) {
      orchard::point_cloud_t msg;
      if (msg.decode(ev->data, 0, ev->datalen) < 0) {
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
  if (file_bytes_ <= 0) return 0.0;
  const long pos = std::ftell(log_->getFilePtr());
  return pos < 0 ? 0.0 : std::min(1.0, static_cast<double>(pos) / static_cast<double>(file_bytes_));
}

std::string LcmLogSource::describe() const { return "LCM log " + path_; }

}  // namespace orchard::mapping::io
