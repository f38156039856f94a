#include "aerie/mavlink/codec.hpp"

#include <openssl/evp.h>

#include <algorithm>

#include "aerie/mavlink/wire.hpp"

namespace aerie::mavlink {

namespace {

template <class M>
constexpr MessageInfo info_of() {
  static_assert(payload_length<M>(true) <= 255, "a MAVLink payload has at most 255 bytes");
  return {M::kId, M::kName, crc_extra<M>(), static_cast<uint8_t>(payload_length<M>(false)),
          static_cast<uint8_t>(payload_length<M>(true))};
}

template <class... Ms>
constexpr auto make_table(const std::variant<Ms...>*) {
  return std::array<MessageInfo, sizeof...(Ms)>{info_of<Ms>()...};
}

constexpr auto kTable = make_table(static_cast<const Message*>(nullptr));

template <size_t I = 0>
std::optional<Message> decode_as(uint32_t id, std::span<const uint8_t> payload) {
  if constexpr (I < std::variant_size_v<Message>) {
    using M = std::variant_alternative_t<I, Message>;
    if (M::kId == id) return Message{decode_payload<M>(payload)};
    return decode_as<I + 1>(id, payload);
  } else {
    return std::nullopt;
  }
}

uint16_t frame_checksum(std::span<const uint8_t> header_and_payload, uint8_t extra) {
  // Everything after the start marker, then CRC_EXTRA.
  return crc_accumulate(extra, crc_accumulate(header_and_payload.subspan(1), kCrcInit));
}

// The first 48 bits of SHA-256(secret, frame through its checksum, link id,
// timestamp) -- message signing specification, "Signature".
std::array<uint8_t, 6> signature_of(const SigningKey& key, std::span<const uint8_t> frame_to_crc,
                                    std::span<const uint8_t> link_and_timestamp) {
  std::vector<uint8_t> data(key.secret.begin(), key.secret.end());
  data.insert(data.end(), frame_to_crc.begin(), frame_to_crc.end());
  data.insert(data.end(), link_and_timestamp.begin(), link_and_timestamp.end());
  std::array<uint8_t, EVP_MAX_MD_SIZE> md{};
  unsigned int n = 0;
  EVP_Digest(data.data(), data.size(), md.data(), &n, EVP_sha256(), nullptr);
  std::array<uint8_t, 6> out{};
  std::copy_n(md.begin(), out.size(), out.begin());
  return out;
}

}  // namespace

const MessageInfo* find_message(uint32_t id) {
  for (const MessageInfo& m : kTable)
    if (m.id == id) return &m;
  return nullptr;
}

uint32_t message_id(const Message& m) {
  return std::visit([](const auto& v) { return std::remove_cvref_t<decltype(v)>::kId; }, m);
}

std::vector<uint8_t> payload_bytes(const Message& m) {
  return std::visit(
      [](const auto& v) {
        const auto bytes = encode_payload(v);
        return std::vector<uint8_t>(bytes.begin(), bytes.end());
      },
      m);
}

std::optional<Message> decode(const Frame& f) {
  return decode_as(f.message_id, f.payload);
}

std::optional<std::vector<uint8_t>> encode(const Message& m, Endpoint from, uint8_t sequence,
                                           Version version, const SigningKey* signing,
                                           uint64_t timestamp) {
  const uint32_t id = message_id(m);
  const MessageInfo& info = *find_message(id);
  std::vector<uint8_t> payload = payload_bytes(m);
  std::vector<uint8_t> out;
  if (version == Version::kV1) {
    if (id > 255 || signing) return std::nullopt;  // v1 has one byte of id and no signature
    payload.resize(info.min_length);
    out = {kStxV1,
           static_cast<uint8_t>(payload.size()),
           sequence,
           from.system_id,
           from.component_id,
           static_cast<uint8_t>(id)};
  } else {
    while (payload.size() > 1 && payload.back() == 0) payload.pop_back();
    out = {kStxV2,
           static_cast<uint8_t>(payload.size()),
           static_cast<uint8_t>(signing ? kIncompatSigned : 0),
           0,
           sequence,
           from.system_id,
           from.component_id,
           static_cast<uint8_t>(id & 0xFF),
           static_cast<uint8_t>((id >> 8) & 0xFF),
           static_cast<uint8_t>((id >> 16) & 0xFF)};
  }
  out.insert(out.end(), payload.begin(), payload.end());
  const uint16_t crc = frame_checksum(out, info.crc_extra);
  out.push_back(static_cast<uint8_t>(crc & 0xFF));
  out.push_back(static_cast<uint8_t>(crc >> 8));
  if (signing) {
    std::array<uint8_t, 7> link_ts{signing->link_id};
    for (size_t i = 0; i < 6; ++i) link_ts[1 + i] = static_cast<uint8_t>(timestamp >> (8 * i));
    const auto sig = signature_of(*signing, out, link_ts);
    out.insert(out.end(), link_ts.begin(), link_ts.end());
    out.insert(out.end(), sig.begin(), sig.end());
  }
  return out;
}

Parser::Parser(std::optional<SigningKey> require_signing) : key_(require_signing) {}

void Parser::push(std::span<const uint8_t> bytes, std::vector<Frame>& out) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
  size_t at = 0;
  while (at < buffer_.size()) {
    if (buffer_[at] != kStxV2 && buffer_[at] != kStxV1) {
      ++stats_.garbage_bytes;
      ++at;
      continue;
    }
    Frame f;
    size_t length = 0;
    const Step step = try_frame(std::span<const uint8_t>(buffer_).subspan(at), f, length);
    if (step == Step::kNeedMore) break;
    if (step == Step::kSkipByte) {
      ++at;  // resynchronise on the next start marker
      continue;
    }
    ++stats_.frames;
    out.push_back(std::move(f));
    at += length;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(at));
}

