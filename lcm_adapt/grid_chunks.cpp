#include "lcm_adapt/grid_chunks.hpp"

#include "lcm_adapt/signing.hpp"

#include <orchard_lcm/channels.hpp>

#include <algorithm>
#include <array>
#include <cstring>
#include <span>

#include "common/crc32.hpp"
#include "lcm_adapt/chunk_layout.hpp"
#include "lcm_adapt/convert.hpp"
#include "lcm_adapt/paced_publish.hpp"

namespace orchard::lcm_adapt {
namespace {

// Bytes before num_cells after the frame string: datum (3 doubles), sig (int8, int64, 32 x
// int8), resolution/origin (3 doubles), width .. chunk_index (6 int32), grid_crc32 (int64).
constexpr std::size_t kDatumBytes = 3 * 8;
constexpr std::size_t kSigBytes = 1 + 8 + 32;

bool check_chunk_wire(WireCursor& c, const Limits& l) {
  int32_t n = 0;
  return c.fixed(16, "utime/grid_id") && c.string("frame", l.max_string_bytes) &&
         c.fixed(kDatumBytes + kSigBytes, "datum/sig") &&
         c.fixed(3 * 8 + 6 * 4 + 8, "chunk header") &&
         c.count("num_cells", static_cast<int64_t>(l.max_chunk_cells), n) && c.array(n, 1, "cells");
}

}  // namespace

uint32_t grid_crc32(const common::OccupancyGrid& grid, const orchard::datum_t& datum) {
  std::array<unsigned char, 6 * 8 + 2 * 4> head{};
  put_le_doubles(&head[0], {grid.resolution_m, grid.origin_x_m, grid.origin_y_m,
                           datum.latitude_deg, datum.longitude_deg, datum.height_m});
  put_le(static_cast<uint32_t>(grid.width), 4, &head[48]);
  put_le(static_cast<uint32_t>(grid.height), 4, &head[52]);
  const uint32_t crc = common::crc32(head);
  return common::crc32(
      std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(grid.cells.data()), grid.cells.size()),
      crc);
}

std::vector<orchard::grid_chunk_t> make_grid_chunks(const common::OccupancyGrid& grid,
                                                    int64_t grid_id, int64_t utime_us,
                                                    const orchard::datum_t& datum, int chunk_cells) {
  const ChunkLayout layout = ChunkLayout::of(static_cast<int32_t>(grid.cells.size()), chunk_cells);
  const uint32_t crc = grid_crc32(grid, datum);
  std::vector<orchard::grid_chunk_t> out(static_cast<std::size_t>(layout.count));
  for (int32_t i = 0; i < layout.count; ++i) {
    orchard::grid_chunk_t& m = out[static_cast<std::size_t>(i)];
    m.utime = utime_us;
    m.grid_id = grid_id;
    m.frame = "map";
    m.datum = datum;
    m.resolution_m = grid.resolution_m;
    m.origin_x_m = grid.origin_x_m;
    m.origin_y_m = grid.origin_y_m;
    m.width = grid.width;
    m.height = grid.height;
    m.total_cells = layout.total;
    m.chunk_cells = layout.per_chunk;
    m.chunk_count = layout.count;
    m.chunk_index = i;
    m.grid_crc32 = crc;
    const int32_t first = layout.first(i);
    const int32_t k = layout.size(i);
    m.num_cells = k;
    m.cells.assign(grid.cells.begin() + first, grid.cells.begin() + first + k);
  }
  return out;
}

Decoded<orchard::grid_chunk_t> decode_grid_chunk(const void* buf, std::size_t len, const Limits& l) {
  return detail::decode_with<orchard::grid_chunk_t>(buf, len, l, check_chunk_wire);
}

std::optional<std::string> GridAssembler::check_header(const orchard::grid_chunk_t& c) const {
  if (auto why = check_frame(c.frame)) return *why;
  if (c.grid_id == 0) return "grid_id 0 is reserved";
  if (c.width <= 0 || c.height <= 0 ||
      int64_t{c.width} * c.height != int64_t{c.total_cells}) {
    return std::to_string(c.width) + " x " + std::to_string(c.height) +
           " does not match total_cells " + std::to_string(c.total_cells);
  }
  if (static_cast<std::size_t>(c.total_cells) > limits_.max_grid_cells) {
    return "total_cells " + std::to_string(c.total_cells) + " more than the limit " +
           std::to_string(limits_.max_grid_cells);
  }
  const ChunkPosition at{c.total_cells, c.chunk_cells, c.chunk_count, c.chunk_index};
  if (auto why = check_chunk_position(at, "chunk_cells", limits_.max_chunk_cells)) return why;
  if (auto why = check_chunk_items(at, c.num_cells, {c.cells.size()}, "cells")) return why;
  if (c.grid_crc32 < 0 || c.grid_crc32 > 0xFFFFFFFFll) return "grid_crc32 outside 32 bits";
  return std::nullopt;
}

