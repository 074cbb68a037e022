#include "tools/vineyard/lcm_log_writer.hpp"

#include <lcm/lcm-cpp.hpp>
#include <orchard/gnss_fix_t.hpp>
#include <orchard/point_cloud_t.hpp>
#include <orchard/robot_pose_t.hpp>
#include <orchard_lcm/channels.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace orchard::vineyard {

struct LcmLogWriter::Impl {
  explicit Impl(const std::string& path) : log(path, "w") {}
  lcm::LogFile log;
  std::vector<uint8_t> buffer;
};

LcmLogWriter::LcmLogWriter(const std::string& path, int64_t start_utime)
    : impl_(std::make_unique<Impl>(path)), path_(path), start_utime_(start_utime) {
  if (!impl_->log.good()) throw std::runtime_error(path + ": cannot open LCM log for writing");
}
LcmLogWriter::~LcmLogWriter() = default;

int64_t LcmLogWriter::utime(double t_s) const {
  return start_utime_ + static_cast<int64_t>(std::llround(t_s * 1e6));
}

void LcmLogWriter::write(const std::string& channel, int64_t utime, const void* data, int size) {
  lcm::LogEvent ev{};
  ev.eventnum = events_;
  ev.timestamp = utime;
  ev.channel = channel;
  ev.datalen = size;
  ev.data = const_cast<void*>(data);
  if (impl_->log.writeEvent(&ev) != 0) throw std::runtime_error(path_ + ": write failed");
  ++events_;
}

template <class Msg>
static void encode(const Msg& msg, std::vector<uint8_t>& buf) {
  buf.resize(static_cast<std::size_t>(msg.getEncodedSize()));
  msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
}

void LcmLogWriter::write_scan(const Scan& scan, const std::string& sensor_name, bool organised) {
  orchard::point_cloud_t m;
  m.utime = utime(scan.t_start_s);
  m.scan_id = scan.index;
  m.sensor = sensor_name;
  m.rows = scan.rows;
  m.cols = organised ? scan.cols : 0;
  const std::size_t n = organised ? scan.size() : scan.returns();
  m.num_points = static_cast<int32_t>(n);
  for (auto* v : {&m.x, &m.y, &m.z, &m.intensity, &m.time_offset_s}) v->reserve(n);
  m.ring.reserve(n);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!organised && scan.range_m[i] <= 0.0f) continue;
    m.x.push_back(scan.xyz[3 * i]);
    m.y.push_back(scan.xyz[3 * i + 1]);
    m.z.push_back(scan.xyz[3 * i + 2]);
    m.intensity.push_back(scan.intensity[i]);
    m.time_offset_s.push_back(scan.time_s[i]);
    m.ring.push_back(static_cast<int16_t>(i / static_cast<std::size_t>(scan.cols)));
  }
  m.pose_valid = true;
  const Eigen::Vector3d t = scan.T_map_sensor_start.translation();
  const Eigen::Quaterniond q(scan.T_map_sensor_start.linear());
  for (int i = 0; i < 3; ++i) m.pose_xyz_m[i] = t[i];
  m.pose_quat_wxyz[0] = q.w();
  m.pose_quat_wxyz[1] = q.x();
  m.pose_quat_wxyz[2] = q.y();
  m.pose_quat_wxyz[3] = q.z();
  encode(m, impl_->buffer);
  write(channels::kLidarPoints, utime(scan.t_end_s), impl_->buffer.data(),
        static_cast<int>(impl_->buffer.size()));
}

void LcmLogWriter::write_gnss(const GnssFix& f) {
  orchard::gnss_fix_t m{};
  m.utime = utime(f.t_s);
  m.gnss_utime = m.utime;
  m.latitude_deg = f.geodetic.latitude_deg;
  m.longitude_deg = f.geodetic.longitude_deg;
  m.height_m = f.geodetic.height_m;
  m.east_m = f.p_map_m.x();
  m.north_m = f.p_map_m.y();
  m.up_m = f.p_map_m.z();
  m.fix_quality = static_cast<int8_t>(f.fix_quality);
  m.satellites = static_cast<int16_t>(f.satellites);
  m.hdop = static_cast<float>(f.hdop);
  m.age_of_corrections_s = 1.0f;
  m.gst_valid = true;
  m.std_east_m = static_cast<float>(f.std_east_m);
  m.std_north_m = static_cast<float>(f.std_north_m);
  m.std_up_m = static_cast<float>(f.std_up_m);
  m.heading_valid = true;
  m.heading_true_deg = f.heading_true_deg;
  m.yaw_enu_rad = f.yaw_enu_rad;
  m.velocity_valid = true;
  m.speed_mps = f.speed_mps;
  m.course_true_deg = f.course_true_deg;
  m.height_source = orchard::gnss_fix_t::HEIGHT_ELLIPSOIDAL;
  encode(m, impl_->buffer);
  write(channels::kGnssFix, m.utime, impl_->buffer.data(), static_cast<int>(impl_->buffer.size()));
}

void LcmLogWriter::write_truth(const TrajectorySample& s) {
  orchard::robot_pose_t m{};
  m.utime = utime(s.t_s);
  m.x_m = s.p_map_m.x();
  m.y_m = s.p_map_m.y();
  m.z_m = s.p_map_m.z();
  m.yaw_rad = s.yaw_rad;
  m.v_mps = s.v_mps;
  m.omega_radps = s.omega_radps;
  m.source = orchard::robot_pose_t::SOURCE_SIM_TRUTH;
  encode(m, impl_->buffer);
  write(channels::kSimTruth, m.utime, impl_->buffer.data(), static_cast<int>(impl_->buffer.size()));
}

}  // namespace orchard::vineyard
