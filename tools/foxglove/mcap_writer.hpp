#pragma once
/// An MCAP writer after the published specification (https://mcap.dev/spec, major version 0):
/// magic, Header, a data section of chunks (zstd or lz4 frame compressed) each followed by its
/// Message Index records, Data End, a summary section (Schema, Channel, Statistics, Chunk Index
/// records), a Summary Offset section, Footer, magic. The indexes let a reader such as
/// Foxglove seek by time without reading the whole file.
///
/// All integers are little-endian; strings and byte arrays carry a uint32 length prefix.

#include <cstdint>
#include <map>
#include <ostream>
#include <span>
#include <string>
#include <vector>

namespace orchard::foxglove {

/// Record opcodes of the MCAP specification.
enum class Opcode : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// The eight magic bytes that open and close every MCAP file.
inline constexpr uint8_t kMcapMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum class ChunkCompression { kNone, kZstd, kLz4 };

/// The name MCAP uses for `c` in Chunk records: "", "zstd" or "lz4".
const char* compression_name(ChunkCompression c);

struct McapWriterConfig {
  std::size_t chunk_size_bytes = 1u << 20;  ///< close a chunk at this uncompressed size [bytes]
  ChunkCompression compression = ChunkCompression::kZstd;
  int zstd_level = 3;                        ///< zstd compression level (1..19)
  std::string profile;                       ///< Header profile ("" = none)
  std::string library = "orchard-nav mcap_writer";
};

/// What the finished file holds (the Statistics record's figures).
struct McapStats {
  uint64_t message_count = 0;
  uint32_t chunk_count = 0;
  uint64_t message_start_time_ns = 0;
  uint64_t message_end_time_ns = 0;
  uint64_t bytes_written = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
};

/// Streams an MCAP file into `out`. Schemas and channels are registered first, then messages
/// are written in log-time order (out-of-order messages are accepted; the indexes stay
/// correct). finish() writes the summary and footer; without it the file has no index.
class McapWriter {
 public:
  explicit McapWriter(std::ostream& out, McapWriterConfig config = {});
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Registers a schema (ids start at 1; 0 means "no schema" in MCAP).
  uint16_t add_schema(const std::string& name, const std::string& encoding,
                      const std::string& data);
  /// Registers a channel on `schema_id` (0 = schemaless). Throws std::invalid_argument for an
  /// unknown schema id.
  uint16_t add_channel(uint16_t schema_id, const std::string& topic,
                       const std::string& message_encoding,
                       const std::map<std::string, std::string>& metadata = {});
  /// Appends one message. Throws std::invalid_argument for an unknown channel id and
  /// std::logic_error after finish().
  void write_message(uint16_t channel_id, uint64_t log_time_ns, uint64_t publish_time_ns,
                     std::span<const uint8_t> data);
  /// Closes the last chunk, writes Data End, the summary, the summary offsets, the footer and
  /// the closing magic. Throws std::runtime_error if the stream failed.
  McapStats finish();

 private:
  struct SchemaRec { uint16_t id; std::string name, encoding, data; };
  struct ChannelRec {
    uint16_t id, schema_id;
    std::string topic, encoding;
    std::map<std::string, std::string> metadata;
  };
  struct IndexEntry { uint64_t log_time_ns, offset; };
  struct ChunkIndexRec {
    uint64_t start_ns, end_ns, chunk_offset, chunk_length;
    std::map<uint16_t, uint64_t> message_index_offsets;
    uint64_t message_index_length, compressed_size, uncompressed_size;
  };

  /// A section of the summary (all records of one opcode), for the Summary Offset records.
  struct SummaryGroup { Opcode op; uint64_t start, length; };

  void emit(std::span<const uint8_t> bytes);
  void flush_chunk();
  /// The summary section (schemas, channels, statistics, chunk indexes), adding its bytes to
  /// `summary_crc`; returns where each group starts.
  std::vector<SummaryGroup> emit_summary(uint32_t& summary_crc);
  /// The Summary Offset section, the footer (with the summary CRC) and the closing magic.
  void emit_footer(uint64_t summary_start, const std::vector<SummaryGroup>& groups,
                   uint32_t summary_crc);
  std::vector<uint8_t> statistics_record() const;
  std::vector<uint8_t> chunk_index_record(const ChunkIndexRec& ci) const;

  std::ostream& out_;
  McapWriterConfig config_;
  uint64_t offset_ = 0;          ///< bytes written so far
  uint32_t data_crc_ = 0;        ///< CRC of everything up to Data End
  bool finished_ = false;
  std::vector<SchemaRec> schemas_;
  std::vector<ChannelRec> channels_;
  std::vector<bool> schema_in_data_, channel_in_data_;
  std::vector<uint32_t> sequence_;
  // the open chunk
  std::vector<uint8_t> chunk_;
  std::map<uint16_t, std::vector<IndexEntry>> chunk_index_;
  uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::vector<ChunkIndexRec> chunk_indexes_;
  McapStats stats_;
};

/// Little-endian record encoding helpers, public for tests and other MCAP producers.
namespace mcap_bytes {
void u8(std::vector<uint8_t>& b, uint8_t v);
void u16(std::vector<uint8_t>& b, uint16_t v);
void u32(std::vector<uint8_t>& b, uint32_t v);
void u64(std::vector<uint8_t>& b, uint64_t v);
void str(std::vector<uint8_t>& b, const std::string& s);  ///< uint32 length + bytes
/// MCAP's Map<uint16, uint64> (channel id -> count or offset): uint32 byte length, then the
/// pairs in key order.
void channel_map(std::vector<uint8_t>& b, const std::map<uint16_t, uint64_t>& m);
/// opcode, uint64 content length, content.
void record(std::vector<uint8_t>& b, Opcode op, const std::vector<uint8_t>& content);
}  // namespace mcap_bytes

}  // namespace orchard::foxglove
