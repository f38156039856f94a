// The vehicle's link to a real station on a loopback port: the byte budget
// of each tick, a transfer cut by the link and resumed at the station's byte
// count, acknowledgements only on a matching checksum, and a refused capture
// that does not hold up the others.
#include "aerie/runtime/station_link.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include "aerie/payload/png16.hpp"
#include "aerie/payload/sha256.hpp"
#include "aerie/station/server.hpp"

namespace aerie::runtime {
namespace {

namespace fs = std::filesystem;

class StationLinkTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("aerie_link_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    station::ServerOptions o;
    o.data_dir = dir_ / "station";
    o.port = 0;
    server_ = std::move(station::Server::create(o)).value();
    server_->start();
    store_ = std::move(payload::CaptureStore::open(
                           dir_ / "payload", (dir_ / "engine.sqlite").string(), int64_t{1} << 30))
                 .value();
  }
  void TearDown() override {
    server_.reset();
    store_.reset();
    fs::remove_all(dir_);
  }
  // A capture of about `bytes` of incompressible PNG data.
  void add_capture(int px) {
    payload::CaptureMeta m;
    m.flight = 1;
    m.seq = store_->next_seq();
    m.name = payload::capture_name(1, m.seq);
    m.width_px = m.height_px = px;
    payload::Gray16 g{px, px, std::vector<uint16_t>(static_cast<size_t>(px) * px), m.to_json()};
    uint64_t x = static_cast<uint64_t>(m.seq) * 0x9e3779b97f4a7c15ULL;
    for (auto& p : g.px) {
      x ^= x << 13, x ^= x >> 7, x ^= x << 17;
      p = static_cast<uint16_t>(x);
    }
    ASSERT_EQ(*store_->add(m, *payload::encode_png16(g, 0)), payload::AddOutcome::kStored);
  }
  StationLink link(double mbps) {
    return StationLink(
        std::move(station::StationClient::create(server_->url(), server_->tokens().vehicle()))
            .value(),
        mbps, 0.05);
  }
  fs::path dir_;
  std::unique_ptr<station::Server> server_;
  std::unique_ptr<payload::CaptureStore> store_;
};

TEST_F(StationLinkTest, EachTickSendsAtMostItsShareOfTheLinksThroughput) {
  add_capture(256);  // about 131 kB
  const int64_t bytes = (*store_->pending())[0].bytes;
  StationLink l = link(8.0);  // 1 MB/s: 50 kB a tick
  int ticks = 0;
  while (store_->pending()->size() == 1 && ticks < 100) {
    l.step(Timestamp::from_seconds(ticks * 0.05), true, *store_);
    ++ticks;
  }
  EXPECT_EQ(ticks, static_cast<int>((bytes + 49999) / 50000));
  EXPECT_EQ(l.tally().downlinked, 1);
  EXPECT_NEAR(l.tally().downlink_s, static_cast<double>(bytes) / 1e6, 1e-9);
}

TEST_F(StationLinkTest, ALostLinkResumesWhereTheStationsCopyEnds) {
  add_capture(256);
  add_capture(64);
  StationLink l = link(8.0);
  l.step(Timestamp::from_seconds(0.0), true, *store_);    // 50 kB of the first
  l.step(Timestamp::from_seconds(0.05), false, *store_);  // the link drops
  EXPECT_EQ(l.tally().interruptions, 1);
  // A reset of the vehicle's computer: a new link that knows nothing.
  StationLink again = link(8.0);
  for (int k = 0; k < 10 && !store_->pending()->empty(); ++k)
    again.step(Timestamp::from_seconds(1.0 + k * 0.05), true, *store_);
  EXPECT_TRUE(store_->pending()->empty());
  EXPECT_EQ(again.tally().downlinked, 2);
  // The first capture's 50 kB were not sent twice: its rest and the second.
  const int64_t total = (*store_->all())[0].bytes + (*store_->all())[1].bytes;
  EXPECT_NEAR(again.tally().downlink_s, static_cast<double>(total - 50000) / 1e6, 1e-9);
  // The station holds both, complete, with their checksums.
  auto c = station::StationClient::create(server_->url(), server_->tokens().operator_token());
  const auto all = store_->all();
  ASSERT_TRUE(all.ok());
  for (const auto& cap : *all) {
    const auto r = (*c)->get("/api/v1/captures/" + cap.meta.name);
    EXPECT_NE(r.body.find("\"state\":\"complete\""), std::string::npos) << r.body;
    EXPECT_NE(r.body.find(cap.sha256), std::string::npos);
  }
}

TEST_F(StationLinkTest, ARefusedCaptureWaitsAndTheOthersGoOn) {
  add_capture(16);
  add_capture(16);
  // The station already holds the first name with other bytes (another
  // vehicle's, say): it refuses it, and the second is sent all the same.
  {
    auto c = station::StationClient::create(server_->url(), server_->tokens().vehicle());
    payload::StoredCapture other = (*store_->pending())[0];
    other.sha256 = payload::sha256_hex("other bytes");
    ASSERT_TRUE((*c)->announce(other).ok());
  }
  StationLink l = link(20.0);
  for (int k = 0; k < 5; ++k) l.step(Timestamp::from_seconds(k * 0.05), true, *store_);
  EXPECT_EQ(l.tally().downlinked, 1);
  ASSERT_TRUE(l.last_error());
  EXPECT_NE(l.last_error()->find("409"), std::string::npos) << *l.last_error();
  const auto left = store_->pending();
  ASSERT_EQ(left->size(), 1u);
  EXPECT_EQ((*left)[0].meta.seq, 1);  // kept on board, not dropped
}

}  // namespace
}  // namespace aerie::runtime
