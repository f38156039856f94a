#include "aerie/mcap/writer.hpp"

#include <gtest/gtest.h>
#include <zstd.h>

#include <cstring>

namespace aerie::mcap {
namespace {

// The file's records in order, as (opcode, body): a walk the format allows
// from the magic on, each record's length in its first nine bytes.
struct Record {
  uint8_t op;
  std::vector<uint8_t> body;
  size_t offset;
};
std::vector<Record> records(const std::vector<uint8_t>& f) {
  std::vector<Record> out;
  size_t at = 8;
  while (at + 9 <= f.size() - 8) {
    uint64_t len = 0;
    std::memcpy(&len, &f[at + 1], 8);
    out.push_back({f[at], std::vector<uint8_t>(f.begin() + at + 9, f.begin() + at + 9 + len), at});
    at += 9 + len;
  }
  return out;
}
template <class T>
T at(const std::vector<uint8_t>& b, size_t i) {
  T v;
  std::memcpy(&v, &b[i], sizeof v);
  return v;
}

std::vector<uint8_t> recording(WriterOptions o, int messages) {
  std::vector<uint8_t> out;
  Writer w([&](std::span<const uint8_t> b) { out.insert(out.end(), b.begin(), b.end()); }, o);
  w.add_schema({1, "foxglove.Log", "jsonschema", {'{', '}'}});
  w.add_channel({1, 1, "/autonomy/events", "json", {}});
  for (int i = 0; i < messages; ++i) {
    const std::string text = "{\"message\": \"event " + std::to_string(i % 7) + "\"}";
    const std::vector<uint8_t> data(text.begin(), text.end());
    w.write({1, static_cast<uint32_t>(i), 1000u * static_cast<uint64_t>(i), 0, data});
  }
  w.close();
  return out;
}

TEST(McapWriter, ZstdChunksHoldTheSameRecordsAsUncompressedOnes) {
  WriterOptions o;
  o.compression = Compression::kNone;
  const auto plain = recording(o, 200);
  o.compression = Compression::kZstd;
  const auto packed = recording(o, 200);
  const auto find_chunk = [](const std::vector<Record>& rs) {
    for (const auto& r : rs)
      if (r.op == static_cast<uint8_t>(Opcode::kChunk)) return r;
    return Record{};
  };
  const Record a = find_chunk(records(plain)), b = find_chunk(records(packed));
  ASSERT_FALSE(a.body.empty());
  ASSERT_FALSE(b.body.empty());
  EXPECT_LT(b.body.size(), a.body.size() / 5) << "repetitive JSON compresses";
  // message_start_time, message_end_time, uncompressed_size, uncompressed_crc, then compression.
  const auto size = at<uint64_t>(b.body, 16);
  const auto crc = at<uint32_t>(b.body, 24);
  ASSERT_EQ(at<uint32_t>(b.body, 28), 4u);
  EXPECT_EQ(std::string(b.body.begin() + 32, b.body.begin() + 36), "zstd");
  const auto stored = at<uint64_t>(b.body, 36);
  std::vector<uint8_t> unpacked(size);
  ASSERT_EQ(ZSTD_decompress(unpacked.data(), unpacked.size(), &b.body[44], stored), size);
  const std::vector<uint8_t> raw(a.body.begin() + 40, a.body.end());
  EXPECT_EQ(unpacked, raw);
  EXPECT_EQ(crc, crc32(raw));
  EXPECT_EQ(crc, at<uint32_t>(a.body, 24));
}

TEST(McapWriter, BigRecordingsAreSplitIntoIndexedChunksAndTheirCrcsHold) {
  WriterOptions o;
  o.chunk_size = 1024;
  const auto f = recording(o, 500);
  const auto rs = records(f);
  size_t chunks = 0, indexes = 0, chunk_indexes = 0;
  uint64_t stats_chunks = 0, stats_messages = 0, summary_start = 0;
  size_t data_end = 0;
  for (const auto& r : rs) {
    chunks += r.op == static_cast<uint8_t>(Opcode::kChunk);
    indexes += r.op == static_cast<uint8_t>(Opcode::kMessageIndex);
    chunk_indexes += r.op == static_cast<uint8_t>(Opcode::kChunkIndex);
    if (r.op == static_cast<uint8_t>(Opcode::kStatistics)) {
      stats_messages = at<uint64_t>(r.body, 0);
      // message_count u64, schema_count u16, channel, attachment, metadata counts u32, chunk_count.
      stats_chunks = at<uint32_t>(r.body, 22);
    }
    if (r.op == static_cast<uint8_t>(Opcode::kDataEnd)) {
      data_end = r.offset;
      // The data section's CRC: every byte before DataEnd.
      EXPECT_EQ(at<uint32_t>(r.body, 0), crc32({f.data(), r.offset}));
    }
    if (r.op == static_cast<uint8_t>(Opcode::kFooter)) {
      summary_start = at<uint64_t>(r.body, 0);
      // The summary's CRC: from the summary's start through the footer's offsets.
      EXPECT_EQ(at<uint32_t>(r.body, 16),
                crc32({f.data() + summary_start, r.offset + 9 + 16 - summary_start}));
    }
  }
  EXPECT_GT(chunks, 10u);
  EXPECT_EQ(indexes, chunks);  // one channel: one index per chunk
  EXPECT_EQ(chunk_indexes, chunks);
  EXPECT_EQ(stats_chunks, chunks);
  EXPECT_EQ(stats_messages, 500u);
  EXPECT_EQ(summary_start, data_end + 13);
  EXPECT_EQ(std::vector<uint8_t>(f.end() - 8, f.end()),
            (std::vector<uint8_t>{0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'}));
}

}  // namespace
}  // namespace aerie::mcap
