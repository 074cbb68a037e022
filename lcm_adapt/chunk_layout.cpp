#include "lcm_adapt/chunk_layout.hpp"

#include <algorithm>

namespace orchard::lcm_adapt {

ChunkLayout ChunkLayout::of(int32_t total, int per_chunk) {
  ChunkLayout l;
  l.total = std::max<int32_t>(0, total);
  l.per_chunk = std::max(1, per_chunk);
  l.count = std::max<int32_t>(1, (l.total + l.per_chunk - 1) / l.per_chunk);
  return l;
}

int32_t ChunkLayout::size(int32_t i) const {
  return std::max(0, std::min(per_chunk, total - first(i)));
}

int64_t ChunkPosition::expected_items() const {
  return std::min<int64_t>(items_per_chunk, total_items - chunk_index * items_per_chunk);
}

std::optional<std::string> check_chunk_position(const ChunkPosition& c, std::string_view per_name,
                                                std::size_t max_per_chunk) {
  if (c.items_per_chunk < 1 || static_cast<std::size_t>(c.items_per_chunk) > max_per_chunk) {
    return std::string(per_name) + " " + std::to_string(c.items_per_chunk) + " outside [1, " +
           std::to_string(max_per_chunk) + "]";
  }
  const int64_t count = (c.total_items + c.items_per_chunk - 1) / c.items_per_chunk;
  if (c.chunk_count != count) {
    return "chunk_count " + std::to_string(c.chunk_count) + " should be " + std::to_string(count);
  }
  if (c.chunk_index < 0 || c.chunk_index >= c.chunk_count) {
    return "chunk_index " + std::to_string(c.chunk_index) + " outside [0, " +
           std::to_string(c.chunk_count) + ")";
  }
  return std::nullopt;
}

std::optional<std::string> check_chunk_items(const ChunkPosition& c, int64_t declared,
                                             std::initializer_list<std::size_t> array_sizes,
                                             std::string_view item_name) {
  const int64_t expect = c.expected_items();
  const bool arrays_match = std::all_of(array_sizes.begin(), array_sizes.end(), [&](std::size_t n) {
    return n == static_cast<std::size_t>(expect);
  });
  if (declared == expect && arrays_match) return std::nullopt;
  return "chunk " + std::to_string(c.chunk_index) + " holds " + std::to_string(declared) + " " +
         std::string(item_name) + ", expected " + std::to_string(expect);
}

}  // namespace orchard::lcm_adapt
