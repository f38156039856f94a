// The onboard store: captures stay until acknowledged with their checksum,
// the quota drops acknowledged data only, and a reopen after a power loss
// recovers whatever had been written.
#include "aerie/payload/capture_store.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <fstream>

#include "aerie/core/durable_file.hpp"
#include "aerie/payload/png16.hpp"
#include "aerie/payload/sha256.hpp"

namespace aerie::payload {
namespace {

namespace fs = std::filesystem;

class CaptureStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("aerie_store_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::unique_ptr<CaptureStore> open(int64_t quota = int64_t{1} << 30) {
    auto s = CaptureStore::open(dir_ / "captures", (dir_ / "engine.sqlite").string(), quota);
    EXPECT_TRUE(s.ok()) << s.error().message;
    return s.ok() ? std::move(s).value() : nullptr;
  }
  // A capture of flight 1 with sequence number `seq`, its PNG about 2 kB.
  static std::pair<CaptureMeta, std::vector<uint8_t>> capture(int64_t seq) {
    CaptureMeta m;
    m.flight = 1;
    m.seq = seq;
    m.name = capture_name(1, seq);
    m.t_ns = seq * 1'000'000'000;
    m.width_px = 32;
    m.height_px = 32;
    Gray16 g{32, 32, std::vector<uint16_t>(1024), m.to_json()};
    uint64_t x = static_cast<uint64_t>(seq) * 0x9e3779b97f4a7c15ULL;
    for (auto& p : g.px) {
      x ^= x << 13, x ^= x >> 7, x ^= x << 17;
      p = static_cast<uint16_t>(x);
    }
    return {m, *encode_png16(g)};
  }
  fs::path dir_;
};

TEST_F(CaptureStoreTest, ACaptureStaysUntilTheStationAcknowledgesItsChecksum) {
  auto store = open();
  auto [m, png] = capture(1);
  ASSERT_EQ(*store->add(m, png), AddOutcome::kStored);
  auto pending = store->pending();
  ASSERT_TRUE(pending.ok());
  ASSERT_EQ(pending->size(), 1u);
  EXPECT_EQ((*pending)[0].sha256, sha256_hex(png.data(), png.size()));
  EXPECT_EQ(*store->read((*pending)[0]), png);
  EXPECT_FALSE(store->acknowledge(m.name, sha256_hex("something else")).ok());
  EXPECT_EQ(store->pending()->size(), 1u);
  ASSERT_TRUE(store->acknowledge(m.name, (*pending)[0].sha256).ok());
  EXPECT_TRUE(store->pending()->empty());
  EXPECT_FALSE(store->acknowledge("f0001-000009.png", (*pending)[0].sha256).ok());
  // A sequence number is never reused.
  EXPECT_FALSE(store->add(m, png).ok());
}

TEST_F(CaptureStoreTest, AFullStoreDropsAcknowledgedCapturesOldestFirstAndNothingElse) {
  const auto size = static_cast<int64_t>(capture(1).second.size());
  auto store = open(3 * size + size / 2);
  for (int64_t s = 1; s <= 3; ++s) {
    auto [m, png] = capture(s);
    ASSERT_EQ(*store->add(m, png), AddOutcome::kStored);
  }
  // Nothing acknowledged: the fourth is refused and the three are kept.
  auto [m4, png4] = capture(4);
  EXPECT_EQ(*store->add(m4, png4), AddOutcome::kRefusedFull);
  EXPECT_EQ(store->pending()->size(), 3u);
  EXPECT_EQ(store->refused(), 1);
  // The first two acknowledged: the fourth takes the oldest one's room only.
  const auto oldest = store->pending(2);
  ASSERT_TRUE(oldest.ok());
  for (const auto& c : *oldest) ASSERT_TRUE(store->acknowledge(c.meta.name, c.sha256).ok());
  auto [m5, png5] = capture(5);
  EXPECT_EQ(*store->add(m5, png5), AddOutcome::kStored);
  EXPECT_FALSE(fs::exists(dir_ / "captures" / capture_name(1, 1)));
  EXPECT_TRUE(fs::exists(dir_ / "captures" / capture_name(1, 2)));
  EXPECT_LE(store->used_bytes(), store->quota_bytes());
  EXPECT_EQ(store->pending()->size(), 2u);  // 3 and 5
  EXPECT_EQ(store->count(), 4);             // 1, 2, 3 and 5 were stored
  store.reset();
  EXPECT_EQ(open(3 * size + size / 2)->refused(), 1);  // the count outlives the process
}

TEST_F(CaptureStoreTest, AReopenRecoversWhatAPowerLossLeftBehind) {
  {
    auto store = open();
    for (int64_t s = 1; s <= 3; ++s) {
      auto [m, png] = capture(s);
      ASSERT_EQ(*store->add(m, png), AddOutcome::kStored);
    }
    auto first = (*store->pending())[0];
    ASSERT_TRUE(store->acknowledge(first.meta.name, first.sha256).ok());
  }
  // The power fails: a capture half written, one renamed into place but not
  // yet indexed, and an acknowledged capture deleted before the index knew.
  const fs::path cap = dir_ / "captures";
  std::ofstream(durable_temporary(cap / capture_name(1, 5))) << "half a capture";
  auto [m4, png4] = capture(4);
  ASSERT_TRUE(write_durably(cap / m4.name, png4).ok());
  fs::remove(cap / capture_name(1, 1));

  auto store = open();
  EXPECT_EQ(store->recovery().temporaries_removed, 1);
  EXPECT_EQ(store->recovery().reindexed, 1);
  EXPECT_TRUE(store->recovery().missing.empty());
  EXPECT_FALSE(fs::exists(durable_temporary(cap / capture_name(1, 5))));
  auto pending = store->pending();
  ASSERT_EQ(pending->size(), 3u);  // 2, 3 and the recovered 4
  EXPECT_EQ((*pending)[2].meta.to_json(), m4.to_json());
  EXPECT_EQ((*pending)[2].sha256, sha256_hex(png4.data(), png4.size()));
  EXPECT_EQ(store->next_seq(), 5);
  int64_t on_board = 0;
  for (const auto& c : *pending) on_board += c.bytes;
  EXPECT_EQ(store->used_bytes(), on_board);
}

TEST_F(CaptureStoreTest, AnUnacknowledgedCaptureWhoseFileIsGoneIsReported) {
  {
    auto store = open();
    auto [m, png] = capture(1);
    ASSERT_EQ(*store->add(m, png), AddOutcome::kStored);
  }
  fs::remove(dir_ / "captures" / capture_name(1, 1));
  auto store = open();
  ASSERT_EQ(store->recovery().missing.size(), 1u);
  EXPECT_EQ(store->recovery().missing[0], capture_name(1, 1));
}

}  // namespace
}  // namespace aerie::payload
