// Google Benchmark kernels: the controller core per cycle (ours: windowed projection, vs the
// whole-path projection baseline) and NMEA parsing (ours vs a std::string/stringstream
// baseline), on the real gpsd captures when present.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "firmware_host/core/controller.hpp"
#include "firmware_host/rt/bench/field_path.hpp"
#include "firmware_host/drivers/nmea_parser.hpp"

namespace {

using namespace orchard;

using firmware::bench::field_path;

void BM_ControllerStep(benchmark::State& state) {
  const common::Path path = field_path();
  firmware::Controller c{firmware::ControllerConfig{}};
  firmware::ControllerInputs in;
  in.dt_s = 0.01;
  in.gnss_quality = 4;
  in.path = {&path, 1, true};
  int64_t t = 1'000'000'000;
  double s = 0.0;
  in.request = firmware::Request::kStart;
  for (auto _ : state) {
    t += 10'000'000;
    s = std::fmod(s + 0.01, path.length_m() - 5.0);
    const common::PathSample p = path.at(s);
    in.now_ns = t;
    in.gnss_position_time_ns = in.gnss_heading_time_ns = in.chassis_time_ns = t;
    in.antenna_east_m = p.x_m + 0.5 * std::cos(p.yaw_rad) + 0.02;  // the antenna lever arm
    in.antenna_north_m = p.y_m + 0.5 * std::sin(p.yaw_rad);
    in.heading_true_deg = 90.0 - p.yaw_rad * 180.0 / M_PI;
    benchmark::DoNotOptimize(c.step(in));
    in.request = firmware::Request::kNone;
  }
}
BENCHMARK(BM_ControllerStep);

/// Baseline: the closest point over the whole path every cycle (no search window).
void BM_BaselineFullProjection(benchmark::State& state) {
  const common::Path path = field_path();
  double s = 0.0;
  for (auto _ : state) {
    s = std::fmod(s + 0.01, path.length_m() - 5.0);
    const common::PathSample p = path.at(s);
    benchmark::DoNotOptimize(path.project({p.x_m + 0.02, p.y_m}));
  }
}
BENCHMARK(BM_BaselineFullProjection);

std::string capture_bytes() {
  const std::filesystem::path dir = std::filesystem::path(ORCHARD_TEST_DATA_DIR) / "nmea";
  std::string all;
  for (const char* f : {"nmea-rtk.log", "skytraq-PX1172RH_DS.log", "ublox-zed-f9p-nmea.log"}) {
    std::ifstream in(dir / f, std::ios::binary);
    all.append((std::istreambuf_iterator<char>(in)), {});
  }
  if (all.empty()) {  // no shared data: a synthetic RTK stream
    for (int i = 0; i < 1000; ++i) {
      all += "$GNGGA,132819.60,4134.49795459,N,09345.03431408,W,4,10,0.9,278.161,M,-31.442,M,6.6,0133*68\r\n";
      all += "$GNHDT,244.28,T*13\r\n";
    }
  }
  return all;
}

void BM_NmeaParse(benchmark::State& state) {
  const std::string bytes = capture_bytes();
  int64_t sentences = 0;
  for (auto _ : state) {
    firmware::NmeaStreamParser p;
    p.feed(bytes, [&](const firmware::NmeaSentence& s) { benchmark::DoNotOptimize(&s); });
    sentences += p.counters().total_ok() + p.counters().errors[static_cast<int>(firmware::NmeaError::kUnsupported)];
  }
  state.SetItemsProcessed(sentences);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_NmeaParse);

/// Baseline: getline + stringstream field split + std::stod, as a first attempt would.
void BM_BaselineNmeaStringstream(benchmark::State& state) {
  const std::string bytes = capture_bytes();
  int64_t sentences = 0;
  for (auto _ : state) {
    std::istringstream in(bytes);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] != '$') continue;
      const auto star = line.find('*');
      if (star == std::string::npos) continue;
      unsigned sum = 0;
      for (std::size_t i = 1; i < star; ++i) sum ^= static_cast<unsigned char>(line[i]);
      if (std::stoul(line.substr(star + 1, 2), nullptr, 16) != sum) continue;
      std::vector<std::string> fields;
      std::istringstream fs(line.substr(1, star - 1));
      std::string f;
      while (std::getline(fs, f, ',')) fields.push_back(f);
      double acc = 0.0;
      for (std::size_t i = 1; i < fields.size(); ++i) {
        try {
          if (!fields[i].empty()) acc += std::stod(fields[i]);
        } catch (const std::exception&) {
        }
      }
      benchmark::DoNotOptimize(acc);
      ++sentences;
    }
  }
  state.SetItemsProcessed(sentences);
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_BaselineNmeaStringstream);

}  // namespace

BENCHMARK_MAIN();
