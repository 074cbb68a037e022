// orchard-sim-drive: publishes a path (built-in comb/smooth two rows, or a planner CSV) as
// PATH_CHUNKs (re-sending what PATH_REQUEST asks for), starts the controller with
// CONTROL_REQUEST, sends heartbeats while it follows and waits until it stops following.
// With orchard-sim, orchard-controller and lcm-logger it makes the cross-process Table 2 run.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>
#include <orchard/control_request_t.hpp>
#include <orchard/controller_status_t.hpp>
#include <orchard_lcm/channels.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <memory>
#include <optional>

#include "common/logging.hpp"
#include "lcm_adapt/decode.hpp"
#include "lcm_adapt/path_sender.hpp"
#include "lcm_adapt/signing.hpp"
#include "common/path_csv.hpp"
#include "tools/sim/test_paths.hpp"

namespace {

using Status = orchard::controller_status_t;

// CONTROLLER_STATUS (validated) and PATH_REQUEST (answered from the sender's chunks).
struct StatusWatch {
  orchard::lcm_adapt::PathSender* sender = nullptr;
  std::optional<Status> last;
  int64_t refused = 0;
  void on(const lcm::ReceiveBuffer* rb, const std::string&) {
    auto s = orchard::lcm_adapt::decode_controller_status(rb->data, rb->data_size, {});
    if (s) last = std::move(*s.value);
    else ++refused;
  }
  void on_request(const lcm::ReceiveBuffer* rb, const std::string&) {
    if (sender == nullptr) return;
    const auto n = sender->on_request(rb->data, rb->data_size, {});
    if (!n) ++refused;
    else if (*n.value > 0) spdlog::info("PATH_REQUEST: re-sent {} chunks", *n.value);
  }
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
  std::string key_file = orchard::lcm_adapt::kDefaultKeyFile;
  bool insecure = false;
  app.add_option("--key", key_file, "signing key file, mode 0600 (lcm_adapt/signing.hpp)");
  app.add_flag("--insecure", insecure, "send unsigned (for an --insecure controller only)");
  CLI11_PARSE(app, argc, argv);
  orchard::common::setup_logging("orchard-sim-drive", "info");
  try {
    const orchard::common::Path path = path_arg == "comb"     ? orchard::sim::make_comb_path(rows)
                                       : path_arg == "smooth" ? orchard::sim::make_smooth_path(rows)
                                                              : orchard::common::read_path_csv(path_arg);
    lcm::LCM lcm(lcm_url);
    if (!lcm.good()) throw std::runtime_error("LCM init failed for " + lcm_url);
    std::unique_ptr<orchard::lcm_adapt::Signer> signer;
    if (!insecure) {
      const orchard::lcm_adapt::KeyLoad key = orchard::lcm_adapt::load_key_file(key_file);
      if (!key.ok()) throw std::runtime_error(key.error + " (or --insecure)");
      signer = std::make_unique<orchard::lcm_adapt::Signer>(*key.key, orchard::lcm_adapt::kLinkDriveTool);
    }
    orchard::lcm_adapt::PathSender sender(lcm, {}, signer.get());
    StatusWatch watch;
    watch.sender = &sender;
    lcm.subscribe(orchard::channels::kControllerStatus, &StatusWatch::on, &watch);
    lcm.subscribe(orchard::channels::kPathRequest, &StatusWatch::on_request, &watch);
    spdlog::info("waiting for the controller (IDLE, GNSS and chassis flowing)");
    if (!wait_for(lcm, watch, 30.0, [](const Status& s) {
          return s.state == Status::STATE_IDLE && s.gnss_sentences_ok > 20 && s.can_frames_rx > 20;
        })) {
      throw std::runtime_error("no ready CONTROLLER_STATUS within 30 s");
    }
    sender.send(path, path_id, 0);
    spdlog::info("path {} ({:.1f} m, {} samples) sent as {} chunks ({} bytes)", path_id,
                 path.length_m(), path.size(), sender.chunk_count(), sender.bytes());
    if (!wait_for(lcm, watch, 30.0, [&](const Status& s) {
          return s.rx_path_id == path_id && s.rx_path_complete;
        })) {
      throw std::runtime_error("the controller did not report path " + std::to_string(path_id) +
                               " complete");
    }
    orchard::control_request_t req{};
    req.path_id = path_id;
    auto send = [&](int8_t command) {
      req.command = command;
      if (signer) signer->sign(orchard::channels::kControlRequest, req);
      lcm.publish(orchard::channels::kControlRequest, &req);
    };
    send(orchard::control_request_t::CMD_START);
    spdlog::info("START");
    if (!wait_for(lcm, watch, 5.0, [](const Status& s) { return s.state == Status::STATE_FOLLOWING; })) {
      throw std::runtime_error("the controller did not start following");
    }
    // Heartbeats at 5 Hz while following (the controller's safety.commander_timeout_s).
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (!wait_for(lcm, watch, 0.2, [](const Status& s) { return s.state != Status::STATE_FOLLOWING; })) {
      if (std::chrono::steady_clock::now() >= end) throw std::runtime_error("still following after the timeout");
      send(orchard::control_request_t::CMD_HEARTBEAT);
    }
    spdlog::info("controller state {} {}", static_cast<int>(watch.last->state), watch.last->fault_text);
    return watch.last->state == Status::STATE_FINISHED ? 0 : 3;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
