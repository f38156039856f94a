#include "aerie/mcap/reader.hpp"

#include <zstd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <set>
#include <vector>

namespace aerie::mcap {
namespace {

constexpr std::array<uint8_t, 8> kMagic = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
constexpr size_t kRecordHeader = 9;  // opcode, uint64 length

// Little-endian fields out of a record's body, each checked against its end.
class Fields {
 public:
  explicit Fields(std::span<const uint8_t> b) : b_(b) {}
  bool u16(uint16_t& v) { return uint(v, 2); }
  bool u32(uint32_t& v) { return uint(v, 4); }
  bool u64(uint64_t& v) { return uint(v, 8); }
  bool str(std::string& s) {
    std::span<const uint8_t> d;
    if (!prefixed(d)) return false;
    s.assign(d.begin(), d.end());
    return true;
  }
  bool prefixed(std::span<const uint8_t>& d) {
    uint32_t n = 0;
    if (!u32(n) || n > left()) return false;
    d = b_.subspan(at_, n);
    at_ += n;
    return true;
  }
  std::span<const uint8_t> rest() {
    auto r = b_.subspan(at_);
    at_ = b_.size();
    return r;
  }
  [[nodiscard]] size_t left() const { return b_.size() - at_; }

 private:
  template <typename T>
  bool uint(T& v, int n) {
    if (left() < static_cast<size_t>(n)) return false;
    uint64_t x = 0;
    for (int i = 0; i < n; ++i) x |= uint64_t{b_[at_ + static_cast<size_t>(i)]} << (8 * i);
    v = static_cast<T>(x);
    at_ += static_cast<size_t>(n);
    return true;
  }
  std::span<const uint8_t> b_;
  size_t at_ = 0;
};

class FileReader {
 public:
  FileReader(std::string path, const ReadHandlers& h) : path_(std::move(path)), h_(h) {}
  ~FileReader() {
    if (f_) std::fclose(f_);
  }
  Result<ReadTally> run();

 private:
  Error fail(uint64_t offset, const std::string& what) const {
    return Error{path_ + ": at byte " + std::to_string(offset) + ": " + what};
  }
  Status record(uint8_t op, std::span<const uint8_t> body, uint64_t offset, bool in_chunk);
  Status chunk(std::span<const uint8_t> body, uint64_t offset);
  Status schema(std::span<const uint8_t> body, uint64_t offset);
  Status channel(std::span<const uint8_t> body, uint64_t offset);
  Status message(std::span<const uint8_t> body, uint64_t offset);

