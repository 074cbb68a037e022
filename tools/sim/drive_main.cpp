// orchard-sim-drive: publishes a path (built-in comb/smooth two rows, or a planner CSV) on
// PATH, starts the controller with CONTROL_REQUEST and waits until it stops following.
// With orchard-sim, orchard-controller and lcm-logger it makes the cross-process Table 2 run.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>
#include <orchard/control_request_t.hpp>
#include <orchard/controller_status_t.hpp>
#include <orchard/path_t.hpp>
#include <orchard_lcm/channels.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <optional>

#include "common/logging.hpp"
#include "tools/eval/path_csv.hpp"
#include "tools/sim/test_paths.hpp"

namespace {

using Status = orchard::controller_status_t;

orchard::path_t to_msg(const orchard::common::Path& p, int64_t id) {
  orchard::path_t m{};
  m.path_id = id;
  m.frame = "map";
  m.num_samples = static_cast<int32_t>(p.size());
  for (const auto& s : p.samples()) {
    m.x_m.push_back(s.x_m);
    m.y_m.push_back(s.y_m);
    m.yaw_rad.push_back(s.yaw_rad);
    m.curvature_radpm.push_back(s.curvature_radpm);
    m.speed_mps.push_back(s.speed_mps);
    m.s_m.push_back(s.s_m);
    m.segment_kind.push_back(static_cast<int8_t>(s.kind));
  }
  return m;
}

struct StatusWatch {
  std::optional<Status> last;
  void on(const lcm::ReceiveBuffer*, const std::string&, const Status* s) { last = *s; }
};

// Handles LCM until pred(status) or the timeout [s]; false on timeout.
template <class Pred>
bool wait_for(lcm::LCM& lcm, StatusWatch& w, double timeout_s, Pred pred) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    lcm.handleTimeout(20);
    if (w.last && pred(*w.last)) return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"orchard-sim-drive: send a path to orchard-controller, start it, wait for the end"};
  std::string path_arg = "smooth", lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  orchard::sim::TwoRowConfig rows;
  int64_t path_id = 1;
  double timeout_s = 300.0;
  app.add_option("--path", path_arg, "comb | smooth | a path CSV file (s,x,y,yaw,kappa,v,segment)");
  app.add_option("--row-length", rows.row_length_m, "built-in paths: row length [m]");
  app.add_option("--row-spacing", rows.row_spacing_m, "built-in paths: row spacing [m]");
  app.add_option("--speed", rows.speed_mps, "built-in paths: speed [m/s]");
  app.add_option("--path-id", path_id, "path_id of the PATH message");
  app.add_option("--timeout", timeout_s, "give up after this long [s]");
  app.add_option("--lcm-url", lcm_url, "LCM URL");
  CLI11_PARSE(app, argc, argv);
  orchard::common::setup_logging("orchard-sim-drive", "info");
  try {
    const orchard::common::Path path = path_arg == "comb"     ? orchard::sim::make_comb_path(rows)
                                       : path_arg == "smooth" ? orchard::sim::make_smooth_path(rows)
                                                              : orchard::eval::read_path_csv(path_arg);
    lcm::LCM lcm(lcm_url);
    if (!lcm.good()) throw std::runtime_error("LCM init failed for " + lcm_url);
    StatusWatch watch;
    lcm.subscribe(orchard::channels::kControllerStatus, &StatusWatch::on, &watch);
    spdlog::info("waiting for the controller (IDLE, GNSS and chassis flowing)");
    if (!wait_for(lcm, watch, 30.0, [](const Status& s) {
          return s.state == Status::STATE_IDLE && s.gnss_sentences_ok > 20 && s.can_frames_rx > 20;
        })) {
      throw std::runtime_error("no ready CONTROLLER_STATUS within 30 s");
    }
    const orchard::path_t msg = to_msg(path, path_id);
    lcm.publish(orchard::channels::kPath, &msg);
    wait_for(lcm, watch, 0.3, [](const Status&) { return false; });
    orchard::control_request_t req{};
    req.command = orchard::control_request_t::CMD_START;
    req.path_id = path_id;
    lcm.publish(orchard::channels::kControlRequest, &req);
    spdlog::info("path {} ({:.1f} m, {} samples) sent; START", path_id, path.length_m(), path.size());
    if (!wait_for(lcm, watch, 5.0, [](const Status& s) { return s.state == Status::STATE_FOLLOWING; })) {
      throw std::runtime_error("the controller did not start following");
    }
    if (!wait_for(lcm, watch, timeout_s, [](const Status& s) { return s.state != Status::STATE_FOLLOWING; })) {
      throw std::runtime_error("still following after the timeout");
    }
    spdlog::info("controller state {} {}", static_cast<int>(watch.last->state), watch.last->fault_text);
    return watch.last->state == Status::STATE_FINISHED ? 0 : 3;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
