// Fuzz target of the MAVLink codec (libs/mavlink): bytes as a serial line
// or a UDP socket brings them to the companion computer.
#include <cstdlib>
#include <vector>

#include "aerie/mavlink/codec.hpp"
#include "aerie/mavlink/wire.hpp"
#include "fuzz_targets.hpp"

namespace aerie::fuzz {

namespace {

namespace ml = mavlink;

// Stops the fuzzer on a finding that is not a crash.
void require(bool ok) {
  if (!ok) std::abort();
}

// A frame the parser took is a message that encodes, parses and decodes
// back to the same bytes.
void check_round_trip(const ml::Frame& f) {
  const auto m = ml::decode(f);
  require(m.has_value());
  const auto bytes = ml::encode(*m, f.from, f.sequence, ml::Version::kV2);
  require(bytes.has_value());
  ml::Parser again;
  std::vector<ml::Frame> back;
  again.push_datagram(*bytes, back);
  require(back.size() == 1);
  const auto m2 = ml::decode(back[0]);
  require(m2.has_value() && ml::payload_bytes(*m2) == ml::payload_bytes(*m));
}

}  // namespace

void mavlink(const uint8_t* data, size_t size) {
  // The first byte chooses how the rest arrives: as one datagram, or as a
  // stream in pieces of (byte % 17) + 1 bytes; odd values also require signing.
  if (size == 0) return;
  const uint8_t how = data[0];
  const std::span<const uint8_t> rest(data + 1, size - 1);
  std::optional<ml::SigningKey> key;
  if (how & 1) key = ml::SigningKey{};  // the all-zero key
  ml::Parser p(key);
  std::vector<ml::Frame> frames;
  if (how < 128) {
    p.push_datagram(rest, frames);
  } else {
    const size_t piece = (how % 17) + 1;
    for (size_t at = 0; at < rest.size(); at += piece)
      p.push(rest.subspan(at, std::min(piece, rest.size() - at)), frames);
  }
  const ml::ParserStats& s = p.stats();
  require(s.frames == frames.size());
  for (const ml::Frame& f : frames) {
    require(ml::find_message(f.message_id) != nullptr);
    require(!key || f.is_signed);
    check_round_trip(f);
  }
}

}  // namespace aerie::fuzz
