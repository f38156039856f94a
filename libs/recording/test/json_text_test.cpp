#include "aerie/recording/json_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "../src/messages.hpp"
#include "aerie/recording/channels.hpp"

namespace aerie::recording {
namespace {

TEST(Json, WritesNestedObjectsAndArraysThatAParserReads) {
  Json j;
  j.begin().key("x").number(1.5).key("ids").begin_array().integer(3).integer(-4).end();
  j.key("inner").begin().key("ok").boolean(true).key("name").string("a\"b\\c\n\x01").end().end();
  EXPECT_EQ(j.text(), R"({"x":1.5,"ids":[3,-4],"inner":{"ok":true,"name":"a\"b\\c\n\u0001"}})");
  const auto parsed = nlohmann::json::parse(j.text());
  EXPECT_EQ(parsed["inner"]["name"], "a\"b\\c\n\x01");
}

TEST(Json, NumbersReadBackToTheSameDoubleAndNonFiniteOnesAreNull) {
  const double values[] = {0.1,           1.0 / 3.0, -2.5e-300,
                           6.02214076e23, 0.0,       std::numeric_limits<double>::denorm_min()};
  for (double v : values) {
    Json j;
    j.begin_array().number(v).end();
    EXPECT_EQ(nlohmann::json::parse(j.text())[0].get<double>(), v) << j.text();
  }
  Json j;
  j.begin_array().number(std::nan("")).number(INFINITY).end();
  EXPECT_EQ(j.text(), "[null,null]");
}

TEST(Base64, RoundTripsEveryLengthAndRefusesJunk) {
  std::vector<uint8_t> bytes;
  for (int n = 0; n < 10; ++n) {
    std::string text;
    detail::append_base64(text, bytes.data(), bytes.size());
    EXPECT_EQ(text.size() % 4, 0u);
    std::vector<uint8_t> back;
    ASSERT_TRUE(detail::decode_base64(text, back)) << text;
    EXPECT_EQ(back, bytes);
    bytes.push_back(static_cast<uint8_t>(37 * n + 200));
  }
  std::string known;
  const uint8_t man[] = {'M', 'a', 'n', 'y'};
  detail::append_base64(known, man, 4);
  EXPECT_EQ(known, "TWFueQ==");  // RFC 4648 style padding
  std::vector<uint8_t> out;
  EXPECT_FALSE(detail::decode_base64("TWF", out));
  EXPECT_FALSE(detail::decode_base64("TW!u", out));
}

TEST(Channels, EverySchemaIsAJsonSchemaObjectWithItsName) {
  for (int i = 0; i < kMessageTypes; ++i) {
    const auto t = static_cast<MessageType>(i);
    const auto schema = nlohmann::json::parse(json_schema(t));
    EXPECT_EQ(schema["type"], "object");
    EXPECT_EQ(schema["title"], std::string(schema_name(t)));
    EXPECT_FALSE(schema["required"].empty());
  }
  EXPECT_EQ(info(Channel::kTf).topic, "/tf");
  EXPECT_EQ(schema_name(info(Channel::kGps).type), "foxglove.LocationFix");
}

}  // namespace
}  // namespace aerie::recording
