#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "aerie/mcap/reader.hpp"
#include "aerie/recording/csv_export.hpp"
#include "aerie/recording/flight_recorder.hpp"

namespace aerie::recording {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A folder of this test process's files, removed when it exits.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("aerie_recorder_test_" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

fs::path scratch(const std::string& name) {
  static const Scratch s;
  return s.dir / name;
}

runtime::RunTick tick_at(double t_s, bool airborne) {
  runtime::RunTick k;
  k.t = Timestamp::from_seconds(t_s);
  k.T_WB.p = Eigen::Vector3d(0.1 * t_s, -0.2, 1.0 + 1.0 / 3.0);
  k.T_WB.q =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * t_s, Eigen::Vector3d(1, 2, 3).normalized()));
  k.T_WE = k.T_WB;
  k.T_WE.p.x() += 0.05;
  k.airborne = airborne;
  k.state = airborne ? "mission" : "charging";
  k.master = airborne ? autonomy::MasterState::kMission : autonomy::MasterState::kCharging;
  k.variance = std::array<double, 9>{1, 2, 3, 4, 5, 6, 7, 8, 9};
  k.rotor_rpm = {5000, 5001, 5002, 5003};
  k.pad.measurements = static_cast<int>(t_s);  // a new pad measurement every second
  k.pad.initialised = t_s >= 1.0;
  return k;
}

// A short synthetic run: its layout, 5 s on the ground at 20 Hz, 5 s in the
// air, two camera frames and an event.
struct Recorded {
  fs::path file;
  std::array<uint64_t, kChannels> counts{};
};

Recorded record_run(const std::string& name) {
  Recorded r{scratch(name), {}};
  fs::remove(r.file);
  auto rec = FlightRecorder::open(r.file.string(), RecordOptions{});
  EXPECT_TRUE(rec.ok());
  runtime::RunSetup s;
  s.pad_size_m = 0.9;
  s.tags = {{1, 0.2, {}}};
  s.T_BC = runtime::FramePose{};
  s.planned_W = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 5)};
  (*rec)->setup(s);
  for (int i = 0; i < 200; ++i) (*rec)->tick(tick_at(0.05 * i, i >= 100));
  msgs::GrayImage image{64, 48, std::vector<uint8_t>(64 * 48)};
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = static_cast<uint8_t>(i * 7);
  runtime::FrameTag tag{3, {{{10, 10}, {20, 10}, {20, 20}, {10, 20}}}};
  (*rec)->frame(runtime::RunFrame{Timestamp::from_seconds(6.0), image, {tag}, true});
  (*rec)->frame(
      runtime::RunFrame{Timestamp::from_seconds(6.1), image, {}, false});  // < 1 s later: no image
  (*rec)->event({7.0, "pad_found", "landing", "landing", "a, \"quoted\" detail"});
  EXPECT_TRUE((*rec)->close().ok());
  r.counts = (*rec)->counts();
  return r;
}

