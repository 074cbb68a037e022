// Cost of message signing (lcm_adapt/signing.hpp) per message: sign and verify of a
// CONTROL_REQUEST and of a 10^4-sample path chunk, beside the plain LCM encode of the same
// message (what every publisher pays anyway). The fastest of repeated runs (the machine is
// shared: the minimum is the cost, the rest is waiting for a core).
//   orchard_signing_bench [--repeat N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "lcm_adapt/path_chunks.hpp"
#include "lcm_adapt/signing.hpp"

namespace la = orchard::lcm_adapt;
using Clock = std::chrono::steady_clock;

namespace {

template <class Fn>
double min_us(int repeat, int per_run, Fn fn) {
  std::vector<double> us;
  for (int r = 0; r < repeat; ++r) {
    const auto t0 = Clock::now();
    for (int i = 0; i < per_run; ++i) fn(i);
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / per_run);
  }
  return *std::min_element(us.begin(), us.end());
}

template <class Msg>
void measure(const char* name, const char* channel, Msg msg, const la::Key& key, int repeat,
             int per_run) {
  la::Signer signer(key, la::kLinkTest);
  std::vector<unsigned char> buf(static_cast<std::size_t>(msg.getEncodedSize()));
  const double encode = min_us(repeat, per_run, [&](int) {
    msg.encode(buf.data(), 0, static_cast<int>(buf.size()));
  });
  const double sign = min_us(repeat, per_run, [&](int) { signer.sign(channel, msg); });
  // Verify fresh messages (each one newer than the last), as a receiver sees them.
  std::vector<Msg> signed_msgs(static_cast<std::size_t>(per_run), msg);
  la::Verifier verifier(key, {});
  int64_t now = la::signing_now_10us();
  double verify = 1e300;
  int refused = 0;
  for (int r = 0; r < repeat; ++r) {
    for (auto& m : signed_msgs) signer.sign(channel, m);
    now = la::signing_now_10us();
    const auto t0 = Clock::now();
    for (auto& m : signed_msgs) refused += verifier.verify(channel, m, now).ok() ? 0 : 1;
    verify = std::min(verify, std::chrono::duration<double, std::micro>(Clock::now() - t0).count() /
                                  per_run);
  }
  std::printf("%-28s %9zu bytes  encode %9.2f us  sign %9.2f us  verify %9.2f us  (refused %d)\n",
              name, buf.size(), encode, sign, verify, refused);
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 15;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--repeat") == 0) repeat = std::max(1, std::atoi(argv[i + 1]));
  }
  std::mt19937 rng(7);
  la::Key key{};
  for (auto& b : key) b = static_cast<unsigned char>(rng());

  orchard::control_request_t req{};
  req.utime = 1;
  req.command = orchard::control_request_t::CMD_START;
  req.path_id = 42;
  measure("CONTROL_REQUEST", "CONTROL_REQUEST", req, key, repeat, 2000);

  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 10'000; ++i) pts.emplace_back(0.05 * i, 0.2 * std::sin(0.002 * i));
  const auto chunk =
      la::make_chunks(orchard::common::Path::from_points(pts, 1.0), 9, 1, 10'000).front();
  measure("PATH_CHUNK 10^4 samples", "PATH_CHUNK", chunk, key, repeat, 20);
  measure("PATH_CHUNK 1000 (default)", "PATH_CHUNK",
          la::make_chunks(orchard::common::Path::from_points(pts, 1.0), 9, 1).front(), key,
          repeat, 100);
  return 0;
}
