#pragma once
/// Message authentication modelled on MAVLink 2 message signing. A signed message carries
/// `orchard.signature_t sig`: the sender's link_id, a 48-bit timestamp in 10 us units since
/// 2015-01-01 00:00 UTC (MAVLink 2's epoch) that strictly increases per sender, and
/// HMAC-SHA256 (libsodium) under a shared 32-byte key over
///     channel name || 0x00 || LCM encoding of the message with sig.hmac zeroed.
/// link_id and timestamp are inside what is signed; the channel is too, so a signed STOP on
/// CONTROL_REQUEST cannot be replayed as another channel's message. An all-zero sig is unsigned.
///
/// Generic over any lcm-gen type with a `sig` field (path_t, path_chunk_t, grid_map_t,
/// control_request_t, plan_request_t, and any later one): `signer.sign(channel, msg)` and
/// `verifier.verify(channel, msg, now_10us)` need no per-type code.
///
/// Key file (default /etc/orchard/lcm.key): a regular file of mode 0600 or 0400 holding the
/// key either as 64 hexadecimal characters (optionally followed by one newline; what
/// `openssl rand -hex 32` prints) or as exactly 32 raw bytes.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace orchard::lcm_adapt {

inline constexpr const char* kDefaultKeyFile = "/etc/orchard/lcm.key";
inline constexpr std::size_t kKeyBytes = 32;
inline constexpr std::size_t kMacBytes = 32;
/// 2015-01-01 00:00:00 UTC as Unix time [s] (MAVLink 2's signing epoch).
inline constexpr int64_t kSigningEpochUnixS = 1'420'070'400;
inline constexpr int64_t kTimestampMax10us = (int64_t{1} << 48) - 1;

using Key = std::array<unsigned char, kKeyBytes>;
using Mac = std::array<unsigned char, kMacBytes>;

/// HMAC-SHA256 of `data` under a key of any length (RFC 2104; libsodium's
/// crypto_auth_hmacsha256 with its init/update/final API).
Mac hmac_sha256(const void* key, std::size_t key_len, const void* data, std::size_t len);

/// The signed MAC of one message: over channel || 0x00 || encoding (encoding's hmac zeroed).
Mac message_mac(const Key& key, const std::string& channel, const unsigned char* encoding,
                std::size_t len);

/// Unix time [ns] -> signature timestamp [10 us since 2015-01-01], clamped to 48 bits.
int64_t signing_timestamp_10us(int64_t unix_ns);
/// Current CLOCK_REALTIME as a signature timestamp. Always the real clock, never a simulated
/// one: sender and receiver compare it across processes.
int64_t signing_now_10us();

/// A key or why there is none (the reason names the file).
struct KeyLoad {
  std::optional<Key> key;
  std::string error;
  bool ok() const { return key.has_value(); }
};

/// Reads a key file: refuses a path that is missing, not a regular file, of a mode other than
/// 0600/0400, or of the wrong length/content.
KeyLoad load_key_file(const std::string& path);
/// Writes a fresh random key (hex, one line) to `path` with mode 0600, created exclusively
/// (an existing file is an error). Returns "" or why not, naming the file.
std::string write_key_file(const std::string& path);

namespace detail {

/// The encoding of `m` with its hmac zeroed. `m` is restored before returning.
template <class Msg>
std::vector<unsigned char> encode_for_mac(Msg& m) {
  decltype(m.sig.hmac) saved;
  std::memcpy(saved, m.sig.hmac, sizeof saved);
  std::memset(m.sig.hmac, 0, sizeof m.sig.hmac);
  std::vector<unsigned char> buf(static_cast<std::size_t>(m.getEncodedSize()));
  const int n = m.encode(buf.data(), 0, static_cast<int>(buf.size()));
  std::memcpy(m.sig.hmac, saved, sizeof saved);
  buf.resize(n < 0 ? 0 : static_cast<std::size_t>(n));
  return buf;
}

static_assert(kMacBytes == 32);

}  // namespace detail

/// Signs messages as one link. Timestamps strictly increase across every message it signs
/// (several in the same 10 us get consecutive values, as MAVLink 2 does). Thread-safe.
class Signer {
 public:
  /// `link_id`: this sender's id (1..127; one per process kind, see kLink*).
  Signer(const Key& key, int8_t link_id);

  /// Fills m.sig (link_id, timestamp, hmac) for publication on `channel`.
  template <class Msg>
  void sign(const std::string& channel, Msg& m) {
    sign_at(channel, m, signing_now_10us());
  }
  /// As sign(), with the clock given (tests): the timestamp is max(now, previous + 1).
  template <class Msg>
  void sign_at(const std::string& channel, Msg& m, int64_t now_10us) {
    m.sig.link_id = link_id_;
    m.sig.timestamp_10us = next_timestamp(now_10us);
    const std::vector<unsigned char> enc = detail::encode_for_mac(m);
    const Mac mac = message_mac(key_, channel, enc.data(), enc.size());
    std::memcpy(m.sig.hmac, mac.data(), mac.size());
  }
  int8_t link_id() const { return link_id_; }

