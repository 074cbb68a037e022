#include "lcm_adapt/path_chunks.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

#include "common/crc32.hpp"
#include "lcm_adapt/chunk_layout.hpp"
#include "lcm_adapt/convert.hpp"

namespace orchard::lcm_adapt {

uint32_t path_crc32(std::span<const common::PathSample> samples) {
  uint32_t crc = 0;
  std::array<unsigned char, 49> rec{};
  for (const common::PathSample& s : samples) {
    put_le_doubles(&rec[0], {s.x_m, s.y_m, s.yaw_rad, s.curvature_radpm, s.speed_mps, s.s_m});
    rec[48] = static_cast<unsigned char>(static_cast<int8_t>(s.kind));
    crc = common::crc32(rec, crc);
  }
  return crc;
}

std::vector<orchard::path_chunk_t> make_chunks(const common::Path& path, int64_t path_id,
                                               int64_t utime_us, int chunk_samples,
                                               const std::optional<common::Datum>& datum) {
  const ChunkLayout layout = ChunkLayout::of(static_cast<int32_t>(path.size()), chunk_samples);
  const uint32_t crc = path_crc32(path.samples());
  std::vector<orchard::path_chunk_t> out(static_cast<std::size_t>(layout.count));
  for (int32_t i = 0; i < layout.count; ++i) {
    orchard::path_chunk_t& m = out[static_cast<std::size_t>(i)];
    m.utime = utime_us;
    m.path_id = path_id;
    m.frame = "map";
    m.datum = to_message(datum);
    m.total_samples = layout.total;
    m.chunk_samples = layout.per_chunk;
    m.chunk_count = layout.count;
    m.chunk_index = i;
    m.path_crc32 = crc;
    set_samples(m, std::span(path.samples())
                       .subspan(static_cast<std::size_t>(layout.first(i)),
                                static_cast<std::size_t>(layout.size(i))));
  }
  return out;
}

PathAssembler::PathAssembler(const AssemblerConfig& config) : config_(config) {}

std::optional<std::string> PathAssembler::check_header(const orchard::path_chunk_t& c) const {
  if (auto why = check_frame(c.frame)) return *why;
  if (config_.limits.own_datum) {
    if (auto why = check_datum(c.datum, *config_.limits.own_datum, config_.limits.datum_tolerance_m)) {
      return *why;
    }
  }
  if (c.total_samples < 2 || static_cast<std::size_t>(c.total_samples) > config_.limits.max_path_samples) {
    return "total_samples " + std::to_string(c.total_samples) + " outside [2, " +
           std::to_string(config_.limits.max_path_samples) + "]";
  }
  const ChunkPosition at{c.total_samples, c.chunk_samples, c.chunk_count, c.chunk_index};
  if (auto why = check_chunk_position(at, "chunk_samples", config_.limits.max_chunk_samples)) {
    return why;
  }
  if (auto why = check_chunk_items(at, c.num_samples,
                                   {c.x_m.size(), c.y_m.size(), c.yaw_rad.size(),
                                    c.curvature_radpm.size(), c.speed_mps.size(), c.s_m.size(),
                                    c.segment_kind.size()},
                                   "samples")) {
    return why;
  }
  if (c.path_crc32 < 0 || c.path_crc32 > 0xFFFFFFFFll) return "path_crc32 outside 32 bits";
  return std::nullopt;
}

PathAssembler::Result PathAssembler::start(const orchard::path_chunk_t& c) {
  state_ = AssemblyState{};
  state_.path_id = c.path_id;
  state_.total_samples = c.total_samples;
  state_.chunk_count = c.chunk_count;
  state_.crc32 = static_cast<uint32_t>(c.path_crc32);
  chunk_samples_ = c.chunk_samples;
  done_.reset();
  // Storage is bounded by the header check (total_samples <= max_path_samples).
  samples_.assign(static_cast<std::size_t>(c.total_samples), common::PathSample{});
  have_.assign(static_cast<std::size_t>(c.chunk_count), 0);
  return {Outcome::kAccepted, {}};
}

PathAssembler::Result PathAssembler::add(const orchard::path_chunk_t& c, int64_t now_ns) {
  if (auto why = check_header(c)) {
    return {Outcome::kInvalid, "path_chunk_t " + std::to_string(c.path_id) + ": " + *why};
  }
  const bool same = c.path_id == state_.path_id && c.total_samples == state_.total_samples &&
                    c.chunk_count == state_.chunk_count && c.chunk_samples == chunk_samples_ &&
                    static_cast<uint32_t>(c.path_crc32) == state_.crc32;
  if (!same) {
    if (assembling()) {
      ++foreign_;
      return {Outcome::kForeign, "chunk of path " + std::to_string(c.path_id) + " while path " +
                                     std::to_string(state_.path_id) + " is being assembled"};
    }
    start(c);
  }
  const auto idx = static_cast<std::size_t>(c.chunk_index);
  if (have_[idx] != 0 || state_.complete) return {Outcome::kDuplicate, {}};
  const std::size_t first = idx * static_cast<std::size_t>(chunk_samples_);
  for (std::size_t j = 0; j < static_cast<std::size_t>(c.num_samples); ++j) {
    samples_[first + j] = sample_at(c, j);
  }
  have_[idx] = 1;
  ++state_.chunks_received;
  last_chunk_ns_ = now_ns;
  if (state_.chunks_received < state_.chunk_count) return {Outcome::kAccepted, {}};
  return finish();
}

PathAssembler::Result PathAssembler::finish() {
  const uint32_t crc = path_crc32(samples_);
  std::optional<std::string> why;
  if (crc != state_.crc32) {
    why = "checksum " + std::to_string(crc) + " does not match the announced " +
          std::to_string(state_.crc32);
  } else {
    why = check_samples(samples_, config_.limits);
  }
  if (why) {
    const int64_t id = state_.path_id;
    state_ = AssemblyState{};
    samples_.clear();
    have_.clear();
    return {Outcome::kCorrupt, "path " + std::to_string(id) + " dropped: " + *why};
  }
  state_.complete = true;
  done_ = common::Path(std::move(samples_));
  state_.length_m = done_->length_m();
  samples_.clear();
  return {Outcome::kCompleted, {}};
}

std::optional<common::Path> PathAssembler::take() {
  std::optional<common::Path> p = std::move(done_);
  done_.reset();
  return p;
}

bool PathAssembler::stalled(int64_t now_ns) const {
  return assembling() && idle_ns(now_ns) > static_cast<int64_t>(config_.stall_timeout_s * 1e9);
}

void PathAssembler::drop() {
  if (!assembling()) return;
  state_ = AssemblyState{};
  samples_.clear();
  samples_.shrink_to_fit();
  have_.clear();
}

std::vector<int32_t> PathAssembler::missing(std::size_t max) const {
  std::vector<int32_t> out;
  for (std::size_t i = 0; i < have_.size() && out.size() < max; ++i) {
    if (have_[i] == 0) out.push_back(static_cast<int32_t>(i));
  }
  return out;
}

orchard::path_request_t PathAssembler::request(int64_t utime_us) const {
  orchard::path_request_t r{};
  r.utime = utime_us;
  r.path_id = state_.path_id;
  r.chunk_count = state_.chunk_count;
  r.missing = missing(config_.limits.max_missing_chunks);
  r.num_missing = static_cast<int32_t>(r.missing.size());
  return r;
}

}  // namespace orchard::lcm_adapt
