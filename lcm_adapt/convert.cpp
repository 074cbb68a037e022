#include "lcm_adapt/convert.hpp"

#include <algorithm>

#include "common/datum.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace orchard::lcm_adapt {

std::optional<std::string> check_frame(const std::string& frame) {
  if (frame.empty() || frame == "map") return std::nullopt;
  return "frame '" + frame + "' is not 'map'";
}

std::optional<std::string> check_samples(const std::vector<common::PathSample>& samples,
                                         const Limits& limits) {
  if (samples.size() > limits.max_path_samples) {
    return std::to_string(samples.size()) + " samples, more than the limit " +
           std::to_string(limits.max_path_samples);
  }
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const common::PathSample& p = samples[i];
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m) || !std::isfinite(p.yaw_rad) ||
        !std::isfinite(p.curvature_radpm) || !std::isfinite(p.speed_mps) || !std::isfinite(p.s_m)) {
      return "sample " + std::to_string(i) + " is not finite";
    }
    const auto k = static_cast<int8_t>(p.kind);
    if (k < orchard::path_t::SEGMENT_ROW || k > orchard::path_t::SEGMENT_TRANSIT) {
      return "sample " + std::to_string(i) + " has unknown segment kind " + std::to_string(k);
    }
    if (i > 0 && p.s_m < samples[i - 1].s_m) {
      return "arc length decreases at sample " + std::to_string(i) + " (" +
             std::to_string(samples[i - 1].s_m) + " -> " + std::to_string(p.s_m) + " m)";
    }
  }
  return std::nullopt;
}

orchard::datum_t to_message(const std::optional<common::Datum>& d) {
  orchard::datum_t m{};
  if (d) {
    m.latitude_deg = d->latitude_deg;
    m.longitude_deg = d->longitude_deg;
    m.height_m = d->height_m;
  }
  return m;
}

std::optional<common::Datum> to_core(const orchard::datum_t& m) {
  const common::Datum d{m.latitude_deg, m.longitude_deg, m.height_m};
  if (common::datum_is_zero(d)) return std::nullopt;
  return d;
}

std::optional<std::string> check_datum(const orchard::datum_t& stated, const common::Datum& own,
                                       double tolerance_m) {
  const std::optional<common::Datum> d = to_core(stated);
  if (!d) return std::nullopt;
  try {
    common::validate_datum(*d);
  } catch (const std::invalid_argument& e) {
    return std::string("datum: ") + e.what();
  }
  const double off_m = common::datum_offset(*d, own).origin_in_to_m.norm();
  if (off_m <= tolerance_m) return std::nullopt;
  char buf[96];
  std::snprintf(buf, sizeof(buf), "%.3f m from ours (tolerance %.3f m)", off_m, tolerance_m);
  return "datum (" + common::datum_line(*d) + ") is not ours (" + common::datum_line(own) +
         "): its origin lies " + buf;
}

std::optional<std::string> unstated_datum_warning(const orchard::datum_t& stated,
                                                  const std::string& what) {
  if (to_core(stated)) return std::nullopt;
  return what + ": datum not stated (all zero: an older sender or log); taken to be ours";
}

Decoded<common::Path> to_core(const orchard::path_t& m, const Limits& limits) {
  using R = Decoded<common::Path>;
  const auto n = static_cast<std::size_t>(m.num_samples < 0 ? 0 : m.num_samples);
  const auto sizes = sample_column_sizes(m);
  const bool agree = std::all_of(sizes.begin(), sizes.end(), [n](std::size_t k) { return k == n; });
  if (m.num_samples < 0 || !agree) {
    return R::failure("path_t " + std::to_string(m.path_id) + ": arrays disagree with num_samples " +
                      std::to_string(m.num_samples));
  }
  if (auto why = check_frame(m.frame)) return R::failure("path_t: " + *why);
  if (limits.own_datum) {
    if (auto why = check_datum(m.datum, *limits.own_datum, limits.datum_tolerance_m)) {
      return R::failure("path_t " + std::to_string(m.path_id) + ": " + *why);
    }
  }
  if (n > limits.max_path_samples) {
    return R::failure("path_t: " + std::to_string(n) + " samples, more than the limit " +
                      std::to_string(limits.max_path_samples));
  }
  std::vector<common::PathSample> samples(n);
  for (std::size_t i = 0; i < n; ++i) samples[i] = sample_at(m, i);
  if (auto why = check_samples(samples, limits)) {
    return R::failure("path_t " + std::to_string(m.path_id) + ": " + *why);
  }
  return R::success(common::Path(std::move(samples)));
}

