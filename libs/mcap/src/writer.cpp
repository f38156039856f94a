#include "aerie/mcap/writer.hpp"

#include <zstd.h>

#include <algorithm>
#include <array>

#include "aerie/core/check.hpp"

namespace aerie::mcap {
namespace {

// The magic that opens and closes every file (spec, "Magic"): 0x89 "MCAP" "0" "\r\n".
constexpr std::array<uint8_t, 8> kMagic = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

// Eight tables for slicing-by-8 (Kounavis and Berry, "A Systematic Approach
// to Building High Performance Software-Based CRC Generators", 2005): table
// 0 is the byte-at-a-time table of the reflected polynomial, table k the
// CRC of a byte followed by k zero bytes.
using CrcTables = std::array<std::array<uint32_t, 256>, 8>;

CrcTables crc_tables() {
  CrcTables t{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1u) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    t[0][i] = c;
  }
  for (size_t k = 1; k < 8; ++k)
    for (size_t i = 0; i < 256; ++i) t[k][i] = (t[k - 1][i] >> 8) ^ t[0][t[k - 1][i] & 0xFFu];
  return t;
}

// Little-endian fields, appended to a record's body.
struct Body {
  std::vector<uint8_t> b;
  void u8(uint8_t v) { b.push_back(v); }
  void u16(uint16_t v) { put(v, 2); }
  void u32(uint32_t v) { put(v, 4); }
  void u64(uint64_t v) { put(v, 8); }
  void put(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) b.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  void bytes(std::span<const uint8_t> d) { b.insert(b.end(), d.begin(), d.end()); }
  void str(const std::string& s) {
    u32(static_cast<uint32_t>(s.size()));
    b.insert(b.end(), s.begin(), s.end());
  }
  void prefixed(std::span<const uint8_t> d) {
    u32(static_cast<uint32_t>(d.size()));
    bytes(d);
  }
};

std::vector<uint8_t> record(Opcode op, const std::vector<uint8_t>& body) {
  Body r;
  r.u8(static_cast<uint8_t>(op));
  r.u64(body.size());
  r.bytes(body);
  return r.b;
}

std::vector<uint8_t> schema_body(const Schema& s) {
  Body b;
  b.u16(s.id);
  b.str(s.name);
  b.str(s.encoding);
  b.prefixed(s.data);
  return b.b;
}

std::vector<uint8_t> channel_body(const Channel& c) {
  Body meta;
  for (const auto& [k, v] : c.metadata) {
    meta.str(k);
    meta.str(v);
  }
  Body b;
  b.u16(c.id);
  b.u16(c.schema_id);
  b.str(c.topic);
  b.str(c.message_encoding);
  b.prefixed(meta.b);
  return b.b;
}

}  // namespace

uint32_t crc32(std::span<const uint8_t> bytes, uint32_t crc) {
  static const CrcTables t = crc_tables();
  const auto le32 = [](const uint8_t* p) {
    return uint32_t{p[0]} | (uint32_t{p[1]} << 8) | (uint32_t{p[2]} << 16) | (uint32_t{p[3]} << 24);
  };
  uint32_t c = ~crc;
  const uint8_t* p = bytes.data();
  size_t n = bytes.size();
  for (; n >= 8; n -= 8, p += 8) {
    const uint32_t lo = c ^ le32(p), hi = le32(p + 4);
    c = t[7][lo & 0xFFu] ^ t[6][(lo >> 8) & 0xFFu] ^ t[5][(lo >> 16) & 0xFFu] ^ t[4][lo >> 24] ^
        t[3][hi & 0xFFu] ^ t[2][(hi >> 8) & 0xFFu] ^ t[1][(hi >> 16) & 0xFFu] ^ t[0][hi >> 24];
  }
  for (; n > 0; --n, ++p) c = t[0][(c ^ *p) & 0xFFu] ^ (c >> 8);
  return ~c;
}

Writer::Writer(Sink sink, WriterOptions options) : sink_(std::move(sink)), o_(std::move(options)) {
  emit(kMagic);
  Body h;
  h.str(o_.profile);
  h.str(o_.library);
  emit_record(Opcode::kHeader, h.b);
}

