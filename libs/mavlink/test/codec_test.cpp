#include "aerie/mavlink/codec.hpp"

#include <gtest/gtest.h>

#include <random>

#include "aerie/mavlink/wire.hpp"

namespace ml = aerie::mavlink;

namespace {

std::vector<ml::Frame> parse(ml::Parser& p, const std::vector<uint8_t>& bytes) {
  std::vector<ml::Frame> out;
  p.push(bytes, out);
  return out;
}

std::vector<uint8_t> frame_of(const ml::Message& m, uint8_t seq = 7,
                              ml::Version v = ml::Version::kV2) {
  return ml::encode(m, {42, 191}, seq, v).value();
}

ml::Heartbeat a_heartbeat() {
  ml::Heartbeat h;
  h.type = 2;         // MAV_TYPE_QUADROTOR
  h.autopilot = 12;   // MAV_AUTOPILOT_PX4
  h.base_mode = 157;  // custom mode, armed, ...
  h.custom_mode = 0x00060000;
  h.system_status = 4;  // MAV_STATE_ACTIVE
  return h;
}

}  // namespace

// The check value of CRC-16/MCRF4XX (the catalogue of parametrised CRC
// algorithms): the checksum of "123456789".
TEST(MavlinkCrc, MatchesTheCheckValueOfCrc16Mcrf4xx) {
  EXPECT_EQ(ml::crc_accumulate(std::string_view("123456789"), ml::kCrcInit), 0x6F91);
}

// CRC_EXTRA and the lengths, derived from each message's field list, equal the
// values the MAVLink generator publishes for common.xml: a wrong name, type
// or order in a field list changes them.
TEST(MavlinkMessages, CrcExtraAndLengthsAreThoseOfTheDefinitions) {
  struct Want {
    uint32_t id;
    uint8_t crc_extra, min_length, max_length;
  };
  const Want want[] = {{0, 50, 9, 9},     {24, 24, 30, 52},   {31, 246, 32, 48},  {32, 185, 28, 28},
                       {76, 152, 33, 33}, {77, 143, 3, 10},   {84, 143, 53, 53},  {85, 140, 51, 51},
                       {105, 93, 62, 63}, {147, 154, 36, 54}, {149, 200, 30, 60}, {245, 130, 2, 2},
                       {253, 83, 51, 54}, {331, 91, 230, 233}};
  for (const Want& w : want) {
    const ml::MessageInfo* info = ml::find_message(w.id);
    ASSERT_NE(info, nullptr) << w.id;
    EXPECT_EQ(info->crc_extra, w.crc_extra) << info->name;
    EXPECT_EQ(info->min_length, w.min_length) << info->name;
    EXPECT_EQ(info->max_length, w.max_length) << info->name;
  }
  EXPECT_EQ(ml::find_message(1), nullptr);
}

// Wire order: the largest types first, the definition's order among equals.
TEST(MavlinkMessages, FieldsAreLaidOutLargestTypeFirst) {
  const auto p = ml::encode_payload(a_heartbeat());
  const std::array<uint8_t, 9> want{0x00, 0x00, 0x06, 0x00, 2, 12, 157, 4, 3};
  EXPECT_EQ(p, want);
  ml::CommandAck ack;
  ack.command = 400;
  ack.result = 4;
  ack.progress = 9;
  ack.result_param2 = -2;
  const auto a = ml::encode_payload(ack);
  // command, result; then the extensions in the definition's order.
  const std::array<uint8_t, 10> want_ack{0x90, 0x01, 4, 9, 0xFE, 0xFF, 0xFF, 0xFF, 0, 0};
  EXPECT_EQ(a, want_ack);
}

TEST(MavlinkCodec, AV2FrameRoundTripsWithItsHeader) {
  ml::Parser p;
  const auto frames = parse(p, frame_of(a_heartbeat()));
  ASSERT_EQ(frames.size(), 1u);
  const ml::Frame& f = frames[0];
  EXPECT_EQ(f.version, ml::Version::kV2);
  EXPECT_EQ(f.sequence, 7);
  EXPECT_EQ(f.from, (ml::Endpoint{42, 191}));
  EXPECT_EQ(f.message_id, 0u);
  const auto m = ml::decode(f);
  ASSERT_TRUE(m);
  const auto& h = std::get<ml::Heartbeat>(*m);
  EXPECT_EQ(h.custom_mode, 0x00060000u);
  EXPECT_EQ(h.base_mode, 157);
  EXPECT_EQ(h.mavlink_version, 3);
}

