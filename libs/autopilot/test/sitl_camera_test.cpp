// The sitl:// camera channel: its frames, read however the stream is cut;
// streams that break the format are refused, not guessed at; and the
// simulator's side never waits for a slow reader.

#include "aerie/autopilot/sitl_camera.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <thread>

namespace ap = aerie::autopilot;
using aerie::Timestamp;

namespace {

aerie::msgs::CameraFrame frame(int64_t t_ns, int w = 8, int h = 4) {
  aerie::msgs::CameraFrame f;
  f.t = Timestamp::from_ns(t_ns);
  f.exposure_s = 0.002;
  f.gain = 1.5;
  f.image.width_px = w;
  f.image.height_px = h;
  for (int i = 0; i < w * h; ++i) f.image.pixels.push_back(static_cast<uint8_t>(i * 7));
  return f;
}

}  // namespace

TEST(SitlCamera, FramesAreReadBackWhateverTheStreamIsCutInto) {
  std::vector<uint8_t> stream;
  for (int64_t t : {1'000'000, 143'000'000, 286'000'000}) {
    const auto b = ap::encode_camera_frame(frame(t));
    stream.insert(stream.end(), b.begin(), b.end());
  }
  ASSERT_EQ(stream.size(), 3u * (ap::kCameraFrameHeaderBytes + 32));
  for (size_t piece : {1u, 5u, 23u, 24u, 56u, 1000u}) {
    ap::CameraFrameParser parser;
    std::vector<aerie::msgs::CameraFrame> out;
    for (size_t at = 0; at < stream.size(); at += piece)
      ASSERT_TRUE(parser.push(stream.data() + at, std::min(piece, stream.size() - at), out));
    ASSERT_EQ(out.size(), 3u) << "pieces of " << piece;
    EXPECT_EQ(out[1].t.ns(), 143'000'000);
    EXPECT_EQ(out[2].image.pixels, frame(0).image.pixels);
    EXPECT_FLOAT_EQ(static_cast<float>(out[0].gain), 1.5f);
    EXPECT_EQ(out[0].image.width_px, 8);
  }
}

TEST(SitlCamera, AStreamThatBreaksTheFormatIsRefused) {
  const auto good = ap::encode_camera_frame(frame(5));
  struct Case {
    const char* what;
    std::function<void(std::vector<uint8_t>&)> spoil;
    const char* error;
  };
  const std::vector<Case> cases = {
      {"magic", [](auto& b) { b[0] = 'X'; }, "bad magic"},
      {"zero width", [](auto& b) { b[4] = b[5] = 0; }, "1 to 4096"},
      {"huge height", [](auto& b) { b[6] = b[7] = 0xFF; }, "65535 px"},
      {"negative time", [](auto& b) { b[15] = 0x80; }, "does not advance"},
      {"NaN gain",
       [](auto& b) {
         const float nan = std::nanf("");
         std::memcpy(b.data() + 20, &nan, 4);
       },
       "positive"},
  };
  for (const Case& c : cases) {
    auto bytes = good;
    c.spoil(bytes);
    ap::CameraFrameParser parser;
    std::vector<aerie::msgs::CameraFrame> out;
    EXPECT_FALSE(parser.push(bytes.data(), bytes.size(), out)) << c.what;
    EXPECT_TRUE(out.empty()) << c.what;
    EXPECT_NE(parser.error().find(c.error), std::string::npos) << c.what << ": " << parser.error();
    EXPECT_FALSE(parser.push(good.data(), good.size(), out)) << "once broken, always refused";
  }
  // A time that repeats.
  ap::CameraFrameParser parser;
  std::vector<aerie::msgs::CameraFrame> out;
  EXPECT_TRUE(parser.push(good.data(), good.size(), out));
  EXPECT_FALSE(parser.push(good.data(), good.size(), out));
  EXPECT_EQ(out.size(), 1u);
}

TEST(SitlCamera, TheServerSendsToItsReaderAndDropsWhatASlowOneCannotTake) {
  auto server = ap::CameraChannelServer::listen("127.0.0.1", 0);
  ASSERT_TRUE(server.ok()) << server.error().message;
  const auto& s = *server;
  ASSERT_NE(s->port(), 0);
  ap::CameraChannelReader reader("127.0.0.1", s->port());
  EXPECT_TRUE(reader.take(0).empty());
  EXPECT_TRUE(reader.connected());
  for (int i = 0; i < 50 && !s->connected(); ++i) {
    s->service();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_TRUE(s->connected());
  // Frames of 640 x 480, sent faster than the reader reads: the socket's
  // buffers fill, and then frames are dropped, not queued without end.
  int64_t t = 1;
  for (int i = 0; i < 200; ++i) s->send(frame(t++, 640, 480));
  EXPECT_GT(s->stats().frames_dropped, 0u);
  EXPECT_EQ(s->stats().frames + s->stats().frames_dropped, 200u);
  size_t read = 0;
  int64_t last = 0;
  for (int i = 0; i < 200 && read < s->stats().frames; ++i) {
    s->service();
    for (const auto& f : reader.take(5)) {
      EXPECT_GT(f.t.ns(), last);
      last = f.t.ns();
      ++read;
    }
  }
  EXPECT_EQ(read, s->stats().frames) << "every frame sent arrives, whole and in order";
}
