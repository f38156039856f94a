#pragma once
/// MAVLink frames: encoding and a streaming parser, v2 with v1 accepted on
/// input, after the MAVLink serialization specification
/// (mavlink.io/en/guide/serialization.html) and the message signing
/// specification (mavlink.io/en/guide/message_signing.html).
///
/// v2 frame: 0xFD, len, incompat_flags, compat_flags, seq, sysid, compid,
/// msgid (3 bytes, little-endian), payload (len bytes, trailing zeros
/// removed), checksum (2), and a 13-byte signature when incompat_flags has
/// bit 0. v1 frame: 0xFE, len, seq, sysid, compid, msgid (1), payload,
/// checksum. The checksum covers every byte after the start marker and then
/// the message's CRC_EXTRA.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string_view>
#include <tuple>
#include <vector>

#include "aerie/mavlink/messages.hpp"

namespace aerie::mavlink {

inline constexpr uint8_t kStxV2 = 0xFD;
inline constexpr uint8_t kStxV1 = 0xFE;
inline constexpr uint8_t kIncompatSigned = 0x01;
inline constexpr size_t kSignatureLength = 13;
inline constexpr size_t kMaxFrameLength = 10 + 255 + 2 + kSignatureLength;

enum class Version : uint8_t { kV1 = 1, kV2 = 2 };

/// What the codec knows of a message id.
struct MessageInfo {
  uint32_t id;
  std::string_view name;
  uint8_t crc_extra;
  uint8_t min_length;  // without extensions (a v1 payload)
  uint8_t max_length;  // with every extension
};

/// nullptr for an id the codec does not know.
const MessageInfo* find_message(uint32_t id);
uint32_t message_id(const Message& m);

/// The sender of a frame.
struct Endpoint {
  uint8_t system_id = 0;
  uint8_t component_id = 0;
  friend bool operator==(const Endpoint&, const Endpoint&) = default;
};

/// MAVLink 2 signing: a 32-byte secret shared by both ends, the link's id,
/// and a timestamp in 10 µs units since 2015-01-01 00:00 UTC that only grows.
struct SigningKey {
  std::array<uint8_t, 32> secret{};
  uint8_t link_id = 0;
};

/// One frame as read from the wire.
struct Frame {
  Version version = Version::kV2;
  uint8_t sequence = 0;
  Endpoint from;
  uint32_t message_id = 0;
  std::vector<uint8_t> payload;  // as sent (a v2 payload may be truncated)
  bool is_signed = false;
  uint8_t link_id = 0;
  uint64_t timestamp = 0;  // signing timestamp, when signed
};

/// The full payload of `m` (extensions included, nothing truncated).
std::vector<uint8_t> payload_bytes(const Message& m);

/// The message in a frame; nullopt for an id the codec does not know.
std::optional<Message> decode(const Frame& f);

/// Encodes `m` as one frame. v2 truncates trailing zero bytes (keeping one);
/// v1 sends only the non-extension fields and refuses ids above 255
/// (nullopt). With `signing`, the frame is signed with `timestamp`.
std::optional<std::vector<uint8_t>> encode(const Message& m, Endpoint from, uint8_t sequence,
                                           Version version = Version::kV2,
                                           const SigningKey* signing = nullptr,
                                           uint64_t timestamp = 0);

/// What the parser dropped, by reason. Malformed or hostile input is never
/// more than a count here.
struct ParserStats {
  uint64_t frames = 0;         // accepted
  uint64_t garbage_bytes = 0;  // bytes outside any frame
  uint64_t bad_checksum = 0;
  uint64_t unknown_message = 0;   // an id the codec does not know (its checksum cannot be checked)
  uint64_t bad_flags = 0;         // incompat flags this codec does not know
  uint64_t truncated = 0;         // a datagram that ended inside a frame
  uint64_t unsigned_refused = 0;  // unsigned (or v1) when signing is required
  uint64_t bad_signature = 0;
  uint64_t replayed = 0;  // a signing timestamp not newer than the last one of its stream
};

/// Reads a byte stream (serial) or datagrams (UDP) into frames. A frame may
/// arrive in pieces; bytes that are not a valid frame are skipped one at a
/// time until the next start marker, so one bad byte costs no good frame.
class Parser {
 public:
  /// With a key, only frames signed with it are accepted.
  explicit Parser(std::optional<SigningKey> require_signing = std::nullopt);

  /// Feeds bytes of a stream (serial); appends the frames they complete to
  /// `out`. The bytes of a frame not yet complete are kept for the next call.
  void push(std::span<const uint8_t> bytes, std::vector<Frame>& out);
  /// Feeds one datagram (UDP), whose end ends every frame in it: what is
  /// left incomplete is dropped.
  void push_datagram(std::span<const uint8_t> bytes, std::vector<Frame>& out);
  const ParserStats& stats() const { return stats_; }

 private:
  enum class Step { kFrame, kNeedMore, kSkipByte };
  Step try_frame(std::span<const uint8_t> b, Frame& f, size_t& length);
  bool signature_ok(std::span<const uint8_t> frame, size_t unsigned_length, Frame& f);

  std::optional<SigningKey> key_;
  std::vector<uint8_t> buffer_;
  ParserStats stats_;
  // The last signing timestamp of each stream (link id, system, component).
  std::map<std::tuple<uint8_t, uint8_t, uint8_t>, uint64_t> last_timestamp_;
};

}  // namespace aerie::mavlink