// MAVLink 2 drops trailing zero bytes of a payload; the receiver reads them
// back as zeros. Extensions a sender does not know are just not there.
TEST(MavlinkCodec, TrailingZerosAreTruncatedAndReadBackAsZeros) {
  ml::GpsRawInt gps;
  gps.time_usec = 123456789;
  gps.fix_type = 3;
  gps.lat = 473977418;
  gps.lon = 85455939;
  gps.alt = 488000;
  gps.satellites_visible = 12;
  gps.h_acc = 0;  // every extension zero
  const auto bytes = frame_of(gps);
  EXPECT_EQ(bytes[1], ml::find_message(24)->min_length);  // the extensions are cut
  ml::Parser p;
  const auto frames = parse(p, bytes);
  ASSERT_EQ(frames.size(), 1u);
  const auto got = std::get<ml::GpsRawInt>(*ml::decode(frames[0]));
  EXPECT_EQ(got.time_usec, 123456789u);
  EXPECT_EQ(got.lat, 473977418);
  EXPECT_EQ(got.satellites_visible, 12);
  EXPECT_EQ(got.yaw, 0);
  EXPECT_EQ(got.h_acc, 0u);
  // A zero that is not trailing stays.
  ml::SetPositionTargetLocalNed sp;
  sp.x = 1.5f;
  EXPECT_EQ(frame_of(sp)[1], ml::find_message(84)->max_length);
  // An all-zero payload keeps one byte.
  EXPECT_EQ(frame_of(ml::ExtendedSysState{})[1], 1);
}

TEST(MavlinkCodec, V1FramesAreAcceptedAndCarryNoExtensions) {
  ml::AttitudeQuaternion q;
  q.time_boot_ms = 5;
  q.q1 = 0.5f;
  q.repr_offset_q = {1, 0, 0, 0};
  const auto bytes = frame_of(q, 3, ml::Version::kV1);
  EXPECT_EQ(bytes[0], ml::kStxV1);
  EXPECT_EQ(bytes.size(), 6u + 32u + 2u);
  ml::Parser p;
  const auto frames = parse(p, bytes);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].version, ml::Version::kV1);
  const auto got = std::get<ml::AttitudeQuaternion>(*ml::decode(frames[0]));
  EXPECT_EQ(got.q1, 0.5f);
  EXPECT_EQ(got.repr_offset_q[0], 0.0f);
  // v1 has one byte of message id.
  EXPECT_FALSE(ml::encode(ml::Odometry{}, {1, 1}, 0, ml::Version::kV1));
}

TEST(MavlinkParser, GarbageBetweenFramesAndSplitFramesCostNoGoodFrame) {
  // Junk with false start markers: a v2 header with unknown flags, and a v1
  // header whose length byte claims 253 bytes.
  std::vector<uint8_t> stream{0x00, 0xFD, 0x13, 0x40, 0xFE};
  const auto a = frame_of(a_heartbeat(), 1);
  const auto b = frame_of(ml::LocalPositionNed{.time_boot_ms = 9, .x = 2}, 2);
  stream.insert(stream.end(), a.begin(), a.end());
  stream.insert(stream.end(), {0x55, 0xAA});
  stream.insert(stream.end(), b.begin(), b.end());
  // The false v1 frame holds the parser until its 261 bytes have come and
  // failed their checksum: the line goes on.
  stream.resize(stream.size() + 300, 0x00);
  ml::Parser p;
  std::vector<ml::Frame> got;
  for (size_t i = 0; i < stream.size(); i += 3) {  // three bytes at a time
    const size_t n = std::min<size_t>(3, stream.size() - i);
    p.push(std::span<const uint8_t>(stream).subspan(i, n), got);
  }
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].sequence, 1);
  EXPECT_EQ(got[1].sequence, 2);
  EXPECT_EQ(p.stats().frames, 2u);
  EXPECT_GT(p.stats().garbage_bytes, 0u);
}

