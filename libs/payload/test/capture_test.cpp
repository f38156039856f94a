// The capture's metadata record: a round trip, and every field checked when
// read from outside.
#include "aerie/payload/capture.hpp"

#include <gtest/gtest.h>

namespace aerie::payload {
namespace {

CaptureMeta example() {
  CaptureMeta m;
  m.flight = 3;
  m.seq = 123;
  m.name = capture_name(3, 123);
  m.t_ns = 4'000'000'000;
  m.lat_deg = 34.2013;
  m.lon_deg = -118.1714;
  m.alt_m = 358.5;
  m.roll_deg = 1.5;
  m.pitch_deg = -2.0;
  m.yaw_deg = 90.0;
  m.width_px = 320;
  m.height_px = 256;
  return m;
}

TEST(CaptureMeta, ARoundTripThroughJsonKeepsEveryField) {
  const CaptureMeta m = example();
  EXPECT_EQ(m.name, "f0003-000123.png");
  auto back = CaptureMeta::from_json(m.to_json(), "m");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->to_json(), m.to_json());
}

TEST(CaptureMeta, BadRecordsAreRefusedNamingTheField) {
  auto refused = [](const std::string& text) {
    auto r = CaptureMeta::from_json(text, "upload");
    return r.ok() ? std::string("accepted") : r.error().message;
  };
  std::string j = example().to_json();
  auto with = [&](const std::string& from, const std::string& to) {
    std::string s = j;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  EXPECT_EQ(refused("[1]"), "upload: expected a JSON object");
  EXPECT_EQ(refused("{"), "upload: expected a JSON object");
  EXPECT_NE(refused(with("\"lat_deg\":34.2013", "\"lat_deg\":1000")).find("'lat_deg'"),
            std::string::npos);
  EXPECT_NE(refused(with("\"f0003-000123.png\"", "\"../../x.png\"")).find("'name'"),
            std::string::npos);
  EXPECT_NE(refused(with("\"f0003-000123.png\"", "\"f0004-000123.png\"")).find("does not match"),
            std::string::npos);
  EXPECT_NE(refused(with("\"seq\":123", "\"seq\":1.5")).find("'seq'"), std::string::npos);
  EXPECT_NE(refused(with("\"seq\":123,", "")).find("missing key 'seq'"), std::string::npos);
}

TEST(CaptureMeta, OnlyWellFormedNamesAreCaptureNames) {
  EXPECT_TRUE(is_capture_name("f0001-000001.png"));
  EXPECT_TRUE(is_capture_name("f12345-1234567.png"));
  for (const char* bad : {"", "f0001-000001.PNG", "f001-000001.png", "f0001-00001.png",
                          "../f0001-000001.png", "f0001/000001.png", "f0001-000001.png/",
                          "f0001-0000a1.png", "f00000000000000001-0000000000001.png"})
    EXPECT_FALSE(is_capture_name(bad)) << bad;
}

}  // namespace
}  // namespace aerie::payload
