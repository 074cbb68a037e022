#include "lcm_adapt/paced_publish.hpp"

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "lcm_adapt/decode.hpp"
#include "lcm_adapt/path_chunks.hpp"

namespace orchard::lcm_adapt {
namespace {

Key key_of(unsigned char seed) {
  Key k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<unsigned char>(seed + 7 * i);
  return k;
}

common::Path straight(int n) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < n; ++i) pts.emplace_back(0.05 * i, 0.0);
  return common::Path::from_points(pts, 1.0);
}

// Every message of a paced pass arrives (bursts of 3 over 7 chunks), signed as it went out:
// a receiver's verifier accepts each in order, and the bytes reported are the encoded sizes.
TEST(PacedPublisher, EveryChunkArrivesSignedAndCounted) {
  const std::string url =
      "udpm://239.255.76.67:" + std::to_string(21000 + getpid() % 20000) + "?ttl=0";
  lcm::LCM tx(url), rx(url);
  ASSERT_TRUE(tx.good() && rx.good());
  const std::string channel = "PACED_TEST";
  struct Sink {
    Verifier verifier{key_of(9), VerifierConfig{}};
    std::vector<int32_t> indices;
    int64_t refused = 0;
    std::atomic<int> n{0};
    void on(const lcm::ReceiveBuffer* rb, const std::string& ch) {
      auto c = decode_path_chunk(rb->data, rb->data_size, {});
      if (!c || !verifier.verify(ch, *c.value, signing_now_10us()).ok()) {
        ++refused;
      } else {
        indices.push_back(c.value->chunk_index);
      }
      ++n;
    }
  } sink;
  rx.subscribe(channel, &Sink::on, &sink);
  std::atomic<bool> stop{false};
  std::thread spin([&] {
    while (!stop) rx.handleTimeout(5);
  });

  std::vector<orchard::path_chunk_t> chunks = make_chunks(straight(70), 5, 1, 10);
  ASSERT_EQ(chunks.size(), 7u);
  Signer signer(key_of(9), kLinkTest);
  std::vector<unsigned char> scratch;
  PacedPublisher out(tx, channel, &signer, PacingConfig{3, 0.002}, scratch);
  std::size_t bytes = 0, encoded = 0;
  for (orchard::path_chunk_t& c : chunks) {
    bytes += out.publish(c);
    encoded += static_cast<std::size_t>(c.getEncodedSize());
    EXPECT_NE(c.sig.timestamp_10us, 0);  // signed in place
  }
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (sink.n < 7 && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  stop = true;
  spin.join();
  EXPECT_EQ(bytes, encoded);
  EXPECT_EQ(sink.refused, 0);
  EXPECT_EQ(sink.indices, (std::vector<int32_t>{0, 1, 2, 3, 4, 5, 6}));
}

// Without a signer the messages go out as they are (the receiver sees them unsigned).
TEST(PacedPublisher, WithoutASignerTheSignatureStaysEmpty) {
  const std::string url =
      "udpm://239.255.76.67:" + std::to_string(22000 + getpid() % 20000) + "?ttl=0";
  lcm::LCM tx(url);
  ASSERT_TRUE(tx.good());
  std::vector<orchard::path_chunk_t> chunks = make_chunks(straight(20), 5, 1, 10);
  std::vector<unsigned char> scratch;
  PacedPublisher out(tx, "PACED_TEST_UNSIGNED", nullptr, PacingConfig{0, 0.0}, scratch);
  for (orchard::path_chunk_t& c : chunks) {
    EXPECT_EQ(out.publish(c), static_cast<std::size_t>(c.getEncodedSize()));
    EXPECT_EQ(c.sig.timestamp_10us, 0);
  }
  Verifier verifier(key_of(9), VerifierConfig{});
  EXPECT_EQ(verifier.verify("PACED_TEST_UNSIGNED", chunks[0], signing_now_10us()).check,
            SigCheck::kUnsigned);
}

}  // namespace
}  // namespace orchard::lcm_adapt