bool GridAssembler::same_grid(const orchard::grid_chunk_t& c) const {
  const orchard::grid_chunk_t& h = header_;
  return grid_id_ != 0 && c.grid_id == grid_id_ && c.total_cells == h.total_cells &&
         c.chunk_cells == h.chunk_cells && c.chunk_count == h.chunk_count &&
         c.grid_crc32 == h.grid_crc32 && c.width == h.width && c.height == h.height &&
         c.resolution_m == h.resolution_m && c.origin_x_m == h.origin_x_m &&
         c.origin_y_m == h.origin_y_m && c.datum.latitude_deg == h.datum.latitude_deg &&
         c.datum.longitude_deg == h.datum.longitude_deg && c.datum.height_m == h.datum.height_m;
}

void GridAssembler::start(const orchard::grid_chunk_t& c) {
  if (assembling()) ++abandoned_;
  header_ = c;
  header_.cells.clear();
  header_.num_cells = 0;
  grid_id_ = c.grid_id;
  chunk_count_ = c.chunk_count;
  received_ = 0;
  complete_ = false;
  done_.reset();
  // Bounded by the header check (total_cells <= max_grid_cells).
  cells_.assign(static_cast<std::size_t>(c.total_cells), common::OccupancyGrid::kUnknown);
  have_.assign(static_cast<std::size_t>(c.chunk_count), 0);
}

GridAssembler::Result GridAssembler::add(const orchard::grid_chunk_t& c) {
  if (auto why = check_header(c)) {
    return {Outcome::kInvalid, "grid_chunk_t " + std::to_string(c.grid_id) + ": " + *why};
  }
  if (!same_grid(c)) {
    if (c.grid_id == grid_id_) {
      return {Outcome::kInvalid, "grid_chunk_t " + std::to_string(c.grid_id) +
                                     ": header differs from the grid's earlier chunks"};
    }
    start(c);
  }
  const auto idx = static_cast<std::size_t>(c.chunk_index);
  if (complete_ || have_[idx] != 0) return {Outcome::kDuplicate, {}};
  std::copy(c.cells.begin(), c.cells.end(),
            cells_.begin() + static_cast<std::ptrdiff_t>(idx * static_cast<std::size_t>(c.chunk_cells)));
  have_[idx] = 1;
  ++received_;
  if (received_ < chunk_count_) return {Outcome::kAccepted, {}};
  return finish();
}

GridAssembler::Result GridAssembler::finish() {
  AssembledGrid a;
  a.grid_id = grid_id_;
  a.utime_us = header_.utime;
  a.datum = header_.datum;
  a.grid.resolution_m = header_.resolution_m;
  a.grid.origin_x_m = header_.origin_x_m;
  a.grid.origin_y_m = header_.origin_y_m;
  a.grid.width = header_.width;
  a.grid.height = header_.height;
  a.grid.cells = std::move(cells_);
  cells_.clear();
  have_.clear();
  std::string why;
  const uint32_t crc = grid_crc32(a.grid, a.datum);
  if (crc != static_cast<uint32_t>(header_.grid_crc32)) {
    why = "checksum " + std::to_string(crc) + " does not match the announced " +
          std::to_string(header_.grid_crc32);
  } else {
    try {
      common::validate_grid(a.grid);  // resolution and origin finite, values -1..100
    } catch (const std::invalid_argument& e) {
      why = e.what();
    }
  }
  if (!why.empty()) {
    const int64_t id = grid_id_;
    grid_id_ = 0;
    chunk_count_ = received_ = 0;
    return {Outcome::kCorrupt, "grid " + std::to_string(id) + " dropped: " + why};
  }
  complete_ = true;
  done_ = std::move(a);
  return {Outcome::kCompleted, {}};
}

std::optional<AssembledGrid> GridAssembler::take() {
  std::optional<AssembledGrid> g = std::move(done_);
  done_.reset();
  return g;
}

std::size_t GridSender::send(const common::OccupancyGrid& grid, int64_t utime_us,
                             const orchard::datum_t& datum) {
  grid_id_ = std::max(grid_id_ + 1, utime_us);  // unique across sender restarts
  chunks_ = make_grid_chunks(grid, grid_id_, utime_us, datum, config_.chunk_cells);
  return republish();
}

std::size_t GridSender::republish() {
  std::size_t bytes = 0;
  PacedPublisher out(lcm_, channels::kGridChunk, signer_, config_.pacing, scratch_);
  for (orchard::grid_chunk_t& c : chunks_) {
    bytes += out.publish(c);
    ++sent_;
  }
  return bytes;
}

}  // namespace orchard::lcm_adapt
