#include "lcm_adapt/signing.hpp"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/clock.hpp"

namespace orchard::lcm_adapt {

namespace {

/// sodium_init() is idempotent and thread-safe; it must run before randombytes.
void ensure_sodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium: sodium_init failed");
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string mode_text(mode_t mode) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "%04o", static_cast<unsigned>(mode & 07777));
  return buf;
}

/// Parses 64 hex characters (one trailing newline allowed) or 32 raw bytes.
std::optional<Key> parse_key(const std::string& bytes, std::string& why) {
  Key key{};
  std::string text = bytes;
  if (!text.empty() && text.back() == '\n') text.pop_back();
  if (text.size() == 2 * kKeyBytes) {
    bool hex = true;
    for (std::size_t i = 0; i < kKeyBytes && hex; ++i) {
      const int hi = hex_value(text[2 * i]);
      const int lo = hex_value(text[2 * i + 1]);
      hex = hi >= 0 && lo >= 0;
      key[i] = static_cast<unsigned char>(hi * 16 + lo);
    }
    if (hex) return key;
  }
  if (bytes.size() == kKeyBytes) {
    std::memcpy(key.data(), bytes.data(), kKeyBytes);
    return key;
  }
  why = "holds " + std::to_string(bytes.size()) +
        " bytes; expected 64 hex characters (one optional newline) or 32 raw bytes";
  return std::nullopt;
}

}  // namespace

Mac hmac_sha256(const void* key, std::size_t key_len, const void* data, std::size_t len) {
  ensure_sodium();
  crypto_auth_hmacsha256_state st;
  crypto_auth_hmacsha256_init(&st, static_cast<const unsigned char*>(key), key_len);
  crypto_auth_hmacsha256_update(&st, static_cast<const unsigned char*>(data), len);
  Mac mac{};
  crypto_auth_hmacsha256_final(&st, mac.data());
  return mac;
}

Mac message_mac(const Key& key, const std::string& channel, const unsigned char* encoding,
                std::size_t len) {
  crypto_auth_hmacsha256_state st;
  crypto_auth_hmacsha256_init(&st, key.data(), key.size());
  // The NUL separates channel from encoding, so "AB"+"C..." differs from "A"+"BC...".
  crypto_auth_hmacsha256_update(&st, reinterpret_cast<const unsigned char*>(channel.c_str()),
                                channel.size() + 1);
  crypto_auth_hmacsha256_update(&st, encoding, len);
  Mac mac{};
  crypto_auth_hmacsha256_final(&st, mac.data());
  return mac;
}

