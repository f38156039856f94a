// The writer against the MCAP project's conformance cases
// (../shared/data/mcap-conformance, beside the repository; its README says
// what the variants are). Given a case's records, the writer must produce
// the case's .mcap byte for byte, for every variant without padding (`pad`
// adds bytes to records that only readers are tested on).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "aerie/mcap/writer.hpp"

namespace aerie::mcap {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kCases = fs::path(AERIE_SOURCE_DIR) / ".." / "shared" / "data" / "mcap-conformance";

std::vector<uint8_t> read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A record's fields, [["name", value], ...], as a map.
std::map<std::string, json> fields(const json& record) {
  std::map<std::string, json> f;
  for (const auto& kv : record.at("fields")) f[kv.at(0).get<std::string>()] = kv.at(1);
  return f;
}
uint64_t number(const json& v) {
  return std::stoull(v.get<std::string>());
}
std::vector<uint8_t> bytes(const json& v) {
  std::vector<uint8_t> out;
  for (const auto& b : v) out.push_back(static_cast<uint8_t>(std::stoul(b.get<std::string>())));
  return out;
}

// What the writer makes of a case's records, with the case's features.
std::vector<uint8_t> write_case(const json& c) {
  std::set<std::string> features;
  for (const auto& f : c.at("meta").at("variant").at("features"))
    features.insert(f.get<std::string>());
  WriterOptions o;
  o.compression = Compression::kNone;  // the cases' chunks are uncompressed
  o.chunked = features.count("ch") != 0;
  o.message_indexes = features.count("mx") != 0;
  o.chunk_indexes = features.count("chx") != 0;
  o.statistics = features.count("st") != 0;
  o.summary_offsets = features.count("sum") != 0;
  o.repeat_channels = features.count("rch") != 0;
  o.repeat_schemas = features.count("rsh") != 0;
  const auto& records = c.at("records");
  const auto header = fields(records.at(0));
  o.profile = header.at("profile").get<std::string>();
  o.library = header.at("library").get<std::string>();
  std::vector<uint8_t> out;
  Writer w([&](std::span<const uint8_t> b) { out.insert(out.end(), b.begin(), b.end()); }, o);
  std::vector<std::vector<uint8_t>> payloads;  // alive until written
  for (const auto& r : records) {
    const std::string type = r.at("type").get<std::string>();
    const auto f = fields(r);
    if (type == "DataEnd") break;  // what follows is the summary, the writer's own
    if (type == "Schema") {
      w.add_schema({static_cast<uint16_t>(number(f.at("id"))), f.at("name").get<std::string>(),
                    f.at("encoding").get<std::string>(), bytes(f.at("data"))});
    } else if (type == "Channel") {
      Channel ch{static_cast<uint16_t>(number(f.at("id"))),
                 static_cast<uint16_t>(number(f.at("schema_id"))),
                 f.at("topic").get<std::string>(),
                 f.at("message_encoding").get<std::string>(),
                 {}};
      for (const auto& [k, v] : f.at("metadata").items()) ch.metadata[k] = v.get<std::string>();
      w.add_channel(ch);
    } else if (type == "Message") {
      payloads.push_back(bytes(f.at("data")));
      w.write({static_cast<uint16_t>(number(f.at("channel_id"))),
               static_cast<uint32_t>(number(f.at("sequence"))), number(f.at("log_time")),
               number(f.at("publish_time")), payloads.back()});
    }
  }
  w.close();
  EXPECT_EQ(w.bytes_written(), out.size());
  return out;
}

TEST(McapConformance, TheWriterReproducesEveryUnpaddedVariantByteForByte) {
  if (!fs::is_directory(kCases)) {
    GTEST_SKIP() << kCases << " is absent (the MCAP conformance cases sit beside the repository)";
  }
  int cases = 0, chunked = 0;
  for (const auto& dir : fs::directory_iterator(kCases)) {
    if (!dir.is_directory()) continue;
    for (const auto& e : fs::directory_iterator(dir.path())) {
      if (e.path().extension() != ".json") continue;
      std::ifstream in(e.path());
      const json c = json::parse(in);
      const auto& features = c.at("meta").at("variant").at("features");
      if (std::find(features.begin(), features.end(), "pad") != features.end()) continue;
      const auto want = read_bytes(fs::path(e.path()).replace_extension(".mcap"));
      const auto got = write_case(c);
      size_t first = 0;
      while (first < want.size() && first < got.size() && want[first] == got[first]) ++first;
      EXPECT_TRUE(got == want) << e.path().filename() << ": " << got.size() << " bytes written, "
                               << want.size() << " expected, first difference at byte " << first;
      ++cases;
      chunked += std::find(features.begin(), features.end(), "ch") != features.end();
    }
  }
  EXPECT_GE(cases, 150);
  EXPECT_GE(chunked, 90);
}

TEST(McapCrc, MatchesTheCheckValueOfCrc32) {
  // The catalogue's check value of CRC-32/ISO-HDLC: "123456789" -> 0xCBF43926.
  const std::string s = "123456789";
  EXPECT_EQ(crc32({reinterpret_cast<const uint8_t*>(s.data()), s.size()}), 0xCBF43926u);
  // Continued in two pieces, the same.
  const auto* p = reinterpret_cast<const uint8_t*>(s.data());
  EXPECT_EQ(crc32({p + 4, 5}, crc32({p, 4})), 0xCBF43926u);
}

}  // namespace
}  // namespace aerie::mcap
