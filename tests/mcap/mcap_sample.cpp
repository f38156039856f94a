// Writes an MCAP recording with libs/mcap for tests/mcap/reader_test.mjs to
// read with an independent implementation (@mcap/core):
//   mcap_sample OUT.mcap zstd|none|unchunked MESSAGES
// Three channels on two schemas; message i goes to channel i % 3 + 1, logged
// at i ms, its JSON {"i": i, "topic": ...}.
#include <cstdio>
#include <fstream>
#include <string>

#include "aerie/mcap/writer.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: mcap_sample OUT.mcap zstd|none|unchunked MESSAGES\n");
    return 2;
  }
  using namespace aerie::mcap;
  std::ofstream out(argv[1], std::ios::binary);
  WriterOptions o;
  o.library = "aerie mcap_sample";
  o.chunk_size = 4096;  // several chunks
  const std::string mode = argv[2];
  o.compression = mode == "zstd" ? Compression::kZstd : Compression::kNone;
  o.chunked = mode != "unchunked";
  Writer w(
      [&](std::span<const uint8_t> b) {
        out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
      },
      o);
  const std::string log_schema = R"({"type":"object","properties":{"i":{"type":"integer"}}})";
  w.add_schema({1, "foxglove.Log", "jsonschema", {log_schema.begin(), log_schema.end()}});
  w.add_schema({2, "aerie.Battery", "jsonschema", {'{', '}'}});
  const char* topics[] = {"/autonomy/events", "/autonomy/state", "/battery"};
  w.add_channel({1, 1, topics[0], "json", {{"origin", "aerie"}}});
  w.add_channel({2, 1, topics[1], "json", {}});
  w.add_channel({3, 2, topics[2], "json", {}});
  const long n = std::stol(argv[3]);
  for (long i = 0; i < n; ++i) {
    const int c = static_cast<int>(i % 3);
    const std::string text =
        "{\"i\":" + std::to_string(i) + ",\"topic\":\"" + std::string(topics[c]) + "\"}";
    const std::vector<uint8_t> data(text.begin(), text.end());
    w.write({static_cast<uint16_t>(c + 1), static_cast<uint32_t>(i),
             static_cast<uint64_t>(i) * 1000000u, static_cast<uint64_t>(i) * 1000000u, data});
  }
  w.close();
  return out.good() ? 0 : 1;
}