void Writer::emit(std::span<const uint8_t> bytes) {
  if (in_data_) data_crc_ = crc32(bytes, data_crc_);
  offset_ += bytes.size();
  sink_(bytes);
}

void Writer::emit_record(Opcode op, const std::vector<uint8_t>& body) {
  emit(record(op, body));
}

void Writer::data_record(Opcode op, const std::vector<uint8_t>& body) {
  if (!o_.chunked) return emit_record(op, body);
  const auto r = record(op, body);
  chunk_.insert(chunk_.end(), r.begin(), r.end());
  chunk_open_ = true;
}

void Writer::add_schema(const Schema& s) {
  AERIE_CHECK(!closed_, "mcap: a schema added after close()");
  schemas_.push_back(s);
  data_record(Opcode::kSchema, schema_body(s));
}

void Writer::add_channel(const Channel& c) {
  AERIE_CHECK(!closed_, "mcap: a channel added after close()");
  channels_.push_back(c);
  data_record(Opcode::kChannel, channel_body(c));
}

void Writer::write(const Message& m) {
  AERIE_CHECK(!closed_, "mcap: a message written after close()");
  Body b;
  b.u16(m.channel_id);
  b.u32(m.sequence);
  b.u64(m.log_time);
  b.u64(m.publish_time);
  b.bytes(m.data);
  if (message_count_ == 0 || m.log_time < start_time_) start_time_ = m.log_time;
  if (message_count_ == 0 || m.log_time > end_time_) end_time_ = m.log_time;
  ++message_count_;
  ++channel_counts_[m.channel_id];
  if (!o_.chunked) return emit_record(Opcode::kMessage, b.b);
  if (chunk_messages_.empty()) {
    chunk_start_time_ = chunk_end_time_ = m.log_time;
  } else {
    chunk_start_time_ = std::min(chunk_start_time_, m.log_time);
    chunk_end_time_ = std::max(chunk_end_time_, m.log_time);
  }
  chunk_messages_[m.channel_id].emplace_back(m.log_time, chunk_.size());
  data_record(Opcode::kMessage, b.b);
  if (chunk_.size() >= o_.chunk_size) flush_chunk();
}

void Writer::flush_chunk() {
  if (!chunk_open_) return;
  ChunkIndexEntry e;
  e.offset = offset_;
  e.start_time = chunk_messages_.empty() ? 0 : chunk_start_time_;
  e.end_time = chunk_messages_.empty() ? 0 : chunk_end_time_;
  e.records_size = chunk_.size();
  Body c;
  c.u64(e.start_time);
  c.u64(e.end_time);
  c.u64(chunk_.size());  // uncompressed size
  c.u32(crc32(chunk_));  // of the uncompressed records
  if (o_.compression == Compression::kZstd) {
    std::vector<uint8_t> packed(ZSTD_compressBound(chunk_.size()));
    const size_t n =
        ZSTD_compress(packed.data(), packed.size(), chunk_.data(), chunk_.size(), o_.zstd_level);
    AERIE_CHECK(!ZSTD_isError(n), "mcap: zstd could not compress a chunk");
    packed.resize(n);
    c.str("zstd");
    c.u64(packed.size());
    c.bytes(packed);
    e.compressed_size = packed.size();
  } else {
    c.str("");
    c.u64(chunk_.size());
    c.bytes(chunk_);
    e.compressed_size = chunk_.size();
  }
  emit_record(Opcode::kChunk, c.b);
  e.length = offset_ - e.offset;
  if (o_.message_indexes) {
    const uint64_t start = offset_;
    for (const auto& [channel, entries] : chunk_messages_) {
      e.index_offsets[channel] = offset_;
      Body entry;
      for (const auto& [t, at] : entries) {
        entry.u64(t);
        entry.u64(at);
      }
      Body mi;
      mi.u16(channel);
      mi.prefixed(entry.b);
      emit_record(Opcode::kMessageIndex, mi.b);
    }
    e.index_length = offset_ - start;
  }
  chunk_indexes_.push_back(std::move(e));
  chunk_.clear();
  chunk_messages_.clear();
  chunk_open_ = false;
}

