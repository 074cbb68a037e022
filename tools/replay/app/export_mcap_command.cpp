// orchard-replay export-mcap: LCM log -> MCAP (tools/replay/mcap_export.hpp).
#include <spdlog/spdlog.h>

#include <chrono>

#include "tools/replay/app/commands.hpp"
#include "tools/replay/mcap_export.hpp"

namespace orchard::replay::app {

int run_export_mcap(const ExportMcapOptions& o) {
  McapExportConfig cfg;
  cfg.writer.chunk_size_bytes = o.chunk_size_bytes;
  cfg.writer.compression = o.compression == "lz4"    ? foxglove::ChunkCompression::kLz4
                           : o.compression == "none" ? foxglove::ChunkCompression::kNone
                                                     : foxglove::ChunkCompression::kZstd;
  const auto t0 = std::chrono::steady_clock::now();
  const McapExportResult r = export_mcap_file(o.log_path, o.out_path, cfg, o.map_yaml_path);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const std::string& e : r.errors) spdlog::error("{}: {}", o.log_path, e);
  for (const auto& [topic, n] : r.messages_per_topic) spdlog::info("  {:<20} {:>8}", topic, n);
  spdlog::info("wrote {}: {} events read, {} messages on {} topics in {} chunks, {} bytes, "
               "{:.2f} s",
               o.out_path, r.events_read, r.stats.message_count, r.messages_per_topic.size(),
               r.stats.chunk_count, r.stats.bytes_written, s);
  return r.errors.empty() ? kExitOk : kExitDamaged;
}

}  // namespace orchard::replay::app
