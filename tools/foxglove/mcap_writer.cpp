#include "tools/foxglove/mcap_writer.hpp"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <array>
#include <stdexcept>

#include "common/crc32.hpp"

namespace orchard::foxglove {
namespace mcap_bytes {

void u8(std::vector<uint8_t>& b, uint8_t v) { b.push_back(v); }
void u16(std::vector<uint8_t>& b, uint16_t v) {
  for (int i = 0; i < 2; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
void u32(std::vector<uint8_t>& b, uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
void u64(std::vector<uint8_t>& b, uint64_t v) {
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
}
void str(std::vector<uint8_t>& b, const std::string& s) {
  u32(b, static_cast<uint32_t>(s.size()));
  b.insert(b.end(), s.begin(), s.end());
}
void channel_map(std::vector<uint8_t>& b, const std::map<uint16_t, uint64_t>& m) {
  u32(b, static_cast<uint32_t>(m.size() * (sizeof(uint16_t) + sizeof(uint64_t))));
  for (const auto& [channel, value] : m) {
    u16(b, channel);
    u64(b, value);
  }
}
void record(std::vector<uint8_t>& b, Opcode op, const std::vector<uint8_t>& content) {
  u8(b, static_cast<uint8_t>(op));
  u64(b, content.size());
  b.insert(b.end(), content.begin(), content.end());
}

}  // namespace mcap_bytes

namespace {

using namespace mcap_bytes;
using Bytes = std::vector<uint8_t>;

using common::crc32;

Bytes schema_record(uint16_t id, const std::string& name, const std::string& encoding,
                    const std::string& data) {
  Bytes c;
  u16(c, id);
  str(c, name);
  str(c, encoding);
  str(c, data);  // uint32 length-prefixed bytes
  Bytes r;
  record(r, Opcode::kSchema, c);
  return r;
}

Bytes channel_record(uint16_t id, uint16_t schema_id, const std::string& topic,
                     const std::string& encoding, const std::map<std::string, std::string>& md) {
  Bytes c;
  u16(c, id);
  u16(c, schema_id);
  str(c, topic);
  str(c, encoding);
  Bytes entries;
  for (const auto& [k, v] : md) {
    str(entries, k);
    str(entries, v);
  }
  u32(c, static_cast<uint32_t>(entries.size()));  // Map<string,string>: byte length first
  c.insert(c.end(), entries.begin(), entries.end());
  Bytes r;
  record(r, Opcode::kChannel, c);
  return r;
}

Bytes compress(const Bytes& in, const McapWriterConfig& cfg) {
  Bytes out;
  if (cfg.compression == ChunkCompression::kZstd) {
    out.resize(ZSTD_compressBound(in.size()));
    const std::size_t n = ZSTD_compress(out.data(), out.size(), in.data(), in.size(),
                                        std::clamp(cfg.zstd_level, 1, 19));
    if (ZSTD_isError(n)) {
      throw std::runtime_error(std::string("mcap: zstd compression failed: ") +
                               ZSTD_getErrorName(n));
    }
    out.resize(n);
  } else if (cfg.compression == ChunkCompression::kLz4) {
    LZ4F_preferences_t prefs{};
    prefs.frameInfo.contentSize = in.size();
    out.resize(LZ4F_compressFrameBound(in.size(), &prefs));
    const std::size_t n = LZ4F_compressFrame(out.data(), out.size(), in.data(), in.size(), &prefs);
    if (LZ4F_isError(n)) {
      throw std::runtime_error(std::string("mcap: lz4 compression failed: ") +
                               LZ4F_getErrorName(n));
    }
    out.resize(n);
  } else {
    out = in;
  }
  return out;
}

}  // namespace

const char* compression_name(ChunkCompression c) {
  switch (c) {
    case ChunkCompression::kZstd: return "zstd";
    case ChunkCompression::kLz4: return "lz4";
    case ChunkCompression::kNone: break;
  }
  return "";
}

McapWriter::McapWriter(std::ostream& out, McapWriterConfig config)
    : out_(out), config_(std::move(config)) {
  emit(kMcapMagic);
  Bytes c;
  str(c, config_.profile);
  str(c, config_.library);
  Bytes r;
  record(r, Opcode::kHeader, c);
  emit(r);
}

uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding,
                                const std::string& data) {
  if (finished_) throw std::logic_error("mcap: add_schema after finish");
  const auto id = static_cast<uint16_t>(schemas_.size() + 1);
  schemas_.push_back({id, name, encoding, data});
  schema_in_data_.push_back(false);
  return id;
}

uint16_t McapWriter::add_channel(uint16_t schema_id, const std::string& topic,
                                 const std::string& message_encoding,
                                 const std::map<std::string, std::string>& metadata) {
  if (finished_) throw std::logic_error("mcap: add_channel after finish");
  if (schema_id > schemas_.size()) {
    throw std::invalid_argument("mcap: channel '" + topic + "' names unknown schema id " +
                                std::to_string(schema_id));
  }
  const auto id = static_cast<uint16_t>(channels_.size() + 1);
  channels_.push_back({id, schema_id, topic, message_encoding, metadata});
  channel_in_data_.push_back(false);
  sequence_.push_back(0);
  return id;
}

void McapWriter::write_message(uint16_t channel_id, uint64_t log_time_ns,
                               uint64_t publish_time_ns, std::span<const uint8_t> data) {
  if (finished_) throw std::logic_error("mcap: write_message after finish");
  if (channel_id == 0 || channel_id > channels_.size()) {
    throw std::invalid_argument("mcap: unknown channel id " + std::to_string(channel_id));
  }
  const ChannelRec& ch = channels_[channel_id - 1];
  // A chunk is self-contained for a linear reader: the schema and channel go in before the
  // first message that uses them.
  if (ch.schema_id != 0 && !schema_in_data_[ch.schema_id - 1]) {
    const SchemaRec& s = schemas_[ch.schema_id - 1];
    const Bytes r = schema_record(s.id, s.name, s.encoding, s.data);
    chunk_.insert(chunk_.end(), r.begin(), r.end());
    schema_in_data_[ch.schema_id - 1] = true;
  }
  if (!channel_in_data_[channel_id - 1]) {
    const Bytes r = channel_record(ch.id, ch.schema_id, ch.topic, ch.encoding, ch.metadata);
    chunk_.insert(chunk_.end(), r.begin(), r.end());
    channel_in_data_[channel_id - 1] = true;
  }
  if (chunk_index_.empty()) {
    chunk_start_ns_ = chunk_end_ns_ = log_time_ns;
  }
  chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
  chunk_index_[channel_id].push_back({log_time_ns, chunk_.size()});
  Bytes head;
  u8(head, static_cast<uint8_t>(Opcode::kMessage));
  u64(head, 2 + 4 + 8 + 8 + data.size());
  u16(head, channel_id);
  u32(head, sequence_[channel_id - 1]++);
  u64(head, log_time_ns);
  u64(head, publish_time_ns);
  chunk_.insert(chunk_.end(), head.begin(), head.end());
  chunk_.insert(chunk_.end(), data.begin(), data.end());

  if (stats_.message_count == 0) {
    stats_.message_start_time_ns = stats_.message_end_time_ns = log_time_ns;
  }
  ++stats_.message_count;
  stats_.message_start_time_ns = std::min(stats_.message_start_time_ns, log_time_ns);
  stats_.message_end_time_ns = std::max(stats_.message_end_time_ns, log_time_ns);
  ++stats_.channel_message_counts[channel_id];
  if (chunk_.size() >= config_.chunk_size_bytes) flush_chunk();
}

void McapWriter::emit(std::span<const uint8_t> bytes) {
  out_.write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  data_crc_ = crc32(bytes, data_crc_);
  offset_ += bytes.size();
}

void McapWriter::flush_chunk() {
  if (chunk_index_.empty()) {
    chunk_.clear();  // schema/channel records only (cannot happen: they precede a message)
    return;
  }
  const Bytes packed = compress(chunk_, config_);
  Bytes c;
  u64(c, chunk_start_ns_);
  u64(c, chunk_end_ns_);
  u64(c, chunk_.size());
  u32(c, crc32(chunk_));
  str(c, compression_name(config_.compression));
  u64(c, packed.size());
  c.insert(c.end(), packed.begin(), packed.end());
  Bytes r;
  record(r, Opcode::kChunk, c);
  ChunkIndexRec idx{chunk_start_ns_, chunk_end_ns_, offset_, r.size(), {}, 0, packed.size(),
                    chunk_.size()};
  emit(r);
  const uint64_t index_start = offset_;
  for (auto& [channel, entries] : chunk_index_) {
    std::stable_sort(entries.begin(), entries.end(),
                     [](const IndexEntry& a, const IndexEntry& b) {
                       return a.log_time_ns < b.log_time_ns;
                     });
    Bytes m;
    u16(m, channel);
    u32(m, static_cast<uint32_t>(entries.size() * 16));  // Array<Tuple<u64,u64>>: byte length
    for (const IndexEntry& e : entries) {
      u64(m, e.log_time_ns);
      u64(m, e.offset);
    }
    Bytes mr;
    record(mr, Opcode::kMessageIndex, m);
    idx.message_index_offsets[channel] = offset_;
    emit(mr);
  }
  idx.message_index_length = offset_ - index_start;
  chunk_indexes_.push_back(std::move(idx));
  ++stats_.chunk_count;
  chunk_.clear();
  chunk_index_.clear();
}

McapStats McapWriter::finish() {
  if (finished_) throw std::logic_error("mcap: finish called twice");
  flush_chunk();
  finished_ = true;
  {
    Bytes c;
    u32(c, data_crc_);  // CRC of every byte before the Data End record
    Bytes r;
    record(r, Opcode::kDataEnd, c);
    emit(r);
  }
  const uint64_t summary_start = offset_;
  uint32_t summary_crc = 0;
  const std::vector<SummaryGroup> groups = emit_summary(summary_crc);
  emit_footer(summary_start, groups, summary_crc);
  out_.flush();
  if (!out_) throw std::runtime_error("mcap: writing the output stream failed");
  stats_.bytes_written = offset_;
  return stats_;
}

std::vector<McapWriter::SummaryGroup> McapWriter::emit_summary(uint32_t& summary_crc) {
  std::vector<SummaryGroup> groups;
  auto emit_group = [&](Opcode op, const std::vector<Bytes>& records) {
    if (records.empty()) return;
    const uint64_t start = offset_;
    for (const Bytes& r : records) {
      emit(r);
      summary_crc = crc32(r, summary_crc);
    }
    groups.push_back({op, start, offset_ - start});
  };
  std::vector<Bytes> recs;
  for (const SchemaRec& s : schemas_) {
    recs.push_back(schema_record(s.id, s.name, s.encoding, s.data));
  }
  emit_group(Opcode::kSchema, recs);
  recs.clear();
  for (const ChannelRec& ch : channels_) {
    recs.push_back(channel_record(ch.id, ch.schema_id, ch.topic, ch.encoding, ch.metadata));
  }
  emit_group(Opcode::kChannel, recs);
  emit_group(Opcode::kStatistics, {statistics_record()});
  recs.clear();
  for (const ChunkIndexRec& ci : chunk_indexes_) recs.push_back(chunk_index_record(ci));
  emit_group(Opcode::kChunkIndex, recs);
  return groups;
}

Bytes McapWriter::statistics_record() const {
  Bytes c;
  u64(c, stats_.message_count);
  u16(c, static_cast<uint16_t>(schemas_.size()));
  u32(c, static_cast<uint32_t>(channels_.size()));
  u32(c, 0);  // attachments
  u32(c, 0);  // metadata
  u32(c, stats_.chunk_count);
  u64(c, stats_.message_start_time_ns);
  u64(c, stats_.message_end_time_ns);
  channel_map(c, stats_.channel_message_counts);
  Bytes r;
  record(r, Opcode::kStatistics, c);
  return r;
}

Bytes McapWriter::chunk_index_record(const ChunkIndexRec& ci) const {
  Bytes c;
  u64(c, ci.start_ns);
  u64(c, ci.end_ns);
  u64(c, ci.chunk_offset);
  u64(c, ci.chunk_length);
  channel_map(c, ci.message_index_offsets);
  u64(c, ci.message_index_length);
  str(c, compression_name(config_.compression));
  u64(c, ci.compressed_size);
  u64(c, ci.uncompressed_size);
  Bytes r;
  record(r, Opcode::kChunkIndex, c);
  return r;
}

void McapWriter::emit_footer(uint64_t summary_start, const std::vector<SummaryGroup>& groups,
                             uint32_t summary_crc) {
  const uint64_t summary_offset_start = offset_;
  for (const SummaryGroup& g : groups) {
    Bytes c;
    u8(c, static_cast<uint8_t>(g.op));
    u64(c, g.start);
    u64(c, g.length);
    Bytes r;
    record(r, Opcode::kSummaryOffset, c);
    emit(r);
    summary_crc = crc32(r, summary_crc);
  }
  // Footer: the summary CRC covers the summary and summary offset sections and the footer's
  // own opcode, length, summary_start and summary_offset_start.
  Bytes footer;
  u8(footer, static_cast<uint8_t>(Opcode::kFooter));
  u64(footer, 8 + 8 + 4);
  u64(footer, summary_start);
  u64(footer, summary_offset_start);
  summary_crc = crc32(footer, summary_crc);
  u32(footer, summary_crc);
  emit(footer);
  emit(kMcapMagic);
}

}  // namespace orchard::foxglove
