// The station's catalogue: uploads resume at the byte the disk holds, a
// wrong checksum is refused, a capture is kept once, and a restart after
// a kill finds its partial uploads.
#include "aerie/station/catalogue.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include "aerie/payload/sha256.hpp"

namespace aerie::station {
namespace {

namespace fs = std::filesystem;

class CatalogueTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("aerie_catalogue_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::unique_ptr<Catalogue> open() {
    auto c = Catalogue::open(dir_);
    EXPECT_TRUE(c.ok()) << c.error().message;
    return std::move(c).value();
  }
  static payload::CaptureMeta meta(int64_t seq) {
    payload::CaptureMeta m;
    m.flight = 2;
    m.seq = seq;
    m.name = payload::capture_name(2, seq);
    m.width_px = m.height_px = 8;
    return m;
  }
  fs::path dir_;
};

TEST_F(CatalogueTest, AnUploadResumesWhereTheDiskLeftItAndIsVerifiedAtTheEnd) {
  const std::string data(10000, 'x');
  const std::string sha = payload::sha256_hex(data);
  {
    auto c = open();
    auto a = c->announce(meta(1), sha, 10000);
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(a->record.state, UploadState::kPartial);
    auto s = c->append(meta(1).name, 0, std::string_view(data).substr(0, 4000));
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s->record.received, 4000);
  }  // the station is killed here
  auto c = open();
  EXPECT_EQ(c->resumed_uploads(), 1);
  auto again = c->announce(meta(1), sha, 10000);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->record.received, 4000);
  // A chunk at the wrong offset is refused with the right one.
  auto wrong = c->append(meta(1).name, 3000, std::string_view(data).substr(3000, 1000));
  EXPECT_EQ(wrong->refusal, UploadRefusal::kOffset);
  EXPECT_EQ(wrong->record.received, 4000);
  auto done = c->append(meta(1).name, 4000, std::string_view(data).substr(4000));
  ASSERT_TRUE(done.ok());
  EXPECT_EQ(done->record.state, UploadState::kComplete);
  auto file = c->capture_file(done->record);
  ASSERT_TRUE(file.ok());
  EXPECT_EQ(std::string(file->begin(), file->end()), data);
  // Announced again (an acknowledgement lost): complete, nothing to send.
  EXPECT_EQ(c->announce(meta(1), sha, 10000)->record.state, UploadState::kComplete);
}

TEST_F(CatalogueTest, BytesThatDoNotMatchTheChecksumAreRefusedAndStartOver) {
  auto c = open();
  const std::string data(100, 'y');
  ASSERT_TRUE(c->announce(meta(1), payload::sha256_hex("something else"), 100).ok());
  auto s = c->append(meta(1).name, 0, data);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->refusal, UploadRefusal::kChecksum);
  EXPECT_EQ((*c->capture(meta(1).name))->state, UploadState::kAbsent);
}

TEST_F(CatalogueTest, ANameOrSequenceNumberBelongsToOneCapture) {
  auto c = open();
  ASSERT_TRUE(c->announce(meta(1), payload::sha256_hex("a"), 1).ok());
  EXPECT_EQ(c->announce(meta(1), payload::sha256_hex("b"), 1)->refusal, UploadRefusal::kConflict);
  EXPECT_EQ(c->announce(meta(1), payload::sha256_hex("a"), 2)->refusal, UploadRefusal::kConflict);
  EXPECT_EQ(c->announce(meta(1), payload::sha256_hex("a"), 0)->refusal, UploadRefusal::kTooLarge);
  EXPECT_EQ(c->append(meta(1).name, 0, "ab")->refusal, UploadRefusal::kTooLarge);
  EXPECT_EQ(c->append(meta(2).name, 0, "a")->refusal, UploadRefusal::kUnknown);
}

TEST_F(CatalogueTest, TheSameBytesUnderTwoNamesAreStoredOnce) {
  auto c = open();
  const std::string data = "same bytes";
  const std::string sha = payload::sha256_hex(data);
  for (int64_t seq : {1, 2}) {
    ASSERT_TRUE(c->announce(meta(seq), sha, static_cast<int64_t>(data.size())).ok());
    ASSERT_EQ(c->append(meta(seq).name, 0, data)->record.state, UploadState::kComplete);
  }
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir_ / "captures"))
    files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1);
  EXPECT_EQ(c->captures()->size(), 2u);
}

TEST_F(CatalogueTest, MissionsAreVersionedAndTheCampaignPersists) {
  {
    auto c = open();
    EXPECT_FALSE(*c->mission());
    EXPECT_EQ(*c->put_mission("a", "name: a", "yaml"), 1);
    EXPECT_EQ(*c->put_mission("b", "name: b", "yaml"), 2);
    ASSERT_TRUE(c->set_campaign(Campaign::kPaused).ok());
  }
  auto c = open();
  EXPECT_EQ((*c->mission())->version, 2);
  EXPECT_EQ((*c->mission())->name, "b");
  EXPECT_EQ(*c->campaign(), Campaign::kPaused);
}

}  // namespace
}  // namespace aerie::station
