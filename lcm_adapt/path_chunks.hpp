#pragma once
/// Chunked path delivery: a path of any length as path_chunk_t messages well under a datagram,
/// a whole-path CRC-32, and the receiver's assembler (bounded storage, duplicate/foreign chunk
/// accounting, the list of chunks still missing for a resend request).

#include <orchard/path_chunk_t.hpp>
#include <orchard/path_request_t.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "common/path.hpp"
#include "lcm_adapt/decode.hpp"

namespace orchard::lcm_adapt {

/// CRC-32 (common/crc32.hpp) of the samples in their wire order: x, y, yaw, curvature, speed, s as IEEE-754
/// little-endian doubles, then the segment kind byte, sample after sample.
uint32_t path_crc32(std::span<const common::PathSample> samples);

/// 1000 samples x 49 bytes + header: about 49 KB per datagram, under the 64 KB UDP limit.
inline constexpr int kDefaultChunkSamples = 1000;

/// The path as chunk_count = ceil(n / chunk_samples) messages (at least one), each stamped
/// with `datum` (nullopt: not stated).
std::vector<orchard::path_chunk_t> make_chunks(const common::Path& path, int64_t path_id,
                                               int64_t utime_us,
                                               int chunk_samples = kDefaultChunkSamples,
                                               const std::optional<common::Datum>& datum = {});

struct AssemblerConfig {
  Limits limits;                  ///< max_path_samples bounds the storage
  double stall_timeout_s = 5.0;   ///< an incomplete path with no new chunk this long is dropped
};

/// What the assembler holds (the controller's status reports it).
struct AssemblyState {
  int64_t path_id = 0;            ///< 0: nothing received yet
  int32_t total_samples = 0;
  int32_t chunk_count = 0;
  int32_t chunks_received = 0;
  uint32_t crc32 = 0;             ///< announced by the sender
  bool complete = false;          ///< every chunk in and the checksum matched
  double length_m = 0.0;          ///< arc length, once complete
  int32_t missing() const { return chunk_count - chunks_received; }
};

/// Assembles one path at a time from PATH_CHUNK messages. Not real-time: runs on the LCM thread.
class PathAssembler {
 public:
  explicit PathAssembler(const AssemblerConfig& config);

  enum class Outcome {
    kAccepted,    ///< stored; more chunks to come
    kCompleted,   ///< this chunk completed the path: take() it
    kDuplicate,   ///< already held (a resend or a re-publish)
    kForeign,     ///< another path id while one is being assembled: ignored
    kInvalid,     ///< inconsistent header or samples (see error); the assembly is unchanged
    kCorrupt,     ///< all chunks in but the checksum or the samples failed: assembly dropped
  };
  struct Result {
    Outcome outcome = Outcome::kInvalid;
    std::string error;
  };
  /// Adds one decoded chunk received at monotonic `now_ns`.
  Result add(const orchard::path_chunk_t& chunk, int64_t now_ns);
  /// The completed path (once, after kCompleted); nullopt otherwise.
  std::optional<common::Path> take();

  /// True when an incomplete assembly has seen no chunk for stall_timeout_s: drop() it.
  bool stalled(int64_t now_ns) const;
  /// Forgets the incomplete assembly (the next path id may start).
  void drop();
  /// Chunk indices still missing, at most `max`.
  std::vector<int32_t> missing(std::size_t max) const;
  /// A resend request for the missing chunks (at most limits.max_missing_chunks of them).
  orchard::path_request_t request(int64_t utime_us) const;
  /// Nanoseconds since the last accepted chunk.
  int64_t idle_ns(int64_t now_ns) const { return now_ns - last_chunk_ns_; }

  const AssemblyState& state() const { return state_; }
  bool assembling() const { return state_.path_id != 0 && !state_.complete; }
  int64_t foreign_chunks() const { return foreign_; }

 private:
  Result start(const orchard::path_chunk_t& chunk);
  std::optional<std::string> check_header(const orchard::path_chunk_t& c) const;
  Result finish();

  AssemblerConfig config_;
  AssemblyState state_;
  int32_t chunk_samples_ = 0;
  std::vector<common::PathSample> samples_;
  std::vector<uint8_t> have_;
  std::optional<common::Path> done_;
  int64_t last_chunk_ns_ = 0;
  int64_t foreign_ = 0;
};

}  // namespace orchard::lcm_adapt
