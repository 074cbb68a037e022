// Path delivery over LCM udpm loopback: the chunked form (PATH_CHUNK + PATH_REQUEST resends,
// lcm_adapt) beside the old single path_t message, for 10^4, 10^5 and 10^6 samples. Two LCM
// instances (two sockets, as two processes would have) on a port of this run's own. Prints
// time to a complete, checksum-verified path, bytes on the wire, chunks re-sent; the old form
// prints LOST when the message never arrives within the wait.
//   orchard_path_delivery_bench [--port N] [--samples 10000,100000,1000000]
#include <lcm/lcm-cpp.hpp>
#include <orchard_lcm/channels.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "lcm_adapt/convert.hpp"
#include "lcm_adapt/path_chunks.hpp"
#include "lcm_adapt/path_sender.hpp"

namespace la = orchard::lcm_adapt;
namespace ch = orchard::channels;
using Clock = std::chrono::steady_clock;

namespace {

orchard::common::Path lane(int n) {
  std::vector<Eigen::Vector2d> pts;
  pts.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) pts.emplace_back(0.05 * i, 0.2 * std::sin(0.002 * i));
  return orchard::common::Path::from_points(pts, 1.0);
}

/// The receiving side: assembles chunks, asks for missing ones like the controller does.
struct Receiver {
  explicit Receiver(const std::string& url) : lcm(url) {
    lcm.subscribe(ch::kPathChunk, &Receiver::on_chunk, this);
    lcm.subscribe(ch::kPath, &Receiver::on_path, this);
  }
  void on_chunk(const lcm::ReceiveBuffer* rb, const std::string&) {
    const auto c = la::decode_path_chunk(rb->data, rb->data_size, limits);
    if (!c) return;
    if (assembler.add(*c.value, Clock::now().time_since_epoch().count()).outcome ==
        la::PathAssembler::Outcome::kCompleted) {
      done_id = assembler.state().path_id;
    }
  }
  void on_path(const lcm::ReceiveBuffer* rb, const std::string&) {
    const auto p = la::decode_path(rb->data, rb->data_size, limits);
    if (p) single_samples = static_cast<int64_t>(p.value->size());
  }
  void spin(const std::atomic<bool>& stop) {
    int64_t last_req = 0;
    while (!stop) {
      lcm.handleTimeout(2);
      const int64_t now = Clock::now().time_since_epoch().count();
      if (assembler.assembling() && assembler.idle_ns(now) > 200'000'000 && now - last_req > 200'000'000) {
        const orchard::path_request_t r = assembler.request(0);
        lcm.publish(ch::kPathRequest, &r);
        last_req = now;
        ++requests;
      }
    }
  }
  lcm::LCM lcm;
  la::Limits limits;
  la::PathAssembler assembler{{}};
  std::atomic<int64_t> done_id{0};
  std::atomic<int64_t> single_samples{0};
  std::atomic<int64_t> requests{0};
};

struct Answerer {
  la::PathSender* sender;
  std::mutex* mu;
  void on(const lcm::ReceiveBuffer* rb, const std::string&) {
    std::lock_guard<std::mutex> lock(*mu);
    sender->on_request(rb->data, rb->data_size, {});
  }
};

}  // namespace

int main(int argc, char** argv) {
  int port = 26000 + static_cast<int>(::getpid() % 3000);
  std::vector<int> sizes = {10'000, 100'000, 1'000'000};
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--port") == 0) port = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--samples") == 0) {
      sizes.clear();
      for (char* t = std::strtok(argv[i + 1], ","); t; t = std::strtok(nullptr, ",")) sizes.push_back(std::atoi(t));
    }
  }
  const std::string url = "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
  lcm::LCM tx(url);
  Receiver rx(url);
  if (!tx.good() || !rx.lcm.good()) {
    std::fprintf(stderr, "cannot open LCM at %s\n", url.c_str());
    return 2;
  }
  la::PathSender sender(tx, {});
  std::mutex sender_mu;
  Answerer answerer{&sender, &sender_mu};
  tx.subscribe(ch::kPathRequest, &Answerer::on, &answerer);
  std::atomic<bool> stop{false};
  std::thread rx_thread([&] { rx.spin(stop); });
  std::atomic<bool> tx_stop{false};
  std::thread tx_thread([&] {
    while (!tx_stop) tx.handleTimeout(5);
  });
  std::printf("path delivery over %s (loopback)\n", url.c_str());
  std::printf("%10s  %-14s %12s %10s %8s %8s  %s\n", "samples", "form", "bytes", "time_s", "chunks", "resent", "result");
  int64_t id = 100;
  for (const int n : sizes) {
    const orchard::common::Path path = lane(n);
    // Chunked.
    ++id;
    const auto t0 = Clock::now();
    {
      std::lock_guard<std::mutex> lock(sender_mu);
      sender.send(path, id, 0);
    }
    const auto deadline = t0 + std::chrono::seconds(60);
    while (rx.done_id != id && Clock::now() < deadline) std::this_thread::sleep_for(std::chrono::microseconds(200));
    const double dt = std::chrono::duration<double>(Clock::now() - t0).count();
    const bool ok = rx.done_id == id;
    std::printf("%10d  %-14s %12zu %10.3f %8zu %8lld  %s\n", n, "PATH_CHUNK", sender.bytes(), dt,
                sender.chunk_count(), static_cast<long long>(sender.chunks_resent()),
                ok ? "complete, CRC-32 verified" : "INCOMPLETE after 60 s");
    // The old single message.
    rx.single_samples = 0;
    const orchard::path_t m = la::to_message(path, id, 0);
    const auto t1 = Clock::now();
    tx.publish(ch::kPath, &m);
    const auto d1 = t1 + std::chrono::seconds(3);
    while (rx.single_samples != n && Clock::now() < d1) std::this_thread::sleep_for(std::chrono::microseconds(200));
    const double dt1 = std::chrono::duration<double>(Clock::now() - t1).count();
    const bool got = rx.single_samples == n;
    std::printf("%10d  %-14s %12d %10.3f %8s %8s  %s\n", n, "path_t (old)", m.getEncodedSize(),
                got ? dt1 : 3.0, "1", "-", got ? "received" : "LOST (nothing within 3 s, no error anywhere)");
  }
  tx_stop = true;
  tx_thread.join();
  stop = true;
  rx_thread.join();
  return 0;
}