void Writer::close() {
  if (closed_) return;
  if (o_.chunked) flush_chunk();
  Body end;
  end.u32(data_crc_);
  in_data_ = false;
  emit_record(Opcode::kDataEnd, end.b);
  closed_ = true;

  // The summary section, its groups in the order the offsets list them.
  std::vector<uint8_t> summary;
  struct Group {
    Opcode op;
    uint64_t start, length;
  };
  std::vector<Group> groups;
  const uint64_t summary_start = offset_;
  const auto group = [&](Opcode op, const std::vector<std::vector<uint8_t>>& records) {
    if (records.empty()) return;
    Group g{op, summary_start + summary.size(), 0};
    for (const auto& r : records) summary.insert(summary.end(), r.begin(), r.end());
    g.length = summary_start + summary.size() - g.start;
    groups.push_back(g);
  };
  if (o_.repeat_schemas) {
    std::vector<std::vector<uint8_t>> rs;
    for (const auto& s : schemas_) rs.push_back(record(Opcode::kSchema, schema_body(s)));
    group(Opcode::kSchema, rs);
  }
  if (o_.repeat_channels) {
    std::vector<std::vector<uint8_t>> rs;
    for (const auto& c : channels_) rs.push_back(record(Opcode::kChannel, channel_body(c)));
    group(Opcode::kChannel, rs);
  }
  if (o_.statistics) {
    Body counts;
    for (const auto& [ch, n] : channel_counts_) {
      counts.u16(ch);
      counts.u64(n);
    }
    Body st;
    st.u64(message_count_);
    st.u16(static_cast<uint16_t>(schemas_.size()));
    st.u32(static_cast<uint32_t>(channels_.size()));
    st.u32(0);  // attachments
    st.u32(0);  // metadata
    st.u32(static_cast<uint32_t>(chunk_indexes_.size()));
    st.u64(message_count_ > 0 ? start_time_ : 0);
    st.u64(message_count_ > 0 ? end_time_ : 0);
    st.prefixed(counts.b);
    group(Opcode::kStatistics, {record(Opcode::kStatistics, st.b)});
  }
  if (o_.chunk_indexes) {
    std::vector<std::vector<uint8_t>> rs;
    for (const auto& e : chunk_indexes_) {
      Body offsets;
      for (const auto& [ch, at] : e.index_offsets) {
        offsets.u16(ch);
        offsets.u64(at);
      }
      Body ci;
      ci.u64(e.start_time);
      ci.u64(e.end_time);
      ci.u64(e.offset);
      ci.u64(e.length);
      ci.prefixed(offsets.b);
      ci.u64(e.index_length);
      ci.str(o_.compression == Compression::kZstd ? "zstd" : "");
      ci.u64(e.compressed_size);
      ci.u64(e.records_size);  // uncompressed size
      rs.push_back(record(Opcode::kChunkIndex, ci.b));
    }
    group(Opcode::kChunkIndex, rs);
  }
  const uint64_t offsets_start = summary_start + summary.size();
  if (o_.summary_offsets) {
    for (const auto& g : groups) {
      Body so;
      so.u8(static_cast<uint8_t>(g.op));
      so.u64(g.start);
      so.u64(g.length);
      const auto r = record(Opcode::kSummaryOffset, so.b);
      summary.insert(summary.end(), r.begin(), r.end());
    }
  }
  const bool has_summary = !summary.empty();
  const bool has_offsets = o_.summary_offsets && !groups.empty();
  // The footer's CRC covers the summary and the footer up to the CRC itself.
  Body footer;
  footer.u8(static_cast<uint8_t>(Opcode::kFooter));
  footer.u64(8 + 8 + 4);
  footer.u64(has_summary ? summary_start : 0);
  footer.u64(has_offsets ? offsets_start : 0);
  const uint32_t crc = crc32(footer.b, crc32(summary));
  footer.u32(crc);
  emit(summary);
  emit(footer.b);
  emit(kMagic);
}

}  // namespace aerie::mcap