  std::string path_;
  const ReadHandlers& h_;
  std::FILE* f_ = nullptr;
  std::set<uint16_t> schemas_{0}, channels_;
  ReadTally tally_;
};

Result<ReadTally> FileReader::run() {
  f_ = std::fopen(path_.c_str(), "rb");
  if (!f_) return Error{path_ + ": cannot open it (" + std::strerror(errno) + ")"};
  std::fseek(f_, 0, SEEK_END);
  const long end = std::ftell(f_);
  std::fseek(f_, 0, SEEK_SET);
  if (end < 0) return Error{path_ + ": cannot read it"};
  const auto size = static_cast<uint64_t>(end);
  std::array<uint8_t, 8> magic{};
  if (size < 2 * kMagic.size() || std::fread(magic.data(), 1, 8, f_) != 8 || magic != kMagic)
    return Error{path_ + ": not an MCAP file (no MCAP magic at its start)"};
  uint64_t at = kMagic.size();
  uint32_t data_crc = crc32(magic);
  bool in_data = true;
  std::vector<uint8_t> body;
  // Records run to the Footer, after which the closing magic stands; a file
  // cut short (no Footer) has records to its last byte.
  while (at + kRecordHeader <= size) {
    std::array<uint8_t, kRecordHeader> head{};
    if (std::fread(head.data(), 1, head.size(), f_) != head.size())
      return fail(at, "cannot read it");
    uint64_t length = 0;
    for (int i = 0; i < 8; ++i) length |= uint64_t{head[1 + static_cast<size_t>(i)]} << (8 * i);
    const uint8_t op = head[0];
    if (length > size - at - kRecordHeader)
      return fail(at,
                  "a record of " + std::to_string(length) + " bytes runs past the end of the file");
    if (op == static_cast<uint8_t>(Opcode::kChunk) && length > kMaxChunkBytes + 1024)
      return fail(at, "a chunk of " + std::to_string(length) + " bytes (at most " +
                          std::to_string(kMaxChunkBytes) + " are read)");
    body.resize(length);
    if (length > 0 && std::fread(body.data(), 1, length, f_) != length)
      return fail(at, "cannot read it");
    if (op == static_cast<uint8_t>(Opcode::kDataEnd)) {
      Fields fl(body);
      uint32_t crc = 0;
      if (!fl.u32(crc)) return fail(at, "a DataEnd record too short for its CRC");
      if (crc != 0 && crc != data_crc) return fail(at, "the data section's CRC does not match");
      in_data = false;
    } else if (in_data) {
      data_crc = crc32(head, data_crc);
      data_crc = crc32(body, data_crc);
    }
    if (op == static_cast<uint8_t>(Opcode::kFooter)) {
      Fields fl(body);
      uint64_t summary_start = 0;
      tally_.has_summary = fl.u64(summary_start) && summary_start != 0;
      tally_.finished = true;
      break;
    }
    // The summary repeats the schemas and channels: read them once.
    if (in_data) {
      if (Status st = record(op, body, at, false); !st) return st.error();
    }
    at += kRecordHeader + length;
  }
  return tally_;
}

Status FileReader::record(uint8_t op, std::span<const uint8_t> body, uint64_t offset,
                          bool in_chunk) {
  switch (static_cast<Opcode>(op)) {
    case Opcode::kSchema:
      return schema(body, offset);
    case Opcode::kChannel:
      return channel(body, offset);
    case Opcode::kMessage:
      return message(body, offset);
    case Opcode::kChunk:
      if (in_chunk) return fail(offset, "a chunk inside a chunk");
      return chunk(body, offset);
    default:
      return {};  // indexes, attachments, metadata: not needed here
  }
}

Status FileReader::chunk(std::span<const uint8_t> body, uint64_t offset) {
  Fields f(body);
  uint64_t start = 0, end = 0, size = 0;
  uint32_t crc = 0;
  std::string compression;
  std::span<const uint8_t> records;
  uint64_t records_length = 0;
  if (!f.u64(start) || !f.u64(end) || !f.u64(size) || !f.u32(crc) || !f.str(compression) ||
      !f.u64(records_length) || records_length != f.left())
    return fail(offset, "a malformed Chunk record");
  records = f.rest();
  if (size > kMaxChunkBytes)
    return fail(offset, "a chunk of " + std::to_string(size) + " bytes uncompressed (at most " +
                            std::to_string(kMaxChunkBytes) + " are read)");
  std::vector<uint8_t> plain;
  if (compression.empty()) {
    if (records.size() != size)
      return fail(offset, "an uncompressed chunk whose size does not match");
    plain.assign(records.begin(), records.end());
  } else if (compression == "zstd") {
    plain.resize(size);
    const size_t n = ZSTD_decompress(plain.data(), plain.size(), records.data(), records.size());
    if (ZSTD_isError(n) || n != size)
      return fail(offset, std::string("a zstd chunk that does not decompress to its size (") +
                              (ZSTD_isError(n) ? ZSTD_getErrorName(n) : "short") + ")");
  } else {
    return fail(offset, "a chunk compressed with '" + compression + "' (zstd or none are read)");
  }
  if (crc != 0 && crc32(plain) != crc) return fail(offset, "a chunk's CRC does not match");
  ++tally_.chunks;
  size_t at = 0;
  while (at < plain.size()) {
    if (plain.size() - at < kRecordHeader) return fail(offset, "a chunk ends inside a record");
    uint64_t length = 0;
    for (int i = 0; i < 8; ++i)
      length |= uint64_t{plain[at + 1 + static_cast<size_t>(i)]} << (8 * i);
    if (length > plain.size() - at - kRecordHeader)
      return fail(offset, "a record in a chunk runs past the chunk's end");
    const std::span<const uint8_t> inner(plain.data() + at + kRecordHeader, length);
    if (Status st = record(plain[at], inner, offset, true); !st) return st;
    at += kRecordHeader + length;
  }
  return {};
}

Status FileReader::schema(std::span<const uint8_t> body, uint64_t offset) {
  Fields f(body);
  Schema s;
  std::span<const uint8_t> data;
  if (!f.u16(s.id) || !f.str(s.name) || !f.str(s.encoding) || !f.prefixed(data) || s.id == 0)
    return fail(offset, "a malformed Schema record");
  s.data.assign(data.begin(), data.end());
  if (!schemas_.insert(s.id).second) return {};  // repeated (chunks may repeat schemas)
  if (h_.schema) h_.schema(s);
  return {};
}

Status FileReader::channel(std::span<const uint8_t> body, uint64_t offset) {
  Fields f(body);
  Channel c;
  std::span<const uint8_t> meta;
  if (!f.u16(c.id) || !f.u16(c.schema_id) || !f.str(c.topic) || !f.str(c.message_encoding) ||
      !f.prefixed(meta))
    return fail(offset, "a malformed Channel record");
  Fields m(meta);
  while (m.left() > 0) {
    std::string k, v;
    if (!m.str(k) || !m.str(v)) return fail(offset, "a Channel record with malformed metadata");
    c.metadata[k] = v;
  }
  if (!schemas_.contains(c.schema_id))
    return fail(offset, "channel " + std::to_string(c.id) + " names schema " +
                            std::to_string(c.schema_id) +
                            ", which no Schema record before it defines");
  if (!channels_.insert(c.id).second) return {};  // repeated
  if (h_.channel) h_.channel(c);
  return {};
}

Status FileReader::message(std::span<const uint8_t> body, uint64_t offset) {
  Fields f(body);
  Message m;
  if (!f.u16(m.channel_id) || !f.u32(m.sequence) || !f.u64(m.log_time) || !f.u64(m.publish_time))
    return fail(offset, "a malformed Message record");
  if (!channels_.contains(m.channel_id))
    return fail(offset, "a message on channel " + std::to_string(m.channel_id) +
                            ", which no Channel record before it defines");
  m.data = f.rest();
  ++tally_.messages;
  if (h_.message) h_.message(m);
  return {};
}

}  // namespace

Result<ReadTally> read_file(const std::string& path, const ReadHandlers& handlers) {
  FileReader r(path, handlers);
  return r.run();
}

}  // namespace aerie::mcap