TEST(FlightRecorder, AnIndependentPassOverTheFileFindsWhatTheRecorderCounted) {
  const Recorded r = record_run("counts.mcap");
  std::map<uint16_t, std::string> schemas, topics;
  std::map<std::string, uint64_t> seen;
  std::vector<json> truth, tf_body;
  mcap::ReadHandlers h;
  h.schema = [&](const mcap::Schema& s) {
    schemas[s.id] = s.name;
    EXPECT_EQ(s.encoding, "jsonschema");
    EXPECT_FALSE(json::parse(s.data.begin(), s.data.end(), nullptr, false).is_discarded());
  };
  h.channel = [&](const mcap::Channel& c) { topics[c.id] = c.topic; };
  h.message = [&](const mcap::Message& m) {
    const json j = json::parse(m.data.begin(), m.data.end());
    const std::string& topic = topics[m.channel_id];
    ++seen[topic];
    if (topic == "/truth/pose") truth.push_back(j);
    if (topic == "/tf" && j["child_frame_id"] == "body") tf_body.push_back(j);
  };
  auto tally = mcap::read_file(r.file.string(), h);
  ASSERT_TRUE(tally.ok()) << tally.error().message;
  EXPECT_TRUE(tally->has_summary);
  EXPECT_TRUE(tally->finished);
  EXPECT_EQ(schemas.size(), static_cast<size_t>(kMessageTypes));
  for (const ChannelInfo& c : channels())
    EXPECT_EQ(seen[std::string(c.topic)], r.counts[static_cast<size_t>(c.channel)]) << c.topic;
  // 5 s on the ground at 1 Hz, then every tick of 5 s in the air.
  EXPECT_EQ(seen["/truth/pose"], 5u + 100u);
  EXPECT_EQ(seen["/camera/image"], 1u);       // the landing frame; the next one is too soon
  EXPECT_EQ(seen["/camera/detections"], 1u);  // and the second frame found no tag
  EXPECT_EQ(seen["/autonomy/events"], 1u);
  EXPECT_EQ(seen["/autonomy/state"], 2u);  // charging, then mission
  // The transform world -> body is the truth's pose, bit for bit.
  ASSERT_EQ(truth.size(), tf_body.size());
  for (size_t i = 0; i < truth.size(); ++i) {
    EXPECT_EQ(truth[i]["pose"]["position"], tf_body[i]["translation"]);
    EXPECT_EQ(truth[i]["pose"]["orientation"], tf_body[i]["rotation"]);
  }
  const runtime::RunTick last = tick_at(0.05 * 199, true);
  EXPECT_EQ(truth.back()["pose"]["position"]["z"].get<double>(), last.T_WB.p.z());
  EXPECT_EQ(truth.back()["pose"]["orientation"]["w"].get<double>(), last.T_WB.q.w());
}

TEST(FlightRecorder, TheSameRunGivesTheSameBytes) {
  const Recorded a = record_run("a.mcap");
  const Recorded b = record_run("b.mcap");
  std::ifstream fa(a.file, std::ios::binary), fb(b.file, std::ios::binary);
  const std::string ba((std::istreambuf_iterator<char>(fa)), {}),
      bb((std::istreambuf_iterator<char>(fb)), {});
  EXPECT_FALSE(ba.empty());
  EXPECT_EQ(ba, bb);
}

TEST(FlightRecorder, RefusesAnExistingFileADirectoryAndBadOptions) {
  const fs::path file = scratch("exists.mcap");
  std::ofstream(file) << "keep me";
  auto r = FlightRecorder::open(file.string(), RecordOptions{});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("exists already"), std::string::npos);
  std::ifstream in(file);
  std::string kept;
  std::getline(in, kept);
  EXPECT_EQ(kept, "keep me");
  EXPECT_FALSE(FlightRecorder::open(fs::temp_directory_path().string(), RecordOptions{}).ok());
  RecordOptions bad;
  bad.image_rate_hz = std::nan("");
  EXPECT_FALSE(FlightRecorder::open(scratch("bad.mcap").string(), bad).ok());
}

TEST(CsvExport, OneFilePerChannelWithTheImagesBeside) {
  const Recorded r = record_run("export.mcap");
  const fs::path dir = scratch("export_csv");
  fs::remove_all(dir);
  auto t = export_csv(r.file.string(), dir.string());
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->rows.at("/truth/pose"), 105u);
  EXPECT_EQ(t->images, 1u);
  std::ifstream pose(dir / "truth_pose.csv");
  std::string header, first;
  std::getline(pose, header);
  std::getline(pose, first);
  EXPECT_EQ(header.rfind("log_time_s,timestamp.sec,timestamp.nsec,frame_id,pose.position.x", 0), 0u)
      << header;
  EXPECT_EQ(first.rfind("0,0,0,world,0,", 0), 0u) << first;
  std::ifstream images(dir / "camera_image.csv");
  std::getline(images, header);
  std::string row;
  std::getline(images, row);
  const std::string name = "camera_image/6000000000.jpeg";
  EXPECT_NE(row.find(name), std::string::npos) << row;
  std::ifstream jpeg(dir / name, std::ios::binary);
  EXPECT_EQ(jpeg.get(), 0xFF);
  EXPECT_EQ(jpeg.get(), 0xD8);  // a JPEG's start-of-image marker
  std::ifstream events(dir / "autonomy_events.csv");
  std::getline(events, header);
  std::getline(events, row);
  EXPECT_NE(row.find("\"pad_found (a, \"\"quoted\"\" detail)\""), std::string::npos) << row;
}