 private:
  int64_t next_timestamp(int64_t now_10us);
  Key key_;
  int8_t link_id_;
  std::atomic<int64_t> last_10us_{0};
};

/// Link ids of the project's senders (any 1..127 is valid on the wire).
inline constexpr int8_t kLinkPlanner = 1;
inline constexpr int8_t kLinkMission = 2;
inline constexpr int8_t kLinkMapper = 3;
inline constexpr int8_t kLinkDriveTool = 4;
inline constexpr int8_t kLinkTest = 100;

/// Why a message was refused (kAccepted: it was not).
enum class SigCheck : uint8_t {
  kAccepted = 0,
  kUnsigned,      ///< sig all zero
  kBadMac,        ///< HMAC does not match (tampered, or another key)
  kUnknownLink,   ///< MAC good, but link_id not in VerifierConfig::allowed_links
  kStale,         ///< timestamp outside now +- window
  kReplayed,      ///< timestamp not after the last accepted one of this (link_id, channel)
  kNoKey,         ///< the receiver has no key: it refuses everything (see Verifier::no_key)
};
inline constexpr std::size_t kSigCheckCount = 7;
/// "unsigned", "bad mac", ...
const char* to_string(SigCheck c);

struct VerifierConfig {
  double window_s = 2.0;            ///< accepted clock skew, both ways [s]
  std::vector<int> allowed_links;   ///< link ids accepted; empty = any
};

/// The outcome of one check: accepted, or the reason with a human detail.
struct SigVerdict {
  SigCheck check = SigCheck::kAccepted;
  std::string detail;  ///< "unsigned", "stale timestamp: 3.20 s behind the receiver", ...
  bool ok() const { return check == SigCheck::kAccepted; }
};

/// Checks signatures and keeps the replay state and the per-reason counters. Not thread-safe
/// (one per receiving thread).
class Verifier {
 public:
  Verifier(const Key& key, const VerifierConfig& config);
  /// A verifier without a key: refuses every message with kNoKey and `why` (the key file's
  /// error), so that a receiver that lost its key stays safe and says why.
  static Verifier no_key(std::string why);

  /// Checks m.sig for `channel` at receiver time `now_10us` (signing_now_10us()); accepting
  /// advances the replay state of (link_id, channel). `m` is restored before returning.
  template <class Msg>
  SigVerdict verify(const std::string& channel, Msg& m, int64_t now_10us) {
    if (!key_) return count({SigCheck::kNoKey, "no key: " + no_key_reason_});
    if (is_zero(m.sig.hmac, sizeof m.sig.hmac) && m.sig.timestamp_10us == 0) {
      return count({SigCheck::kUnsigned, "unsigned"});
    }
    const std::vector<unsigned char> enc = detail::encode_for_mac(m);
    const Mac mac = message_mac(*key_, channel, enc.data(), enc.size());
    return check(channel, m.sig.link_id, m.sig.timestamp_10us, mac_equal(mac, m.sig.hmac),
                 now_10us);
  }

  /// Messages refused for `c` so far.
  int64_t count_of(SigCheck c) const { return counts_[static_cast<std::size_t>(c)]; }
  int64_t rejected() const;
  bool has_key() const { return key_.has_value(); }
  /// The key file's error for a verifier made by no_key() ("" otherwise).
  const std::string& no_key_reason() const { return no_key_reason_; }

 private:
  Verifier() = default;
  static bool is_zero(const void* p, std::size_t n);
  static bool mac_equal(const Mac& mac, const void* hmac);
  SigVerdict check(const std::string& channel, int8_t link_id, int64_t ts_10us, bool mac_ok,
                   int64_t now_10us);
  SigVerdict count(SigVerdict v);

  std::optional<Key> key_;
  VerifierConfig config_;
  std::string no_key_reason_;
  std::map<std::pair<int8_t, std::string>, int64_t> last_10us_;
  std::array<int64_t, kSigCheckCount> counts_{};
};

/// A receiver's signature settings (the controller's LCM bridge, the planner service): with
/// `key` every signed input must verify; without one (and not insecure) every one is refused,
/// `key_error` saying why. `insecure` (--insecure) accepts unsigned messages: the only opt-out.
struct LinkSecurity {
  std::optional<Key> key;
  std::string key_error = "no key configured";
  bool insecure = false;
  VerifierConfig verifier;
};

/// The verifier `s` asks for: under its key, else one that refuses everything saying
/// `key_error` (with `insecure` the receiver checks nothing and needs none).
Verifier verifier_for(const LinkSecurity& s);
/// "insecure", "signed", or "refusing: <key_error>" (CONTROLLER_STATUS.auth_mode).
std::string auth_mode(const LinkSecurity& s);

}  // namespace orchard::lcm_adapt
