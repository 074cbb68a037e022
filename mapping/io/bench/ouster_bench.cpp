// Ouster pcap decoding speed on the real OS1-64 capture (one 65,536-pixel frame, 64 packets):
// libpcap reading alone (the floor), packet assembly into a frame, and the whole path to a
// destaggered Cartesian frame. Frames per second are the items_per_second counter.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "mapping/io/ouster_pcap_source.hpp"

namespace {

using namespace orchard::mapping::io;

const std::string kDir = std::string(ORCHARD_TEST_DATA_DIR) + "/lidar/ouster/";
const std::string kPcap = kDir + "OS-1-64_1024x10_fw20.pcap";
const std::string kMeta = kDir + "OS-1-64_sensor_config_reduced.json";

bool have_data(benchmark::State& state) {
  if (std::filesystem::exists(kPcap)) return true;
  state.SkipWithError("Ouster capture not found");
  return false;
}

void BM_PcapReadOnly(benchmark::State& state) {
  if (!have_data(state)) return;
  for (auto _ : state) {
    PcapUdpReader r(kPcap);
    std::size_t bytes = 0;
    while (auto d = r.next()) bytes += d->payload.size();
    benchmark::DoNotOptimize(bytes);
  }
  state.SetItemsProcessed(state.iterations());  // one frame per capture
}
BENCHMARK(BM_PcapReadOnly)->Unit(benchmark::kMillisecond);

void BM_AssembleFrame(benchmark::State& state) {
  if (!have_data(state)) return;
  std::vector<std::vector<std::uint8_t>> packets;
  PcapUdpReader r(kPcap);
  while (auto d = r.next()) {
    if (d->dst_port == 7502) packets.push_back(d->payload);
  }
  const auto meta = orchard::common::read_ouster_metadata(kMeta);
  OusterFrameAssembler a(meta);
  for (auto _ : state) {
    for (const auto& p : packets) benchmark::DoNotOptimize(a.add_packet(p.data(), p.size()));
    auto f = a.flush();
    benchmark::DoNotOptimize(f);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_AssembleFrame)->Unit(benchmark::kMillisecond);

void BM_PcapToCartesianFrame(benchmark::State& state) {
  if (!have_data(state)) return;
  const auto meta = orchard::common::read_ouster_metadata(kMeta);
  for (auto _ : state) {
    OusterPcapSource src(kPcap, meta);
    while (auto f = src.next()) benchmark::DoNotOptimize(f->points_m.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PcapToCartesianFrame)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