void Parser::push_datagram(std::span<const uint8_t> bytes, std::vector<Frame>& out) {
  push(bytes, out);
  // What is left starts with a start marker but is no complete frame; the
  // bytes after that marker may still hold frames.
  while (!buffer_.empty()) {
    ++stats_.truncated;
    std::vector<uint8_t> rest(buffer_.begin() + 1, buffer_.end());
    buffer_.clear();
    push(rest, out);
  }
}

Parser::Step Parser::try_frame(std::span<const uint8_t> b, Frame& f, size_t& length) {
  const bool v2 = b[0] == kStxV2;
  const size_t header = v2 ? 10 : 6;
  if (b.size() < header) return Step::kNeedMore;
  const size_t len = b[1];
  bool is_signed = false;
  if (v2) {
    const uint8_t incompat = b[2];
    if ((incompat & ~kIncompatSigned) != 0) {
      ++stats_.bad_flags;
      return Step::kSkipByte;
    }
    is_signed = (incompat & kIncompatSigned) != 0;
  }
  const size_t unsigned_length = header + len + 2;
  length = unsigned_length + (is_signed ? kSignatureLength : 0);
  if (b.size() < length) return Step::kNeedMore;
  const uint32_t id = v2 ? (uint32_t{b[7]} | uint32_t{b[8]} << 8 | uint32_t{b[9]} << 16) : b[5];
  const MessageInfo* info = find_message(id);
  if (!info) {
    ++stats_.unknown_message;
    return Step::kSkipByte;
  }
  const uint16_t crc = frame_checksum(b.first(header + len), info->crc_extra);
  if (crc !=
      (uint16_t{b[header + len]} | static_cast<uint16_t>(uint16_t{b[header + len + 1]} << 8))) {
    ++stats_.bad_checksum;
    return Step::kSkipByte;
  }
  f.version = v2 ? Version::kV2 : Version::kV1;
  f.sequence = v2 ? b[4] : b[2];
  f.from = v2 ? Endpoint{b[5], b[6]} : Endpoint{b[3], b[4]};
  f.message_id = id;
  f.payload.assign(b.begin() + static_cast<std::ptrdiff_t>(header),
                   b.begin() + static_cast<std::ptrdiff_t>(header + len));
  f.is_signed = is_signed;
  if (is_signed) {
    f.link_id = b[unsigned_length];
    for (size_t i = 0; i < 6; ++i) f.timestamp |= uint64_t{b[unsigned_length + 1 + i]} << (8 * i);
  }
  if (key_) {
    if (!is_signed) {
      ++stats_.unsigned_refused;
      return Step::kSkipByte;
    }
    if (!signature_ok(b.first(length), unsigned_length, f)) return Step::kSkipByte;
  }
  return Step::kFrame;
}

bool Parser::signature_ok(std::span<const uint8_t> frame, size_t unsigned_length, Frame& f) {
  const auto link_ts = frame.subspan(unsigned_length, 7);
  const auto expected = signature_of(*key_, frame.first(unsigned_length), link_ts);
  if (!std::equal(expected.begin(), expected.end(),
                  frame.begin() + static_cast<std::ptrdiff_t>(unsigned_length + 7))) {
    ++stats_.bad_signature;
    return false;
  }
  // Replay protection: each stream's timestamps only grow.
  const auto stream = std::make_tuple(f.link_id, f.from.system_id, f.from.component_id);
  const auto it = last_timestamp_.find(stream);
  if (it != last_timestamp_.end() && f.timestamp <= it->second) {
    ++stats_.replayed;
    return false;
  }
  last_timestamp_[stream] = f.timestamp;
  return true;
}

}  // namespace aerie::mavlink