TEST(MavlinkParser, ABadChecksumAnUnknownIdAndUnknownFlagsAreDroppedAndCounted) {
  auto bad = frame_of(a_heartbeat(), 1);
  bad[12] ^= 0x01;  // a payload bit
  auto unknown = frame_of(a_heartbeat(), 2);
  unknown[7] = 200;  // message id 200: not known here
  auto flags = frame_of(a_heartbeat(), 3);
  flags[2] = 0x02;
  const auto good = frame_of(a_heartbeat(), 4);
  std::vector<uint8_t> stream;
  for (const std::vector<uint8_t>* f :
       std::initializer_list<const std::vector<uint8_t>*>{&bad, &unknown, &flags, &good})
    stream.insert(stream.end(), f->begin(), f->end());
  ml::Parser p;
  const auto frames = parse(p, stream);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].sequence, 4);
  EXPECT_EQ(p.stats().bad_checksum, 1u);
  EXPECT_EQ(p.stats().unknown_message, 1u);
  EXPECT_EQ(p.stats().bad_flags, 1u);
}

TEST(MavlinkParser, ADatagramThatEndsInsideAFrameDropsOnlyThatFrame) {
  const auto a = frame_of(a_heartbeat(), 1);
  std::vector<uint8_t> datagram = a;
  datagram.insert(datagram.end(), a.begin(), a.begin() + 8);  // a second frame, cut
  ml::Parser p;
  std::vector<ml::Frame> got;
  p.push_datagram(datagram, got);
  EXPECT_EQ(got.size(), 1u);
  EXPECT_GE(p.stats().truncated, 1u);
  p.push_datagram(a, got);  // the next datagram starts clean
  EXPECT_EQ(got.size(), 2u);
}

TEST(MavlinkSigning, SignedFramesAreVerifiedAndReplaysRefused) {
  ml::SigningKey key;
  for (size_t i = 0; i < key.secret.size(); ++i) key.secret[i] = static_cast<uint8_t>(i * 7 + 1);
  key.link_id = 3;
  const auto signed1 = ml::encode(a_heartbeat(), {42, 1}, 1, ml::Version::kV2, &key, 1000).value();
  const auto signed2 = ml::encode(a_heartbeat(), {42, 1}, 2, ml::Version::kV2, &key, 1001).value();
  EXPECT_EQ(signed1.size(), 10u + 9u + 2u + 13u);
  EXPECT_EQ(signed1[2] & ml::kIncompatSigned, ml::kIncompatSigned);

  ml::Parser p(key);
  std::vector<ml::Frame> got;
  p.push(signed1, got);
  p.push(signed2, got);
  p.push(signed1, got);                  // replayed
  p.push(frame_of(a_heartbeat()), got);  // unsigned
  ASSERT_EQ(got.size(), 2u);
  EXPECT_TRUE(got[0].is_signed);
  EXPECT_EQ(got[0].link_id, 3);
  EXPECT_EQ(got[0].timestamp, 1000u);
  EXPECT_EQ(p.stats().replayed, 1u);
  EXPECT_EQ(p.stats().unsigned_refused, 1u);

  ml::SigningKey other = key;
  other.secret[0] ^= 1;
  ml::Parser q(other);
  q.push(signed1, got);
  EXPECT_EQ(q.stats().bad_signature, 1u);
  EXPECT_EQ(got.size(), 2u);

  // Without a key of its own, a receiver takes signed frames as they are.
  ml::Parser open;
  std::vector<ml::Frame> any;
  open.push(signed1, any);
  EXPECT_EQ(any.size(), 1u);
}

// Seeded random bytes, and frames with random corruption: the parser never
// fails, and every frame it accepts checks out.
TEST(MavlinkParser, RandomBytesAndCorruptedFramesNeverBreakIt) {
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> byte(0, 255);
  ml::Parser p;
  std::vector<ml::Frame> got;
  std::vector<uint8_t> noise(1 << 20);
  for (auto& b : noise) b = static_cast<uint8_t>(byte(rng));
  p.push(noise, got);
  const auto good = frame_of(ml::Odometry{}, 9);
  size_t intact = 0;
  for (int i = 0; i < 2000; ++i) {
    auto f = good;
    if (i % 2 == 0) f[static_cast<size_t>(byte(rng)) % f.size()] = static_cast<uint8_t>(byte(rng));
    if (f == good) ++intact;
    p.push_datagram(f, got);
  }
  size_t odometry = 0;
  for (const auto& f : got) {
    ASSERT_NE(ml::find_message(f.message_id), nullptr);
    ASSERT_TRUE(ml::decode(f));
    if (f.message_id == 331 && f.sequence == 9) ++odometry;
  }
  EXPECT_GE(odometry, intact);
  EXPECT_EQ(p.stats().frames, got.size());
}
