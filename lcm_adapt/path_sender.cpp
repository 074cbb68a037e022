#include "lcm_adapt/path_sender.hpp"

#include <orchard_lcm/channels.hpp>

namespace orchard::lcm_adapt {

PathSender::PathSender(lcm::LCM& lcm, const PathSenderConfig& config, Signer* signer)
    : lcm_(lcm), config_(config), signer_(signer) {}

void PathSender::send(const common::Path& path, int64_t path_id, int64_t utime_us) {
  chunks_ = make_chunks(path, path_id, utime_us, config_.chunk_samples, config_.datum);
  path_id_ = path_id;
  republish();
}

void PathSender::republish() {
  PacedPublisher out(lcm_, channels::kPathChunk, signer_, config_.pacing, scratch_);
  for (orchard::path_chunk_t& c : chunks_) out.publish(c);
}

Decoded<int> PathSender::on_request(const void* buf, std::size_t len, const Limits& limits) {
  const auto req = decode_path_request(buf, len, limits);
  if (!req) return Decoded<int>::failure(req.error);
  // A request for another sender's path is not an error: it is simply not ours to answer.
  if (req.value->path_id != path_id_ || chunks_.empty()) return Decoded<int>::success(0);
  for (const int32_t i : req.value->missing) {
    if (i < 0 || static_cast<std::size_t>(i) >= chunks_.size()) {
      return Decoded<int>::failure("PATH_REQUEST chunk index " + std::to_string(i) + " outside [0, " +
                                   std::to_string(chunks_.size()) + ")");
    }
  }
  PacedPublisher out(lcm_, channels::kPathChunk, signer_, config_.pacing, scratch_);
  int n = 0;
  for (const int32_t i : req.value->missing) {
    out.publish(chunks_[static_cast<std::size_t>(i)]);
    ++n;
  }
  resent_ += n;
  return Decoded<int>::success(n);
}

std::size_t PathSender::bytes() const {
  std::size_t n = 0;
  for (const auto& c : chunks_) n += static_cast<std::size_t>(c.getEncodedSize());
  return n;
}

}  // namespace orchard::lcm_adapt
