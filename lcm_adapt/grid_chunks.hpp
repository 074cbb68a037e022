#pragma once
/// Chunked grid delivery: an occupancy grid of any size as grid_chunk_t messages well under a
/// datagram (GRID_CHUNK), a whole-grid CRC-32, the sender (paced publication of the held grid)
/// and the receiver's assembler. A grid_map_t bigger than the receiver's socket buffer (the
/// kernel default is about 208 KB; the paper's plot at 5 cm is 7.6 MB) is lost silently: every
/// map publisher uses GRID_CHUNK. There is no resend request: the mapper re-publishes its grid
/// each period, so a lost chunk costs one period and never gives a truncated map.

#include <lcm/lcm-cpp.hpp>
#include <orchard/datum_t.hpp>
#include <orchard/grid_chunk_t.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/grid_map.hpp"
#include "lcm_adapt/decode.hpp"
#include "lcm_adapt/paced_publish.hpp"

namespace orchard::lcm_adapt {

/// CRC-32 (common/crc32.hpp) over the grid's header and cells in this order: resolution,
/// origin x, origin y, datum latitude, longitude, height as IEEE-754 little-endian doubles,
/// width and height as little-endian int32, then every cell byte (row-major, x fastest).
uint32_t grid_crc32(const common::OccupancyGrid& grid, const orchard::datum_t& datum);

/// 32768 cells + about 180 bytes of header per datagram: well under the 64 KB UDP limit.
inline constexpr int kDefaultChunkCells = 32'768;

/// The grid as chunk_count = ceil(cells / chunk_cells) messages (at least one), frame "map".
std::vector<orchard::grid_chunk_t> make_grid_chunks(const common::OccupancyGrid& grid,
                                                    int64_t grid_id, int64_t utime_us,
                                                    const orchard::datum_t& datum = {},
                                                    int chunk_cells = kDefaultChunkCells);

/// Decodes GRID_CHUNK bytes (sizes checked against limits before lcm-gen decode).
Decoded<orchard::grid_chunk_t> decode_grid_chunk(const void* buf, std::size_t len,
                                                 const Limits& limits);

/// A grid assembled from its chunks.
struct AssembledGrid {
  int64_t grid_id = 0;
  int64_t utime_us = 0;           ///< stamp of the chunks (the sender's clock)
  orchard::datum_t datum{};       ///< as the chunks state it (all zero = not stated)
  common::OccupancyGrid grid;
};

/// Assembles one grid at a time from GRID_CHUNK messages. A chunk of another grid id starts
/// that grid and abandons an incomplete one (a map publisher's newer grid supersedes its older
/// one; counted). Storage is bounded by limits.max_grid_cells. Runs on the LCM thread.
class GridAssembler {
 public:
  explicit GridAssembler(const Limits& limits) : limits_(limits) {}

  enum class Outcome {
    kAccepted,    ///< stored; more chunks to come
    kCompleted,   ///< this chunk completed the grid: take() it
    kDuplicate,   ///< already held
    kInvalid,     ///< inconsistent header or cells (see error); the assembly is unchanged
    kCorrupt,     ///< all chunks in but the checksum or the grid failed: assembly dropped
  };
  struct Result {
    Outcome outcome = Outcome::kInvalid;
    std::string error;
  };
  Result add(const orchard::grid_chunk_t& chunk);
  /// The completed grid (once, after kCompleted); nullopt otherwise.
  std::optional<AssembledGrid> take();

  bool assembling() const { return grid_id_ != 0 && !complete_; }
  int64_t grid_id() const { return grid_id_; }
  int32_t chunk_count() const { return chunk_count_; }
  int32_t chunks_received() const { return received_; }
  /// Incomplete grids given up because chunks of a newer grid arrived.
  int64_t abandoned() const { return abandoned_; }

 private:
  std::optional<std::string> check_header(const orchard::grid_chunk_t& c) const;
  bool same_grid(const orchard::grid_chunk_t& c) const;
  void start(const orchard::grid_chunk_t& c);
  Result finish();

  Limits limits_;
  orchard::grid_chunk_t header_{};  // the first chunk's header (cells cleared)
  int64_t grid_id_ = 0;
  int32_t chunk_count_ = 0;
  int32_t received_ = 0;
  bool complete_ = false;
  std::vector<int8_t> cells_;
  std::vector<uint8_t> have_;
  std::optional<AssembledGrid> done_;
  int64_t abandoned_ = 0;
};

struct GridSenderConfig {
  int chunk_cells = kDefaultChunkCells;  ///< cells per GRID_CHUNK
  PacingConfig pacing{};                 ///< chunks per burst and the pause between bursts
};

/// Publishes grids as GRID_CHUNK, paced so that a receiver's socket buffer is not overrun, and
/// keeps the encoded chunks of the latest grid. Re-publishing an unchanged grid keeps its grid
/// id, so a receiver that lost chunks of one publication fills them from the next (its
/// assembler counts the rest as duplicates): the resend without a request channel.
class GridSender {
 public:
  /// `signer` (may be nullptr: unsigned) signs every chunk as it goes out, re-publications
  /// included, so a receiver's replay check sees strictly newer timestamps.
  GridSender(lcm::LCM& lcm, const GridSenderConfig& config, Signer* signer = nullptr)
      : lcm_(lcm), config_(config), signer_(signer) {}
  void set_signer(Signer* signer) { signer_ = signer; }
  /// Keeps the grid under a new grid id and publishes it whole (blocks for about chunks /
  /// burst x pause). Returns the bytes put on the wire.
  std::size_t send(const common::OccupancyGrid& grid, int64_t utime_us,
                   const orchard::datum_t& datum = {});
  /// Publishes every chunk of the held grid again, same grid id. Returns the bytes.
  std::size_t republish();
  int64_t grid_id() const { return grid_id_; }
  std::size_t chunk_count() const { return chunks_.size(); }
  std::size_t chunks_sent() const { return sent_; }

 private:
  lcm::LCM& lcm_;
  GridSenderConfig config_;
  Signer* signer_ = nullptr;
  int64_t grid_id_ = 0;
  std::vector<orchard::grid_chunk_t> chunks_;
  std::vector<unsigned char> scratch_;
  std::size_t sent_ = 0;
};

}  // namespace orchard::lcm_adapt