TEST(CsvExport, MessagesThatAreNotObjectsOrNestTooDeepAreRefused) {
  for (const std::string& body :
       {std::string("[1, 2]"), "{\"a\":" + std::string(200, '[') + std::string(200, ']') + "}"}) {
    const fs::path file = scratch("hostile.mcap");
    std::vector<uint8_t> bytes;
    mcap::Writer w(
        [&](std::span<const uint8_t> b) { bytes.insert(bytes.end(), b.begin(), b.end()); },
        mcap::WriterOptions{});
    w.add_schema({1, "x", "jsonschema", {'{', '}'}});
    w.add_channel({1, 1, "/x", "json", {}});
    w.write({1, 0, 5, 5, std::span(reinterpret_cast<const uint8_t*>(body.data()), body.size())});
    w.close();
    std::ofstream(file, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
    auto r = export_csv(file.string(), scratch("hostile_csv").string());
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("channel /x: the message at"), std::string::npos)
        << r.error().message;
  }
}

TEST(McapReader, AFileCutAtARecordIsReadUpToTheCutAndSaidToBeUnfinished) {
  const Recorded r = record_run("unfinished.mcap");
  std::ifstream in(r.file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  // Walk the records from after the magic to the DataEnd (opcode 0x0F): the
  // file as a killed run would have left it, every chunk whole.
  size_t at = 8;
  while (at + 9 <= bytes.size() && static_cast<uint8_t>(bytes[at]) != 0x0F) {
    uint64_t length = 0;
    for (int i = 0; i < 8; ++i)
      length |= uint64_t{static_cast<uint8_t>(bytes[at + 1 + static_cast<size_t>(i)])} << (8 * i);
    at += 9 + length;
  }
  ASSERT_LT(at, bytes.size());
  const fs::path cut = scratch("unfinished_cut.mcap");
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, at);
  uint64_t messages = 0;
  mcap::ReadHandlers h;
  h.message = [&](const mcap::Message&) { ++messages; };
  auto t = mcap::read_file(cut.string(), h);
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_FALSE(t->finished);
  uint64_t recorded = 0;
  for (uint64_t n : r.counts) recorded += n;
  EXPECT_EQ(messages, recorded);
}

TEST(McapReader, ACutOrCorruptedFileIsOneSentence) {
  const Recorded r = record_run("cut.mcap");
  std::ifstream in(r.file, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const fs::path cut = scratch("cut_short.mcap");
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  auto a = mcap::read_file(cut.string(), {});
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("cut_short.mcap: at byte"), std::string::npos)
      << a.error().message;
  std::string flipped = bytes;
  flipped[bytes.size() / 3] = static_cast<char>(flipped[bytes.size() / 3] ^ 0x40);
  const fs::path bad = scratch("flipped.mcap");
  std::ofstream(bad, std::ios::binary) << flipped;
  EXPECT_FALSE(mcap::read_file(bad.string(), {}).ok());
  const fs::path junk = scratch("junk.mcap");
  std::ofstream(junk) << "not an mcap file at all";
  auto c = mcap::read_file(junk.string(), {});
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().message.find("not an MCAP file"), std::string::npos);
}

}  // namespace
}  // namespace aerie::recording