orchard::path_t to_message(const common::Path& path, int64_t path_id, int64_t utime_us,
                           const std::optional<common::Datum>& datum) {
  orchard::path_t m{};
  m.utime = utime_us;
  m.path_id = path_id;
  m.frame = "map";
  m.datum = to_message(datum);
  set_samples(m, path.samples());
  return m;
}

Decoded<common::Path> decode_path(const void* buf, std::size_t len, const Limits& limits) {
  auto msg = decode_path_msg(buf, len, limits);
  if (!msg) return Decoded<common::Path>::failure(msg.error);
  return to_core(*msg.value, limits);
}

Decoded<common::OccupancyGrid> to_core(const orchard::grid_map_t& m, const Limits& limits) {
  using R = Decoded<common::OccupancyGrid>;
  if (auto why = check_frame(m.frame)) return R::failure("grid_map_t: " + *why);
  if (m.width <= 0 || m.height <= 0 ||
      static_cast<int64_t>(m.width) * m.height != static_cast<int64_t>(m.num_cells) ||
      m.cells.size() != static_cast<std::size_t>(m.num_cells < 0 ? 0 : m.num_cells)) {
    return R::failure("grid_map_t: " + std::to_string(m.width) + " x " + std::to_string(m.height) +
                      " does not match num_cells " + std::to_string(m.num_cells));
  }
  if (m.cells.size() > limits.max_grid_cells) {
    return R::failure("grid_map_t: " + std::to_string(m.cells.size()) +
                      " cells, more than the limit " + std::to_string(limits.max_grid_cells));
  }
  common::OccupancyGrid g;
  g.resolution_m = m.resolution_m;
  g.origin_x_m = m.origin_x_m;
  g.origin_y_m = m.origin_y_m;
  g.width = m.width;
  g.height = m.height;
  g.cells = m.cells;
  g.datum = to_core(m.datum);
  try {
    common::validate_grid(g);  // resolution and origin finite and positive, values -1..100
  } catch (const std::invalid_argument& e) {
    return R::failure(std::string("grid_map_t: ") + e.what());
  }
  return R::success(std::move(g));
}

orchard::grid_map_t to_message(const common::OccupancyGrid& grid, int64_t utime_us) {
  orchard::grid_map_t m{};
  m.utime = utime_us;
  m.frame = "map";
  m.datum = to_message(grid.datum);
  m.resolution_m = grid.resolution_m;
  m.origin_x_m = grid.origin_x_m;
  m.origin_y_m = grid.origin_y_m;
  m.width = grid.width;
  m.height = grid.height;
  m.num_cells = static_cast<int32_t>(grid.cells.size());
  m.cells = grid.cells;
  return m;
}

Decoded<common::OccupancyGrid> decode_grid_map(const void* buf, std::size_t len,
                                               const Limits& limits) {
  auto msg = decode_grid_map_msg(buf, len, limits);
  if (!msg) return Decoded<common::OccupancyGrid>::failure(msg.error);
  return to_core(*msg.value, limits);
}

void set_loop_stats(orchard::controller_status_t& msg, const firmware::LoopStatsSummary& stats) {
  msg.cycles = stats.cycles;
  msg.overruns = stats.overruns;
  msg.rate_hz = stats.rate_hz;
  msg.jitter_p50_us = stats.jitter_p50_us;
  msg.jitter_p99_us = stats.jitter_p99_us;
  msg.jitter_max_us = stats.jitter_max_us;
  msg.compute_p50_us = stats.compute_p50_us;
  msg.compute_p99_us = stats.compute_p99_us;
  msg.compute_max_us = stats.compute_max_us;
}

firmware::LoopStatsSummary loop_stats_of(const orchard::controller_status_t& msg) {
  return {msg.cycles,         msg.overruns,       msg.rate_hz,
          msg.jitter_p50_us,  msg.jitter_p99_us,  msg.jitter_max_us,
          msg.compute_p50_us, msg.compute_p99_us, msg.compute_max_us};
}

}  // namespace orchard::lcm_adapt
