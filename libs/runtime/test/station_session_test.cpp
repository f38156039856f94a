// The vehicle's side of the station's campaign and missions, against a real
// station on a loopback port: a mission is checked again on board, against
// this vehicle's limits, and one that fails is refused and reported to the
// station's event log; the campaign's state is what the station last said.
#include "aerie/runtime/station_session.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "aerie/station/server.hpp"

namespace aerie::runtime {
namespace {

namespace fs = std::filesystem;

class StationSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("aerie_session_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    auto v = load_vehicle_config(std::string(AERIE_SOURCE_DIR) + "/config/vehicles/pelican.yaml");
    ASSERT_TRUE(v.ok()) << v.error().message;
    vehicle_ = std::move(v).value();
    station::ServerOptions o;
    o.data_dir = dir_ / "station";
    o.port = 0;
    // A station that takes any mission (one set up for another vehicle):
    // the vehicle's own check is the last word.
    o.validate_mission = [](const std::string&, const std::string&) -> Result<std::string> {
      return std::string("unchecked");
    };
    o.initial_campaign = station::Campaign::kWaiting;
    server_ = std::move(station::Server::create(o)).value();
    server_->start();
    operator_ = std::move(station::StationClient::create(server_->url(),
                                                         server_->tokens().operator_token()))
                    .value();
  }
  void TearDown() override {
    operator_.reset();  // no keep-alive connection holds the server's stop
    server_.reset();
    fs::remove_all(dir_);
  }
  StationSession session() {
    auto link = std::make_unique<StationLink>(
        std::move(station::StationClient::create(server_->url(), server_->tokens().vehicle()))
            .value(),
        20.0, 0.05);
    return StationSession(std::move(link), vehicle_, 30.0, 0);
  }
  void upload(const std::string& text, const std::string& format = "yaml") {
    ASSERT_TRUE(operator_->post("/api/v1/mission?format=" + format, text, "text/plain").ok());
  }
  void command(const std::string& c) {
    ASSERT_TRUE(operator_->post("/api/v1/commands", "{\"command\":\"" + c + "\"}").ok());
  }
  static void tick(StationSession& s, double t_s) {
    s.step(Timestamp::from_seconds(t_s), true, nullptr,
           [](station::CheckIn& c) { c.state = "charging"; });
  }

  fs::path dir_;
  VehicleConfig vehicle_;
  std::unique_ptr<station::Server> server_;
  std::unique_ptr<station::StationClient> operator_;
};

const char* const kGood =
    "name: square\ncruise_speed_mps: 2.0\nrepeat: once\ncorner_tolerance_m: 1.5\n"
    "waypoints:\n  - {p: [0, 0, 8]}\n  - {p: [20, 0, 8]}\n  - {p: [20, 20, 8]}\n";
const char* const kTooFast =
    "name: dash\ncruise_speed_mps: 40.0\nrepeat: once\ncorner_tolerance_m: 1.5\n"
    "waypoints:\n  - {p: [0, 0, 8]}\n  - {p: [200, 0, 8]}\n";

TEST_F(StationSessionTest, TheCampaignIsWhatTheStationLastSaid) {
  StationSession s = session();
  EXPECT_FALSE(s.campaign());  // not heard yet: no takeoff
  tick(s, 0.0);
  EXPECT_EQ(s.campaign(), station::Campaign::kWaiting);
  command("start");
  tick(s, 10.0);  // no check-in due yet
  EXPECT_EQ(s.campaign(), station::Campaign::kWaiting);
  tick(s, 30.0);
  EXPECT_EQ(s.campaign(), station::Campaign::kRunning);
  command("pause");
  s.step(Timestamp::from_seconds(60.0), false, nullptr, [](station::CheckIn&) {});  // link down
  EXPECT_EQ(s.campaign(), station::Campaign::kRunning);
  tick(s, 60.05);
  EXPECT_EQ(s.campaign(), station::Campaign::kPaused);
}

TEST_F(StationSessionTest, AMissionBeyondTheVehiclesLimitsIsRefusedOnBoardAndReported) {
  StationSession s = session();
  upload(kTooFast);
  tick(s, 0.0);
  EXPECT_FALSE(s.take_mission());
  auto notes = s.take_notes();
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0].event, "mission_refused");
  EXPECT_NE(notes[0].detail.find("station mission version 1:"), std::string::npos)
      << notes[0].detail;
  EXPECT_NE(notes[0].detail.find("exceeds the vehicle limit"), std::string::npos)
      << notes[0].detail;
  const station::Reply events = operator_->get("/api/v1/events");
  EXPECT_NE(events.body.find("mission version 1 refused on board"), std::string::npos)
      << events.body;
  // Not fetched again; a newer, good one is taken.
  tick(s, 30.0);
  EXPECT_TRUE(s.take_notes().empty());
  upload(kGood);
  tick(s, 60.0);
  const auto m = s.take_mission();
  ASSERT_TRUE(m);
  EXPECT_EQ(m->name, "square");
  EXPECT_EQ(m->version, 2);
  EXPECT_FALSE(m->cyclic);
  ASSERT_TRUE(m->mission);
  EXPECT_GT(m->mission->duration(), 10.0);
  tick(s, 90.0);
  EXPECT_FALSE(s.take_mission());  // once
}

TEST_F(StationSessionTest, AQGroundControlPlanUploadIsFlownFromTheNextTakeoff) {
  StationSession s = session();
  std::ifstream in(std::string(AERIE_SOURCE_DIR) + "/config/missions/survey-qgc.plan");
  std::stringstream plan;
  plan << in.rdbuf();
  upload(plan.str(), "plan");
  tick(s, 0.0);
  const auto m = s.take_mission();
  ASSERT_TRUE(m);
  EXPECT_EQ(m->name, "station mission version 1");  // a plan has no name of its own
  ASSERT_TRUE(m->mission);
  EXPECT_GT(m->mission->duration(), 100.0);  // the whole survey
}

TEST_F(StationSessionTest, FlightReportsWaitForAnAnswer) {
  StationSession s = session();
  station::FlightReport f;
  f.number = 1;
  f.outcome = "pad";
  f.mission_name = "square";
  s.report_flight(f);
  s.step(Timestamp::from_seconds(0.0), false, nullptr, [](station::CheckIn&) {});
  EXPECT_EQ(operator_->get("/api/v1/flights").body.find("square"), std::string::npos);
  tick(s, 0.05);
  EXPECT_NE(operator_->get("/api/v1/flights").body.find("square"), std::string::npos);
}

TEST_F(StationSessionTest, AResumedRunDoesNotRepeatTheOperatorsEarlierActions) {
  sim::OperatorAction upload;
  upload.at_s = 5.0;
  upload.kind = sim::OperatorActionKind::kUploadMission;
  upload.mission_path = "square.yaml";
  upload.mission_text = kGood;
  sim::OperatorAction start;
  start.at_s = 15.0;
  start.kind = sim::OperatorActionKind::kStart;
  OperatorScript script(
      {upload, start},
      std::move(station::StationClient::create(server_->url(), server_->tokens().operator_token()))
          .value(),
      Timestamp::from_seconds(10.0));
  script.step(Timestamp::from_seconds(20.0));
  const auto notes = script.take_notes();
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0].event, "operator_command");
  EXPECT_EQ(notes[0].detail, "start");
  EXPECT_EQ(operator_->get("/api/v1/mission").status, 404);  // not uploaded again
}

}  // namespace
}  // namespace aerie::runtime