int64_t signing_timestamp_10us(int64_t unix_ns) {
  const int64_t t = (unix_ns - kSigningEpochUnixS * 1'000'000'000) / 10'000;
  if (t < 1) return 1;
  return t > kTimestampMax10us ? kTimestampMax10us : t;
}

int64_t signing_now_10us() {
  return signing_timestamp_10us(common::kernel_clock_ns(CLOCK_REALTIME));
}

KeyLoad load_key_file(const std::string& path) {
  const auto fail = [&](const std::string& why) { return KeyLoad{std::nullopt, "key file " + path + ": " + why}; };
  // O_NOFOLLOW is not used: a symlink to a 0600 regular file is how keys are often deployed;
  // what is checked is the file that is read (fstat of the open descriptor).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return fail(std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    return fail(std::string("stat: ") + std::strerror(e));
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    return fail("not a regular file");
  }
  const mode_t perm = st.st_mode & 07777;
  if (perm != 0600 && perm != 0400) {
    ::close(fd);
    return fail("mode " + mode_text(perm) + "; must be 0600 or 0400 (install -m 0600)");
  }
  if (st.st_size > 256) {
    ::close(fd);
    return fail("holds " + std::to_string(st.st_size) + " bytes; expected 64 hex or 32 raw");
  }
  std::string bytes(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  bytes.resize(got);
  std::string why;
  auto key = parse_key(bytes, why);
  sodium_memzero(bytes.data(), bytes.size());
  if (!key) return fail(why);
  return KeyLoad{key, {}};
}

std::string write_key_file(const std::string& path) {
  ensure_sodium();
  Key key{};
  randombytes_buf(key.data(), key.size());
  char hex[2 * kKeyBytes + 2];
  sodium_bin2hex(hex, sizeof hex - 1, key.data(), key.size());
  hex[2 * kKeyBytes] = '\n';
  hex[2 * kKeyBytes + 1] = '\0';
  sodium_memzero(key.data(), key.size());
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return "key file " + path + ": " + std::strerror(errno);
  // The umask may only remove bits; 0600 is set explicitly in case it was wider.
  bool ok = ::fchmod(fd, 0600) == 0;
  ok = ok && ::write(fd, hex, 2 * kKeyBytes + 1) == static_cast<ssize_t>(2 * kKeyBytes + 1);
  ok = ok && ::fsync(fd) == 0;
  const int e = errno;
  ok = (::close(fd) == 0) && ok;
  sodium_memzero(hex, sizeof hex);
  if (!ok) return "key file " + path + ": write failed: " + std::strerror(e);
  return {};
}

Signer::Signer(const Key& key, int8_t link_id) : key_(key), link_id_(link_id) {
  if (link_id < 1) throw std::invalid_argument("Signer: link_id must be 1..127");
  ensure_sodium();
}

int64_t Signer::next_timestamp(int64_t now_10us) {
  int64_t last = last_10us_.load(std::memory_order_relaxed);
  int64_t next = 0;
  do {
    next = now_10us > last ? now_10us : last + 1;
  } while (!last_10us_.compare_exchange_weak(last, next, std::memory_order_relaxed));
  return next;
}

const char* to_string(SigCheck c) {
  switch (c) {
    case SigCheck::kAccepted: return "accepted";
    case SigCheck::kUnsigned: return "unsigned";
    case SigCheck::kBadMac: return "bad mac";
    case SigCheck::kUnknownLink: return "unknown link";
    case SigCheck::kStale: return "stale timestamp";
    case SigCheck::kReplayed: return "replayed timestamp";
    case SigCheck::kNoKey: return "no key";
  }
  return "?";
}

Verifier::Verifier(const Key& key, const VerifierConfig& config) : key_(key), config_(config) {
  if (!std::isfinite(config.window_s) || config.window_s <= 0.0) {
    throw std::invalid_argument("VerifierConfig: window_s must be finite and > 0");
  }
  ensure_sodium();
}

Verifier Verifier::no_key(std::string why) {
  Verifier v;
  v.no_key_reason_ = std::move(why);
  return v;
}

Verifier verifier_for(const LinkSecurity& s) {
  if (s.key) return Verifier(*s.key, s.verifier);
  return Verifier::no_key(s.key_error);
}

std::string auth_mode(const LinkSecurity& s) {
  if (s.insecure) return "insecure";
  return s.key ? "signed" : "refusing: " + s.key_error;
}

bool Verifier::is_zero(const void* p, std::size_t n) {
  return sodium_is_zero(static_cast<const unsigned char*>(p), n) == 1;
}

bool Verifier::mac_equal(const Mac& mac, const void* hmac) {
  return sodium_memcmp(mac.data(), hmac, mac.size()) == 0;  // constant time
}

int64_t Verifier::rejected() const {
  int64_t n = 0;
  for (std::size_t i = 1; i < counts_.size(); ++i) n += counts_[i];
  return n;
}

SigVerdict Verifier::count(SigVerdict v) {
  ++counts_[static_cast<std::size_t>(v.check)];
  return v;
}

SigVerdict Verifier::check(const std::string& channel, int8_t link_id, int64_t ts_10us,
                           bool mac_ok, int64_t now_10us) {
  if (!mac_ok) return count({SigCheck::kBadMac, "bad mac (tampered, or signed with another key)"});
  if (!config_.allowed_links.empty()) {
    bool known = false;
    for (int l : config_.allowed_links) known = known || l == link_id;
    if (!known) return count({SigCheck::kUnknownLink, "unknown link " + std::to_string(link_id)});
  }
  const auto window_10us = static_cast<int64_t>(config_.window_s * 1e5);
  const int64_t skew_10us = ts_10us - now_10us;
  if (skew_10us > window_10us || skew_10us < -window_10us) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "stale timestamp: %.3f s %s the receiver (window %.3f s)",
                  std::fabs(static_cast<double>(skew_10us)) * 1e-5,
                  skew_10us > 0 ? "ahead of" : "behind", config_.window_s);
    return count({SigCheck::kStale, buf});
  }
  auto [it, fresh] = last_10us_.try_emplace({link_id, channel}, ts_10us);
  if (!fresh) {
    if (ts_10us <= it->second) {
      return count({SigCheck::kReplayed, "replayed timestamp " + std::to_string(ts_10us) +
                                             " (link " + std::to_string(link_id) + " last " +
                                             std::to_string(it->second) + ")"});
    }
    it->second = ts_10us;
  }
  return count({SigCheck::kAccepted, {}});
}

}  // namespace orchard::lcm_adapt
