#pragma once
/// An MCAP writer (https://mcap.dev/spec, format version 0): the magic, a
/// Header, the data section (records, or records in chunks each followed by
/// its message indexes), DataEnd with the data section's CRC, the summary
/// section (schemas and channels repeated, statistics, chunk indexes), the
/// summary offsets and the Footer with the summary's CRC. No C++ MCAP library
/// is packaged for Debian; this one is ours, and it reproduces the MCAP
/// project's conformance files byte for byte (libs/mcap/test).
///
/// Records are laid out as the specification's record table gives them,
/// little-endian; strings and byte arrays are prefixed by their uint32
/// length, maps by their uint32 byte length.

#include <cstdint>
#include <functional>
#include <map>
#include <span>
#include <string>
#include <vector>

namespace aerie::mcap {

enum class Opcode : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

struct Schema {
  uint16_t id = 0;
  std::string name;
  std::string encoding;
  std::vector<uint8_t> data;
};

struct Channel {
  uint16_t id = 0;
  uint16_t schema_id = 0;
  std::string topic;
  std::string message_encoding;
  std::map<std::string, std::string> metadata;
};

struct Message {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time = 0;      ///< ns
  uint64_t publish_time = 0;  ///< ns
  std::span<const uint8_t> data;
};

/// How a chunk's records are stored (the Chunk record's `compression`).
enum class Compression { kNone, kZstd };

/// Which of the format's optional parts are written.
struct WriterOptions {
  std::string profile;
  std::string library;
  bool chunked = true;          ///< messages (and their schemas, channels) in chunks
  size_t chunk_size = 1 << 20;  ///< a chunk is closed once its records reach this many bytes
  Compression compression = Compression::kZstd;
  int zstd_level = 3;           ///< Zstandard's own default
  bool message_indexes = true;  ///< a MessageIndex per channel after each chunk
  bool chunk_indexes = true;    ///< a ChunkIndex per chunk in the summary
  bool statistics = true;
  bool repeat_schemas = true;   ///< every Schema again in the summary
  bool repeat_channels = true;  ///< every Channel again in the summary
  bool summary_offsets = true;  ///< a SummaryOffset per group of the summary
};

/// Where the bytes go, in order (a file, a buffer).
using Sink = std::function<void(std::span<const uint8_t>)>;

class Writer {
 public:
  /// Writes the magic and the Header.
  Writer(Sink sink, WriterOptions options);

  /// A schema and a channel are written when they are added (into the open
  /// chunk when chunked), and again in the summary when the options say so.
  /// A channel's schema must have been added before it (or be 0: none).
  void add_schema(const Schema& s);
  void add_channel(const Channel& c);
  void write(const Message& m);
  /// The last chunk, DataEnd, the summary and the Footer. Nothing may be
  /// written after.
  void close();

  [[nodiscard]] uint64_t bytes_written() const { return offset_; }

 private:
  struct ChunkIndexEntry {
    uint64_t start_time = 0, end_time = 0, offset = 0, length = 0;
    std::map<uint16_t, uint64_t> index_offsets;
    uint64_t index_length = 0;
    uint64_t compressed_size = 0;
    uint64_t records_size = 0;
  };
  void emit(std::span<const uint8_t> bytes);
  void emit_record(Opcode op, const std::vector<uint8_t>& body);
  /// A record into the data section: the open chunk, or the file.
  void data_record(Opcode op, const std::vector<uint8_t>& body);
  void flush_chunk();

  Sink sink_;
  WriterOptions o_;
  uint64_t offset_ = 0;
  uint32_t data_crc_ = 0;  ///< running CRC of the data section
  bool in_data_ = true;

  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;

  // The open chunk.
  std::vector<uint8_t> chunk_;
  uint64_t chunk_start_time_ = 0, chunk_end_time_ = 0;
  bool chunk_open_ = false;
  // The open chunk's messages: channel -> (log time, offset in the chunk's records).
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_messages_;

  std::vector<ChunkIndexEntry> chunk_indexes_;
  uint64_t message_count_ = 0, start_time_ = 0, end_time_ = 0;
  std::map<uint16_t, uint64_t> channel_counts_;
  bool closed_ = false;
};

/// CRC-32 (ISO-HDLC, as zlib's crc32: reflected polynomial 0xEDB88320),
/// continued from `crc` -- the checksum the MCAP specification uses.
[[nodiscard]] uint32_t crc32(std::span<const uint8_t> bytes, uint32_t crc = 0);

}  // namespace aerie::mcap
