#include "tools/sim/sim_world.hpp"

#include <cmath>
#include <stdexcept>

namespace orchard::sim {

SimWorld::SimWorld(const SimConfig& config)
    : config_(config),
      plant_(config.plant, config.start),
      chassis_(config.chassis),
      receiver_(config.rtk, config.datum),
      scenario_(config.events),
      garbage_rng_(config.seed + 7) {
  // Receivers put epochs on whole multiples of the period in GNSS time (12:00:00.10, ...).
  const auto period_us = static_cast<int64_t>(std::llround(1e6 / config_.rtk.rate_hz));
  const int64_t into = ((config_.utc_start_us % period_us) + period_us) % period_us;
  epoch_phase_s_ = into == 0 ? 0.0 : static_cast<double>(period_us - into) * 1e-6;
}

FixMode SimWorld::fix_mode() const {
  const double t = t_s();
  if (scenario_.active(EventKind::kRtkNoFix, t)) return FixMode::kNone;
  if (scenario_.active(EventKind::kRtkFloat, t)) return FixMode::kFloat;
  return FixMode::kFixed;
}

void SimWorld::receive(const can_frame& frame) {
  if (link_lost()) {
    ++counters_.frames_dropped_link;
    return;
  }
  chassis_.on_frame(frame, t_s());
}

void SimWorld::sample_epoch(double epoch_t_s) {
  ++counters_.epochs;
  const PlantState& s = plant_.state();
  const RtkTruth truth{s.pose, s.v_mps, s.v_lateral_mps, s.omega_radps};
  RtkEpoch e = receiver_.sample(epoch_t_s, truth, fix_mode());
  if (scenario_.active(EventKind::kHeadingLoss, epoch_t_s)) e.heading_valid = false;
  if (scenario_.active(EventKind::kRtkSilence, epoch_t_s)) {
    ++counters_.epochs_silenced;
    return;
  }
  const bool garbage = scenario_.active(EventKind::kRtkGarbage, epoch_t_s);
  const int64_t utc_raw_us = config_.utc_start_us + static_cast<int64_t>(std::llround(epoch_t_s * 1e6));
  const int64_t utc_us = (utc_raw_us + 500) / 1000 * 1000;  // whole ms: the phase is exact to 1 us
  std::string bytes;
  for (const std::string& sentence : nmea_sentences(e, utc_us, config_.nmea)) {
    if (garbage) {
      bytes += garbage_burst(garbage_rng_);
      ++counters_.garbage_bursts;
    }
    bytes += sentence;
  }
  pending_.push_back({epoch_t_s + config_.rtk.latency_s, std::move(bytes)});
}

StepOutput SimWorld::step(double dt_s) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("SimWorld::step: dt must be positive");
  StepOutput out;
  chassis_.set_estop(estop_pressed());
  chassis_.drive(plant_, t_s());
  plant_.step(dt_s);
  const double t = t_s();

  const double period = 1.0 / config_.rtk.rate_hz;
  while (epoch_phase_s_ + static_cast<double>(next_epoch_) * period <= t + 1e-9) {
    sample_epoch(epoch_phase_s_ + static_cast<double>(next_epoch_) * period);
    ++next_epoch_;
  }
  while (!pending_.empty() && pending_.front().emit_t_s <= t + 1e-9) {
    out.serial_bytes += pending_.front().bytes;
    pending_.pop_front();
    ++out.epochs_emitted;
  }
  std::vector<can_frame> frames = chassis_.feedback(plant_, t);
  if (link_lost()) {
    counters_.frames_dropped_link += static_cast<int64_t>(frames.size());
  } else {
    out.can_frames = std::move(frames);
  }
  return out;
}

}  // namespace orchard::sim
