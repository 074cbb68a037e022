#pragma once
/// The sending side of chunked path delivery: publishes a path as PATH_CHUNK messages, paced so
/// that a receiver's socket buffer is not overrun, keeps the encoded chunks of the latest path,
/// and re-sends the chunks a PATH_REQUEST names. Used by the planner and every tool that
/// publishes a path. With a Signer every chunk is signed when it goes out, re-sends included
/// (a re-sent chunk carries a fresh timestamp, so the receiver's replay check lets it through).

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/path.hpp"
#include "lcm_adapt/decode.hpp"
#include "lcm_adapt/paced_publish.hpp"
#include "lcm_adapt/path_chunks.hpp"
#include "lcm_adapt/signing.hpp"

namespace orchard::lcm_adapt {

struct PathSenderConfig {
  int chunk_samples = kDefaultChunkSamples;  ///< samples per PATH_CHUNK
  PacingConfig pacing{};                     ///< chunks per burst and the pause between bursts
  std::optional<common::Datum> datum;        ///< stamped into every chunk (nullopt: not stated)
};

class PathSender {
 public:
  /// `signer`: signs each chunk as published (nullptr: unsigned); must outlive the sender.
  PathSender(lcm::LCM& lcm, const PathSenderConfig& config, Signer* signer = nullptr);

  /// Keeps and publishes the whole path (blocks for about chunks / burst x pause).
  void send(const common::Path& path, int64_t path_id, int64_t utime_us);
  /// Publishes every chunk of the held path again.
  void republish();
  /// Answers a PATH_REQUEST (raw bytes): re-sends the named chunks of the held path. Returns
  /// the number re-sent (0 for another path id), or why the message is malformed.
  Decoded<int> on_request(const void* buf, std::size_t len, const Limits& limits);

  int64_t path_id() const { return path_id_; }
  std::size_t chunk_count() const { return chunks_.size(); }
  /// Bytes of the held path on the wire (sum of its encoded chunks).
  std::size_t bytes() const;
  int64_t chunks_resent() const { return resent_; }

 private:
  lcm::LCM& lcm_;
  PathSenderConfig config_;
  Signer* signer_;
  int64_t path_id_ = 0;
  std::vector<orchard::path_chunk_t> chunks_;
  std::vector<unsigned char> scratch_;
  int64_t resent_ = 0;
};

}  // namespace orchard::lcm_adapt
