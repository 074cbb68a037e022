#include "lcm_adapt/path_sender.hpp"

#include <orchard_lcm/channels.hpp>

#include <thread>

namespace orchard::lcm_adapt {

PathSender::PathSender(lcm::LCM& lcm, const PathSenderConfig& config, Signer* signer)
    : lcm_(lcm), config_(config), signer_(signer) {}

void PathSender::send(const common::Path& path, int64_t path_id, int64_t utime_us) {
  chunks_ = make_chunks(path, path_id, utime_us, config_.chunk_samples, config_.datum);
  path_id_ = path_id;
  republish();
}

void PathSender::publish(std::size_t index, std::size_t& in_burst) {
  orchard::path_chunk_t& c = chunks_[index];
  if (signer_ != nullptr) signer_->sign(channels::kPathChunk, c);
  scratch_.resize(static_cast<std::size_t>(c.getEncodedSize()));
  c.encode(scratch_.data(), 0, static_cast<int>(scratch_.size()));
  lcm_.publish(channels::kPathChunk, scratch_.data(), static_cast<unsigned int>(scratch_.size()));
  if (++in_burst >= static_cast<std::size_t>(std::max(1, config_.burst_chunks))) {
    in_burst = 0;
    if (config_.burst_pause_s > 0.0) {
      std::this_thread::sleep_for(std::chrono::duration<double>(config_.burst_pause_s));
    }
  }
}

void PathSender::republish() {
  std::size_t in_burst = 0;
  for (std::size_t i = 0; i < chunks_.size(); ++i) publish(i, in_burst);
}

Decoded<int> PathSender::on_request(const void* buf, std::size_t len, const Limits& limits) {
  const auto req = decode_path_request(buf, len, limits);
  if (!req) return Decoded<int>::failure(req.error);
  // A request for another sender's path is not an error: it is simply not ours to answer.
  if (req.value->path_id != path_id_ || chunks_.empty()) return Decoded<int>::success(0);
  int n = 0;
  std::size_t in_burst = 0;
  for (const int32_t i : req.value->missing) {
    if (i < 0 || static_cast<std::size_t>(i) >= chunks_.size()) {
      return Decoded<int>::failure("PATH_REQUEST chunk index " + std::to_string(i) + " outside [0, " +
                                   std::to_string(chunks_.size()) + ")");
    }
  }
  for (const int32_t i : req.value->missing) {
    publish(static_cast<std::size_t>(i), in_burst);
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
