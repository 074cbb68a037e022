#include "firmware_host/app/lcm_bridge.hpp"

#include <orchard_lcm/channels.hpp>

#include "common/clock.hpp"
#include "lcm_adapt/convert.hpp"

namespace orchard::firmware {

namespace ch = orchard::channels;
namespace la = orchard::lcm_adapt;

namespace {

la::Limits limits_for(const BridgeConfig& c) {
  la::Limits l;
  l.max_path_samples = c.path_limits.max_samples;
  l.own_datum = c.datum;
  return l;
}

}  // namespace

LcmBridge::LcmBridge(lcm::LCM& lcm, ControlLoop& loop, const BridgeConfig& config,
                     CountersFn counters, std::function<void(const std::string&)> log)
    : lcm_(lcm),
      loop_(loop),
      config_(config),
      limits_(limits_for(config)),
      counters_(std::move(counters)),
      log_(std::move(log)),
      wall_(config.wall != nullptr ? *config.wall : default_wall_),
      mono_(config.mono != nullptr ? *config.mono : default_mono_),
      rejects_(config.log_every),
      verifier_(lcm_adapt::verifier_for(config.security)),
      assembler_({limits_, config.stall_timeout_s}) {
  // Raw subscriptions: lcm-gen's typed handler would decode (and throw) before we could check.
  lcm_.subscribe(ch::kPath, &LcmBridge::on_path, this);
  lcm_.subscribe(ch::kPathChunk, &LcmBridge::on_chunk, this);
  lcm_.subscribe(ch::kControlRequest, &LcmBridge::on_request, this);
}

ClockPair LcmBridge::clocks() const { return {mono_.now_ns(), wall_.now_ns() / 1000}; }

void LcmBridge::reject(const std::string& channel, const std::string& why) {
  if (rejects_.count(channel, why)) {
    log_(channel + " rejected (" + std::to_string(rejects_.on(channel)) + " so far): " + why);
  }
}

template <class Msg>
bool LcmBridge::authentic(const std::string& channel, Msg& m) {
  if (config_.security.insecure) return true;
  const lcm_adapt::SigVerdict v = verifier_.verify(channel, m, lcm_adapt::signing_now_10us());
  if (v.ok()) return true;
  auth_last_reject_ = channel + ": " + v.detail;
  if (channel == ch::kControlRequest) request_refused_ = "CONTROL_REQUEST refused: " + v.detail;
  reject(channel, v.detail);
  return false;
}

void LcmBridge::install(std::optional<common::Path> path, int64_t path_id, std::string error) {
  if (path && error.empty()) {
    if (auto why = common::validate_path(*path, config_.path_limits)) error = *why;
  }
  // A rejected path still replaces the held one: following an older path after the operator
  // sent a new one would be wrong; the loop faults (invalid path) if it was following.
  PathSnapshot& slot = loop_.paths().back();
  slot.path_id = path_id;
  slot.present = true;
  slot.valid = error.empty();
  slot.path = path ? std::move(*path) : common::Path();
  const std::size_t n = slot.path.size();
  const double length = slot.path.length_m();
  loop_.paths().publish();
  held_path_id_ = path_id;
  if (error.empty()) {
    log_("PATH " + std::to_string(path_id) + " accepted: " + std::to_string(n) + " samples, " +
         std::to_string(length) + " m");
  } else {
    log_("PATH " + std::to_string(path_id) + " rejected: " + error);
  }
}

void LcmBridge::warn_unstated(int64_t path_id, const std::string& warning) {
  // Once per path id: senders re-publish the same path every few seconds.
  if (path_id == unstated_warned_path_id_) return;
  unstated_warned_path_id_ = path_id;
  log_(warning);
}

void LcmBridge::on_path(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  auto msg = la::decode_path_msg(rbuf->data, rbuf->data_size, limits_);
  if (!msg) return reject(channel, msg.error);
  if (!authentic(channel, *msg.value)) return;
  if (auto w = la::unstated_datum_warning(msg.value->datum, "PATH")) warn_unstated(msg.value->path_id, *w);
  auto path = la::to_core(*msg.value, limits_);
  if (!path) reject(channel, path.error);
  install(std::move(path.value), msg.value->path_id, path.error);
}

void LcmBridge::on_chunk(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  auto chunk = la::decode_path_chunk(rbuf->data, rbuf->data_size, limits_);
  if (!chunk) return reject(channel, chunk.error);
  if (!authentic(channel, *chunk.value)) return;
  if (chunk.value->chunk_index == 0) {
    if (auto w = la::unstated_datum_warning(chunk.value->datum, "PATH_CHUNK")) {
      warn_unstated(chunk.value->path_id, *w);
    }
  }
  using O = la::PathAssembler::Outcome;
  const auto r = assembler_.add(*chunk.value, mono_.now_ns());
  switch (r.outcome) {
    case O::kAccepted:
    case O::kDuplicate:
      return;
    case O::kForeign:
      if ((assembler_.foreign_chunks() - 1) % config_.log_every == 0) log_(r.error + " (ignored)");
      return;
    case O::kInvalid:
      return reject(channel, r.error);
    case O::kCorrupt:
      reject(channel, r.error);
      return install(std::nullopt, chunk.value->path_id, r.error);
    case O::kCompleted:
      return install(assembler_.take(), assembler_.state().path_id, {});
  }
}

std::string LcmBridge::refuse_start(int64_t path_id) const {
  const la::AssemblyState& a = assembler_.state();
  if (assembler_.assembling() && (path_id == 0 || path_id == a.path_id)) {
    return "START refused: path " + std::to_string(a.path_id) + " incomplete, " +
           std::to_string(a.missing()) + " of " + std::to_string(a.chunk_count) +
           " chunks missing";
  }
  if (path_id != 0 && path_id != held_path_id_) {
    return "START refused: path " + std::to_string(path_id) + " not received (holding " +
           std::to_string(held_path_id_) + ")";
  }
  return {};
}

void LcmBridge::on_request(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  auto req = la::decode_control_request(rbuf->data, rbuf->data_size, limits_);
  if (!req) return reject(channel, req.error);
  if (!authentic(channel, *req.value)) return;
  const orchard::control_request_t& m = *req.value;
  last_command_ns_ = mono_.now_ns();
  if (m.command == orchard::control_request_t::CMD_HEARTBEAT) return;
  if (m.command == orchard::control_request_t::CMD_START) {
    if (std::string why = refuse_start(m.path_id); !why.empty()) {
      if (why != request_refused_) log_(why);
      request_refused_ = std::move(why);
      return;
    }
    commander_lost_ = false;
  }
  request_refused_.clear();
  if (!loop_.requests().try_push({static_cast<Request>(m.command), m.path_id})) {
    log_("CONTROL_REQUEST dropped: request queue full");
    return;
  }
  log_("CONTROL_REQUEST command " + std::to_string(m.command) + " path " + std::to_string(m.path_id));
}

void LcmBridge::supervise(int64_t now_ns) {
  const auto resend_ns = static_cast<int64_t>(config_.resend_after_s * 1e9);
  if (assembler_.stalled(now_ns)) {
    const la::AssemblyState a = assembler_.state();
    log_("PATH_CHUNK: path " + std::to_string(a.path_id) + " dropped after " +
         std::to_string(config_.stall_timeout_s) + " s: " + std::to_string(a.missing()) + " of " +
         std::to_string(a.chunk_count) + " chunks never arrived");
    reject(ch::kPathChunk, "path " + std::to_string(a.path_id) + " incomplete (stalled)");
    assembler_.drop();
  } else if (assembler_.assembling() && assembler_.idle_ns(now_ns) >= resend_ns &&
             now_ns - last_request_sent_ns_ >= resend_ns) {
    const orchard::path_request_t req = assembler_.request(wall_.now_ns() / 1000);
    lcm_.publish(ch::kPathRequest, &req);
    last_request_sent_ns_ = now_ns;
    ++resend_requests_;
    if ((resend_requests_ - 1) % 10 == 0) {
      log_("PATH_REQUEST: path " + std::to_string(req.path_id) + ", " +
           std::to_string(req.num_missing) + " chunks missing");
    }
  }
  if (config_.commander_timeout_s <= 0.0 || commander_lost_) return;
  const auto s = loop_.status().read();
  const bool driving = s && (s->state == ControllerState::kFollowing);
  const double age_s = last_command_ns_ < 0 ? 1e9 : static_cast<double>(now_ns - last_command_ns_) * 1e-9;
  if (driving && age_s > config_.commander_timeout_s) {
    commander_lost_ = true;
    if (loop_.requests().try_push({Request::kStop, 0})) {
      log_("commander lost: no CONTROL_REQUEST for " + std::to_string(age_s) +
           " s while following: STOP");
    }
  }
}

void LcmBridge::flush_telemetry() {
  const ClockPair c = clocks();
  while (auto rec = loop_.telemetry().try_pop()) {
    if (rec->gnss_present) {
      const orchard::gnss_fix_t fix = to_gnss_fix(rec->gnss, c);
      lcm_.publish(ch::kGnssFix, &fix);
    }
    if (rec->out.pose_valid) {
      const orchard::robot_pose_t pose = to_robot_pose(*rec);
      lcm_.publish(ch::kRobotPose, &pose);
    }
    const orchard::drive_cmd_t cmd = to_drive_cmd(*rec);
    lcm_.publish(ch::kDriveCmd, &cmd);
    const orchard::tracking_t trk = to_tracking(*rec);
    lcm_.publish(ch::kTracking, &trk);
  }
}

void LcmBridge::publish_status() {
  const auto s = loop_.status().read();
  if (!s) return;
  BridgeStatus b;
  b.assembly = assembler_.state();
  b.foreign_chunks = assembler_.foreign_chunks();
  b.resend_requests = resend_requests_;
  b.request_refused = request_refused_;
  b.rejects = &rejects_;
  orchard::controller_status_t m = to_status(*s, counters_(), b, wall_.now_ns() / 1000);
  m.commander_age_s =
      last_command_ns_ < 0 ? -1.0 : static_cast<double>(mono_.now_ns() - last_command_ns_) * 1e-9;
  m.commander_lost = commander_lost_;
  using S = la::SigCheck;
  m.auth_mode = lcm_adapt::auth_mode(config_.security);
  m.auth_accepted = verifier_.count_of(S::kAccepted);
  m.auth_unsigned = verifier_.count_of(S::kUnsigned);
  m.auth_bad_mac = verifier_.count_of(S::kBadMac);
  m.auth_stale = verifier_.count_of(S::kStale);
  m.auth_replayed = verifier_.count_of(S::kReplayed);
  m.auth_unknown_link = verifier_.count_of(S::kUnknownLink);
  m.auth_no_key = verifier_.count_of(S::kNoKey);
  m.auth_last_reject = auth_last_reject_;
  lcm_.publish(ch::kControllerStatus, &m);
}

void LcmBridge::run(const std::atomic<bool>& stop) {
  const auto status_period_ns = static_cast<int64_t>(1e9 / config_.status_rate_hz);
  int64_t next_status = mono_.now_ns();
  while (!stop.load(std::memory_order_acquire)) {
    // Drain what is queued (a path arrives as many chunks), then the periodic work.
    if (lcm_.handleTimeout(2) > 0) {
      for (int i = 0; i < 64 && lcm_.handleTimeout(0) > 0; ++i) {
      }
    }
    flush_telemetry();
    if (loop_.chassis().version() != chassis_version_) {
      chassis_version_ = loop_.chassis().version();
      if (auto fb = loop_.chassis().read()) {
        const orchard::chassis_state_t m = to_chassis_state(*fb, wall_.now_ns() / 1000);
        lcm_.publish(ch::kChassisState, &m);
      }
    }
    const int64_t now = mono_.now_ns();
    supervise(now);
    if (now >= next_status) {
      publish_status();
      next_status = now + status_period_ns;
    }
  }
  flush_telemetry();
  publish_status();
}

}  // namespace orchard::firmware
