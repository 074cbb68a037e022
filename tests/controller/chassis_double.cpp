#include "tests/controller/chassis_double.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "common/angles.hpp"
#include "common/clock.hpp"
#include "firmware_host/drivers/agilex_protocol.hpp"

namespace orchard::testing {
namespace {

std::string with_checksum(const std::string& body) {
  uint8_t sum = 0;
  for (const char c : body) sum ^= static_cast<uint8_t>(c);
  char hex[8];
  std::snprintf(hex, sizeof(hex), "*%02X\r\n", sum);
  return "$" + body + hex;
}

std::string ddmm(double deg, bool lat) {
  const double a = std::abs(deg);
  const int d = static_cast<int>(a);
  char buf[32];
  std::snprintf(buf, sizeof(buf), lat ? "%02d%011.8f,%c" : "%03d%011.8f,%c", d, (a - d) * 60.0,
                lat ? (deg >= 0 ? 'N' : 'S') : (deg >= 0 ? 'E' : 'W'));
  return buf;
}

}  // namespace

World::World(const WorldConfig& config) : cfg_(config), enu_(config.datum), pose_(config.start) {
  char name[128];
  if (::openpty(&master_, &slave_, name, nullptr, nullptr) != 0) throw std::runtime_error("openpty");
  slave_name_ = name;
  // Never block the feeder when nobody reads the slave yet (the kernel buffer fills).
  ::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
  termios tio{};
  ::tcgetattr(slave_, &tio);
  ::cfmakeraw(&tio);
  ::tcsetattr(slave_, TCSANOW, &tio);
  ::unlink(cfg_.bus_path.c_str());
  listener_ = ::socket(AF_UNIX, SOCK_SEQPACKET, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, cfg_.bus_path.c_str(), sizeof(addr.sun_path) - 1);
  if (::bind(listener_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
      ::listen(listener_, 2) != 0) {
    throw std::runtime_error("bus listen at " + cfg_.bus_path);
  }
  bus_ = std::thread([this] { bus_loop(); });
  gnss_ = std::thread([this] { gnss_loop(); });
}

World::~World() {
  stop_ = true;
  bus_.join();
  gnss_.join();
  ::close(listener_);
  ::unlink(cfg_.bus_path.c_str());
  ::close(master_);
  ::close(slave_);
}

common::Se2 World::pose() const {
  std::lock_guard<std::mutex> lock(mu_);
  return pose_;
}
double World::speed_mps() const {
  std::lock_guard<std::mutex> lock(mu_);
  return v_;
}
double World::last_cmd_v() const {
  std::lock_guard<std::mutex> lock(mu_);
  return cmd_v_;
}

void World::bus_loop() {
  int conn = -1;
  common::SteadyClock clock;
  int64_t last_ns = clock.now_ns(), last_fb_ns = 0;
  uint8_t counter = 0;
  while (!stop_) {
    if (conn < 0) {
      pollfd p{listener_, POLLIN, 0};
      if (::poll(&p, 1, 10) > 0) conn = ::accept(listener_, nullptr, nullptr);
    } else {
      pollfd p{conn, POLLIN, 0};
      ::poll(&p, 1, 5);
    }
    can_frame f{};
    while (conn >= 0 && ::recv(conn, &f, sizeof(f), MSG_DONTWAIT) == sizeof(f)) {
      if (auto m = firmware::decode_motion_command(f)) {
        std::lock_guard<std::mutex> lock(mu_);
        cmd_v_ = m->linear_mps;
        cmd_omega_ = m->angular_radps;
        ++commands_;
      } else if (auto mode = firmware::decode_control_mode(f)) {
        can_mode_ = mode->mode == firmware::agilex::kControlModeCan;
      }
    }
    const int64_t now = clock.now_ns();
    const double dt = static_cast<double>(now - last_ns) * 1e-9;
    last_ns = now;
    {
      // First-order response to the command; the e-stop cuts the drive at once.
      std::lock_guard<std::mutex> lock(mu_);
      const double a = std::min(1.0, dt / cfg_.lag_s);
      const double tv = estop ? 0.0 : cmd_v_, tw = estop ? 0.0 : cmd_omega_;
      v_ += a * (tv - v_);
      omega_ += a * (tw - omega_);
      const double yaw_mid = pose_.yaw_rad + 0.5 * omega_ * dt;
      pose_.x_m += v_ * dt * std::cos(yaw_mid);
      pose_.y_m += v_ * dt * std::sin(yaw_mid);
      pose_.yaw_rad = common::wrap_angle(pose_.yaw_rad + omega_ * dt);
    }
    if (conn >= 0 && !feedback_cut && now - last_fb_ns >= 20'000'000) {
      last_fb_ns = now;
      firmware::SystemState s;
      s.vehicle_state = estop ? 1 : 0;
      s.control_mode = can_mode_ ? 1 : 0;
      s.battery_v = 26.4;
      s.counter = counter++;
      const can_frame sf = firmware::encode_system_state(s);
      firmware::MotionState ms;
      {
        std::lock_guard<std::mutex> lock(mu_);
        ms.linear_mps = v_;
        ms.angular_radps = omega_;
      }
      const can_frame mf = firmware::encode_motion_state(ms);
      if (::send(conn, &sf, sizeof(sf), MSG_NOSIGNAL) < 0 ||
          ::send(conn, &mf, sizeof(mf), MSG_NOSIGNAL) < 0) {
        ::close(conn);
        conn = -1;
      }
    }
  }
  if (conn >= 0) ::close(conn);
}

void World::gnss_loop() {
  // 20 Hz GGA + HDT + RMC, as a dual-antenna RTK receiver configured for control would send.
  int epoch = 0;
  while (!stop_) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (gnss_cut) continue;
    const common::Se2 T = pose();
    const double v = speed_mps();
    const common::Se2 ant = T * common::Se2{cfg_.antenna_x_m, 0.0, 0.0};
    const common::Geodetic g = enu_.to_geodetic(Eigen::Vector3d(ant.x_m, ant.y_m, 0.0));
    const double tod = 36000.0 + epoch++ * 0.05;
    char hms[16];
    std::snprintf(hms, sizeof(hms), "%02d%02d%05.2f", static_cast<int>(tod / 3600),
                  static_cast<int>(std::fmod(tod, 3600) / 60), std::fmod(tod, 60.0));
    char tail[96];
    std::snprintf(tail, sizeof(tail), ",4,16,0.6,%.3f,M,0.000,M,1.0,0001", g.height_m);
    std::string out = with_checksum("GNGGA," + std::string(hms) + "," + ddmm(g.latitude_deg, true) +
                                    "," + ddmm(g.longitude_deg, false) + tail);
    char hdt[32];
    std::snprintf(hdt, sizeof(hdt), "GNHDT,%.3f,T", common::enu_yaw_to_heading_deg(T.yaw_rad));
    out += with_checksum(hdt);
    char rmc[160];
    std::snprintf(rmc, sizeof(rmc), "GNRMC,%s,A,%s,%s,%.3f,%.2f,121226,,,R", hms,
                  ddmm(g.latitude_deg, true).c_str(), ddmm(g.longitude_deg, false).c_str(),
                  std::abs(v) / (1852.0 / 3600.0), common::enu_yaw_to_heading_deg(T.yaw_rad));
    out += with_checksum(rmc);
    if (::write(master_, out.data(), out.size()) < 0) continue;
  }
}

}  // namespace orchard::testing
