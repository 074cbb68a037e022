#pragma once
/// "Chunk i of n over a total of items": the arithmetic every chunked message (PATH_CHUNK,
/// GRID_CHUNK) shares. The sender splits with ChunkLayout; the receiver checks a chunk's
/// header with check_chunk_position and its payload with check_chunk_items before storing it.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

namespace orchard::lcm_adapt {

/// How `total` items split into chunks of `per_chunk`: count = ceil(total / per_chunk), at least
/// one chunk (an empty payload still goes out as one chunk with no items).
struct ChunkLayout {
  int32_t total = 0;      ///< items in the whole message [-]
  int32_t per_chunk = 1;  ///< items per chunk, >= 1 [-]
  int32_t count = 1;      ///< chunks [-]

  /// The layout for `total` items, `per_chunk` clamped to >= 1.
  static ChunkLayout of(int32_t total, int per_chunk);
  /// Index of chunk i's first item.
  int32_t first(int32_t i) const { return i * per_chunk; }
  /// Items chunk i carries (the last one may be short; 0 when total is 0).
  int32_t size(int32_t i) const;
};

/// A received chunk's header as its message states it.
struct ChunkPosition {
  int64_t total_items = 0;
  int64_t items_per_chunk = 0;
  int64_t chunk_count = 0;
  int64_t chunk_index = 0;
  /// Items chunk `chunk_index` must carry (valid once check_chunk_position passed).
  int64_t expected_items() const;
};

/// Checks that items_per_chunk lies in [1, max_per_chunk], chunk_count = ceil(total_items /
/// items_per_chunk) and chunk_index in [0, chunk_count). `per_name` names the per-chunk field
/// in the error ("chunk_cells"). Returns why not, or nullopt. total_items is checked by the
/// caller (its bounds differ per message).
std::optional<std::string> check_chunk_position(const ChunkPosition& c, std::string_view per_name,
                                                std::size_t max_per_chunk);

/// Checks that the chunk's declared item count and every payload array hold exactly
/// c.expected_items(). `item_name` names the items in the error ("cells").
std::optional<std::string> check_chunk_items(const ChunkPosition& c, int64_t declared,
                                             std::initializer_list<std::size_t> array_sizes,
                                             std::string_view item_name);

/// The whole-message CRCs (path_crc32, grid_crc32) run over little-endian records, independent
/// of the host's byte order and of LCM's big-endian encoding. put_le writes the low `bytes`
/// bytes of `u` at `out`; put_le_doubles writes each value's IEEE-754 bits, 8 bytes each, one
/// after another.
inline void put_le(uint64_t u, int bytes, unsigned char* out) {
  for (int i = 0; i < bytes; ++i) out[i] = static_cast<unsigned char>(u >> (8 * i));
}
inline void put_le_doubles(unsigned char* out, std::initializer_list<double> values) {
  for (const double v : values) {
    uint64_t u = 0;
    std::memcpy(&u, &v, sizeof u);
    put_le(u, 8, out);
    out += 8;
  }
}

}  // namespace orchard::lcm_adapt
