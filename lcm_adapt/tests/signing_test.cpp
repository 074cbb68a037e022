// Message signing: the HMAC wrapper against RFC 4231's published vectors, then the signer and
// verifier on real messages (tamper, replay, stale, unsigned, another key, another channel) and
// the key file rules (mode, type, length).
#include "lcm_adapt/signing.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "lcm_adapt/convert.hpp"
#include "lcm_adapt/decode.hpp"
#include "lcm_adapt/path_chunks.hpp"
#include "tests/support/test_dir.hpp"

namespace orchard::lcm_adapt {
namespace {

std::string hex(const Mac& m) {
  static const char* d = "0123456789abcdef";
  std::string s;
  for (unsigned char c : m) {
    s += d[c >> 4];
    s += d[c & 15];
  }
  return s;
}

std::string repeat(unsigned char c, std::size_t n) { return std::string(n, static_cast<char>(c)); }

struct Rfc4231Case {
  std::string key, data, hmac_hex;
};

// RFC 4231 section 4: test cases 1, 2, 3, 4, 6, 7 (case 5 is a truncated MAC).
TEST(HmacSha256, Rfc4231Vectors) {
  std::string key4;
  for (int i = 1; i <= 25; ++i) key4 += static_cast<char>(i);
  const Rfc4231Case cases[] = {
      {repeat(0x0b, 20), "Hi There",
       "b0344c61d8db38535ca8afceaf0bf12b881dc200c9833da726e9376c2e32cff7"},
      {"Jefe", "what do ya want for nothing?",
       "5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843"},
      {repeat(0xaa, 20), repeat(0xdd, 50),
       "773ea91e36800e46854db8ebd09181a72959098b3ef8c122d9635514ced565fe"},
      {key4, repeat(0xcd, 50), "82558a389a443c0ea4cc819899f2083a85f0faa3e578f8077a2e3ff46729665b"},
      {repeat(0xaa, 131), "Test Using Larger Than Block-Size Key - Hash Key First",
       "60e431591ee0b67f0d8a26aacbf5b77f8e0bc6213728c5140546040f0ee37f54"},
      {repeat(0xaa, 131),
       "This is a test using a larger than block-size key and a larger than block-size data. "
       "The key needs to be hashed before being used by the HMAC algorithm.",
       "9b09ffa71b942fcb27635fbcd5b0e944bfdc63644f0713938a7f51535c3a35e2"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(hex(hmac_sha256(c.key.data(), c.key.size(), c.data.data(), c.data.size())),
              c.hmac_hex);
  }
}

Key test_key(unsigned seed) {
  std::mt19937 rng(seed);
  Key k{};
  for (auto& b : k) b = static_cast<unsigned char>(rng());
  return k;
}

// The message MAC is HMAC(key, channel || NUL || encoding with hmac zeroed), nothing else.
TEST(MessageMac, IsHmacOverChannelNulAndEncodingWithHmacZeroed) {
  const Key key = test_key(1);
  Signer signer(key, kLinkTest);
  orchard::control_request_t r{};
  r.utime = 42;
  r.command = orchard::control_request_t::CMD_START;
  r.path_id = 7;
  signer.sign_at("CONTROL_REQUEST", r, 123456);
  EXPECT_EQ(r.sig.link_id, kLinkTest);
  EXPECT_EQ(r.sig.timestamp_10us, 123456);
  orchard::control_request_t zeroed = r;
  std::memset(zeroed.sig.hmac, 0, sizeof zeroed.sig.hmac);
  std::vector<unsigned char> bytes(std::string("CONTROL_REQUEST").size() + 1, 0);
  std::memcpy(bytes.data(), "CONTROL_REQUEST", bytes.size() - 1);
  std::vector<unsigned char> enc(static_cast<std::size_t>(zeroed.getEncodedSize()));
  zeroed.encode(enc.data(), 0, static_cast<int>(enc.size()));
  bytes.insert(bytes.end(), enc.begin(), enc.end());
  const Mac expected = hmac_sha256(key.data(), key.size(), bytes.data(), bytes.size());
  EXPECT_EQ(0, std::memcmp(expected.data(), r.sig.hmac, kMacBytes));
}

TEST(SigningTimestamp, TenMicrosecondsSince2015) {
  EXPECT_EQ(signing_timestamp_10us(kSigningEpochUnixS * 1'000'000'000 + 1'000'000'000), 100'000);
  // 2026-01-01 00:00 UTC = Unix 1767225600 s: 347155200 s after the epoch.
  EXPECT_EQ(signing_timestamp_10us(int64_t{1'767'225'600} * 1'000'000'000),
            int64_t{347'155'200} * 100'000);
  EXPECT_LT(signing_now_10us(), kTimestampMax10us);  // 48 bits last until 2104
}

TEST(Signer, TimestampsStrictlyIncreaseWithinOneTick) {
  Signer s(test_key(2), kLinkTest);
  orchard::control_request_t a{}, b{}, c{};
  s.sign_at("X", a, 1000);
  s.sign_at("X", b, 1000);
  s.sign_at("Y", c, 999);  // a clock step back does not repeat a timestamp either
  EXPECT_EQ(a.sig.timestamp_10us, 1000);
  EXPECT_EQ(b.sig.timestamp_10us, 1001);
  EXPECT_EQ(c.sig.timestamp_10us, 1002);
}

class VerifyTest : public ::testing::Test {
 protected:
  static constexpr int64_t kNow = 400'000'000'000;  // about 2027
  Key key = test_key(3);
  Signer signer{key, kLinkTest};
  Verifier verifier{key, VerifierConfig{}};

  orchard::control_request_t start(int64_t at = kNow) {
    orchard::control_request_t r{};
    r.utime = 5;
    r.command = orchard::control_request_t::CMD_START;
    r.path_id = 11;
    signer.sign_at("CONTROL_REQUEST", r, at);
    return r;
  }
};

TEST_F(VerifyTest, SignedMessageIsAccepted) {
  auto r = start();
  const auto v = verifier.verify("CONTROL_REQUEST", r, kNow);
  EXPECT_TRUE(v.ok()) << v.detail;
  EXPECT_EQ(verifier.count_of(SigCheck::kAccepted), 1);
  EXPECT_EQ(verifier.rejected(), 0);
}

TEST_F(VerifyTest, UnsignedIsRejectedAndCounted) {
  orchard::control_request_t r{};
  r.command = orchard::control_request_t::CMD_START;
  const auto v = verifier.verify("CONTROL_REQUEST", r, kNow);
  EXPECT_EQ(v.check, SigCheck::kUnsigned);
  EXPECT_EQ(v.detail, "unsigned");
  EXPECT_EQ(verifier.count_of(SigCheck::kUnsigned), 1);
}

TEST_F(VerifyTest, ReplayIsRejectedPerLinkAndChannel) {
  auto r = start();
  auto copy = r;
  EXPECT_TRUE(verifier.verify("CONTROL_REQUEST", r, kNow).ok());
  const auto v = verifier.verify("CONTROL_REQUEST", copy, kNow + 10);
  EXPECT_EQ(v.check, SigCheck::kReplayed) << v.detail;
  // An older signed message (captured earlier, sent later) is a replay too.
  orchard::control_request_t older{};
  older.command = orchard::control_request_t::CMD_STOP;
  Signer other_clock(key, kLinkTest);
  other_clock.sign_at("CONTROL_REQUEST", older, kNow - 100);
  EXPECT_EQ(verifier.verify("CONTROL_REQUEST", older, kNow).check, SigCheck::kReplayed);
  // The next message of the same sender goes through.
  auto next = start();
  EXPECT_TRUE(verifier.verify("CONTROL_REQUEST", next, kNow).ok());
  // Another link with an equal timestamp has its own sequence.
  Signer link2(key, 2);
  orchard::control_request_t r2{};
  link2.sign_at("CONTROL_REQUEST", r2, next.sig.timestamp_10us);
  EXPECT_TRUE(verifier.verify("CONTROL_REQUEST", r2, kNow).ok());
  EXPECT_EQ(verifier.count_of(SigCheck::kReplayed), 2);
}

TEST_F(VerifyTest, StaleOutsideTheWindowBothWays) {
  auto early = start(kNow - 250'000);  // 2.5 s behind
  EXPECT_EQ(verifier.verify("CONTROL_REQUEST", early, kNow).check, SigCheck::kStale);
  auto ahead = start(kNow + 250'000);
  const auto v = verifier.verify("CONTROL_REQUEST", ahead, kNow - 10);
  EXPECT_EQ(v.check, SigCheck::kStale);
  EXPECT_NE(v.detail.find("ahead"), std::string::npos) << v.detail;
  auto inside = start(kNow + 390'000);  // 1.9 s ahead of kNow + 200000
  EXPECT_TRUE(verifier.verify("CONTROL_REQUEST", inside, kNow + 200'000).ok());
  EXPECT_EQ(verifier.count_of(SigCheck::kStale), 2);
}

TEST_F(VerifyTest, OtherKeyOrOtherChannelIsABadMac) {
  Signer stranger(test_key(4), kLinkTest);
  orchard::control_request_t r{};
  r.command = orchard::control_request_t::CMD_START;
  stranger.sign_at("CONTROL_REQUEST", r, kNow);
  EXPECT_EQ(verifier.verify("CONTROL_REQUEST", r, kNow).check, SigCheck::kBadMac);
  auto moved = start();
  EXPECT_EQ(verifier.verify("PLAN_REQUEST", moved, kNow).check, SigCheck::kBadMac);
  // A rejected message leaves no replay state behind: the genuine one is still accepted.
  EXPECT_TRUE(verifier.verify("CONTROL_REQUEST", moved, kNow).ok());
}

TEST_F(VerifyTest, UnknownLinkWhenLinksAreListed) {
  Verifier listed(key, VerifierConfig{2.0, {1, 2}});
  auto r = start();
  EXPECT_EQ(listed.verify("CONTROL_REQUEST", r, kNow).check, SigCheck::kUnknownLink);
}

TEST_F(VerifyTest, NoKeyRefusesEverything) {
  Verifier none = Verifier::no_key("key file /nope: No such file or directory");
  auto r = start();
  const auto v = none.verify("CONTROL_REQUEST", r, kNow);
  EXPECT_EQ(v.check, SigCheck::kNoKey);
  EXPECT_NE(v.detail.find("/nope"), std::string::npos);
  EXPECT_FALSE(none.has_key());
}

// A receiver's settings choose its verifier and the auth mode it reports.
TEST_F(VerifyTest, LinkSecurityChoosesTheVerifierAndNamesTheMode) {
  LinkSecurity with_key;
  with_key.key = key;
  Verifier by_key = verifier_for(with_key);
  auto r = start();
  EXPECT_TRUE(by_key.verify("CONTROL_REQUEST", r, kNow).ok());
  EXPECT_EQ(auth_mode(with_key), "signed");

  LinkSecurity without;
  without.key_error = "key file /nope: No such file or directory";
  Verifier refusing = verifier_for(without);
  auto r2 = start(kNow + 1);
  const auto v = refusing.verify("CONTROL_REQUEST", r2, kNow);
  EXPECT_EQ(v.check, SigCheck::kNoKey);
  EXPECT_NE(v.detail.find("/nope"), std::string::npos);
  EXPECT_EQ(auth_mode(without), "refusing: key file /nope: No such file or directory");

  without.insecure = true;
  EXPECT_EQ(auth_mode(without), "insecure");
}

// Every single-byte change of a signed 300-sample path chunk on the wire is refused: the decode
// fails or the signature does not verify, unless the byte is one the decoder does not carry
// (a string's NUL terminator): then the decoded message is the signed one, byte for byte.
TEST_F(VerifyTest, TamperingAnyByteOfAPathChunkIsRejected) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 300; ++i) pts.emplace_back(0.1 * i, 0.01 * i);
  const auto chunks = make_chunks(common::Path::from_points(pts, 1.0), 9, 77, 4096);
  ASSERT_EQ(chunks.size(), 1u);
  orchard::path_chunk_t c = chunks[0];
  signer.sign_at("PATH_CHUNK", c, kNow);
  std::vector<unsigned char> wire(static_cast<std::size_t>(c.getEncodedSize()));
  c.encode(wire.data(), 0, static_cast<int>(wire.size()));
  {
    Verifier fresh(key, {});
    auto d = decode_path_chunk(wire.data(), wire.size(), Limits{});
    ASSERT_TRUE(d) << d.error;
    ASSERT_TRUE(fresh.verify("PATH_CHUNK", *d.value, kNow).ok());
  }
  int decoded_and_refused = 0;
  for (std::size_t i = 0; i < wire.size(); ++i) {
    auto bad = wire;
    bad[i] ^= 0x01;
    auto d = decode_path_chunk(bad.data(), bad.size(), Limits{});
    if (!d) continue;
    Verifier fresh(key, {});
    const auto v = fresh.verify("PATH_CHUNK", *d.value, kNow);
    if (v.ok()) {
      std::vector<unsigned char> again(static_cast<std::size_t>(d.value->getEncodedSize()));
      d.value->encode(again.data(), 0, static_cast<int>(again.size()));
      ASSERT_EQ(again, wire) << "byte " << i << " flipped: another message accepted";
      continue;
    }
    ++decoded_and_refused;
  }
  EXPECT_GT(decoded_and_refused, static_cast<int>(wire.size()) / 2);
}

TEST(KeyFile, WrittenKeyLoadsAndIsMode0600) {
  test_support::TestDir dir;
  const std::string path = dir.file("lcm.key");
  ASSERT_EQ(write_key_file(path), "");
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_EQ(std::filesystem::file_size(path), 65u);
  const KeyLoad k = load_key_file(path);
  ASSERT_TRUE(k.ok()) << k.error;
  // Two keys written are different (randombytes), and an existing file is not overwritten.
  ASSERT_EQ(write_key_file(dir.file("second.key")), "");
  EXPECT_NE(*load_key_file(dir.file("second.key")).key, *k.key);
  EXPECT_NE(write_key_file(path).find(path), std::string::npos);
}

TEST(KeyFile, HexAndRawFormsGiveTheSameKey) {
  test_support::TestDir dir;
  const Key key = test_key(5);
  std::string hex_text;
  for (unsigned char b : key) {
    char buf[3];
    std::snprintf(buf, sizeof buf, "%02X", b);
    hex_text += buf;
  }
  std::ofstream(dir.file("hex.key")) << hex_text;  // no newline, upper case
  std::ofstream(dir.file("raw.key"), std::ios::binary)
      .write(reinterpret_cast<const char*>(key.data()), key.size());
  std::filesystem::permissions(dir / "hex.key", std::filesystem::perms::owner_read);  // 0400
  std::filesystem::permissions(dir / "raw.key",
                               std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  const auto a = load_key_file(dir.file("hex.key"));
  const auto b = load_key_file(dir.file("raw.key"));
  ASSERT_TRUE(a.ok()) << a.error;
  ASSERT_TRUE(b.ok()) << b.error;
  EXPECT_EQ(*a.key, key);
  EXPECT_EQ(*b.key, key);
}

TEST(KeyFile, RefusedWithAReasonNamingTheFile) {
  test_support::TestDir dir;
  const std::string good = dir.file("lcm.key");
  ASSERT_EQ(write_key_file(good), "");
  ::chmod(good.c_str(), 0644);
  auto k = load_key_file(good);
  EXPECT_FALSE(k.ok());
  EXPECT_NE(k.error.find(good), std::string::npos) << k.error;
  EXPECT_NE(k.error.find("mode 0644"), std::string::npos) << k.error;
  ::chmod(good.c_str(), 0640);
  EXPECT_FALSE(load_key_file(good).ok());

  k = load_key_file(dir.path().string());
  EXPECT_NE(k.error.find("not a regular file"), std::string::npos) << k.error;

  k = load_key_file(dir.file("missing.key"));
  EXPECT_NE(k.error.find("No such file"), std::string::npos) << k.error;

  const std::string short_key = dir.file("short.key");
  std::ofstream(short_key) << "00112233\n";
  ::chmod(short_key.c_str(), 0600);
  k = load_key_file(short_key);
  EXPECT_NE(k.error.find("holds 9 bytes"), std::string::npos) << k.error;

  const std::string not_hex = dir.file("nothex.key");
  std::ofstream(not_hex) << std::string(64, 'g') << "\n";
  ::chmod(not_hex.c_str(), 0600);
  EXPECT_FALSE(load_key_file(not_hex).ok());
}

}  // namespace
}  // namespace orchard::lcm_adapt
